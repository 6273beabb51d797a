#pragma once
// The Eigenvalues dock (issue 12 §2): the modes of the current linear model (CR-144020 III-18,
// III-19) in a sortable, filterable table (re, im, wn, f, zeta, time constant, dominant states,
// as `flexdyn-cli eig` prints them), an s-plane plot with a constant-zeta / constant-wn grid
// sharing the selection with the table, and the participation of the selected mode per state. The
// selected mode is what the 3-D view animates (modeSelected).
#include <QWidget>

#include "app/workbench/linear_analysis.h"

class QLineEdit;
class QSortFilterProxyModel;
class QStandardItemModel;
class QTableView;
class QTableWidget;
class QCheckBox;

namespace flexdyn::widgets {
class SPlanePlot;
}  // namespace flexdyn::widgets

namespace flexdyn::workbench {

class EigenPanel : public QWidget {
  Q_OBJECT
 public:
  enum Column { kIndex, kRe, kIm, kWn, kFreq, kZeta, kTau, kDominant, kNumColumns };

  explicit EigenPanel(LinearAnalysis* analysis, QWidget* parent = nullptr);

  /// Selects mode `index` (0-based, in the core's order) in the table.
  void selectMode(int index);
  int selectedMode() const { return selected_; }
  QTableView* table() const { return table_; }
  QStandardItemModel* tableModel() const { return model_; }
  QSortFilterProxyModel* proxy() const { return proxy_; }
  QLineEdit* filterEdit() const { return filter_; }
  QTableWidget* participation() const { return participation_; }
  widgets::SPlanePlot* sPlane() const { return s_plane_; }

 signals:
  /// A mode was picked (0-based index into LinearModel::modes), e.g. to animate it in 3-D.
  void modeSelected(int index);

 private:
  void rebuild();
  void showParticipation(int index);

  LinearAnalysis* analysis_;
  QStandardItemModel* model_;
  QSortFilterProxyModel* proxy_;
  QTableView* table_;
  QLineEdit* filter_;
  QCheckBox* oscillatory_only_;
  QTableWidget* participation_;
  widgets::SPlanePlot* s_plane_;
  int selected_ = -1;
};

}  // namespace flexdyn::workbench
