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

}  // namespace

int PixelColumnOf(double x, double x_lo, double x_hi, int num_columns) {
  if (x < x_lo) return -1;
  if (x > x_hi) return num_columns;
  if (!(x_hi > x_lo)) return 0;
  // Written so that the compiler hoists the division out of a loop over samples.
  const int k = static_cast<int>((x - x_lo) * (num_columns / (x_hi - x_lo)));
  return std::min(k, num_columns - 1);
}

void DecimateSortedMinMax(const double* x, const double* y, int n, double x_lo, double x_hi,
                          int num_columns, bool positive_only, std::vector<int>* indices) {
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
  int column = -2, first = -1, last = -1, lowest = -1, highest = -1;
  for (int i = begin; i < end; ++i) {
    const double v = y[i];
    if (!Drawable(v, positive_only)) continue;
    const int k = PixelColumnOf(x[i], x_lo, x_hi, num_columns);
    if (k != column) {
      if (first >= 0) AppendGroup(first, lowest, highest, last, indices);
      column = k;
      first = lowest = highest = i;
    } else if (v < y[lowest]) {
      lowest = i;
    } else if (v > y[highest]) {
      highest = i;
    }
    last = i;
  }
  if (first >= 0) AppendGroup(first, lowest, highest, last, indices);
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
