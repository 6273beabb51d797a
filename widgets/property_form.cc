#include "widgets/property_form.h"

#include <QCheckBox>
#include <QComboBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QMap>
#include <QSignalBlocker>
#include <QVBoxLayout>

#include "widgets/quantity_spin_box.h"
#include "widgets/time_function_editor.h"

namespace flexdyn::widgets {
namespace {

QString UnitLabel(const io::FieldDescriptor& field) {
  if (field.kind != io::FieldKind::kQuantity && field.kind != io::FieldKind::kVector3) return "";
  return QString::fromStdString(io::SiUnitString(field.dimension));
}

}  // namespace

PropertyForm::PropertyForm(QWidget* parent) : QWidget(parent) {
  layout_ = new QVBoxLayout(this);
  title_ = new QLabel(this);
  QFont bold = title_->font();
  bold.setBold(true);
  bold.setPointSizeF(bold.pointSizeF() * 1.15);
  title_->setFont(bold);
  messages_ = new QLabel(this);
  messages_->setWordWrap(true);
  messages_->setStyleSheet("QLabel { color: #b00000; }");
  messages_->hide();
  layout_->addWidget(title_);
  layout_->addWidget(messages_);
  layout_->addStretch(1);
}

std::vector<const io::FieldDescriptor*> PropertyForm::applicableFields(const ModelSpec& spec) const {
  std::vector<const io::FieldDescriptor*> fields;
  for (const io::FieldDescriptor& f : io::SectionFields(item_.section))
    if (!f.applies || f.applies(spec, item_.index)) fields.push_back(&f);
  return fields;
}

void PropertyForm::clearItem() {
  has_item_ = false;
  fields_.clear();
  editors_.clear();
  discardBody();
  title_->clear();
  messages_->hide();
}

void PropertyForm::showItem(const ModelSpec& spec, const io::SpecItem& item) {
  if (item.index >= io::SectionSize(spec, item.section) ||
      (item.index < 0 && io::SectionSize(spec, item.section) != 1)) {
    clearItem();
    return;
  }
  const bool same_item = has_item_ && item == item_;
  item_ = item;
  has_item_ = true;
  title_->setText(QString::fromStdString(io::ItemPath(spec, item)));
  if (same_item && applicableFields(spec) == fields_) refresh(spec);
  else rebuild(spec);
}

void PropertyForm::setMessages(const QStringList& messages) {
  messages_->setText(messages.join("\n"));
  messages_->setVisible(!messages.isEmpty());
}

QWidget* PropertyForm::editorFor(const std::string& key) const {
  for (size_t i = 0; i < fields_.size(); ++i)
    if (fields_[i]->key == key) return editors_[i];
  return nullptr;
}

void PropertyForm::focusField(const std::string& key) {
  if (QWidget* editor = editorFor(key)) {
    QWidget* target = editor->focusProxy() ? editor->focusProxy() : editor;
    if (auto* first = editor->findChild<QuantitySpinBox*>()) target = first;
    target->setFocus(Qt::OtherFocusReason);
  }
}

QWidget* PropertyForm::makeEditor(const io::FieldDescriptor& field, const ModelSpec& spec) {
  const io::FieldDescriptor* f = &field;
  QWidget* editor = nullptr;
  auto emit_edit = [this, f](const io::FieldValue& v, int session) {
    if (!refreshing_) emit fieldEdited(item_, f, v, session);
  };
  switch (field.kind) {
    case io::FieldKind::kQuantity:
    case io::FieldKind::kNumber:
    case io::FieldKind::kInteger: {
      auto* box = new QuantitySpinBox(f, true);
      connect(box, qOverload<double>(&QDoubleSpinBox::valueChanged), this,
              [box, emit_edit](double v) { emit_edit(v, box->session()); });
      connect(box, &QuantitySpinBox::inputError, this, &PropertyForm::inputError);
      editor = box;
      break;
    }
    case io::FieldKind::kBool: {
      auto* check = new QCheckBox;
      connect(check, &QCheckBox::toggled, this, [emit_edit](bool on) { emit_edit(on, 0); });
      editor = check;
      break;
    }
    case io::FieldKind::kText: {
      auto* line = new QLineEdit;
      connect(line, &QLineEdit::editingFinished, this, [line, emit_edit] {
        if (line->isModified()) emit_edit(line->text().trimmed().toStdString(), 0);
        line->setModified(false);
      });
      editor = line;
      break;
    }
    case io::FieldKind::kChoice: {
      auto* combo = new QComboBox;
      for (const std::string& c : io::FieldChoices(field, spec)) combo->addItem(QString::fromStdString(c));
      connect(combo, qOverload<int>(&QComboBox::activated), this, [combo, emit_edit](int) {
        emit_edit(combo->currentText().toStdString(), 0);
      });
      editor = combo;
      break;
    }
    case io::FieldKind::kVector3: {
      editor = new QWidget;
      auto* row = new QHBoxLayout(editor);
      row->setContentsMargins(0, 0, 0, 0);
      for (int k = 0; k < 3; ++k) {
        auto* box = new QuantitySpinBox(f, false);
        box->setObjectName(QString("component%1").arg(k));
        box->setMinimumWidth(60);
        row->addWidget(box);
        connect(box, &QuantitySpinBox::inputError, this, &PropertyForm::inputError);
        connect(box, qOverload<double>(&QDoubleSpinBox::valueChanged), this, [this, editor, box, emit_edit] {
          Eigen::Vector3d v;
          for (int j = 0; j < 3; ++j)
            v[j] = editor->findChild<QuantitySpinBox*>(QString("component%1").arg(j))->value();
          emit_edit(v, box->session());
        });
      }
      break;
    }
    case io::FieldKind::kLoadFunction:
    case io::FieldKind::kTimeFunction: {
      auto* function = new TimeFunctionEditor(f);
      function->setTimeSpan(spec.simulation.t_end);
      connect(function, &TimeFunctionEditor::valueEdited, this,
              [emit_edit](const io::FieldValue& v, int session) { emit_edit(v, session); });
      connect(function, &TimeFunctionEditor::inputError, this, &PropertyForm::inputError);
      editor = function;
      break;
    }
  }
  editor->setToolTip(QString::fromStdString(field.help));
  if (!field.set) editor->setEnabled(false);  // read-only (e.g. the mode count of FE data)
  editor->setObjectName(editor->objectName().isEmpty() ? QString::fromStdString(field.key)
                                                       : editor->objectName());
  return editor;
}

void PropertyForm::discardBody() {
  // Later, not now: the edit that caused the rebuild may still be inside an editor's event
  // handler (a combo box emitting activated()).
  if (!body_) return;
  layout_->removeWidget(body_);
  body_->hide();
  body_->deleteLater();
  body_ = nullptr;
}

void PropertyForm::rebuild(const ModelSpec& spec) {
  discardBody();
  body_ = new QWidget(this);
  auto* body_layout = new QVBoxLayout(body_);
  body_layout->setContentsMargins(0, 0, 0, 0);
  fields_ = applicableFields(spec);
  editors_.clear();
  QMap<QString, QFormLayout*> groups;
  auto* main_form = new QFormLayout;
  body_layout->addLayout(main_form);
  for (const io::FieldDescriptor* f : fields_) {
    QFormLayout* form = main_form;
    const QString group = QString::fromStdString(f->group);
    if (!group.isEmpty()) {
      if (!groups.contains(group)) {
        auto* box = new QGroupBox(group, body_);
        groups[group] = new QFormLayout(box);
        body_layout->addWidget(box);
      }
      form = groups[group];
    }
    QWidget* editor = makeEditor(*f, spec);
    editors_.push_back(editor);
    auto* row = new QWidget;
    auto* h = new QHBoxLayout(row);
    h->setContentsMargins(0, 0, 0, 0);
    h->addWidget(editor, 1);
    const QString unit = UnitLabel(*f);
    if (!unit.isEmpty()) {
      auto* label = new QLabel(unit);
      label->setMinimumWidth(75);
      h->addWidget(label);
    }
    auto* label = new QLabel(QString::fromStdString(f->label));
    label->setToolTip(QString::fromStdString(f->help));
    form->addRow(label, row);
  }
  layout_->insertWidget(2, body_);
  refresh(spec);
}

void PropertyForm::refresh(const ModelSpec& spec) {
  refreshing_ = true;
  for (size_t i = 0; i < fields_.size(); ++i) {
    const io::FieldDescriptor& f = *fields_[i];
    const io::FieldValue v = f.get(spec, item_.index);
    QWidget* editor = editors_[i];
    const QSignalBlocker block(editor);
    if (auto* box = qobject_cast<QuantitySpinBox*>(editor)) {
      if (box->value() != std::get<double>(v)) box->setValue(std::get<double>(v));
    } else if (auto* check = qobject_cast<QCheckBox*>(editor)) {
      check->setChecked(std::get<bool>(v));
    } else if (auto* line = qobject_cast<QLineEdit*>(editor)) {
      if (!line->isModified()) line->setText(QString::fromStdString(std::get<std::string>(v)));
    } else if (auto* combo = qobject_cast<QComboBox*>(editor)) {
      const QString text = QString::fromStdString(std::get<std::string>(v));
      if (f.choices_from) {  // the names may have changed
        combo->clear();
        for (const std::string& c : io::FieldChoices(f, spec)) combo->addItem(QString::fromStdString(c));
      }
      if (combo->findText(text) < 0) combo->addItem(text);
      combo->setCurrentText(text);
    } else if (auto* function = qobject_cast<TimeFunctionEditor*>(editor)) {
      function->setTimeSpan(spec.simulation.t_end);
      function->setValue(v);  // in place: rows are rebuilt only for another type
    } else {
      const Eigen::Vector3d& vec = std::get<Eigen::Vector3d>(v);
      for (int k = 0; k < 3; ++k) {
        auto* box = editor->findChild<QuantitySpinBox*>(QString("component%1").arg(k));
        const QSignalBlocker block_box(box);
        box->setValue(vec[k]);
      }
    }
  }
  refreshing_ = false;
}

}  // namespace flexdyn::widgets
