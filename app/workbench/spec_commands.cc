#include "app/workbench/spec_commands.h"

namespace flexdyn::workbench {

FieldEditCommand::FieldEditCommand(Document* document, const io::SpecItem& item,
                                   const io::FieldDescriptor* field, io::FieldValue old_value,
                                   io::FieldValue new_value, int session)
    : document_(document), item_(item), field_(field), old_value_(std::move(old_value)),
      new_value_(std::move(new_value)), session_(session) {
  setText(QString::fromStdString(io::ItemPath(document->spec(), item) + "." + field->key + " = " +
                                 io::FormatFieldValue(*field, new_value_)));
}

void FieldEditCommand::undo() { document_->applyField(*field_, item_.index, old_value_); }
void FieldEditCommand::redo() { document_->applyField(*field_, item_.index, new_value_); }

bool FieldEditCommand::mergeWith(const QUndoCommand* other) {
  const auto* o = static_cast<const FieldEditCommand*>(other);
  if (session_ <= 0 || o->session_ != session_ || o->item_ != item_ || o->field_ != field_)
    return false;
  new_value_ = o->new_value_;
  setText(QString::fromStdString(io::ItemPath(document_->spec(), item_) + "." + field_->key +
                                 " = " + io::FormatFieldValue(*field_, new_value_)));
  return true;
}

SpecEditCommand::SpecEditCommand(Document* document, const QString& text, ModelSpec before,
                                 ModelSpec after)
    : document_(document), before_(std::move(before)), after_(std::move(after)) {
  setText(text);
}

void SpecEditCommand::undo() { document_->replaceSpec(before_); }
void SpecEditCommand::redo() { document_->replaceSpec(after_); }

CoupledFieldEditCommand::CoupledFieldEditCommand(Document* document, const io::SpecItem& item,
                                                 const io::FieldDescriptor* field, ModelSpec before,
                                                 ModelSpec after, int session)
    : document_(document), item_(item), field_(field), before_(std::move(before)),
      after_(std::move(after)), session_(session) {
  setText(QString::fromStdString(io::ItemPath(after_, item) + "." + field->key + " = " +
                                 io::FormatFieldValue(*field, field->get(after_, item.index))));
}

void CoupledFieldEditCommand::undo() { document_->replaceSpec(before_); }
void CoupledFieldEditCommand::redo() { document_->replaceSpec(after_); }

bool CoupledFieldEditCommand::mergeWith(const QUndoCommand* other) {
  const auto* o = static_cast<const CoupledFieldEditCommand*>(other);
  if (session_ <= 0 || o->session_ != session_ || o->item_ != item_ || o->field_ != field_)
    return false;
  after_ = o->after_;
  setText(o->text());
  return true;
}

MoveNodeCommand::MoveNodeCommand(Document* document, const std::string& node,
                                 const Eigen::Vector2d& from, const Eigen::Vector2d& to,
                                 int session)
    : document_(document), node_(node), from_(from), to_(to), session_(session) {
  setText(QString("move %1").arg(QString::fromStdString(node)));
}

void MoveNodeCommand::place(const Eigen::Vector2d& xy) { document_->setNodePosition(node_, xy); }

void MoveNodeCommand::undo() { place(from_); }
void MoveNodeCommand::redo() { place(to_); }

bool MoveNodeCommand::mergeWith(const QUndoCommand* other) {
  const auto* o = static_cast<const MoveNodeCommand*>(other);
  if (o->session_ != session_ || o->node_ != node_) return false;
  to_ = o->to_;
  return true;
}

bool PushSpecEdit(Document* document, const QString& text,
                  const std::function<bool(ModelSpec*)>& edit) {
  ModelSpec after = document->spec();
  if (!edit(&after)) return false;
  document->undoStack()->push(new SpecEditCommand(document, text, document->spec(), std::move(after)));
  return true;
}

bool IsCoupledField(io::SpecSection section, const io::FieldDescriptor& field) {
  return section == io::SpecSection::kHinge &&
         (field.key == "initial_attitude" || field.key == "initial_rates");
}

void PushFieldEdit(Document* document, const io::SpecItem& item, const io::FieldDescriptor& field,
                   const io::FieldValue& value, int session) {
  const io::FieldValue old = field.get(document->spec(), item.index);
  if (old == value) return;
  if (IsCoupledField(item.section, field)) {
    ModelSpec after = document->spec();
    field.set(&after, item.index, value);
    document->undoStack()->push(
        new CoupledFieldEditCommand(document, item, &field, document->spec(), std::move(after), session));
    return;
  }
  document->undoStack()->push(new FieldEditCommand(document, item, &field, old, value, session));
}

}  // namespace flexdyn::workbench
