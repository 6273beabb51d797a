#pragma once
// The model tree: the spec's sections and items (bodies, hinges, sensors, wheels, loads,
// controllers, simulation, environment). Selecting an item reports it; it edits nothing.
#include <QTreeWidget>

#include "core/io/spec_fields.h"

namespace flexdyn::widgets {

class ModelTree : public QTreeWidget {
  Q_OBJECT
 public:
  explicit ModelTree(QWidget* parent = nullptr);
  /// Rebuilds from the spec, keeping the expansion state and the selection.
  void setSpec(const ModelSpec& spec);
  /// Selects an item without emitting itemSelected.
  void selectItem(const io::SpecItem& item);
  void clearItemSelection();

 signals:
  void itemSelected(const io::SpecItem& item);
  /// Context-menu requests: "delete", or "sensor"/"wheel"/"shape" on a body; "controller" on the
  /// Controllers group (item {kController, -1}); "block:<type>" on a controller (add a block of
  /// that control::BlockTypeName); "type:<type>" on a controller block (change its type).
  void itemActionRequested(const io::SpecItem& item, const QString& action);

 protected:
  void contextMenuEvent(QContextMenuEvent* event) override;

 private:
  QTreeWidgetItem* find(const io::SpecItem& item) const;
  bool updating_ = false;
};

}  // namespace flexdyn::widgets
