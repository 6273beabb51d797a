#pragma once
// PoleTableModel: a table of poles for a QTableView -- Re, Im (rad/s), damping ratio zeta and
// natural frequency wn (rad/s) from linear::MakeMode; rows outside a PoleDesignSpec in red.
// setPoles() with the same number of poles only signals dataChanged (cheap during a drag).

#include <Eigen/Core>
#include <QAbstractTableModel>

#include "widgets/analysis/pole_design_spec.h"

namespace flexdyn::widgets {

class PoleTableModel : public QAbstractTableModel {
  Q_OBJECT

 public:
  enum Column { kRe = 0, kIm, kZeta, kWn, kNumColumns };

  explicit PoleTableModel(QObject* parent = nullptr);

  void setPoles(const Eigen::VectorXcd& poles);
  const Eigen::VectorXcd& poles() const { return poles_; }
  void setDesignSpec(const PoleDesignSpec& spec);

  int rowCount(const QModelIndex& parent = QModelIndex()) const override;
  int columnCount(const QModelIndex& parent = QModelIndex()) const override;
  QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
  QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;

 private:
  Eigen::VectorXcd poles_;
  PoleDesignSpec spec_;
};

}  // namespace flexdyn::widgets
