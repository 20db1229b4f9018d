// K-means (k-means++ seeding with the project's Rng, Lloyd iterations) and silhouettes.
#include "learners/kmeans.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

#include <fmt/format.h>

#include "learners/random.h"

namespace autoexp::learners {

namespace {

double squared_distance(const PointMatrix& a, Eigen::Index i, const PointMatrix& b,
                        Eigen::Index j) {
  return (a.row(i) - b.row(j)).squaredNorm();
}

// k-means++: the first centre uniformly, each further one with probability proportional to
// the squared distance to the nearest chosen centre.
PointMatrix seed_centres(const PointMatrix& points, int k, Rng& rng) {
  const Eigen::Index n = points.rows();
  PointMatrix centres(k, points.cols());
  centres.row(0) = points.row(rng.uniform_int(0, n - 1));
  std::vector<double> nearest(static_cast<std::size_t>(n), std::numeric_limits<double>::infinity());
  for (int c = 1; c < k; ++c) {
    double total = 0;
    for (Eigen::Index i = 0; i < n; ++i) {
      nearest[i] = std::min(nearest[i], squared_distance(points, i, centres, c - 1));
      total += nearest[i];
    }
    Eigen::Index chosen = n - 1;
    if (total > 0) {
      double target = rng.uniform01() * total;
      for (Eigen::Index i = 0; i < n; ++i) {
        target -= nearest[i];
        if (target < 0) {
          chosen = i;
          break;
        }
      }
    } else {
      chosen = rng.uniform_int(0, n - 1);
    }
    centres.row(c) = points.row(chosen);
  }
  return centres;
}

KMeansResult lloyd(const PointMatrix& points, PointMatrix centres, int max_iterations) {
  const Eigen::Index n = points.rows();
  const Eigen::Index k = centres.rows();
  const Eigen::Index d = points.cols();
  KMeansResult r;
  r.assignment.assign(static_cast<std::size_t>(n), -1);
  PointMatrix sums(k, d);
  std::vector<int> counts(static_cast<std::size_t>(k));
  for (int iteration = 1; iteration <= max_iterations; ++iteration) {
    // Assign each point to its nearest centre (first of equals).
    bool changed = false;
    for (Eigen::Index i = 0; i < n; ++i) {
      int best = 0;
      double best_distance = std::numeric_limits<double>::infinity();
      for (Eigen::Index c = 0; c < k; ++c) {
        const double dist = squared_distance(points, i, centres, c);
        if (dist < best_distance) {
          best_distance = dist;
          best = static_cast<int>(c);
        }
      }
      if (r.assignment[i] != best) {
        r.assignment[i] = best;
        changed = true;
      }
    }
    r.iterations = iteration;
    if (!changed && iteration > 1) break;
    // Move the centres to their means; an empty cluster takes the point farthest from its
    // centre.
    sums.setZero();
    std::fill(counts.begin(), counts.end(), 0);
    for (Eigen::Index i = 0; i < n; ++i) {
      sums.row(r.assignment[i]) += points.row(i);
      ++counts[r.assignment[i]];
    }
    for (Eigen::Index c = 0; c < k; ++c) {
      if (counts[c] > 0) {
        centres.row(c) = sums.row(c) / counts[c];
        continue;
      }
      Eigen::Index farthest = 0;
      double farthest_distance = -1;
      for (Eigen::Index i = 0; i < n; ++i) {
        const double dist = squared_distance(points, i, centres, r.assignment[i]);
        if (dist > farthest_distance) {
          farthest_distance = dist;
          farthest = i;
        }
      }
      centres.row(c) = points.row(farthest);
      r.assignment[farthest] = static_cast<int>(c);
    }
  }
  r.centres = std::move(centres);
  r.sizes.assign(static_cast<std::size_t>(k), 0);
  r.inertia = 0;
  for (Eigen::Index i = 0; i < n; ++i) {
    ++r.sizes[r.assignment[i]];
    r.inertia += squared_distance(points, i, r.centres, r.assignment[i]);
  }
  return r;
}

}  // namespace

KMeansResult kmeans(const PointMatrix& points, const KMeansOptions& options) {
  if (options.k < 1 || options.k > points.rows()) {
    throw std::invalid_argument(fmt::format(
        "k-means: k = {} needs 1 <= k <= {} (the number of points)", options.k, points.rows()));
  }
  Rng rng(stream_seed(options.seed, fmt::format("kmeans-k{}", options.k)));
  KMeansResult best;
  bool have = false;
  for (int restart = 0; restart < std::max(1, options.restarts); ++restart) {
    KMeansResult r = lloyd(points, seed_centres(points, options.k, rng), options.max_iterations);
    if (!have || r.inertia < best.inertia) {
      best = std::move(r);
      have = true;
    }
  }
  return best;
}

KMeansResult kmeans_original_tool(const PointMatrix& points, int k, std::uint64_t seed) {
  const Eigen::Index n = points.rows();
  if (k < 1 || k > n) {
    throw std::invalid_argument(
        fmt::format("k-means: k = {} needs 1 <= k <= {} (the number of points)", k, n));
  }
  Rng rng(stream_seed(seed, fmt::format("kmeans-original-k{}", k)));
  PointMatrix centres = points.topRows(k);
  KMeansResult r;
  r.assignment.assign(static_cast<std::size_t>(n), 0);
  std::vector<int> counts(static_cast<std::size_t>(k));
  for (int iteration = 0; iteration < 1000; ++iteration) {
    const PointMatrix old = centres;
    r.iterations = iteration + 1;
    for (Eigen::Index i = 0; i < n; ++i) {
      double best = -1;
      for (int c = 0; c < k; ++c) {
        const double dist = std::sqrt(squared_distance(points, i, centres, c));
        if (best < 0 || dist < best) {
          best = dist;
          r.assignment[i] = c;
        }
      }
    }
    std::fill(counts.begin(), counts.end(), 0);
    for (int a : r.assignment) ++counts[a];
    if (std::find(counts.begin(), counts.end(), 0) != counts.end()) {
      // Restart from k distinct random points.
      std::vector<Eigen::Index> picked;
      while (static_cast<int>(picked.size()) < k) {
        const Eigen::Index i = rng.uniform_int(0, n - 1);
        if (std::find(picked.begin(), picked.end(), i) == picked.end()) picked.push_back(i);
      }
      for (int c = 0; c < k; ++c) centres.row(c) = points.row(picked[c]);
    } else {
      centres.setZero();
      for (Eigen::Index i = 0; i < n; ++i) centres.row(r.assignment[i]) += points.row(i);
      for (int c = 0; c < k; ++c) centres.row(c) /= counts[c];
    }
    bool moved = false;
    for (int c = 0; c < k; ++c) moved = moved || (centres.row(c) - old.row(c)).norm() > 1e-4;
    if (!moved) break;
  }
  r.centres = centres;
  r.sizes.assign(static_cast<std::size_t>(k), 0);
  for (Eigen::Index i = 0; i < n; ++i) {
    ++r.sizes[r.assignment[i]];
    r.inertia += squared_distance(points, i, r.centres, r.assignment[i]);
  }
  return r;
}

double mean_silhouette(const PointMatrix& all_points, const std::vector<int>& all_assignment, int k,
                       SilhouetteMode mode, std::size_t sample_size, std::uint64_t seed) {
  if (k < 2) return 0.0;
  // The points scored (all, or a seeded sample without replacement).
  std::vector<Eigen::Index> chosen(static_cast<std::size_t>(all_points.rows()));
  std::iota(chosen.begin(), chosen.end(), 0);
  if (sample_size > 0 && chosen.size() > sample_size) {
    Rng rng(stream_seed(seed, "silhouette-sample"));
    for (std::size_t i = 0; i < sample_size; ++i) {
      const auto j = static_cast<std::size_t>(rng.uniform_int(
          static_cast<std::int64_t>(i), static_cast<std::int64_t>(chosen.size()) - 1));
      std::swap(chosen[i], chosen[j]);
    }
    chosen.resize(sample_size);
    std::sort(chosen.begin(), chosen.end());
  }
  const std::size_t n = chosen.size();
  std::vector<int> sizes(static_cast<std::size_t>(k), 0);
  for (Eigen::Index i : chosen) ++sizes[all_assignment[i]];

  double total = 0;
  std::vector<double> sum(static_cast<std::size_t>(k));
  for (std::size_t a = 0; a < n; ++a) {
    const Eigen::Index i = chosen[a];
    const int own = all_assignment[i];
    std::fill(sum.begin(), sum.end(), 0.0);
    for (std::size_t b = 0; b < n; ++b) {
      const Eigen::Index j = chosen[b];
      sum[all_assignment[j]] += std::sqrt(squared_distance(all_points, i, all_points, j));
    }
    double a_i;
    if (mode == SilhouetteMode::kCorrect) {
      if (sizes[own] <= 1) continue;  // s(i) = 0 for a point alone in its cluster
      a_i = sum[own] / (sizes[own] - 1);
    } else {
      a_i = sum[own] / sizes[own];
    }
    double b_i = std::numeric_limits<double>::infinity();
    for (int c = 0; c < k; ++c) {
      if (c != own && sizes[c] > 0) b_i = std::min(b_i, sum[c] / sizes[c]);
    }
    if (!std::isfinite(b_i)) continue;
    const double denominator = std::max(a_i, b_i);
    if (denominator > 0) total += (b_i - a_i) / denominator;
  }
  return total / static_cast<double>(n);
}

}  // namespace autoexp::learners
