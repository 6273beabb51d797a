#include "widgets/model_tree.h"

#include <QContextMenuEvent>
#include <QHeaderView>
#include <QMenu>
#include <QSignalBlocker>

namespace flexdyn::widgets {
namespace {

constexpr int kSectionRole = Qt::UserRole;
constexpr int kIndexRole = Qt::UserRole + 1;
constexpr int kGroupRole = Qt::UserRole + 2;  // a section group (no item: not selectable as one)

struct Group {
  io::SpecSection section;
  const char* label;
};
const Group kGroups[] = {
    {io::SpecSection::kBody, "Bodies"},         {io::SpecSection::kHinge, "Hinges"},
    {io::SpecSection::kSensor, "Sensors"},      {io::SpecSection::kWheel, "Wheels"},
    {io::SpecSection::kLoad, "Loads"},          {io::SpecSection::kController, "Controllers"},
    {io::SpecSection::kSurface, "Surfaces"},     {io::SpecSection::kGeometry, "Geometry"},
    {io::SpecSection::kThermal, "Thermal"},     {io::SpecSection::kForceElement, "Force elements"},
};

}  // namespace

ModelTree::ModelTree(QWidget* parent) : QTreeWidget(parent) {
  setHeaderLabels({"Item", "Details"});
  header()->setSectionResizeMode(0, QHeaderView::ResizeToContents);
  connect(this, &QTreeWidget::itemSelectionChanged, this, [this] {
    if (updating_) return;
    const QList<QTreeWidgetItem*> items = selectedItems();
    if (items.size() != 1 || !items.front()->data(0, kSectionRole).isValid()) return;
    emit itemSelected({static_cast<io::SpecSection>(items.front()->data(0, kSectionRole).toInt()),
                       items.front()->data(0, kIndexRole).toInt()});
  });
}

void ModelTree::setSpec(const ModelSpec& spec) {
  updating_ = true;
  QSet<QString> collapsed;
  for (int i = 0; i < topLevelItemCount(); ++i) {
    QTreeWidgetItem* top = topLevelItem(i);
    if (!top->isExpanded()) collapsed.insert(top->text(0));
    if (top->text(0) == "Controllers")
      for (int k = 0; k < top->childCount(); ++k)
        if (!top->child(k)->isExpanded()) collapsed.insert("controllers[" + top->child(k)->text(0) + "]");
  }
  io::SpecItem selected{io::SpecSection::kModel, -2};
  if (!selectedItems().isEmpty() && selectedItems().front()->data(0, kSectionRole).isValid())
    selected = {static_cast<io::SpecSection>(selectedItems().front()->data(0, kSectionRole).toInt()),
                selectedItems().front()->data(0, kIndexRole).toInt()};
  clear();
  auto add_item = [](QTreeWidgetItem* parent, const QString& text, const QString& details,
                     io::SpecSection section, int index) {
    auto* item = new QTreeWidgetItem(parent, {text, details});
    item->setData(0, kSectionRole, static_cast<int>(section));
    item->setData(0, kIndexRole, index);
    return item;
  };
  auto* model = new QTreeWidgetItem(this, {QString::fromStdString(spec.name.empty() ? "model" : spec.name), "model"});
  model->setData(0, kSectionRole, static_cast<int>(io::SpecSection::kModel));
  model->setData(0, kIndexRole, -1);
  add_item(model, "Simulation", "", io::SpecSection::kSimulation, -1);
  add_item(model, "Environment", "", io::SpecSection::kEnvironment, -1);
  model->setExpanded(true);
  for (const Group& g : kGroups) {
    const int n = io::SectionSize(spec, g.section);
    auto* group = new QTreeWidgetItem(this, {QString(g.label), QString::number(n)});
    group->setData(0, kGroupRole, static_cast<int>(g.section));
    for (int i = 0; i < n; ++i) {
      QString details;
      if (g.section == io::SpecSection::kBody)
        details = spec.bodies[i].flexible ? QString("flexible, %1 modes").arg(spec.bodies[i].flexible->num_modes)
                                          : QString("rigid, %1 kg").arg(spec.bodies[i].mass);
      if (g.section == io::SpecSection::kHinge)
        details = QString::fromStdString(spec.hinges[i].p.body + " -> " + spec.hinges[i].q.body + ", " +
                                         io::HingeTypeName(spec.hinges[i]));
      if (g.section == io::SpecSection::kSensor)
        details = QString::fromStdString("on " + spec.sensors[i].point.body);
      if (g.section == io::SpecSection::kWheel)
        details = QString::fromStdString("at " + spec.wheels[i].sensor);
      QString text = QString::fromStdString(io::ItemName(spec, {g.section, i}));
      if (g.section == io::SpecSection::kGeometry) {
        const auto [body, shape] = io::GeometryShapeOf(spec, i);
        text = QString::fromStdString(spec.bodies[body].name + " #" + std::to_string(shape + 1));
        details = QString::fromStdString(std::get<std::string>(io::FindField(g.section, "type")->get(spec, i)));
      }
      if (g.section == io::SpecSection::kThermal) {
        text = QString::fromStdString(spec.thermal[i].body + " #" + std::to_string(i + 1));
        details = spec.thermal[i].law == ThermalSpec::Law::kCommand ? "command" : "sun angle";
      }
      if (g.section == io::SpecSection::kController)
        details = QString("%1 blocks").arg(spec.controllers[i].blocks.size());
      if (g.section == io::SpecSection::kForceElement) {
        const ForceElementSpec& f = spec.force_elements[i];
        details = QString::fromStdString(
            std::string(f.type == ForceElementSpec::Type::kBushing ? "bushing " : "spring ") +
            f.from.body + " - " + f.to.body);
      }
      QTreeWidgetItem* row = add_item(group, text, details, g.section, i);
      // A controller's blocks under it (kControllerBlock, numbered over all controllers).
      if (g.section == io::SpecSection::kController) {
        const std::vector<control::BlockSpec>& blocks = spec.controllers[i].blocks;
        for (size_t b = 0; b < blocks.size(); ++b)
          add_item(row, QString::fromStdString(blocks[b].name), control::BlockTypeName(blocks[b].type),
                   io::SpecSection::kControllerBlock, io::ControllerBlockIndex(spec, i, static_cast<int>(b)));
        row->setExpanded(!collapsed.contains("controllers[" + row->text(0) + "]"));
      }
    }
    group->setExpanded(!collapsed.contains(group->text(0)));
  }
  if (QTreeWidgetItem* item = find(selected)) item->setSelected(true);
  updating_ = false;
}

QTreeWidgetItem* ModelTree::find(const io::SpecItem& target) const {
  QTreeWidgetItemIterator it(const_cast<ModelTree*>(this));
  for (; *it; ++it) {
    QTreeWidgetItem* item = *it;
    if (item->data(0, kSectionRole).isValid() &&
        item->data(0, kSectionRole).toInt() == static_cast<int>(target.section) &&
        item->data(0, kIndexRole).toInt() == target.index)
      return item;
  }
  return nullptr;
}

void ModelTree::selectItem(const io::SpecItem& target) {
  updating_ = true;
  clearSelection();
  if (QTreeWidgetItem* item = find(target)) {
    item->setSelected(true);
    scrollToItem(item);
  }
  updating_ = false;
}

void ModelTree::contextMenuEvent(QContextMenuEvent* event) {
  QTreeWidgetItem* item = itemAt(event->pos());
  if (item && item->data(0, kGroupRole).isValid() &&
      item->data(0, kGroupRole).toInt() == static_cast<int>(io::SpecSection::kController)) {
    QMenu menu;
    menu.addAction("Add controller", this,
                   [this] { emit itemActionRequested({io::SpecSection::kController, -1}, "controller"); });
    menu.exec(event->globalPos());
    return;
  }
  if (!item || !item->data(0, kSectionRole).isValid()) return;
  const io::SpecItem target{static_cast<io::SpecSection>(item->data(0, kSectionRole).toInt()),
                            item->data(0, kIndexRole).toInt()};
  if (target.index < 0) return;  // the model, simulation, environment
  QMenu menu;
  auto request = [this, target](const QString& action) { emit itemActionRequested(target, action); };
  // One action per block type, requesting "<prefix><type>".
  auto add_types = [&](const QString& title, const QString& prefix) {
    QMenu* types = menu.addMenu(title);
    for (const std::string& name : control::BlockTypeNames()) {
      const QString type = QString::fromStdString(name);
      types->addAction(type, this, [request, prefix, type] { request(prefix + type); });
    }
    menu.addSeparator();
  };
  if (target.section == io::SpecSection::kBody) {
    menu.addAction("Add sensor", this, [request] { request("sensor"); });
    menu.addAction("Add momentum wheel", this, [request] { request("wheel"); });
    menu.addAction("Add 3-D shape", this, [request] { request("shape"); });
    menu.addSeparator();
  }
  if (target.section == io::SpecSection::kController) add_types("Add block", "block:");
  if (target.section == io::SpecSection::kControllerBlock) add_types("Change type", "type:");
  menu.addAction("Delete", this, [request] { request("delete"); });
  menu.exec(event->globalPos());
}

void ModelTree::clearItemSelection() {
  updating_ = true;
  clearSelection();
  updating_ = false;
}

}  // namespace flexdyn::widgets
