#pragma once
// A table editor of one matrix field (modal integrals, modal matrices, FE data): every entry a
// cell, typed text converted by the model file's unit code (io::ParseQuantity, the reader's
// inline matrix entries). It only returns the matrix; the caller pushes ONE undo command for
// the whole edit (widgets never change the spec).
#include <Eigen/Core>
#include <QDialog>

#include "core/io/units.h"

class QDialogButtonBox;
class QLabel;
class QTableWidget;

namespace flexdyn::widgets {

class MatrixEditor : public QDialog {
  Q_OBJECT
 public:
  /// `dimension`: the unit of every entry (SI shown; other units typed are converted).
  MatrixEditor(const QString& title, const Eigen::MatrixXd& matrix, io::Dimension dimension,
               QWidget* parent = nullptr);

  /// The edited matrix (the shape never changes). Valid when every cell parses (isValid()).
  Eigen::MatrixXd matrix() const;
  bool isValid() const { return invalid_cells_ == 0; }
  QTableWidget* table() const { return table_; }

 private:
  void onCellChanged(int row, int column);
  Eigen::MatrixXd matrix_;
  io::Dimension dimension_;
  int invalid_cells_ = 0;
  QTableWidget* table_ = nullptr;
  QLabel* status_ = nullptr;
  QDialogButtonBox* buttons_ = nullptr;
};

}  // namespace flexdyn::widgets
