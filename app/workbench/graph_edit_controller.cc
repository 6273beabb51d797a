#include "app/workbench/graph_edit_controller.h"

#include <QApplication>
#include <algorithm>
#include <QMessageBox>

#include "app/workbench/spec_commands.h"
#include "app/workbench/topology_adapter.h"
#include "core/model/spec_edit.h"

namespace flexdyn::workbench {

using io::SpecItem;
using io::SpecSection;

GraphEditController::GraphEditController(Document* document, widgets::TopologyScene* scene,
                                         QObject* parent)
    : QObject(parent), document_(document), scene_(scene) {
  connect(document, &Document::specChanged, this, &GraphEditController::refreshScene);
  connect(document, &Document::compiled, this, &GraphEditController::refreshScene);  // error marks
  connect(document, &Document::layoutChanged, this, [this] {
    QMap<QString, QPointF> positions;
    for (const auto& [name, xy] : document_->spec().layout.node_positions)
      positions[QString::fromStdString(name)] = QPointF(xy.x(), xy.y());
    scene_->setNodePositions(positions);
  });
  connect(scene, &widgets::TopologyScene::bodyRequested, this, &GraphEditController::addBody);
  connect(scene, &widgets::TopologyScene::hingeRequested, this, &GraphEditController::addHinge);
  connect(scene, &widgets::TopologyScene::addSensorRequested, this, &GraphEditController::addSensor);
  connect(scene, &widgets::TopologyScene::addWheelRequested, this, &GraphEditController::addWheel);
  connect(scene, &widgets::TopologyScene::tidyRequested, this, &GraphEditController::tidy);
  connect(scene, &widgets::TopologyScene::renameRequested, this,
          [this](const QString& kind, const QString& old_name, const QString& new_name) {
            const SpecSection section = kind == "body" ? SpecSection::kBody : SpecSection::kHinge;
            const int n = io::SectionSize(document_->spec(), section);
            for (int i = 0; i < n; ++i)
              if (io::ItemName(document_->spec(), {section, i}) == old_name.toStdString())
                rename({section, i}, new_name);
          });
  connect(scene, &widgets::TopologyScene::deleteRequested, this,
          [this](const QString& kind, const QString& name) {
            const SpecSection section = kind == "body" ? SpecSection::kBody : SpecSection::kHinge;
            const int n = io::SectionSize(document_->spec(), section);
            for (int i = 0; i < n; ++i)
              if (io::ItemName(document_->spec(), {section, i}) == name.toStdString())
                return deleteItem({section, i}, true);
          });
  connect(scene, &widgets::TopologyScene::nodeMoved, this,
          [this](const QString& name, const QPointF& p, int session) {
            const auto& positions = document_->spec().layout.node_positions;
            auto it = positions.find(name.toStdString());
            const Eigen::Vector2d to(p.x(), p.y());
            // A node without a stored position started where the tidy layout put it.
            const QPointF start = widgets::TidyLayout(scene_->graph()).value(name);
            const Eigen::Vector2d from = it != positions.end() ? it->second : Eigen::Vector2d(start.x(), start.y());
            document_->undoStack()->push(new MoveNodeCommand(document_, name.toStdString(), from, to, session));
          });
  refreshScene();
}

void GraphEditController::refreshScene() {
  // The diagnostics belong to the spec only once its compile has finished.
  const bool current = !document_->isCompiling();
  scene_->setGraph(MakeTopologyGraph(document_->spec(), current ? &document_->diagnostics() : nullptr));
}

void GraphEditController::addBody(const QPointF& scene_position) {
  const std::string name = UniqueItemName(document_->spec(), SpecSection::kBody, "body");
  int index = -1;
  PushSpecEdit(document_, QString("add body %1").arg(QString::fromStdString(name)), [&](ModelSpec* spec) {
    index = AddRigidBody(spec, name);
    spec->layout.node_positions[name] = Eigen::Vector2d(scene_position.x(), scene_position.y());
    return true;
  });
  emit itemCreated({SpecSection::kBody, index});
}

void GraphEditController::addHinge(const QString& p_body, const QString& q_body) {
  const std::string name = UniqueItemName(document_->spec(), SpecSection::kHinge, "hinge");
  int index = -1;
  PushSpecEdit(document_, QString("add hinge %1").arg(QString::fromStdString(name)), [&](ModelSpec* spec) {
    index = AddHinge(spec, name, p_body.toStdString(), q_body.toStdString());
    return true;
  });
  emit itemCreated({SpecSection::kHinge, index});
}

void GraphEditController::addSensor(const QString& body) {
  const std::string name = UniqueItemName(document_->spec(), SpecSection::kSensor, body.toStdString() + "_sensor");
  int index = -1;
  PushSpecEdit(document_, QString("add sensor %1").arg(QString::fromStdString(name)), [&](ModelSpec* spec) {
    index = AddSensor(spec, name, body.toStdString());
    return true;
  });
  emit itemCreated({SpecSection::kSensor, index});
}

void GraphEditController::addWheel(const QString& body) {
  const std::string name = UniqueItemName(document_->spec(), SpecSection::kWheel, "wheel");
  int index = -1;
  PushSpecEdit(document_, QString("add wheel %1").arg(QString::fromStdString(name)), [&](ModelSpec* spec) {
    index = AddWheel(spec, name, body.toStdString());
    return true;
  });
  emit itemCreated({SpecSection::kWheel, index});
}

void GraphEditController::addShape(const QString& body) {
  const int b = FindBody(document_->spec(), body.toStdString());
  if (b < 0) return;
  int index = -1;
  PushSpecEdit(document_, QString("add shape to %1").arg(body), [&](ModelSpec* spec) {
    index = AddGeometryShape(spec, b);
    return true;
  });
  emit itemCreated({SpecSection::kGeometry, index});
}

namespace {

/// The BlockType spelled `name`, false if none is.
bool ParseBlockType(const QString& name, control::BlockType* type) {
  const std::vector<std::string>& names = control::BlockTypeNames();
  const auto it = std::find(names.begin(), names.end(), name.toStdString());
  if (it == names.end()) return false;
  *type = control::BlockType(it - names.begin());
  return true;
}

}  // namespace

void GraphEditController::addController() {
  const std::string name = UniqueItemName(document_->spec(), SpecSection::kController, "controller");
  int index = -1;
  PushSpecEdit(document_, QString("add controller %1").arg(QString::fromStdString(name)), [&](ModelSpec* spec) {
    index = AddController(spec, name);
    return true;
  });
  emit itemCreated({SpecSection::kController, index});
}

void GraphEditController::addBlock(int controller, const QString& type) {
  control::BlockType t;
  if (!ParseBlockType(type, &t) || controller < 0 ||
      controller >= static_cast<int>(document_->spec().controllers.size()))
    return;
  const std::string name = UniqueBlockName(document_->spec(), controller, type.toStdString());
  const QString path = QString::fromStdString(document_->spec().controllers[controller].name + "." + name);
  int index = -1;
  PushSpecEdit(document_, QString("add %1 block %2").arg(type, path), [&](ModelSpec* spec) {
    index = AddControllerBlock(spec, controller, t, name);
    return true;
  });
  emit itemCreated({SpecSection::kControllerBlock, index});
}

void GraphEditController::setBlockType(const SpecItem& block, const QString& type) {
  control::BlockType t;
  const auto [c, b] = io::ControllerBlockOf(document_->spec(), block.index);
  if (block.section != SpecSection::kControllerBlock || c < 0 || !ParseBlockType(type, &t)) return;
  if (document_->spec().controllers[c].blocks[b].type == t) return;
  const QString path = QString::fromStdString(io::ItemPath(document_->spec(), block));
  PushSpecEdit(document_, QString("change %1 to %2").arg(path, type), [&](ModelSpec* spec) {
    SetControllerBlockType(spec, block.index, t);
    return true;
  });
  emit itemCreated(block);  // the form shows the new type's keys
}

void GraphEditController::deleteItem(const SpecItem& item, bool confirm) {
  const ModelSpec& spec = document_->spec();
  if (item.index < 0 || item.index >= io::SectionSize(spec, item.section)) return;
  const std::vector<SpecItem> dependents = DependentItems(spec, item);
  const QString path = QString::fromStdString(io::ItemPath(spec, item));
  if (confirm && !dependents.empty() && qobject_cast<QApplication*>(QCoreApplication::instance())) {
    QStringList names;
    for (const SpecItem& d : dependents) names << QString::fromStdString(io::ItemPath(spec, d));
    QMessageBox box(QMessageBox::Question, "Delete", QString("Delete %1?").arg(path),
                    QMessageBox::Yes | QMessageBox::Cancel);
    box.setInformativeText("These go with it (undo brings them back):\n" + names.join("\n"));
    box.setObjectName("confirmDelete");
    if (box.exec() != QMessageBox::Yes) return;
  }
  std::vector<std::string> removed;
  PushSpecEdit(document_, "delete " + path, [&](ModelSpec* s) {
    removed = RemoveItem(s, item);
    return true;
  });
  emit message(QString("Deleted %1 item(s)").arg(removed.size()));
}

void GraphEditController::rename(const SpecItem& item, const QString& new_name) {
  std::string error;
  const QString old_path = QString::fromStdString(io::ItemPath(document_->spec(), item));
  const bool ok = PushSpecEdit(document_, QString("rename %1 to %2").arg(old_path, new_name), [&](ModelSpec* spec) {
    return RenameItem(spec, item, new_name.toStdString(), &error) &&
           io::ItemName(document_->spec(), item) != new_name.toStdString();
  });
  if (!ok && !error.empty()) emit message(QString::fromStdString(error));
}

void GraphEditController::tidy() {
  const QMap<QString, QPointF> positions = widgets::TidyLayout(scene_->graph());
  PushSpecEdit(document_, "tidy layout", [&](ModelSpec* spec) {
    spec->layout.node_positions.clear();
    for (auto it = positions.begin(); it != positions.end(); ++it)
      spec->layout.node_positions[it.key().toStdString()] = Eigen::Vector2d(it.value().x(), it.value().y());
    return true;
  });
}

}  // namespace flexdyn::workbench
