#pragma once
// Turns the topology scene's requests (add body, connect, rename, delete, move, tidy, add
// sensor/wheel/shape, controllers and their blocks) into undoable edits of the document, and keeps the scene showing the spec.
#include <QObject>

#include "app/workbench/document.h"
#include "widgets/topology_scene.h"

namespace flexdyn::workbench {

class GraphEditController : public QObject {
  Q_OBJECT
 public:
  GraphEditController(Document* document, widgets::TopologyScene* scene, QObject* parent = nullptr);

  // The actions, also used by menus and the toolbar. Each is one undo step.
  void addBody(const QPointF& scene_position);
  void addHinge(const QString& p_body, const QString& q_body);
  void addSensor(const QString& body);
  void addWheel(const QString& body);
  /// A 3-D view shape (box; the FE mesh on FE bodies) on the body.
  void addShape(const QString& body);
  /// An empty controller ("controller", "controller2", ...).
  void addController();
  /// A block of `type` (a control::BlockTypeName) with the type's defaults and no input, named
  /// after its type, in controller `controller` (index).
  void addBlock(int controller, const QString& type);
  /// Changes the type of controller block `block` (kControllerBlock), resetting its parameters
  /// (SetControllerBlockType); undo restores them.
  void setBlockType(const io::SpecItem& block, const QString& type);
  /// Asks for confirmation listing the dependents unless `confirm` is false.
  void deleteItem(const io::SpecItem& item, bool confirm);
  void rename(const io::SpecItem& item, const QString& new_name);
  void tidy();

 signals:
  /// An action created this item (the window selects it).
  void itemCreated(const io::SpecItem& item);
  void message(const QString& text);

 private:
  void refreshScene();
  Document* document_;
  widgets::TopologyScene* scene_;
};

}  // namespace flexdyn::workbench
