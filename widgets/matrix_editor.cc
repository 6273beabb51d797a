#include "widgets/matrix_editor.h"

#include <QDialogButtonBox>
#include <QHeaderView>
#include <QLabel>
#include <QLocale>
#include <QPushButton>
#include <QSignalBlocker>
#include <QTableWidget>
#include <QVBoxLayout>

namespace flexdyn::widgets {
namespace {

constexpr int kInvalidRole = Qt::UserRole + 1;

}  // namespace

MatrixEditor::MatrixEditor(const QString& title, const Eigen::MatrixXd& matrix, io::Dimension dimension,
                           QWidget* parent)
    : QDialog(parent), matrix_(matrix), dimension_(dimension) {
  setWindowTitle(title);
  setObjectName("matrixEditor");
  auto* layout = new QVBoxLayout(this);
  const QString unit = QString::fromStdString(io::SiUnitString(dimension));
  layout->addWidget(new QLabel(QString("%1 x %2%3").arg(matrix.rows()).arg(matrix.cols())
                                   .arg(unit.isEmpty() ? QString() : ", SI (" + unit + ")")));
  table_ = new QTableWidget(static_cast<int>(matrix.rows()), static_cast<int>(matrix.cols()), this);
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::Interactive);
  // 0-based labels, as the file's node and DOF indices.
  QStringList rows, cols;
  for (Eigen::Index i = 0; i < matrix.rows(); ++i) rows << QString::number(i);
  for (Eigen::Index j = 0; j < matrix.cols(); ++j) cols << QString::number(j);
  table_->setVerticalHeaderLabels(rows);
  table_->setHorizontalHeaderLabels(cols);
  {
    const QSignalBlocker block(table_);
    for (Eigen::Index i = 0; i < matrix.rows(); ++i)
      for (Eigen::Index j = 0; j < matrix.cols(); ++j)
        table_->setItem(static_cast<int>(i), static_cast<int>(j),
                        new QTableWidgetItem(QString::number(matrix(i, j), 'g', QLocale::FloatingPointShortest)));
  }
  layout->addWidget(table_, 1);
  status_ = new QLabel(this);
  status_->setStyleSheet("QLabel { color: #b00000; }");
  layout->addWidget(status_);
  buttons_ = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
  layout->addWidget(buttons_);
  connect(buttons_, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons_, &QDialogButtonBox::rejected, this, &QDialog::reject);
  connect(table_, &QTableWidget::cellChanged, this, &MatrixEditor::onCellChanged);
  resize(640, 420);
}

void MatrixEditor::onCellChanged(int row, int column) {
  QTableWidgetItem* item = table_->item(row, column);
  double v = 0.0;
  std::string error, hint;
  const bool ok = io::ParseQuantity(item->text().trimmed().toStdString(), dimension_, &v, &error, &hint);
  const bool was_invalid = item->data(kInvalidRole).toBool();
  const QSignalBlocker block(table_);
  if (ok) matrix_(row, column) = v;
  item->setData(kInvalidRole, !ok);
  item->setBackground(ok ? QBrush() : QBrush(QColor("#ffd6d6")));
  invalid_cells_ += (!ok ? 1 : 0) - (was_invalid ? 1 : 0);
  status_->setText(ok ? QString() : QString("[%1, %2]: %3").arg(row).arg(column)
                                        .arg(QString::fromStdString(error + (hint.empty() ? "" : " (" + hint + ")"))));
  buttons_->button(QDialogButtonBox::Ok)->setEnabled(isValid());
}

Eigen::MatrixXd MatrixEditor::matrix() const { return matrix_; }

}  // namespace flexdyn::widgets
