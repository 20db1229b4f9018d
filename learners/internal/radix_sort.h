// A stable LSD radix sort of (double key, position) pairs, used to order each numeric
// attribute once at the root of a tree: several times faster than a comparison sort on
// large tables, and ties keep their input (row) order.
#pragma once

#include <cstdint>
#include <cstring>
#include <utility>
#include <vector>

namespace autoexp::learners::internal {

/// Sorts `items` ascending by key (no NaNs; -0.0 equals 0.0), stable.
inline void radix_sort_by_key(std::vector<std::pair<double, std::uint32_t>>& items) {
  const std::size_t n = items.size();
  if (n < 2) return;
  std::vector<std::uint64_t> keys(n), keys_tmp(n);
  std::vector<std::uint32_t> index(n), index_tmp(n);
  for (std::size_t i = 0; i < n; ++i) {
    double v = items[i].first;
    if (v == 0) v = 0.0;  // -0.0 sorts with +0.0
    std::uint64_t bits;
    std::memcpy(&bits, &v, sizeof bits);
    keys[i] = (bits & 0x8000000000000000ULL) ? ~bits : (bits | 0x8000000000000000ULL);
    index[i] = static_cast<std::uint32_t>(i);
  }
  for (int shift = 0; shift < 64; shift += 8) {
    std::size_t count[257] = {0};
    for (std::size_t i = 0; i < n; ++i) ++count[((keys[i] >> shift) & 0xFF) + 1];
    if (count[((keys[0] >> shift) & 0xFF) + 1] == n) continue;  // all share this digit
    for (int b = 0; b < 256; ++b) count[b + 1] += count[b];
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t slot = count[(keys[i] >> shift) & 0xFF]++;
      keys_tmp[slot] = keys[i];
      index_tmp[slot] = index[i];
    }
    keys.swap(keys_tmp);
    index.swap(index_tmp);
  }
  std::vector<std::pair<double, std::uint32_t>> sorted(n);
  for (std::size_t i = 0; i < n; ++i) sorted[i] = items[index[i]];
  items.swap(sorted);
}

/// An allocator that leaves trivially constructible elements uninitialised on resize().
template <typename T>
struct DefaultInitAllocator : std::allocator<T> {
  template <typename U>
  struct rebind {
    using other = DefaultInitAllocator<U>;
  };
  DefaultInitAllocator() = default;
  template <typename U>
  DefaultInitAllocator(const DefaultInitAllocator<U>&) noexcept {}
  template <typename U>
  void construct(U* p) noexcept {
    ::new (static_cast<void*>(p)) U;
  }
  template <typename U, typename... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
};

}  // namespace autoexp::learners::internal
