#include "widgets/channel_browser.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QRegularExpression>
#include <QSplitter>
#include <QTreeWidget>
#include <QVBoxLayout>
#include <cmath>

#include "widgets/channel_grouping.h"
#include "widgets/monitor_plot.h"
#include "widgets/monitor_run_list.h"
#include "widgets/run_series_set.h"

namespace flexdyn::widgets {
namespace {

constexpr int kColumnRole = Qt::UserRole;

QTreeWidgetItem* ChildGroup(QTreeWidgetItem* parent, QTreeWidget* tree, const QString& name) {
  const int n = parent != nullptr ? parent->childCount() : tree->topLevelItemCount();
  for (int i = 0; i < n; ++i) {
    QTreeWidgetItem* item = parent != nullptr ? parent->child(i) : tree->topLevelItem(i);
    if (item->data(0, kColumnRole).isNull() && item->text(0) == name) return item;
  }
  auto* group = new QTreeWidgetItem(QStringList{name});
  if (parent != nullptr) {
    parent->addChild(group);
  } else {
    tree->addTopLevelItem(group);
  }
  return group;
}

// Hides leaves that do not match and groups left empty; returns whether `item` stays shown.
bool FilterItem(QTreeWidgetItem* item, const QRegularExpression& re) {
  if (!item->data(0, kColumnRole).isNull()) {
    const bool shown = re.match(item->data(0, kColumnRole).toString()).hasMatch();
    item->setHidden(!shown);
    return shown;
  }
  bool any = false;
  for (int i = 0; i < item->childCount(); ++i) any = FilterItem(item->child(i), re) || any;
  item->setHidden(!any);
  return any;
}

}  // namespace

ChannelBrowser::ChannelBrowser(RunSeriesSet* runs, QWidget* parent)
    : QWidget(parent), runs_(runs), filter_edit_(new QLineEdit(this)),
      x_combo_(new QComboBox(this)), tree_(new QTreeWidget(this)), plot_(new MonitorPlot(this)) {
  filter_edit_->setPlaceholderText(tr("Filter, e.g. hinge.*.theta1"));
  filter_edit_->setClearButtonEnabled(true);
  tree_->setHeaderLabel(tr("Output channels"));
  x_combo_->addItem(QStringLiteral("t"));

  auto* left = new QWidget(this);
  auto* left_layout = new QVBoxLayout(left);
  left_layout->setContentsMargins(0, 0, 0, 0);
  left_layout->addWidget(filter_edit_);
  auto* x_row = new QHBoxLayout();
  x_row->addWidget(new QLabel(tr("X:"), left));
  x_row->addWidget(x_combo_, 1);
  left_layout->addLayout(x_row);
  left_layout->addWidget(tree_, 1);
  left_layout->addWidget(new MonitorRunList(runs_, left));

  auto* splitter = new QSplitter(this);
  splitter->addWidget(left);
  splitter->addWidget(plot_);
  splitter->setStretchFactor(1, 1);
  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(splitter);
  plot_->setLabels(tr("Channels"), tr("Time t [s]"), tr("Value [SI units]"));

  connect(filter_edit_, &QLineEdit::textChanged, this, &ChannelBrowser::setFilter);
  connect(x_combo_, &QComboBox::currentTextChanged, this, &ChannelBrowser::setXColumn);
  connect(tree_, &QTreeWidget::itemChanged, this, [this](QTreeWidgetItem* item, int) {
    if (rebuilding_ || item->data(0, kColumnRole).isNull()) return;
    setChannelChecked(item->data(0, kColumnRole).toString(), item->checkState(0) == Qt::Checked);
  });
  connect(plot_, &MonitorPlot::timeClicked, this, &ChannelBrowser::timeClicked);
  connect(runs_, &RunSeriesSet::runAdded, this, [this] {
    rebuildTree();
    rebuildCurves();
  });
  connect(runs_, &RunSeriesSet::runAboutToBeRemoved, this, [this](int id) {
    plot_->removeRunCurves(id);
    plot_->refresh();
  });
  // The tree is the union of the runs' columns: rebuilt once the run is gone.
  connect(runs_, &RunSeriesSet::runAboutToBeRemoved, this, &ChannelBrowser::rebuildTree,
          Qt::QueuedConnection);
  connect(runs_, &RunSeriesSet::runVisibilityChanged, this, [this](int id, bool visible) {
    plot_->setRunVisible(id, visible);
    plot_->refresh();
  });
  connect(runs_, &RunSeriesSet::rowsAppended, this, [this](const QList<int>& ids) {
    for (int id : ids) {
      if (plot_->hasRunCurves(id)) {
        plot_->refresh();
        return;
      }
    }
  });
  rebuildTree();
  rebuildCurves();
}

ChannelBrowser::~ChannelBrowser() = default;

void ChannelBrowser::rebuildTree() {
  rebuilding_ = true;
  // Union of the runs' columns, in the order the runs list them.
  QStringList columns;
  for (int id : runs_->runIds()) {
    if (const RunEntry* run = runs_->run(id)) {
      for (const std::string& name : run->series->columns()) {
        const QString q = QString::fromStdString(name);
        if (!columns.contains(q)) columns.append(q);
      }
    }
  }
  tree_->clear();
  for (const QString& column : columns) {
    if (column == QLatin1String(kTimeColumn)) continue;
    QString leaf;
    QTreeWidgetItem* parent = nullptr;
    for (const QString& group : ChannelGroupPath(column, &leaf)) parent = ChildGroup(parent, tree_, group);
    auto* item = new QTreeWidgetItem(QStringList{leaf});
    item->setData(0, kColumnRole, column);
    item->setToolTip(0, column);
    item->setFlags(item->flags() | Qt::ItemIsUserCheckable);
    item->setCheckState(0, checked_.contains(column) ? Qt::Checked : Qt::Unchecked);
    parent->addChild(item);
  }
  // X column choices follow the columns.
  const QString x = x_column_;
  x_combo_->blockSignals(true);
  x_combo_->clear();
  x_combo_->addItem(QString::fromLatin1(kTimeColumn));
  for (const QString& column : columns)
    if (column != QLatin1String(kTimeColumn)) x_combo_->addItem(column);
  x_combo_->setCurrentText(x);
  x_combo_->blockSignals(false);
  applyFilter();
  rebuilding_ = false;
}

void ChannelBrowser::applyFilter() {
  QRegularExpression re;
  if (filter_.isEmpty()) {
    re = QRegularExpression(QStringLiteral(".*"));
  } else if (filter_.contains(QRegularExpression(QStringLiteral("[*?\\[]")))) {
    re = QRegularExpression(QRegularExpression::wildcardToRegularExpression(filter_));
  } else {
    re = QRegularExpression(QRegularExpression::escape(filter_),
                            QRegularExpression::CaseInsensitiveOption);
  }
  for (int i = 0; i < tree_->topLevelItemCount(); ++i) FilterItem(tree_->topLevelItem(i), re);
  if (!filter_.isEmpty()) tree_->expandAll();
}

void ChannelBrowser::setFilter(const QString& pattern) {
  filter_ = pattern.trimmed();
  if (filter_edit_->text() != pattern) filter_edit_->setText(pattern);
  applyFilter();
}

QStringList ChannelBrowser::shownChannels() const {
  QStringList shown;
  for (QTreeWidgetItemIterator it(tree_); *it; ++it) {
    const QTreeWidgetItem* item = *it;
    if (item->data(0, kColumnRole).isNull()) continue;
    bool hidden = false;
    for (const QTreeWidgetItem* p = item; p != nullptr; p = p->parent()) hidden = hidden || p->isHidden();
    if (!hidden) shown.append(item->data(0, kColumnRole).toString());
  }
  return shown;
}

QStringList ChannelBrowser::checkedChannels() const { return checked_; }

void ChannelBrowser::setChannelChecked(const QString& column, bool checked) {
  if (checked == checked_.contains(column)) return;
  if (checked) {
    checked_.append(column);
  } else {
    checked_.removeAll(column);
  }
  rebuilding_ = true;
  for (QTreeWidgetItemIterator it(tree_); *it; ++it) {
    if ((*it)->data(0, kColumnRole).toString() == column)
      (*it)->setCheckState(0, checked ? Qt::Checked : Qt::Unchecked);
  }
  rebuilding_ = false;
  rebuildCurves();
}

void ChannelBrowser::setXColumn(const QString& column) {
  const QString x = column.isEmpty() ? QString::fromLatin1(kTimeColumn) : column;
  if (x == x_column_) return;
  x_column_ = x;
  if (x_combo_->currentText() != x) x_combo_->setCurrentText(x);
  rebuildCurves();
}

void ChannelBrowser::rebuildCurves() {
  plot_->removeAllCurves();
  const bool against_time = x_column_ == QLatin1String(kTimeColumn);
  plot_->setTimeAxis(against_time);
  plot_->setTimeCursor(plot_->timeCursor());  // hidden on a column-vs-column plot
  const QString title = checked_.isEmpty()             ? tr("No channel checked")
                        : checked_.join(QStringLiteral(", ")).size() > 80
                            ? tr("%1 channels").arg(checked_.size())
                            : checked_.join(QStringLiteral(", "));
  plot_->setLabels(title, against_time ? tr("Time t [s]") : x_column_ + tr(" [SI units]"),
                   tr("Value [SI units]"));
  for (int id : runs_->runIds()) {
    const RunEntry* run = runs_->run(id);
    for (int k = 0; k < checked_.size(); ++k) {
      const std::string y = checked_[k].toStdString(), x = x_column_.toStdString();
      if (!run->series->hasColumn(y) || !run->series->hasColumn(x)) continue;
      DecimatedCurve* curve = plot_->addCurve(id, run->series, x, y,
                                              run->name + QStringLiteral(": ") + checked_[k],
                                              RunComponentPen(run->color, k));
      curve->setVisible(run->visible);
    }
  }
  plot_->rescale();
}

void ChannelBrowser::setTimeCursor(double t_s) { plot_->setTimeCursor(t_s); }

}  // namespace flexdyn::widgets
