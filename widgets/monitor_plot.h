#pragma once
// MonitorPlot: one live plot of RunSeries columns (a monitor panel row, the channel browser's
// plot). Curves are DecimatedCurves tagged with their run; the axes follow the data while the
// user has not zoomed or panned (rescale() goes back to that). Mouse: left drag zooms, right
// click zooms out (to following the data), middle drag pans, wheel zooms, double click rescales,
// a left click on a time plot emits timeClicked(t_s). The tracker shows the cursor's coordinates.

#include <QPen>
#include <QString>
#include <QVector>
#include <memory>
#include <string>

#include <qwt_plot.h>

#include "widgets/decimated_curve.h"
#include "widgets/run_series.h"

class QwtPlotGrid;
class QwtPlotMarker;
class QwtPlotTextLabel;
class QwtPlotZoneItem;
class QwtPlotZoomer;

namespace flexdyn::widgets {

class MonitorPlot : public QwtPlot {
  Q_OBJECT

 public:
  explicit MonitorPlot(QWidget* parent = nullptr);
  ~MonitorPlot() override;

  /// Title and axis titles with units, e.g. "Time t [s]", "H [N m s]".
  void setLabels(const QString& title, const QString& x_label, const QString& y_label);
  /// Logarithmic value axis (drifts); curves then skip values <= 0.
  void setLogValueAxis(bool on);
  bool isLogValueAxis() const { return log_values_; }
  /// Whether x is time (the time cursor and timeClicked apply). Default true.
  void setTimeAxis(bool on) { time_axis_ = on; }
  bool isTimeAxis() const { return time_axis_; }

  /// Adds a curve of `y_column` against `x_column` of `series` for run `run_id`. Throws
  /// std::invalid_argument if a column is missing.
  DecimatedCurve* addCurve(int run_id, std::shared_ptr<const RunSeries> series,
                           const std::string& x_column, const std::string& y_column,
                           const QString& legend, const QPen& pen);
  void removeRunCurves(int run_id);
  void removeAllCurves();
  void setRunVisible(int run_id, bool visible);
  QVector<DecimatedCurve*> curves() const { return curves_; }
  bool hasRunCurves(int run_id) const;

  /// The data grew or changed: follow it with the axes (unless zoomed) and replot.
  void refresh();
  /// Back to axes that follow the data; clears the zoom stack.
  void rescale();
  /// The user zoomed or panned: the axes stay where they are.
  bool isZoomed() const { return !autoscale_; }

  /// A horizontal band from the axis bottom up to `upper` (a tolerance), always in view.
  void setToleranceBand(double upper, const QString& label);
  /// A note in the canvas. bottom left corner (e.g. whether the runs stay inside the tolerance).
  void setNote(const QString& text, const QColor& color);
  QString note() const;

  /// A vertical line at t_s on a time plot (NaN hides it).
  void setTimeCursor(double t_s);
  double timeCursor() const { return time_cursor_s_; }
  bool isTimeCursorShown() const;

 signals:
  void timeClicked(double t_s);

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  void followData();

  QwtPlotGrid* grid_ = nullptr;
  QwtPlotMarker* time_cursor_ = nullptr;
  QwtPlotZoneItem* tolerance_zone_ = nullptr;
  QwtPlotMarker* tolerance_line_ = nullptr;
  QwtPlotTextLabel* note_ = nullptr;
  QwtPlotZoomer* zoomer_ = nullptr;
  QVector<DecimatedCurve*> curves_;
  bool log_values_ = false;
  bool time_axis_ = true;
  bool autoscale_ = true;
  double time_cursor_s_;
  // Axis intervals followData() set last: if the axes differ, the user moved them.
  double set_x_[2] = {0, 0}, set_y_[2] = {0, 0};
  bool have_set_ = false;
  QPoint press_pos_;
};

}  // namespace flexdyn::widgets
