#pragma once
// The editor of one function-of-time field (io::FieldKind kLoadFunction: a load component or a
// wheel torque; kTimeFunction: prescribed hinge motion): the model file's `type:` in a combo
// box, the chosen type's parameters as QuantitySpinBox rows (typed units such as "5 deg" or
// "0.5 Hz" converted by the reader's code), its list (polynomial coefficients, table rows) as
// one line of text, a prescribed table's `after_end` choice, and a small preview of the function
// over [0, t_end]. Rows and units come from core/io/function_fields.h; the preview plots
// samples the core evaluated (core/model/function_samples.h), or the core's message if the
// function is inconsistent.
// The editor reports edits through valueEdited() and never changes a spec itself.
#include <QWidget>
#include <string>
#include <vector>

#include "core/io/function_fields.h"

class QComboBox;
class QFormLayout;
class QLabel;
class QLineEdit;

namespace flexdyn::widgets {

class QuantitySpinBox;
class TimeHistoryPlot;

class TimeFunctionEditor : public QWidget {
  Q_OBJECT
 public:
  /// `field` (kind kLoadFunction or kTimeFunction) must outlive the editor (the io tables are
  /// static); its dimension is the unit of the function's value.
  explicit TimeFunctionEditor(const io::FieldDescriptor* field, QWidget* parent = nullptr);
  ~TimeFunctionEditor() override;

  /// Shows `value` (a LoadFunctionSpec or TimeFunctionSpec, as the field's kind) without
  /// emitting anything. The parameter rows are rebuilt only if the type changed, and a list
  /// being typed keeps its text.
  void setValue(const io::FieldValue& value);
  const io::FieldValue& value() const { return value_; }
  /// The preview spans [0, t_end] (s; the model's simulation.t_end). t_end <= 0 is ignored.
  void setTimeSpan(double t_end);
  double timeSpan() const { return t_end_; }

  // The parts, for tests and focus.
  QComboBox* typeBox() const { return type_box_; }
  /// The spin box of a scalar parameter of the current type ("amplitude"), or nullptr.
  QuantitySpinBox* parameterBox(const std::string& key) const;
  /// The list's text field (polynomial, table), or nullptr for other types.
  QLineEdit* listEdit() const { return list_; }
  /// Prescribed tables only: `after_end` (item data: the TimeFunctionSpec::AfterEnd as int;
  /// the first item is "not given"), or nullptr for other types and for load functions.
  QComboBox* afterEndBox() const { return after_end_; }
  /// What the table does past its last row when that matters for [0, t_end] ("" otherwise):
  /// the default's warning, or that a run past the table is refused.
  QString afterEndNote() const;
  TimeHistoryPlot* preview() const { return plot_; }
  /// The core's message when the function is inconsistent, else "".
  QString previewMessage() const { return preview_error_; }

 signals:
  /// The user changed the function. `session` > 0: part of a continuing spin-box drag (merge).
  void valueEdited(const io::FieldValue& value, int session);
  /// A typed parameter or list the reader would reject ("" when the text is fine again).
  void inputError(const QString& message);

 private:
  void buildRows();
  void updateRows();
  void updatePreview();
  void onTypeActivated(int index);
  void onParameterChanged(size_t index, double value);
  void onListTextEdited(const QString& text);
  void onListEditingFinished();
  void onAfterEndActivated(int index);
  void updateAfterEndNote();
  void markList(const QString& message);  // red with the message as tool tip, or normal

  const io::FieldDescriptor* field_;
  io::FieldValue value_;
  std::string type_;  // the type the rows show
  double t_end_ = 10.0;
  // The boxes point at the descriptors in params_: rows_ is deleted before params_ changes.
  std::vector<io::FunctionParameter> params_;
  std::vector<QuantitySpinBox*> boxes_;
  QComboBox* type_box_ = nullptr;
  QWidget* rows_ = nullptr;
  QLineEdit* list_ = nullptr;
  QComboBox* after_end_ = nullptr;
  QLabel* after_end_note_ = nullptr;
  TimeHistoryPlot* plot_ = nullptr;
  QLabel* message_ = nullptr;
  QString preview_error_;
};

}  // namespace flexdyn::widgets
