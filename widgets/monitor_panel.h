#pragma once
// MonitorPanel: the conservation monitors of CR-144020 appendix D for the runs of a RunSeriesSet,
// as stacked live plots: H components and |H|, L components and |L|, energy, relative energy
// drift (log), |H| and H-vector relative drift (log) against a tolerance band, loop-closure error
// (when a run has a nonzero one) and wheel momenta (when a run has wheels). The drifts are the
// quantities flexdyn-plot draws (app/plot/figures.cc), as magnitudes (widgets/run_series.h).
// Runs are overlaid in their palette colours; components differ by dash pattern.

#include <QSizeF>
#include <QString>
#include <QVector>
#include <QWidget>
#include <map>

class QLineEdit;

namespace flexdyn::widgets {

class MonitorPlot;
class RunSeriesSet;

class MonitorPanel : public QWidget {
  Q_OBJECT

 public:
  enum class Monitor {
    kAngularMomentum,
    kLinearMomentum,
    kEnergy,
    kEnergyDrift,
    kMomentumDrift,
    kClosureError,
    kWheelMomenta,
  };

  /// Observes `runs` (not owned; must outlive the panel).
  explicit MonitorPanel(RunSeriesSet* runs, QWidget* parent = nullptr);
  ~MonitorPanel() override;

  RunSeriesSet* runs() const { return runs_; }
  /// Tolerance of the relative angular momentum drift (default 1e-6); the momentum drift plot
  /// says whether every visible run stays below it.
  void setMomentumTolerance(double relative_drift);
  double momentumTolerance() const { return momentum_tolerance_; }

  /// A vertical line at t_s on every plot (NaN hides it).
  void setTimeCursor(double t_s);

  MonitorPlot* plot(Monitor monitor) const;
  /// The plots shown now, top to bottom (closure and wheels only when there is something to show).
  QVector<MonitorPlot*> shownPlots() const;
  /// The shown plots stacked into one file (.png/.svg/.pdf; widgets/plot_export.h).
  bool exportPlots(const QString& path, QSizeF size_mm, int dpi, QString* error);

 signals:
  /// A click on a plot at time t_s.
  void timeClicked(double t_s);

 private:
  void addRunCurves(int run_id);
  void onRowsAppended(const QList<int>& run_ids);
  void updateOptionalPlots();
  void updateToleranceNote();
  void exportWithDialog();

  RunSeriesSet* runs_;
  std::map<Monitor, MonitorPlot*> plots_;
  QLineEdit* tolerance_edit_ = nullptr;
  double momentum_tolerance_ = 1e-6;
};

}  // namespace flexdyn::widgets
