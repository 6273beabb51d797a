#include "widgets/analysis/pole_table_model.h"

#include <QColor>
#include <QString>
#include <cmath>

#include "core/linear/eigen_analysis.h"

namespace flexdyn::widgets {

PoleTableModel::PoleTableModel(QObject* parent) : QAbstractTableModel(parent) {}

void PoleTableModel::setPoles(const Eigen::VectorXcd& poles) {
  if (poles.size() == poles_.size()) {
    poles_ = poles;
    if (poles_.size() > 0) emit dataChanged(index(0, 0), index(rowCount() - 1, kNumColumns - 1));
    return;
  }
  beginResetModel();
  poles_ = poles;
  endResetModel();
}

void PoleTableModel::setDesignSpec(const PoleDesignSpec& spec) {
  spec_ = spec;
  if (poles_.size() > 0) emit dataChanged(index(0, 0), index(rowCount() - 1, kNumColumns - 1));
}

int PoleTableModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : static_cast<int>(poles_.size());
}

int PoleTableModel::columnCount(const QModelIndex& parent) const { return parent.isValid() ? 0 : kNumColumns; }

QVariant PoleTableModel::data(const QModelIndex& index, int role) const {
  if (!index.isValid() || index.row() >= poles_.size()) return QVariant();
  const std::complex<double> s = poles_(index.row());
  if (role == Qt::ForegroundRole) {
    return spec_.isActive() && !MeetsDesignSpec(s, spec_) ? QVariant(QColor(0xc0, 0x00, 0x00)) : QVariant();
  }
  if (role == Qt::TextAlignmentRole) return QVariant(Qt::AlignRight | Qt::AlignVCenter);
  if (role != Qt::DisplayRole) return QVariant();
  const linear::Mode mode = linear::MakeMode(s);
  switch (index.column()) {
    case kRe: return QString::number(s.real(), 'g', 6);
    case kIm: return QString::number(s.imag(), 'g', 6);
    // zeta is undefined (NaN) for a pole at s = 0 exactly: an empty cell, as in `flexdyn-cli eig`.
    case kZeta: return std::isnan(mode.zeta) ? QString() : QString::number(mode.zeta, 'f', 4);
    case kWn: return QString::number(mode.wn_rad_s, 'g', 6);
    default: return QVariant();
  }
}

QVariant PoleTableModel::headerData(int section, Qt::Orientation orientation, int role) const {
  if (role != Qt::DisplayRole) return QVariant();
  if (orientation == Qt::Vertical) return section + 1;
  switch (section) {
    case kRe: return QStringLiteral("Re [rad/s]");
    case kIm: return QStringLiteral("Im [rad/s]");
    case kZeta: return QStringLiteral("\u03b6");
    case kWn: return QStringLiteral("\u03c9n [rad/s]");
    default: return QVariant();
  }
}

}  // namespace flexdyn::widgets
