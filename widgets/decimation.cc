#include "widgets/decimation.h"

#include <algorithm>
#include <cmath>

namespace flexdyn::widgets {
namespace {

bool Drawable(double y, bool positive_only) {
  return std::isfinite(y) && (!positive_only || y > 0.0);
}

// Appends the first, min, max and last of one group of samples in index order.
void AppendGroup(int first, int lowest, int highest, int last, std::vector<int>* indices) {
  int group[4] = {first, lowest, highest, last};
  std::sort(group, group + 4);
  for (int i : group) {
    if (indices->empty() || indices->back() != i) indices->push_back(i);
  }
}

// First, last, lowest and highest drawable sample of a group being scanned.
struct GroupScan {
  int first = -1, last = -1, lowest = -1, highest = -1;
  double y_low = 0.0, y_high = 0.0;

  void Add(const double* y, int j) {
    const double v = y[j];
    if (first < 0) {
      first = lowest = highest = j;
      y_low = y_high = v;
    } else if (v < y_low) {
      lowest = j;
      y_low = v;
    } else if (v > y_high) {
      highest = j;
      y_high = v;
    }
    last = j;
  }
  void Scan(const double* y, int from, int to, bool positive_only) {
    for (int j = from; j < to; ++j)
      if (Drawable(y[j], positive_only)) Add(y, j);
  }
  void Merge(const MinMaxBlocks::Block& b) {
    if (b.first < 0) return;
    if (first < 0) {
      *this = GroupScan{};
      first = b.first;
      lowest = b.lowest;
      highest = b.highest;
      y_low = b.y_low;
      y_high = b.y_high;
    } else {
      if (b.y_low < y_low) {
        lowest = b.lowest;
        y_low = b.y_low;
      }
      if (b.y_high > y_high) {
        highest = b.highest;
        y_high = b.y_high;
      }
    }
    last = b.last;
  }
};

// First index in (i, end) whose sample lies right of the pixel column of x[i] (or end), searched
// outwards from `guess`. Probing near a good guess touches one or two cache lines per column; a
// search from i would miss the cache on every probe of a long history.
template <typename InColumn>
int ColumnEnd(const double* x, int i, int end, int guess, const InColumn& in_column) {
  guess = std::clamp(guess, i + 1, end);
  int lo, hi;  // in_column(x[lo]); hi == end or !in_column(x[hi])
  if (guess == end || !in_column(x[guess])) {
    hi = guess;
    for (int step = 1;; step *= 2) {
      lo = std::max(i, hi - step);
      if (lo == i || in_column(x[lo])) break;
      hi = lo;
    }
  } else {
    lo = guess;
    for (int step = 1;; step *= 2) {
      hi = std::min(end, lo + step);
      if (hi == end || !in_column(x[hi])) break;
      lo = hi;
    }
  }
  return static_cast<int>(std::partition_point(x + lo + 1, x + hi, in_column) - x);
}

}  // namespace

void MinMaxBlocks::Update(const double* y, int n, bool positive_only) {
  if (positive_only != positive_only_) {
    blocks_.clear();
    positive_only_ = positive_only;
  }
  const int full = n / kSamples;
  blocks_.reserve(static_cast<size_t>(full));
  for (int b = static_cast<int>(blocks_.size()); b < full; ++b) {
    GroupScan scan;
    scan.Scan(y, b * kSamples, (b + 1) * kSamples, positive_only);
    blocks_.push_back({scan.first, scan.last, scan.lowest, scan.highest, scan.y_low, scan.y_high});
  }
}

int PixelColumnOf(double x, double x_lo, double x_hi, int num_columns) {
  if (x < x_lo) return -1;
  if (x > x_hi) return num_columns;
  if (!(x_hi > x_lo)) return 0;
  // Written so that the compiler hoists the division out of a loop over samples.
  const int k = static_cast<int>((x - x_lo) * (num_columns / (x_hi - x_lo)));
  return std::min(k, num_columns - 1);
}

void DecimateSortedMinMax(const double* x, const double* y, int n, double x_lo, double x_hi,
                          int num_columns, bool positive_only, std::vector<int>* indices,
                          const MinMaxBlocks* blocks) {
  indices->clear();
  if (n <= 0 || num_columns <= 0) return;
  // Visible samples [begin, end) by binary search on the sorted abscissae.
  const int begin = static_cast<int>(std::lower_bound(x, x + n, x_lo) - x);
  const int end = static_cast<int>(std::upper_bound(x, x + n, x_hi) - x);

  for (int i = begin - 1; i >= 0; --i) {  // the line enters from the left edge
    if (Drawable(y[i], positive_only)) {
      indices->push_back(i);
      break;
    }
  }
  // Column by column: the end of each column by binary search (with the same PixelColumnOf, so
  // the split is exactly the per-sample one), then the column's samples: whole blocks through
  // their summaries, the ragged ends sample by sample.
  constexpr int kB = MinMaxBlocks::kSamples;
  const int num_blocks = blocks != nullptr ? static_cast<int>(blocks->blocks().size()) : 0;
  int i = begin;
  while (i < end) {
    const int column = PixelColumnOf(x[i], x_lo, x_hi, num_columns);
    auto in_column = [&](double xi) { return PixelColumnOf(xi, x_lo, x_hi, num_columns) <= column; };
    // Guess the column's end as if the samples were evenly spaced (an output step is).
    const double x_right = x_lo + (column + 1) * ((x_hi - x_lo) / num_columns);
    const double span = x[end - 1] - x[i];
    double guess = end;
    if (span > 0.0) guess = i + (x_right - x[i]) / span * (end - 1 - i);
    guess = std::clamp(guess, static_cast<double>(i + 1), static_cast<double>(end));
    const int stop = ColumnEnd(x, i, end, static_cast<int>(guess), in_column);
    GroupScan scan;
    int j = i;
    const int head_end = std::min(stop, (i + kB - 1) / kB * kB);
    scan.Scan(y, j, head_end, positive_only);
    j = head_end;
    while (j + kB <= stop && j / kB < num_blocks) {
      scan.Merge(blocks->blocks()[static_cast<size_t>(j / kB)]);
      j += kB;
    }
    scan.Scan(y, j, stop, positive_only);
    if (scan.first >= 0) AppendGroup(scan.first, scan.lowest, scan.highest, scan.last, indices);
    i = stop;
  }
  for (int i = end; i < n; ++i) {  // and leaves at the right edge
    if (Drawable(y[i], positive_only)) {
      indices->push_back(i);
      break;
    }
  }
}

void DecimateByIndexMinMax(const double* x, const double* y, int n, int num_chunks,
                           bool positive_only, std::vector<int>* indices) {
  indices->clear();
  if (n <= 0) return;
  num_chunks = std::max(num_chunks, 1);
  const bool keep_all = n <= 6 * num_chunks;
  const long long chunk_size = keep_all ? 1 : (n + num_chunks - 1) / num_chunks;
  for (long long start = 0; start < n; start += chunk_size) {
    const int stop = static_cast<int>(std::min<long long>(n, start + chunk_size));
    int first = -1, last = -1, x_min = -1, x_max = -1, y_min = -1, y_max = -1;
    for (int i = static_cast<int>(start); i < stop; ++i) {
      if (!std::isfinite(x[i]) || !Drawable(y[i], positive_only)) continue;
      if (first < 0) first = x_min = x_max = y_min = y_max = i;
      if (x[i] < x[x_min]) x_min = i;
      if (x[i] > x[x_max]) x_max = i;
      if (y[i] < y[y_min]) y_min = i;
      if (y[i] > y[y_max]) y_max = i;
      last = i;
    }
    if (first < 0) continue;
    int group[6] = {first, x_min, x_max, y_min, y_max, last};
    std::sort(group, group + 6);
    for (int i : group) {
      if (indices->empty() || indices->back() != i) indices->push_back(i);
    }
  }
}

}  // namespace flexdyn::widgets
