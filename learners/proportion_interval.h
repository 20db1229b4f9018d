// The Wilson score interval of a proportion: sound at small counts and at 0 or n successes,
// where the normal approximation collapses to a point.
#pragma once

#include <cstdint>
#include <utility>

namespace autoexp::learners {

/// z of a two-sided 95 % interval (and of a one-sided 97.5 % bound).
inline constexpr double kZ95 = 1.959963984540054;
/// z of a one-sided 95 % bound.
inline constexpr double kZ95OneSided = 1.6448536269514722;

/// Wilson interval {low, high} of `successes` in `n` trials at normal quantile `z`; {0, 1}
/// for n <= 0.
std::pair<double, double> wilson_interval(std::int64_t successes, std::int64_t n, double z = kZ95);

}  // namespace autoexp::learners
