// The benchmark data sets, generated with the project's seeded RNG: a 10-attribute table
// (6 numeric + 3 nominal attributes + a 3-label class that depends on them through rules
// with 10% label noise, 5% missing values per attribute) like the RTP → outcome tables the
// learners see, and 4-D point clouds around a few centres for MMVG.
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

#include "learners/dataset.h"
#include "learners/random.h"

namespace autoexp::learners::bench {

/// `rows` rows, 9 attributes + class, `missing` fraction of missing values per attribute.
inline Dataset tree_benchmark_data(std::size_t rows, double missing, std::uint64_t seed) {
  std::vector<Attribute> attributes = {
      Attribute::numeric("distance"),
      Attribute::numeric("angle"),
      Attribute::numeric("attempts"),
      Attribute::numeric("offset"),
      Attribute::numeric("duration"),
      Attribute::numeric("load"),
      Attribute::nominal("arm", {"left", "right", "both", "none"}),
      Attribute::nominal("grasp", {"top", "side", "front"}),
      Attribute::nominal("object", {"cup", "plate", "bowl", "spoon", "fork", "knife", "glass"}),
      Attribute::nominal("outcome", {"success", "collision", "slipped"})};
  Dataset data("synthetic-rtp-outcome", attributes);
  Rng rng(seed);
  std::vector<double> v(attributes.size());
  for (std::size_t r = 0; r < rows; ++r) {
    v[0] = rng.uniform(0.3, 1.5);                        // metres, continuous
    v[1] = std::round(rng.normal(0, 45) * 10) / 10;      // degrees, 0.1 resolution
    v[2] = static_cast<double>(rng.uniform_int(1, 20));  // small integers
    v[3] = std::round(rng.uniform(-0.2, 0.2) * 1000) / 1000;
    v[4] = -std::log(1 - rng.uniform01()) * 8;  // seconds, exponential
    v[5] = rng.uniform(0, 5);
    v[6] = static_cast<double>(rng.uniform_int(0, 3));
    v[7] = static_cast<double>(rng.uniform_int(0, 2));
    v[8] = static_cast<double>(rng.uniform_int(0, 6));
    // The outcome: rules over the attributes, then label noise.
    int outcome = 0;
    if (v[0] > 1.1 && v[7] != 0) outcome = 1;
    if (std::fabs(v[1]) > 60 && v[6] == 0) outcome = 2;
    if (v[5] > 4 && (v[8] == 1 || v[8] == 2)) outcome = 2;
    if (v[3] > 0.12 && v[2] > 10) outcome = 1;
    if (v[4] > 20 && v[0] < 0.5) outcome = 1;
    if (rng.bernoulli(0.1)) outcome = static_cast<int>(rng.uniform_int(0, 2));
    v[9] = outcome;
    for (std::size_t a = 0; a + 1 < attributes.size(); ++a) {
      if (rng.bernoulli(missing)) v[a] = kMissing;
    }
    data.add_row(v);
  }
  return data;
}

/// `rows` 4-D points (x, y in metres, theta as sin/cos-free angle in radians, a 4th
/// parameter) around `centres` centres.
inline std::vector<std::vector<double>> mmvg_benchmark_points(std::size_t rows, int centres,
                                                              std::uint64_t seed) {
  Rng rng(seed);
  std::vector<std::vector<double>> means;
  for (int c = 0; c < centres; ++c) {
    means.push_back(
        {rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-3, 3), rng.uniform(0, 1)});
  }
  std::vector<std::vector<double>> points(rows, std::vector<double>(4));
  for (std::size_t r = 0; r < rows; ++r) {
    const auto& m = means[static_cast<std::size_t>(rng.uniform_int(0, centres - 1))];
    for (int d = 0; d < 4; ++d) points[r][d] = m[d] + rng.normal(0, d == 2 ? 0.3 : 0.08);
  }
  return points;
}

}  // namespace autoexp::learners::bench
