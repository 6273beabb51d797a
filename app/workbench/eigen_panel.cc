#include "app/workbench/eigen_panel.h"

#include "app/workbench/mode_labels.h"
#include "widgets/analysis/s_plane_plot.h"

#include <QCheckBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QRegularExpression>
#include <QSortFilterProxyModel>
#include <QSplitter>
#include <QStandardItemModel>
#include <QTableView>
#include <QTableWidget>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <limits>

namespace flexdyn::workbench {
namespace {

constexpr int kSortRole = Qt::UserRole + 1;

// Filters on the dominant states (wildcards: "body.boom.*", "hinge.*.theta1") and, optionally,
// keeps one eigenvalue of each complex pair (im > 0).
class ModeFilter : public QSortFilterProxyModel {
 public:
  using QSortFilterProxyModel::QSortFilterProxyModel;
  void setPattern(const QString& text) {
    pattern_ = text.trimmed().isEmpty()
                   ? QRegularExpression()
                   : QRegularExpression(QRegularExpression::wildcardToRegularExpression(
                                            QStringLiteral("*") + text.trimmed() + QStringLiteral("*")),
                                        QRegularExpression::CaseInsensitiveOption);
    invalidateFilter();
  }
  void setOscillatoryOnly(bool on) {
    oscillatory_only_ = on;
    invalidateFilter();
  }

 protected:
  bool filterAcceptsRow(int row, const QModelIndex& parent) const override {
    const QAbstractItemModel* m = sourceModel();
    if (oscillatory_only_ && !(m->index(row, EigenPanel::kIm, parent).data(kSortRole).toDouble() > 0.0))
      return false;
    if (!pattern_.isValid() || pattern_.pattern().isEmpty()) return true;
    return pattern_.match(m->index(row, EigenPanel::kDominant, parent).data().toString()).hasMatch();
  }

