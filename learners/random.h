// Seeded random numbers that are the same on every standard library: SplitMix64 for seed
// derivation and mt19937_64's raw output turned into uniforms, integers and normals here,
// never through std:: distributions (their output differs between library versions).
// Used by the supervisor (variance), the world (noise), the plans and the learners.
#pragma once

#include <cstdint>
#include <random>
#include <string_view>

namespace autoexp {

/// One step of SplitMix64: advances `state` and returns the next 64-bit output.
std::uint64_t splitmix64(std::uint64_t& state);

/// The seed of episode `index` (0-based) of a campaign: the (index+1)-th output of
/// SplitMix64 started at `campaign_seed`, i.e. mix(campaign_seed + (index+1)*0x9E3779B97F4A7C15).
std::uint64_t episode_seed(std::uint64_t campaign_seed, std::uint64_t index);

/// The seed of a named sub-stream of `seed` (e.g. "variance", "perception", "planner"), so
/// that drawing more numbers in one stream never shifts another.
std::uint64_t stream_seed(std::uint64_t seed, std::string_view stream);

/// A deterministic generator: mt19937_64 plus portable distributions.
class Rng {
 public:
  explicit Rng(std::uint64_t seed) : engine_(seed) {}
  /// Raw 64-bit output.
  std::uint64_t next() { return engine_(); }
  /// Uniform in [0, 1) with 53 random bits.
  double uniform01();
  /// Uniform in [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform01(); }
  /// Uniform integer in [lo, hi] (inclusive), unbiased by rejection.
  std::int64_t uniform_int(std::int64_t lo, std::int64_t hi);
  /// Standard normal (Box–Muller, one value per call).
  double normal();
  /// Normal with the given mean and standard deviation.
  double normal(double mean, double sigma) { return mean + sigma * normal(); }
  /// True with probability p.
  bool bernoulli(double p) { return uniform01() < p; }

 private:
  std::mt19937_64 engine_;
};

}  // namespace autoexp
