// Portable seeded distributions on top of mt19937_64's raw output.
#include "learners/random.h"

#include <cmath>
#include <stdexcept>

namespace autoexp {

std::uint64_t splitmix64(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9E3779B97F4A7C15ULL);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

std::uint64_t episode_seed(std::uint64_t campaign_seed, std::uint64_t index) {
  std::uint64_t state = campaign_seed + index * 0x9E3779B97F4A7C15ULL;
  return splitmix64(state);
}

std::uint64_t stream_seed(std::uint64_t seed, std::string_view stream) {
  // FNV-1a of the stream name, mixed with the seed.
  std::uint64_t hash = 0xCBF29CE484222325ULL;
  for (unsigned char ch : stream) hash = (hash ^ ch) * 0x100000001B3ULL;
  std::uint64_t state = seed ^ hash;
  return splitmix64(state);
}

double Rng::uniform01() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }

std::int64_t Rng::uniform_int(std::int64_t lo, std::int64_t hi) {
  if (lo > hi) throw std::logic_error("Rng::uniform_int: lo > hi");
  const std::uint64_t span = static_cast<std::uint64_t>(hi - lo) + 1;  // 0 means 2^64
  if (span == 0) return static_cast<std::int64_t>(engine_());
  const std::uint64_t limit = UINT64_MAX - UINT64_MAX % span;
  std::uint64_t x;
  do x = engine_();
  while (x >= limit);
  return lo + static_cast<std::int64_t>(x % span);
}

double Rng::normal() {
  double u1;
  do u1 = uniform01();
  while (u1 <= 0.0);
  const double u2 = uniform01();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
}

}  // namespace autoexp
