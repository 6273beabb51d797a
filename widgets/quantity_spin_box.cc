#include "widgets/quantity_spin_box.h"

#include <QEvent>
#include <QKeyEvent>
#include <QLineEdit>
#include <cmath>
#include <limits>

namespace flexdyn::widgets {
namespace {

int NextSession() {
  static int counter = 0;
  return ++counter;
}

}  // namespace

QuantitySpinBox::QuantitySpinBox(const io::FieldDescriptor* field, bool check_range, QWidget* parent)
    : QDoubleSpinBox(parent), field_(field), check_range_(check_range) {
  setDecimals(300);  // QDoubleSpinBox rounds setValue() to `decimals`: keep tiny values (1e-20) exact
  const double big = std::numeric_limits<double>::max();
  setRange(check_range && field->min ? *field->min : -big, check_range && field->max ? *field->max : big);
  setKeyboardTracking(false);
  setAccelerated(true);
  setCorrectionMode(QAbstractSpinBox::CorrectToPreviousValue);
  connect(lineEdit(), &QLineEdit::textEdited, this, &QuantitySpinBox::onTextEdited);
  connect(this, qOverload<double>(&QDoubleSpinBox::valueChanged), this, [this](double v) {
    // Steps of about 1 % of the value, at least 1e-3 of the SI unit.
    const double magnitude = std::abs(v) > 0 ? std::pow(10.0, std::floor(std::log10(std::abs(v))) - 1) : 0.1;
    setSingleStep(std::max(magnitude, 1e-12));
  });
}

bool QuantitySpinBox::parse(const QString& text, double* value, QString* error) const {
  io::FieldDescriptor field = *field_;
  if (!check_range_) field.min.reset(), field.max.reset();
  if (field.kind == io::FieldKind::kVector3)
    field.kind = field.dimension == io::kDimensionless ? io::FieldKind::kNumber : io::FieldKind::kQuantity;
  io::FieldValue parsed;
  std::string message, hint;
  if (!io::ParseFieldText(field, text.trimmed().toStdString(), &parsed, &message, &hint)) {
    if (error) *error = QString::fromStdString(message + (hint.empty() ? "" : " (" + hint + ")"));
    return false;
  }
  *value = std::get<double>(parsed);
  return true;
}

QValidator::State QuantitySpinBox::validate(QString& text, int&) const {
  double v = 0.0;
  return parse(text, &v, nullptr) ? QValidator::Acceptable : QValidator::Intermediate;
}

double QuantitySpinBox::valueFromText(const QString& text) const {
  double v = value();
  parse(text, &v, nullptr);
  return v;
}

QString QuantitySpinBox::textFromValue(double value) const { return QString::number(value, 'g', 12); }

void QuantitySpinBox::fixup(QString& text) const { text = textFromValue(value()); }

void QuantitySpinBox::onTextEdited(const QString& text) {
  double v = 0.0;
  QString error;
  const bool ok = parse(text, &v, &error);
  setStyleSheet(ok ? "" : "QDoubleSpinBox { background: #ffd6d6; }");
  setToolTip(ok ? QString::fromStdString(field_->help) : error);
  emit inputError(ok ? QString() : error);
}

bool QuantitySpinBox::event(QEvent* event) {
  switch (event->type()) {
    case QEvent::MouseButtonPress:
    case QEvent::Wheel:
      session_ = NextSession();
      break;
    case QEvent::KeyPress:
      if (!static_cast<QKeyEvent*>(event)->isAutoRepeat()) session_ = NextSession();
      break;
    case QEvent::FocusOut:
      setStyleSheet("");
      emit inputError(QString());
      break;
    default:
      break;
  }
  return QDoubleSpinBox::event(event);
}

}  // namespace flexdyn::widgets
