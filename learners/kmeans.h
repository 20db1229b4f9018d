// K-means clustering (k-means++ seeding, Lloyd iterations, best of several seeded restarts)
// and the mean silhouette used to choose k (thesis 5.6.2). Deterministic for a given seed.
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Dense>

namespace autoexp::learners {

/// Points as rows (n × d), Euclidean distance.
using PointMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

/// How to cluster.
struct KMeansOptions {
  int k = 2;                 ///< number of clusters (>= 1, <= number of points)
  int max_iterations = 100;  ///< Lloyd iterations per restart
  int restarts = 3;          ///< seeded k-means++ starts; the lowest inertia wins
  std::uint64_t seed = 1;    ///< seed of the project's Rng (learners/random.h)
};

/// A clustering.
struct KMeansResult {
  PointMatrix centres;          ///< k × d
  std::vector<int> assignment;  ///< cluster of each point
  std::vector<int> sizes;       ///< points per cluster
  double inertia = 0;           ///< sum of squared distances to the assigned centres
  int iterations = 0;           ///< Lloyd iterations of the winning restart
};

/// Clusters `points`. Throws std::invalid_argument if k < 1 or k > number of points.
KMeansResult kmeans(const PointMatrix& points, const KMeansOptions& options);

/// K-means as the thesis's original tool (MultiVarGauss) ran it, for compatibility: the
/// first k points are the initial centres, Lloyd iterations stop when no centre moves more
/// than 1e-4 (or after 1000), and a clustering with an empty cluster restarts from k
/// distinct random points (seeded here; the original used the clock).
KMeansResult kmeans_original_tool(const PointMatrix& points, int k, std::uint64_t seed);

/// How a point's distance to its own cluster is averaged.
enum class SilhouetteMode {
  /// Rousseeuw's definition: the mean over the *other* members (|A| − 1); a point alone in
  /// its cluster scores 0.
  kCorrect,
  /// The original thesis tool's quirk: the point itself is included (distance 0, divided by
  /// |A|), which inflates silhouettes of small clusters.
  kOriginalTool,
};

/// Mean silhouette of a clustering of `points` (0 for k = 1). With `sample_size` > 0 and
/// more points than that, it is computed on a seeded random sample of that many points
/// (each scored against the sample), as is usual for large data.
double mean_silhouette(const PointMatrix& points, const std::vector<int>& assignment, int k,
                       SilhouetteMode mode = SilhouetteMode::kCorrect, std::size_t sample_size = 0,
                       std::uint64_t seed = 1);

}  // namespace autoexp::learners
