#pragma once
// Min/max decimation of a curve for drawing: out of n samples keep the few that draw the same
// picture on a canvas `num_columns` pixels wide, so a repaint costs O(visible samples) in a tight
// loop plus O(num_columns) drawing, instead of one line segment per sample.
// Qt-free; DecimatedCurve (widgets/decimated_curve.h) uses it.

#include <vector>

namespace flexdyn::widgets {

/// Pixel column of abscissa x on a canvas whose `num_columns` columns evenly split [x_lo, x_hi]
/// (x_hi in the last column); -1 left of x_lo, num_columns right of x_hi. Linear x axis.
int PixelColumnOf(double x, double x_lo, double x_hi, int num_columns);

/// Per-block summaries of an append-only y column (blocks of kSamples consecutive samples): the
/// first, last, lowest and highest drawable sample of each full block. With them a pixel column
/// spanning many blocks costs one merge per block instead of one comparison per sample, so the
/// repaint of a long history costs about O(width + n / kSamples).
class MinMaxBlocks {
 public:
  static constexpr int kSamples = 64;
  struct Block {
    int first = -1, last = -1, lowest = -1, highest = -1;  ///< -1: no drawable sample
    double y_low = 0.0, y_high = 0.0;  ///< y[lowest], y[highest]: merging reads no samples
  };
  /// Summarizes the full blocks of y[0, n) not yet summarized. y must only have grown since the
  /// last call (earlier samples unchanged); a different `positive_only` starts over.
  void Update(const double* y, int n, bool positive_only);
  void Clear() { blocks_.clear(); }
  const std::vector<Block>& blocks() const { return blocks_; }

 private:
  std::vector<Block> blocks_;
  bool positive_only_ = false;
};

/// Samples x[i], y[i] (i < n) with x sorted ascending (a time column). Writes to *indices, in
/// ascending order without repeats, the samples to draw for the view [x_lo, x_hi] split into
/// `num_columns` pixel columns: in each column the first, the smallest y, the largest y and the
/// last sample (so the drawn envelope has each column's exact min and max), plus the last sample
/// left of x_lo and the first right of x_hi (the line runs on to the canvas edges).
/// Samples with a non-finite y, or y <= 0 when `positive_only` (log axes), are skipped.
/// `blocks` (optional, Update()d for these y and positive_only) gives the same result faster.
void DecimateSortedMinMax(const double* x, const double* y, int n, double x_lo, double x_hi,
                          int num_columns, bool positive_only, std::vector<int>* indices,
                          const MinMaxBlocks* blocks = nullptr);

/// Fallback for samples not sorted by x (one column against another): the samples are cut, in
/// index order, into `num_chunks` chunks, and each chunk keeps its first and last samples and those
/// with the smallest and largest x and y. The path is then simplified in index order, so detail
/// smaller than a chunk (n / num_chunks samples) can change shape, but the extremes of every
/// chunk, and so the bounding box of the picture, are kept. All samples if n <= 6 * num_chunks.
/// Skips samples as DecimateSortedMinMax does (non-finite x too).
void DecimateByIndexMinMax(const double* x, const double* y, int n, int num_chunks,
                           bool positive_only, std::vector<int>* indices);

}  // namespace flexdyn::widgets
