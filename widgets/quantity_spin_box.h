#pragma once
// A spin box for one SI quantity of the model format. It shows the value in SI (the unit in a
// label beside it) and accepts any text the model file accepts for the field ("5 rpm",
// "30 deg", "1.2 km"), converted by the file reader's own code (io::ParseFieldText). Text that
// the reader would reject is flagged while it is typed (red, the reader's message as tool tip
// and through inputError()).
#include <QDoubleSpinBox>

#include "core/io/spec_fields.h"

namespace flexdyn::widgets {

class QuantitySpinBox : public QDoubleSpinBox {
  Q_OBJECT
 public:
  /// `field` must outlive the box (the io tables are static). Vector components pass a field
  /// whose range is ignored.
  QuantitySpinBox(const io::FieldDescriptor* field, bool check_range, QWidget* parent = nullptr);

  QValidator::State validate(QString& text, int& pos) const override;
  double valueFromText(const QString& text) const override;
  QString textFromValue(double value) const override;
  void fixup(QString& text) const override;
  /// An edit session: consecutive changes in one press-and-hold, or one typed value, share it.
  int session() const { return session_; }

 signals:
  void inputError(const QString& message);  ///< "" when the text is fine again

 protected:
  bool event(QEvent* event) override;

 private:
  bool parse(const QString& text, double* value, QString* error) const;
  void onTextEdited(const QString& text);
  const io::FieldDescriptor* field_;
  bool check_range_;
  int session_ = 0;
};

}  // namespace flexdyn::widgets
