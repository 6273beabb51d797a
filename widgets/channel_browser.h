#pragma once
// ChannelBrowser: the output columns of the runs in a RunSeriesSet as a tree grouped by prefix
// (hinge.<name>.*, body.<name>.*, sensor.<name>.*, wheel.<name>.*, lambda.<hinge>.*, and the
// undotted monitors t, H_x, ..., energy, closure_error, |H| drifts), a filter accepting glob
// patterns ("hinge.*.theta1"), and one live plot of the checked channels against time or against
// a chosen X column, for every run that has them, in the run's colour. The selection is by column
// name, so a new run with the same columns shows the same channels.

#include <QSet>
#include <QString>
#include <QStringList>
#include <QWidget>

class QComboBox;
class QLineEdit;
class QTreeWidget;
class QTreeWidgetItem;

namespace flexdyn::widgets {

class MonitorPlot;
class RunSeriesSet;

class ChannelBrowser : public QWidget {
  Q_OBJECT

 public:
  /// Observes `runs` (not owned; must outlive the browser).
  explicit ChannelBrowser(RunSeriesSet* runs, QWidget* parent = nullptr);
  ~ChannelBrowser() override;

  RunSeriesSet* runs() const { return runs_; }
  /// Shows only columns matching `pattern`: a glob if it has * ? or [, else a case-insensitive
  /// substring; empty shows all.
  void setFilter(const QString& pattern);
  /// Names of the columns the filter lets through, in tree order.
  QStringList shownChannels() const;

  /// Checked column names (kept across runs).
  QStringList checkedChannels() const;
  void setChannelChecked(const QString& column, bool checked);
  /// X column: "t" (default) plots against time; any other column plots column vs column.
  void setXColumn(const QString& column);
  QString xColumn() const { return x_column_; }

  void setTimeCursor(double t_s);
  MonitorPlot* plot() const { return plot_; }
  QTreeWidget* tree() const { return tree_; }

 signals:
  void timeClicked(double t_s);

 private:
  void rebuildTree();
  void rebuildCurves();
  void applyFilter();

  RunSeriesSet* runs_;
  QLineEdit* filter_edit_;
  QComboBox* x_combo_;
  QTreeWidget* tree_;
  MonitorPlot* plot_;
  QStringList checked_;  // in the order they were checked
  QString x_column_ = QStringLiteral("t");
  QString filter_;
  bool rebuilding_ = false;  // re-entrancy guard for itemChanged during tree rebuilds
};

}  // namespace flexdyn::widgets
