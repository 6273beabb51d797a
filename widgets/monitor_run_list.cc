#include "widgets/monitor_run_list.h"

#include <QHBoxLayout>
#include <QListWidget>
#include <QPixmap>
#include <QPushButton>
#include <QVBoxLayout>

#include "widgets/run_series_set.h"

namespace flexdyn::widgets {

MonitorRunList::MonitorRunList(RunSeriesSet* runs, QWidget* parent)
    : QWidget(parent), runs_(runs), list_(new QListWidget(this)),
      remove_(new QPushButton(tr("Remove run"), this)) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(list_);
  layout->addWidget(remove_);
  list_->setMaximumHeight(110);
  connect(list_, &QListWidget::itemChanged, this, [this](QListWidgetItem* item) {
    if (rebuilding_) return;
    runs_->setRunVisible(item->data(Qt::UserRole).toInt(), item->checkState() == Qt::Checked);
  });
  connect(remove_, &QPushButton::clicked, this, [this] {
    if (QListWidgetItem* item = list_->currentItem()) runs_->removeRun(item->data(Qt::UserRole).toInt());
  });
  connect(runs_, &RunSeriesSet::runAdded, this, &MonitorRunList::rebuild);
  connect(runs_, &RunSeriesSet::runLiveChanged, this, &MonitorRunList::rebuild);
  connect(runs_, &RunSeriesSet::runVisibilityChanged, this, &MonitorRunList::rebuild);
  // The entry is still there while the signal is delivered: rebuild once it is gone.
  connect(runs_, &RunSeriesSet::runAboutToBeRemoved, this, &MonitorRunList::rebuild,
          Qt::QueuedConnection);
  rebuild();
}

void MonitorRunList::rebuild() {
  rebuilding_ = true;
  const int current = list_->currentItem() ? list_->currentItem()->data(Qt::UserRole).toInt() : -1;
  list_->clear();
  for (int id : runs_->runIds()) {
    const RunEntry* run = runs_->run(id);
    QPixmap swatch(14, 14);
    swatch.fill(run->color);
    auto* item = new QListWidgetItem(QIcon(swatch), run->live ? run->name + tr("  (running)") : run->name);
    item->setData(Qt::UserRole, id);
    item->setFlags(item->flags() | Qt::ItemIsUserCheckable);
    item->setCheckState(run->visible ? Qt::Checked : Qt::Unchecked);
    list_->addItem(item);
    if (id == current) list_->setCurrentItem(item);
  }
  remove_->setEnabled(list_->count() > 0);
  rebuilding_ = false;
}

}  // namespace flexdyn::widgets
