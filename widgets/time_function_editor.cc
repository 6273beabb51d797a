#include "widgets/time_function_editor.h"

#include <QComboBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QSignalBlocker>
#include <QVBoxLayout>
#include <qwt_plot_curve.h>

#include "core/model/function_samples.h"
#include "widgets/quantity_spin_box.h"
#include "widgets/time_history_plot.h"

namespace flexdyn::widgets {
namespace {

constexpr int kPreviewSamples = 400;

QString Unit(const io::Dimension& dimension) {
  return QString::fromStdString(io::SiUnitString(dimension));
}

// What the list text holds, in the field's unit.
QString ListHint(const std::string& type, const QString& unit) {
  if (type == "polynomial") return QString("c0, c1, c2, ...  (c_k in %1/s^k)").arg(unit);
  return QString("t0, v0; t1, v1; ...  (s, %1)").arg(unit);
}

using AfterEnd = TimeFunctionSpec::AfterEnd;

// The after_end choices of a prescribed table, as the model file names them; "not given" first.
const std::vector<std::pair<AfterEnd, QString>>& AfterEndChoices() {
  static const std::vector<std::pair<AfterEnd, QString>> choices = {
      {AfterEnd::kUnspecified, "not given (as hold_value, with a warning)"},
      {AfterEnd::kHoldValue, "hold_value"},
      {AfterEnd::kHoldRate, "hold_rate"},
      {AfterEnd::kError, "error"},
  };
  return choices;
}

}  // namespace

TimeFunctionEditor::TimeFunctionEditor(const io::FieldDescriptor* field, QWidget* parent)
    : QWidget(parent), field_(field) {
  if (field->kind == io::FieldKind::kTimeFunction) value_ = TimeFunctionSpec{};
  else value_ = LoadFunctionSpec{};
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(4);
  type_box_ = new QComboBox(this);
  type_box_->setObjectName("type");
  type_box_->setToolTip("type: the kind of function, as the model file names it");
  for (const std::string& t : io::FunctionTypes(field->kind)) type_box_->addItem(QString::fromStdString(t));
  connect(type_box_, qOverload<int>(&QComboBox::activated), this, &TimeFunctionEditor::onTypeActivated);
  layout->addWidget(type_box_);
  // The rows widget is (re)made by buildRows at index 1.
  message_ = new QLabel(this);
  message_->setObjectName("message");
  message_->setWordWrap(true);
  message_->setStyleSheet("QLabel { color: #b00000; }");
  message_->hide();
  layout->addWidget(message_);
  plot_ = new TimeHistoryPlot(this);
  plot_->setObjectName("preview");
  plot_->insertLegend(nullptr);  // one curve: the axis title says what it is
  plot_->setContentsMargins(0, 2, 6, 0);
  plot_->setAxisLabels("t [s]", QString("[%1]").arg(Unit(field->dimension)));
  plot_->setFixedHeight(150);
  plot_->setAxisMaxMajor(QwtPlot::yLeft, 4);  // a small plot: few, readable ticks
  plot_->setAxisMaxMajor(QwtPlot::xBottom, 6);
  layout->addWidget(plot_);
  buildRows();
  updatePreview();
}

// The spin boxes point at params_; delete them first.
TimeFunctionEditor::~TimeFunctionEditor() { delete rows_; }

QuantitySpinBox* TimeFunctionEditor::parameterBox(const std::string& key) const {
  for (size_t i = 0; i < params_.size(); ++i)
    if (params_[i].field.key == key) return boxes_[i];
  return nullptr;
}

void TimeFunctionEditor::setValue(const io::FieldValue& value) {
  if (value == value_) return;
  value_ = value;
  if (io::FunctionType(value_) != type_) buildRows();
  else updateRows();
  updatePreview();
}

void TimeFunctionEditor::setTimeSpan(double t_end) {
  if (!(t_end > 0.0) || t_end == t_end_) return;
  t_end_ = t_end;
  updatePreview();
}

void TimeFunctionEditor::buildRows() {
  delete rows_;  // before params_ changes: the boxes hold pointers into it
  boxes_.clear();
  list_ = nullptr;
  after_end_ = nullptr;
  after_end_note_ = nullptr;
  type_ = io::FunctionType(value_);
  params_ = io::FunctionParameters(type_, field_->dimension);
  {
    const QSignalBlocker block(type_box_);
    const QString type = QString::fromStdString(type_);
    if (type_box_->findText(type) < 0) type_box_->addItem(type);  // e.g. a load's spin_up
    type_box_->setCurrentText(type);
  }
  rows_ = new QWidget(this);
  auto* form = new QFormLayout(rows_);
  form->setContentsMargins(8, 0, 0, 0);
  form->setVerticalSpacing(3);
  for (size_t i = 0; i < params_.size(); ++i) {
    const io::FieldDescriptor& f = params_[i].field;
    auto* box = new QuantitySpinBox(&f, true);
    box->setObjectName(QString::fromStdString(f.key));
    box->setToolTip(QString::fromStdString(f.help));
    box->setMinimumWidth(80);  // not the width of the range's text: the dock stays narrow
    connect(box, qOverload<double>(&QDoubleSpinBox::valueChanged), this,
            [this, i](double v) { onParameterChanged(i, v); });
    connect(box, &QuantitySpinBox::inputError, this, &TimeFunctionEditor::inputError);
    boxes_.push_back(box);
    auto* row = new QWidget;
    auto* h = new QHBoxLayout(row);
    h->setContentsMargins(0, 0, 0, 0);
    h->addWidget(box, 1);
    auto* unit = new QLabel(f.kind == io::FieldKind::kQuantity ? Unit(f.dimension) : QString());
    unit->setMinimumWidth(60);
    h->addWidget(unit);
    auto* label = new QLabel(QString::fromStdString(f.label));
    label->setToolTip(QString::fromStdString(f.help));
    form->addRow(label, row);
  }
  const std::string list_key = io::FunctionListKey(type_);
  if (!list_key.empty()) {
    list_ = new QLineEdit;
    list_->setObjectName(QString::fromStdString(list_key));
    list_->setPlaceholderText(ListHint(type_, Unit(field_->dimension)));
    list_->setToolTip(list_->placeholderText());
    connect(list_, &QLineEdit::textEdited, this, &TimeFunctionEditor::onListTextEdited);
    connect(list_, &QLineEdit::editingFinished, this, &TimeFunctionEditor::onListEditingFinished);
    form->addRow(new QLabel(list_key == "table" ? "Table" : "Coefficients"), list_);
  }
  if (type_ == "table" && std::holds_alternative<TimeFunctionSpec>(value_)) {
    after_end_ = new QComboBox;
    after_end_->setObjectName("after_end");
    after_end_->setToolTip("after_end: what the coordinate does after the table's last time "
                           "(hold_value: last value, rate 0; hold_rate: on at the end rate; "
                           "error: a run past the table is refused)");
    for (const auto& [choice, text] : AfterEndChoices()) after_end_->addItem(text, static_cast<int>(choice));
    connect(after_end_, qOverload<int>(&QComboBox::activated), this, &TimeFunctionEditor::onAfterEndActivated);
    auto* label = new QLabel("After end");
    label->setToolTip(after_end_->toolTip());
    form->addRow(label, after_end_);
    after_end_note_ = new QLabel;
    after_end_note_->setObjectName("afterEndNote");
    after_end_note_->setWordWrap(true);
    after_end_note_->setStyleSheet("QLabel { color: #8a5a00; }");
    form->addRow(after_end_note_);
  }
  static_cast<QVBoxLayout*>(layout())->insertWidget(1, rows_);
  rows_->setVisible(!params_.empty() || list_ != nullptr);
  updateRows();
}

void TimeFunctionEditor::updateRows() {
  for (size_t i = 0; i < params_.size(); ++i) {
    const double v = params_[i].get(value_);
    const QSignalBlocker block(boxes_[i]);
    if (boxes_[i]->value() != v) boxes_[i]->setValue(v);
  }
  if (list_ && !list_->isModified()) {
    list_->setText(QString::fromStdString(io::FormatFunctionList(value_)));
    markList(QString());
  }
  if (after_end_) {
    const QSignalBlocker block(after_end_);
    after_end_->setCurrentIndex(after_end_->findData(static_cast<int>(std::get<TimeFunctionSpec>(value_).after_end)));
  }
  updateAfterEndNote();
}

QString TimeFunctionEditor::afterEndNote() const {
  const auto* f = std::get_if<TimeFunctionSpec>(&value_);
  if (f == nullptr || f->kind != TimeFunctionSpec::Kind::kTable || f->table_time.empty() ||
      !(t_end_ > f->table_time.back()))
    return QString();
  const QString end = QString::number(f->table_time.back(), 'g', 6);
  const QString t_end = QString::number(t_end_, 'g', 6);
  if (f->after_end == AfterEnd::kUnspecified)
    return QString("Not given: after t = %1 s the last value is held (rate 0), and the model "
                   "warns because t_end = %2 s is past the table. Choose hold_value to say so.")
        .arg(end, t_end);
  if (f->after_end == AfterEnd::kError)
    return QString("A run past t = %1 s is refused: t_end = %2 s is past the table.").arg(end, t_end);
  return QString();
}

void TimeFunctionEditor::updateAfterEndNote() {
  if (!after_end_note_) return;
  const QString note = afterEndNote();
  after_end_note_->setText(note);
  after_end_note_->setVisible(!note.isEmpty());
}

void TimeFunctionEditor::onAfterEndActivated(int index) {
  io::FieldValue next = value_;
  std::get<TimeFunctionSpec>(next).after_end = static_cast<AfterEnd>(after_end_->itemData(index).toInt());
  if (next == value_) return;
  value_ = next;
  updatePreview();
  emit valueEdited(value_, 0);
}

void TimeFunctionEditor::updatePreview() {
  updateAfterEndNote();  // it depends on the table's end and t_end, as the preview does
  // A constant needs no picture; every other type shows its samples or the core's message.
  const bool constant = type_ == "constant";
  FunctionSamples samples;
  if (!constant) {
    samples = std::holds_alternative<LoadFunctionSpec>(value_)
                  ? SampleLoadFunction(std::get<LoadFunctionSpec>(value_), 0.0, t_end_, kPreviewSamples)
                  : SampleTimeFunction(std::get<TimeFunctionSpec>(value_), 0.0, t_end_, kPreviewSamples);
  }
  preview_error_ = QString::fromStdString(samples.error);
  message_->setText(preview_error_);
  message_->setVisible(!samples.ok());
  plot_->setVisible(!constant && samples.ok());
  if (!samples.ok() || constant) {
    plot_->clearSeries();
    return;
  }
  const QVector<double> t(samples.t.begin(), samples.t.end());
  const QVector<double> v(samples.value.begin(), samples.value.end());
  plot_->setSeries(t, {PlotSeries{QString::fromStdString(field_->key), v}});
}

void TimeFunctionEditor::onTypeActivated(int index) {
  const std::string type = type_box_->itemText(index).toStdString();
  if (type == type_ || !io::SetFunctionType(&value_, type)) return;
  buildRows();
  updatePreview();
  emit valueEdited(value_, 0);
}

void TimeFunctionEditor::onParameterChanged(size_t index, double v) {
  io::FieldValue next = value_;
  params_[index].set(&next, v);
  if (next == value_) return;
  value_ = next;
  updatePreview();
  emit valueEdited(value_, boxes_[index]->session());
}

void TimeFunctionEditor::onListTextEdited(const QString& text) {
  io::FieldValue probe = value_;
  std::string error;
  const bool ok = io::ParseFunctionList(text.toStdString(), field_->dimension, &probe, &error);
  markList(ok ? QString() : QString::fromStdString(error));
  emit inputError(ok ? QString() : QString::fromStdString(error));
}

void TimeFunctionEditor::onListEditingFinished() {
  if (!list_->isModified()) return;
  io::FieldValue next = value_;
  std::string error;
  if (!io::ParseFunctionList(list_->text().toStdString(), field_->dimension, &next, &error)) {
    markList(QString::fromStdString(error));
    emit inputError(QString::fromStdString(error));
    return;  // the text stays for correction; the function keeps its last good list
  }
  list_->setModified(false);
  markList(QString());
  emit inputError(QString());
  if (next == value_) return;
  value_ = next;
  list_->setText(QString::fromStdString(io::FormatFunctionList(value_)));  // in SI, as stored
  updatePreview();
  emit valueEdited(value_, 0);
}

void TimeFunctionEditor::markList(const QString& message) {
  list_->setStyleSheet(message.isEmpty() ? "" : "QLineEdit { background: #ffd6d6; }");
  list_->setToolTip(message.isEmpty() ? list_->placeholderText() : message);
}

}  // namespace flexdyn::widgets
