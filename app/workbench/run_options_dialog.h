#pragma once
// Run options (flexdyn-cli simulate's: t_end, output step, tolerances, maximum step, method,
// --conventional), defaulting to the model's `simulation:` section. Values are checked by the
// core's CheckSimulationOptions, so the dialog accepts exactly what a run accepts.
#include <QDialog>

#include "app/workbench/run_manager.h"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;

namespace flexdyn::workbench {

class RunOptionsDialog : public QDialog {
  Q_OBJECT
 public:
  /// `model_defaults`: the document's `simulation:` section ("Model defaults" restores it).
  RunOptionsDialog(const RunOptions& options, const SimulationSpec& model_defaults,
                   QWidget* parent = nullptr);

  RunOptions options() const;
  /// The problems CheckSimulationOptions finds in the entered values (empty if none).
  QString problems() const;

  QLineEdit* tEndEdit() const { return t_end_; }

 private:
  void setOptions(const RunOptions& options);
  void updateProblems();

  SimulationSpec model_defaults_;
  QLineEdit *t_end_, *output_step_, *rtol_, *atol_, *max_step_;
  QComboBox* method_;
  QCheckBox* conventional_;
  QLabel* problems_;
};

}  // namespace flexdyn::workbench
