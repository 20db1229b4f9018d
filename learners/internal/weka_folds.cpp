// java.util.Random and Weka's fold construction.
#include "learners/internal/weka_folds.h"

#include <stdexcept>

namespace autoexp::learners::internal {

std::int32_t JavaRandom::next(int bits) {
  seed_ = (seed_ * 0x5DEECE66DULL + 0xBULL) & ((1ULL << 48) - 1);
  return static_cast<std::int32_t>(static_cast<std::uint32_t>(seed_ >> (48 - bits)));
}

std::int32_t JavaRandom::next_int(std::int32_t bound) {
  if (bound <= 0) throw std::invalid_argument("bound must be positive");
  if ((bound & -bound) == bound) {
    return static_cast<std::int32_t>((static_cast<std::int64_t>(bound) * next(31)) >> 31);
  }
  std::int32_t bits, value;
  do {
    bits = next(31);
    value = bits % bound;
    // Java's int overflow test: bits - value + (bound - 1) < 0.
  } while (static_cast<std::int64_t>(bits) - value + (bound - 1) > INT32_MAX);
  return value;
}

double JavaRandom::next_double() {
  const std::int64_t high = static_cast<std::int64_t>(next(26)) << 27;
  return static_cast<double>(high + next(27)) * 0x1.0p-53;
}

void weka_stratify(std::vector<std::uint32_t>& rows, const std::vector<int>& klass, int folds) {
  if (folds <= 1) throw std::invalid_argument("number of folds must be greater than 1");
  // Group by class: each pass pulls the rows of one class next to its first row.
  std::size_t index = 1;
  const std::size_t n = rows.size();
  while (index < n) {
    const int first = klass[rows[index - 1]];
    for (std::size_t j = index; j < n; ++j) {
      if (klass[rows[j]] == first) {
        std::swap(rows[index], rows[j]);
        ++index;
      }
    }
    ++index;
  }
  // Interleave: every folds-th row, starting at 0, 1, ...
  std::vector<std::uint32_t> out;
  out.reserve(n);
  std::size_t start = 0;
  while (out.size() < n) {
    for (std::size_t j = start; j < n; j += static_cast<std::size_t>(folds)) out.push_back(rows[j]);
    ++start;
  }
  rows = std::move(out);
}

namespace {

void fold_bounds(std::size_t n, int folds, int fold, std::size_t& first, std::size_t& count) {
  if (folds < 2) throw std::invalid_argument("number of folds must be at least 2");
  if (static_cast<std::size_t>(folds) > n) {
    throw std::invalid_argument("cannot have more folds than instances");
  }
  const std::size_t k = static_cast<std::size_t>(folds);
  const std::size_t f = static_cast<std::size_t>(fold);
  count = n / k;
  std::size_t offset;
  if (f < n % k) {
    ++count;
    offset = f;
  } else {
    offset = n % k;
  }
  first = f * (n / k) + offset;
}

}  // namespace

std::vector<std::uint32_t> weka_train_fold(const std::vector<std::uint32_t>& rows, int folds,
                                           int fold) {
  std::size_t first, count;
  fold_bounds(rows.size(), folds, fold, first, count);
  std::vector<std::uint32_t> out(rows.begin(), rows.begin() + static_cast<std::ptrdiff_t>(first));
  out.insert(out.end(), rows.begin() + static_cast<std::ptrdiff_t>(first + count), rows.end());
  return out;
}

std::vector<std::uint32_t> weka_test_fold(const std::vector<std::uint32_t>& rows, int folds,
                                          int fold) {
  std::size_t first, count;
  fold_bounds(rows.size(), folds, fold, first, count);
  return std::vector<std::uint32_t>(rows.begin() + static_cast<std::ptrdiff_t>(first),
                                    rows.begin() + static_cast<std::ptrdiff_t>(first + count));
}

}  // namespace autoexp::learners::internal
