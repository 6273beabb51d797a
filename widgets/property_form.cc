#include "widgets/property_form.h"

#include <QCheckBox>
#include <QComboBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QFileDialog>
#include <QFileInfo>
#include <QMap>
#include <QPushButton>
#include <QSignalBlocker>
#include <QVBoxLayout>

#include "widgets/matrix_editor.h"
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
  spec_ = nullptr;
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
  spec_ = &spec;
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
    case io::FieldKind::kText:
      editor = makeTextEditor(f);
      break;
    case io::FieldKind::kMatrix:
      editor = makeMatrixEditor(f);
      break;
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
  // Read-only (e.g. the mode count of FE data, a hinge's R_PQ converted): text stays readable
  // and selectable; other editors are disabled.
  if (!field.set) {
    if (auto* line = qobject_cast<QLineEdit*>(editor)) line->setReadOnly(true);
    else editor->setEnabled(false);
  }
  editor->setObjectName(editor->objectName().isEmpty() ? QString::fromStdString(field.key)
                                                       : editor->objectName());
  return editor;
}

// Free text, or text in the file's syntax (field->parse): checked by the reader's code when the
// edit is finished; bad text stays (red, the reader's message) and changes nothing.
QWidget* PropertyForm::makeTextEditor(const io::FieldDescriptor* f) {
  auto* line = new QLineEdit;
  connect(line, &QLineEdit::editingFinished, this, [this, line, f] {
    if (!line->isModified() || refreshing_) return;
    const std::string text = line->text().trimmed().toStdString();
    io::FieldValue value = text;
    if (f->parse) {
      std::string error, hint;
      if (!io::ParseItemFieldText(*f, spec_, item_.index, text, &value, &error, &hint)) {
        const QString message = QString::fromStdString(error + (hint.empty() ? "" : " (" + hint + ")"));
        line->setStyleSheet("QLineEdit { background: #ffd6d6; }");
        line->setToolTip(message);
        emit inputError(message);
        return;
      }
      line->setStyleSheet("");
      line->setToolTip(QString::fromStdString(f->help));
      emit inputError(QString());
    }
    line->setModified(false);
    emit fieldEdited(item_, f, value, 0);
  });
  return line;
}

// A matrix: its shape as a summary, "Edit as table..." and, for side-file data, a path box with
// a file picker whose file is read and checked by the reader before anything is applied.
QWidget* PropertyForm::makeMatrixEditor(const io::FieldDescriptor* f) {
  auto* editor = new QWidget;
  auto* column = new QVBoxLayout(editor);
  column->setContentsMargins(0, 0, 0, 0);
  auto* row = new QHBoxLayout;
  auto* summary = new QLabel;
  summary->setObjectName("summary");
  row->addWidget(summary, 1);
  auto* table = new QPushButton("Edit as table...");
  table->setObjectName("editTable");
  row->addWidget(table);
  column->addLayout(row);
  connect(table, &QPushButton::clicked, this, [this, f] { openMatrixEditor(f->key); });
  if (f->load_file) {
    auto* file_row = new QHBoxLayout;
    auto* path = new QLineEdit;
    path->setObjectName("path");
    path->setPlaceholderText("side file (plain SI numbers), relative to the model file");
    file_row->addWidget(path, 1);
    auto* browse = new QPushButton("Browse...");
    browse->setObjectName("browse");
    file_row->addWidget(browse);
    column->addLayout(file_row);
    auto* status = new QLabel;
    status->setObjectName("fileStatus");
    status->setWordWrap(true);
    status->hide();
    column->addWidget(status);
    connect(path, &QLineEdit::editingFinished, this, [this, f, path] {
      if (path->isModified() && !path->text().trimmed().isEmpty()) loadSideFile(f->key, path->text().trimmed());
      path->setModified(false);
    });
    connect(browse, &QPushButton::clicked, this, [this, f, path] {
      const QString dir = spec_ ? QFileInfo(QString::fromStdString(spec_->source_file)).absolutePath() : QString();
      const QString file = QFileDialog::getOpenFileName(this, "Side file", dir, "Matrix files (*.txt *.csv *.dat);;All files (*)");
      if (file.isEmpty()) return;
      path->setText(file);
      loadSideFile(f->key, file);
    });
  }
  return editor;
}

const io::FieldDescriptor* PropertyForm::shownField(const std::string& key) const {
  for (const io::FieldDescriptor* f : fields_)
    if (f->key == key) return f;
  return nullptr;
}

MatrixEditor* PropertyForm::openMatrixEditor(const std::string& key) {
  const io::FieldDescriptor* f = shownField(key);
  if (f == nullptr || f->kind != io::FieldKind::kMatrix || spec_ == nullptr) return nullptr;
  const io::SpecItem item = item_;
  const Eigen::MatrixXd old = std::get<io::MatrixValue>(f->get(*spec_, item.index)).value;
  auto* dialog = new MatrixEditor(QString::fromStdString(io::ItemPath(*spec_, item) + "." + f->label), old,
                                  f->dimension, this);
  dialog->setAttribute(Qt::WA_DeleteOnClose);
  connect(dialog, &QDialog::accepted, this, [this, dialog, f, item, old] {
    const io::MatrixValue edited{dialog->matrix()};
    if (dialog->isValid() && !(edited == io::MatrixValue{old})) emit fieldEdited(item, f, edited, 0);
  });
  dialog->open();
  return dialog;
}

bool PropertyForm::loadSideFile(const std::string& key, const QString& path) {
  const io::FieldDescriptor* f = shownField(key);
  if (f == nullptr || !f->load_file || spec_ == nullptr) return false;
  QLabel* status = editorFor(key)->findChild<QLabel*>("fileStatus");
  io::FieldValue value;
  std::string error, hint;
  const bool ok = f->load_file(*spec_, item_.index, path.toStdString(), &value, &error, &hint);
  const QString message = ok ? QString("read %1 %2").arg(path, QString::fromStdString(io::FormatFieldValue(*f, value)))
                             : QString::fromStdString(error + (hint.empty() ? "" : " (" + hint + ")"));
  status->setText(message);
  status->setStyleSheet(ok ? "" : "QLabel { color: #b00000; }");
  status->show();
  emit inputError(ok ? QString() : message);
  if (ok && !(value == f->get(*spec_, item_.index))) emit fieldEdited(item_, f, value, 0);
  return ok;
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
    } else if (f.kind == io::FieldKind::kMatrix) {
      const Eigen::MatrixXd& m = std::get<io::MatrixValue>(v).value;
      QString text = QString("%1 x %2").arg(m.rows()).arg(m.cols());
      if (m.size() > 0) text += QString(", |max| %1").arg(m.cwiseAbs().maxCoeff(), 0, 'g', 4);
      editor->findChild<QLabel*>("summary")->setText(text);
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
