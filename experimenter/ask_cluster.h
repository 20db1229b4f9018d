// Deterministic K-means for `ask where-to-stand`: base poses relative to the object grouped
// into spots (k chosen by the highest mean silhouette, k-means++ seeding from a fixed seed).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

namespace autoexp::experimenter {

/// A clustering result: one label per point (0..k-1) and the k centres.
struct Clustering {
  int k = 0;
  std::vector<int> labels;
  std::vector<std::array<double, 3>> centres;
  double silhouette = 0;  ///< mean silhouette of the chosen k (0 when k == 1)
};

/// Clusters 3-D points (e.g. x m, y m, scaled yaw) with k = 1..max_k (at most n/2); the k
/// with the highest mean silhouette wins, k = 1 when no k > 1 has a positive one. The same
/// points give the same result (seeded k-means++, 100 Lloyd iterations at most).
Clustering cluster_points(const std::vector<std::array<double, 3>>& points, int max_k,
                          std::uint64_t seed = 5);

}  // namespace autoexp::experimenter
