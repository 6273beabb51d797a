#pragma once
// The Transfer functions dock (issue 12 §3): a SISO transfer function of the current linear
// model, set up by name — one input/output channel, or a report type I..VII (CR-144020 ch. III)
// of the plant/controller loop — with its poles, zeros, root gain, Bode gain and relative degree
// (what `flexdyn-cli tf` prints) and its pole-zero map. Several can be kept; the kept and checked ones are what the
// frequency-response and root-locus panels show.
#include <QWidget>
#include <vector>

#include "app/workbench/linear_analysis.h"
#include "core/linear/transfer_function.h"

class QComboBox;
class QLabel;
class QListWidget;
class QPlainTextEdit;
class QPushButton;

namespace flexdyn::widgets {
class SPlanePlot;
}  // namespace flexdyn::widgets

namespace flexdyn::workbench {

/// A transfer function set up in the panel.
struct KeptTransferFunction {
  QString label;          ///< e.g. "III: R_T:wheel.rw1.torque -> wheel.rw1.torque"
  QString type_name;      ///< "channel" or "I".."VII", as flexdyn-cli tf prints "type"
  linear::StateSpace siso;
  linear::TransferFunction tf;
  QString operating_point;  ///< the linear model's description
};

class TransferFunctionPanel : public QWidget {
  Q_OBJECT
 public:
  explicit TransferFunctionPanel(LinearAnalysis* analysis, QWidget* parent = nullptr);

  /// Sets up and computes: `type` is "channel" or "I".."VII"; input/output by name or 1-based
  /// index (flexdyn-cli --input/--output). Returns false with the reason shown.
  bool compute(const QString& type, const QString& input, const QString& output);
  /// Keeps the last computed transfer function in the list (checked). Returns its index.
  int keepCurrent();
  const KeptTransferFunction* current() const { return current_ ? &*current_ : nullptr; }
  const std::vector<KeptTransferFunction>& kept() const { return kept_; }
  /// Kept transfer functions that are checked (overlaid in the plots).
  std::vector<const KeptTransferFunction*> checked() const;
  QLabel* statusLabel() const { return status_; }
  QComboBox* typeBox() const { return type_; }
  QComboBox* inputBox() const { return input_; }
  QComboBox* outputBox() const { return output_; }
  /// The pole-zero map of the current transfer function.
  widgets::SPlanePlot* poleZeroMap() const { return pole_zero_; }

 signals:
  /// A transfer function was computed (the current one changed).
  void currentChanged();
  /// The set of checked kept transfer functions changed.
  void checkedChanged();

 private:
  void refillChannels();
  void showResult();

  LinearAnalysis* analysis_;
  QComboBox* type_;
  QComboBox* input_;
  QComboBox* output_;
  QPushButton* compute_button_;
  QPushButton* keep_button_;
  QLabel* status_;
  QPlainTextEdit* result_;
  QListWidget* list_;
  widgets::SPlanePlot* pole_zero_;
  std::optional<KeptTransferFunction> current_;
  std::vector<KeptTransferFunction> kept_;
};

}  // namespace flexdyn::workbench
