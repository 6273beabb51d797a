#pragma once
// The undo commands of a Document (LabPlot's pattern: every edit is a QUndoCommand).
//  * FieldEditCommand: one field of one item; consecutive edits of the same field in one edit
//    session (a spin-box or slider drag) merge into one undo step.
//  * SpecEditCommand: a structural edit (add/remove/rename...) kept as before/after specs.
//  * MoveNodeCommand: a graph node dragged; one drag is one undo step.
#include <QUndoCommand>
#include <functional>

#include "app/workbench/document.h"

namespace flexdyn::workbench {

class FieldEditCommand : public QUndoCommand {
 public:
  /// `session` > 0 lets the command merge with the previous one of the same item, field and
  /// session; 0 never merges.
  FieldEditCommand(Document* document, const io::SpecItem& item, const io::FieldDescriptor* field,
                   io::FieldValue old_value, io::FieldValue new_value, int session);
  void undo() override;
  void redo() override;
  int id() const override { return 1; }
  bool mergeWith(const QUndoCommand* other) override;

 private:
  Document* document_;
  io::SpecItem item_;
  const io::FieldDescriptor* field_;
  io::FieldValue old_value_, new_value_;
  int session_;
};

class SpecEditCommand : public QUndoCommand {
 public:
  SpecEditCommand(Document* document, const QString& text, ModelSpec before, ModelSpec after);
  void undo() override;
  void redo() override;

 private:
  Document* document_;
  ModelSpec before_, after_;
};

/// A field whose setter changes other fields too (a hinge's initial_attitude / initial_rates
/// replace theta1..3 initial / rate): kept as before/after specs, so that undo restores those as
/// well. Merges like FieldEditCommand (same item, field and session > 0).
class CoupledFieldEditCommand : public QUndoCommand {
 public:
  CoupledFieldEditCommand(Document* document, const io::SpecItem& item,
                          const io::FieldDescriptor* field, ModelSpec before, ModelSpec after,
                          int session);
  void undo() override;
  void redo() override;
  int id() const override { return 3; }
  bool mergeWith(const QUndoCommand* other) override;

 private:
  Document* document_;
  io::SpecItem item_;
  const io::FieldDescriptor* field_;
  ModelSpec before_, after_;
  int session_;
};

class MoveNodeCommand : public QUndoCommand {
 public:
  MoveNodeCommand(Document* document, const std::string& node, const Eigen::Vector2d& from,
                  const Eigen::Vector2d& to, int session);
  void undo() override;
  void redo() override;
  int id() const override { return 2; }
  bool mergeWith(const QUndoCommand* other) override;

 private:
  void place(const Eigen::Vector2d& xy);
  Document* document_;
  std::string node_;
  Eigen::Vector2d from_, to_;
  int session_;
};

/// Applies `edit` to a copy of the document's spec and pushes it as a SpecEditCommand if the
/// edit returns true. Returns what `edit` returned.
bool PushSpecEdit(Document* document, const QString& text,
                  const std::function<bool(ModelSpec*)>& edit);

/// Whether `field` of `section` sets other fields too and is pushed as a CoupledFieldEditCommand.
bool IsCoupledField(io::SpecSection section, const io::FieldDescriptor& field);

/// Pushes a FieldEditCommand setting `field` of `item` to `value` (no-op if equal); a
/// CoupledFieldEditCommand for the fields IsCoupledField names.
void PushFieldEdit(Document* document, const io::SpecItem& item, const io::FieldDescriptor& field,
                   const io::FieldValue& value, int session);

}  // namespace flexdyn::workbench
