#pragma once
// DecimatedCurve: a QwtPlotCurve of one RunSeries column against another that draws, per pixel
// column, only the first/min/max/last samples (widgets/decimation.h), so a repaint costs about the
// same for 1e3 and 1e6 samples. It reads the run's shared cache directly; nothing is copied.

#include <memory>
#include <string>

#include <qwt_plot_curve.h>
#include <qwt_series_data.h>

#include "widgets/decimation.h"
#include "widgets/run_series.h"

namespace flexdyn::widgets {

/// Column `y_column` of `series` against column `x_column`, as Qwt series data. size() follows
/// the cache as it grows; boundingRect() comes from the cached column ranges (no pass over the
/// data), with the smallest positive y as the lower bound when `positive_only` (log axes).
class RunColumnData : public QwtSeriesData<QPointF> {
 public:
  RunColumnData(std::shared_ptr<const RunSeries> series, int x_column, int y_column,
                bool positive_only);
  size_t size() const override;
  QPointF sample(size_t i) const override;
  QRectF boundingRect() const override;

  const RunSeries& series() const { return *series_; }
  int xColumn() const { return x_column_; }
  int yColumn() const { return y_column_; }
  void setPositiveOnly(bool on) { positive_only_ = on; }
  bool positiveOnly() const { return positive_only_; }

 private:
  std::shared_ptr<const RunSeries> series_;
  int x_column_, y_column_;
  bool positive_only_;
};

class DecimatedCurve : public QwtPlotCurve {
 public:
  /// Throws std::invalid_argument if a column is not in `series`. `x_sorted`: the x column is
  /// ascending (time), which allows per-pixel decimation; otherwise the index-chunk fallback.
  DecimatedCurve(const QString& title, std::shared_ptr<const RunSeries> series,
                 const std::string& x_column, const std::string& y_column, bool x_sorted);

  const RunColumnData& columnData() const;
  /// Skip y <= 0 (for a log value axis). Default off.
  void setPositiveOnly(bool on);
  /// Off: Qwt's own drawing of every sample (for benchmarks). Default on.
  void setDecimationEnabled(bool on) { decimation_enabled_ = on; }
  bool decimationEnabled() const { return decimation_enabled_; }
  bool xSorted() const { return x_sorted_; }

  /// Run the curve belongs to (set by its owner; not used for drawing).
  int runId() const { return run_id_; }
  void setRunId(int id) { run_id_ = id; }

  /// Sample indices the last repaint drew, and the view and pixel columns it decimated for
  /// (for tests and benchmarks).
  const std::vector<int>& lastDrawnIndices() const { return drawn_; }
  struct DrawnView {
    double x_lo = 0.0, x_hi = 0.0;
    int num_columns = 0;
  };
  DrawnView lastDrawnView() const { return drawn_view_; }

 protected:
  void drawSeries(QPainter* painter, const QwtScaleMap& x_map, const QwtScaleMap& y_map,
                  const QRectF& canvas_rect, int from, int to) const override;

 private:
  bool x_sorted_;
  bool decimation_enabled_ = true;
  int run_id_ = -1;
  mutable std::vector<int> drawn_;
  mutable DrawnView drawn_view_;
  mutable MinMaxBlocks blocks_;  // of the y column, extended as the run grows
};

}  // namespace flexdyn::widgets
