// Weka's quicksort on an index array.
#include "learners/internal/weka_sort.h"

#include <cfloat>
#include <cmath>
#include <utility>

namespace autoexp::learners::internal {

namespace {

void conditional_swap(const double* a, int* index, int left, int right) {
  if (a[index[left]] > a[index[right]]) std::swap(index[left], index[right]);
}

int sort_left_right_and_center(const double* a, int* index, int l, int r) {
  const int c = (l + r) / 2;
  conditional_swap(a, index, l, c);
  conditional_swap(a, index, l, r);
  conditional_swap(a, index, c, r);
  return c;
}

int partition(const double* a, int* index, int l, int r, double pivot) {
  --r;
  while (true) {
    while (a[index[++l]] < pivot) {
    }
    while (a[index[--r]] > pivot) {
    }
    if (l >= r) return l;
    std::swap(index[l], index[r]);
  }
}

void quick_sort(const double* a, int* index, int left, int right) {
  while (true) {
    const int diff = right - left;
    if (diff <= 0) return;
    if (diff == 1) {
      conditional_swap(a, index, left, right);
      return;
    }
    if (diff == 2) {
      conditional_swap(a, index, left, left + 1);
      conditional_swap(a, index, left, right);
      conditional_swap(a, index, left + 1, right);
      return;
    }
    const int pivot_location = sort_left_right_and_center(a, index, left, right);
    std::swap(index[pivot_location], index[right - 1]);
    const int center = partition(a, index, left, right, a[index[right - 1]]);
    std::swap(index[center], index[right - 1]);
    // Recurse into the smaller side first; the larger continues in the loop (same result).
    if (center - left < right - center) {
      quick_sort(a, index, left, center - 1);
      left = center + 1;
    } else {
      quick_sort(a, index, center + 1, right);
      right = center - 1;
    }
  }
}

}  // namespace

std::vector<int> weka_sort_indices(std::vector<double> values) {
  std::vector<int> index(values.size());
  for (std::size_t i = 0; i < index.size(); ++i) index[i] = static_cast<int>(i);
  for (double& v : values) {
    if (std::isnan(v)) v = DBL_MAX;
  }
  if (values.size() > 1) {
    quick_sort(values.data(), index.data(), 0, static_cast<int>(values.size()) - 1);
  }
  return index;
}

}  // namespace autoexp::learners::internal