 private:
  QRegularExpression pattern_;
  bool oscillatory_only_ = false;
};

// An undefined value (NaN: zeta of an eigenvalue at 0, the time constant of a mode that does not
// decay) is an empty cell that sorts after every number, as `flexdyn-cli eig` leaves it empty.
QStandardItem* NumberItem(double value, int precision = 6) {
  auto* item = new QStandardItem(std::isnan(value)   ? QString()
                                 : std::isinf(value) ? QStringLiteral("inf")
                                                     : QString::number(value, 'g', precision));
  item->setData(std::isnan(value) ? std::numeric_limits<double>::max() : value, kSortRole);
  item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
  return item;
}

}  // namespace

EigenPanel::EigenPanel(LinearAnalysis* analysis, QWidget* parent)
    : QWidget(parent), analysis_(analysis) {
  model_ = new QStandardItemModel(0, kNumColumns, this);
  model_->setHorizontalHeaderLabels({tr("#"), tr("Re [1/s]"), tr("Im [rad/s]"), tr("ωn [rad/s]"),
                                     tr("f [Hz]"), tr("ζ"), tr("τ [s]"), tr("Dominant states")});
  auto* proxy = new ModeFilter(this);
  proxy_ = proxy;
  proxy_->setSourceModel(model_);
  proxy_->setSortRole(kSortRole);
  table_ = new QTableView;
  table_->setObjectName(QStringLiteral("eigenTable"));
  table_->setModel(proxy_);
  table_->setSortingEnabled(true);
  table_->sortByColumn(kIndex, Qt::AscendingOrder);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSelectionMode(QAbstractItemView::SingleSelection);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->verticalHeader()->hide();
  table_->horizontalHeader()->setStretchLastSection(true);
  filter_ = new QLineEdit;
  filter_->setPlaceholderText(tr("filter dominant states, e.g. body.boom.* or hinge.*.theta1"));
  filter_->setClearButtonEnabled(true);
  oscillatory_only_ = new QCheckBox(tr("one per complex pair"));
  participation_ = new QTableWidget(0, 3);
  participation_->setHorizontalHeaderLabels({tr("State"), tr("|v|"), tr("Phase [deg]")});
  participation_->verticalHeader()->hide();
  participation_->horizontalHeader()->setStretchLastSection(true);
  participation_->setEditTriggers(QAbstractItemView::NoEditTriggers);

  auto* filters = new QHBoxLayout;
  filters->addWidget(filter_, 1);
  filters->addWidget(oscillatory_only_);
  auto* top = new QWidget;
  auto* top_layout = new QVBoxLayout(top);
  top_layout->setContentsMargins(0, 0, 0, 0);
  top_layout->addLayout(filters);
  top_layout->addWidget(table_, 1);
  auto* bottom = new QWidget;
  auto* bottom_layout = new QVBoxLayout(bottom);
  bottom_layout->setContentsMargins(0, 0, 0, 0);
  bottom_layout->addWidget(new QLabel(tr("Participation of the selected mode (eigenvector, unit norm)")));
  bottom_layout->addWidget(participation_, 1);
  s_plane_ = new widgets::SPlanePlot;
  s_plane_->setMinimumHeight(220);
  auto* split = new QSplitter(Qt::Vertical);
  split->addWidget(top);
  split->addWidget(s_plane_);
  split->addWidget(bottom);
  split->setStretchFactor(0, 3);
  split->setStretchFactor(1, 3);
  split->setStretchFactor(2, 1);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  layout->addWidget(split);

  connect(filter_, &QLineEdit::textChanged, this, [proxy](const QString& t) { proxy->setPattern(t); });
  connect(oscillatory_only_, &QCheckBox::toggled, this, [proxy](bool on) { proxy->setOscillatoryOnly(on); });
  connect(table_->selectionModel(), &QItemSelectionModel::currentRowChanged, this,
          [this](const QModelIndex& current) {
            if (!current.isValid()) return;
            const int index = proxy_->index(current.row(), kIndex).data(kSortRole).toInt() - 1;
            if (index == selected_) return;
            selected_ = index;
            showParticipation(index);
            s_plane_->setSelected(index);
            emit modeSelected(index);
          });
  // One selection: a pole clicked in the s-plane selects its row.
  connect(s_plane_, &widgets::SPlanePlot::poleSelected, this, &EigenPanel::selectMode);
  connect(analysis_, &LinearAnalysis::finished, this, [this](bool ok, const QString&) {
    if (ok) rebuild();
  });
  rebuild();
}

void EigenPanel::rebuild() {
  model_->removeRows(0, model_->rowCount());
  participation_->setRowCount(0);
  selected_ = -1;
  const LinearModel* lm = analysis_->current();
  if (lm == nullptr) return;
  Eigen::VectorXcd poles(static_cast<Eigen::Index>(lm->modes.size()));
  for (size_t k = 0; k < lm->modes.size(); ++k) poles(static_cast<Eigen::Index>(k)) = lm->modes[k].eigenvalue;
  s_plane_->setPoles(poles);  // indices = mode indices
  // Lightly damped oscillatory modes are labelled with what they belong to ("boom mode 2"); not
  // those crowding the origin (below 1 % of the fastest).
  double wn_max = 0.0;
  for (const linear::Mode& mode : lm->modes) wn_max = std::max(wn_max, mode.wn_rad_s);
  QStringList labels;
  for (size_t k = 0; k < lm->modes.size(); ++k) labels << QString();
  for (const ModeLabel& label : MakeModeLabels(lm->modes, lm->sys.state_names, 0.2, 0.01 * wn_max))
    labels[label.mode] = label.text;
  s_plane_->setPoleLabels(labels);
  s_plane_->fitView();
  for (size_t k = 0; k < lm->modes.size(); ++k) {
    const linear::Mode& mode = lm->modes[k];
    QList<QStandardItem*> row;
    row << NumberItem(static_cast<double>(k + 1)) << NumberItem(mode.eigenvalue.real(), 8)
        << NumberItem(mode.eigenvalue.imag(), 8) << NumberItem(mode.wn_rad_s, 8)
        << NumberItem(mode.freq_Hz, 8) << NumberItem(mode.zeta, 6)
        << NumberItem(mode.time_constant_s, 6);
    QStringList dominant;
    if (mode.eigenvector.size() == lm->sys.num_states()) {
      const std::vector<linear::ModeComponent> shape =
          linear::CalcModeShape(mode, lm->sys.state_names, 0.1);
      for (size_t i = 0; i < shape.size() && i < 3; ++i)
        dominant << QString::fromStdString(shape[i].state_name);
    }
    row << new QStandardItem(dominant.join(QStringLiteral(", ")));
    model_->appendRow(row);
  }
}

void EigenPanel::selectMode(int index) {
  for (int row = 0; row < proxy_->rowCount(); ++row) {
    if (proxy_->index(row, kIndex).data(kSortRole).toInt() == index + 1) {
      table_->selectRow(row);
      table_->setCurrentIndex(proxy_->index(row, kIndex));
      return;
    }
  }
}

void EigenPanel::showParticipation(int index) {
  participation_->setRowCount(0);
  const LinearModel* lm = analysis_->current();
  if (lm == nullptr || index < 0 || index >= static_cast<int>(lm->modes.size())) return;
  const std::vector<linear::ModeComponent> shape =
      linear::CalcModeShape(lm->modes[index], lm->sys.state_names, 0.01);
  participation_->setRowCount(static_cast<int>(shape.size()));
  for (size_t i = 0; i < shape.size(); ++i) {
    const int r = static_cast<int>(i);
    participation_->setItem(r, 0, new QTableWidgetItem(QString::fromStdString(shape[i].state_name)));
    participation_->setItem(r, 1, new QTableWidgetItem(QString::number(shape[i].magnitude, 'g', 5)));
    participation_->setItem(r, 2, new QTableWidgetItem(QString::number(shape[i].phase_deg, 'f', 1)));
  }
}

}  // namespace flexdyn::workbench
