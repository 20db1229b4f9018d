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

// Above this many points, restarts are compared on a sample of this size.
constexpr Eigen::Index kRestartSample = 20000;

double squared_distance(const PointMatrix& a, Eigen::Index i, const PointMatrix& b,
                        Eigen::Index j) {
  return (a.row(i) - b.row(j)).squaredNorm();
}

// k-means++: the first centre uniformly, each further one with probability proportional to
// the squared distance to the nearest chosen centre.
PointMatrix seed_centres(const PointMatrix& points, int k, Rng& rng) {
  const std::size_t n = static_cast<std::size_t>(points.rows());
  const std::size_t d = static_cast<std::size_t>(points.cols());
  const double* x = points.data();
  PointMatrix centres(k, points.cols());
  centres.row(0) = points.row(rng.uniform_int(0, static_cast<std::int64_t>(n) - 1));
  std::vector<double> nearest(n, std::numeric_limits<double>::infinity());
  for (int c = 1; c < k; ++c) {
    const double* last = centres.data() + static_cast<std::size_t>(c - 1) * d;
    double total = 0;
    for (std::size_t i = 0; i < n; ++i) {
      double s2 = 0;
      for (std::size_t t = 0; t < d; ++t) {
        const double diff = x[i * d + t] - last[t];
        s2 += diff * diff;
      }
      nearest[i] = std::min(nearest[i], s2);
      total += nearest[i];
    }
    std::size_t chosen = n - 1;
    if (total > 0) {
      double target = rng.uniform01() * total;
      for (std::size_t i = 0; i < n; ++i) {
        target -= nearest[i];
        if (target < 0) {
          chosen = i;
          break;
        }
      }
    } else {
      chosen = static_cast<std::size_t>(rng.uniform_int(0, static_cast<std::int64_t>(n) - 1));
    }
    centres.row(c) = points.row(static_cast<Eigen::Index>(chosen));
  }
  return centres;
}

// Lloyd's algorithm accelerated with Hamerly's bounds: an upper bound on each point's
// distance to its centre and a lower bound on the distance to any other centre let most
// points skip the distance computations; the clustering is Lloyd's.
KMeansResult lloyd(const PointMatrix& points, PointMatrix centre_matrix, int max_iterations) {
  const std::size_t n = static_cast<std::size_t>(points.rows());
  const std::size_t k = static_cast<std::size_t>(centre_matrix.rows());
  const std::size_t d = static_cast<std::size_t>(points.cols());
  const double* x = points.data();
  std::vector<double> c(centre_matrix.data(), centre_matrix.data() + k * d);
  auto dist2 = [&](std::size_t i, std::size_t j) {
    double s = 0;
    for (std::size_t t = 0; t < d; ++t) {
      const double diff = x[i * d + t] - c[j * d + t];
      s += diff * diff;
    }
    return s;
  };
  std::vector<int> a(n, 0);
  std::vector<double> upper(n), lower(n);
  // Exact nearest and second nearest centre of point i.
  auto assign = [&](std::size_t i) {
    double best = std::numeric_limits<double>::infinity(), second = best;
    int index = 0;
    for (std::size_t j = 0; j < k; ++j) {
      const double v = dist2(i, j);
      if (v < best) {
        second = best;
        best = v;
        index = static_cast<int>(j);
      } else if (v < second) {
        second = v;
      }
    }
    a[i] = index;
    upper[i] = std::sqrt(best);
    lower[i] = std::sqrt(second);
  };
  for (std::size_t i = 0; i < n; ++i) assign(i);

  KMeansResult r;
  std::vector<double> sums(k * d), half_gap(k), moved(k), old(k * d);
  std::vector<int> counts(k);
  for (int iteration = 1; iteration <= max_iterations; ++iteration) {
    r.iterations = iteration;
    // New centres; an empty cluster takes the point farthest from its centre.
    std::fill(sums.begin(), sums.end(), 0.0);
    std::fill(counts.begin(), counts.end(), 0);
    for (std::size_t i = 0; i < n; ++i) {
      for (std::size_t t = 0; t < d; ++t) sums[a[i] * d + t] += x[i * d + t];
      ++counts[a[i]];
    }
    old = c;
    bool reseeded = false;
    for (std::size_t j = 0; j < k; ++j) {
      if (counts[j] > 0) {
        for (std::size_t t = 0; t < d; ++t) c[j * d + t] = sums[j * d + t] / counts[j];
        continue;
      }
      std::size_t far = 0;
      double far_distance = -1;
      for (std::size_t i = 0; i < n; ++i) {
        const double v = dist2(i, static_cast<std::size_t>(a[i]));
        if (v > far_distance) {
          far_distance = v;
          far = i;
        }
      }
      for (std::size_t t = 0; t < d; ++t) c[j * d + t] = x[far * d + t];
      a[far] = static_cast<int>(j);
      reseeded = true;
    }
    // How far each centre moved, and bound updates.
    double max_move = 0;
    for (std::size_t j = 0; j < k; ++j) {
      double s2 = 0;
      for (std::size_t t = 0; t < d; ++t) {
        const double diff = c[j * d + t] - old[j * d + t];
        s2 += diff * diff;
      }
      moved[j] = std::sqrt(s2);
      max_move = std::max(max_move, moved[j]);
    }
    if (reseeded) {
      for (std::size_t i = 0; i < n; ++i) assign(i);
    } else {
      for (std::size_t i = 0; i < n; ++i) {
        upper[i] += moved[a[i]];
        lower[i] -= max_move;
      }
    }
    // Half the distance from each centre to its nearest other centre.
    for (std::size_t j = 0; j < k; ++j) {
      double nearest = std::numeric_limits<double>::infinity();
      for (std::size_t o = 0; o < k; ++o) {
        if (o == j) continue;
        double s2 = 0;
        for (std::size_t t = 0; t < d; ++t) {
          const double diff = c[j * d + t] - c[o * d + t];
          s2 += diff * diff;
        }
        nearest = std::min(nearest, s2);
      }
      half_gap[j] = 0.5 * std::sqrt(nearest);
    }
    // Reassign where the bounds cannot rule a change out.
    bool changed = reseeded;
    for (std::size_t i = 0; i < n; ++i) {
      const double bound = std::max(half_gap[a[i]], lower[i]);
      if (upper[i] <= bound) continue;
      upper[i] = std::sqrt(dist2(i, static_cast<std::size_t>(a[i])));
      if (upper[i] <= bound) continue;
      const int before = a[i];
      assign(i);
      changed = changed || a[i] != before;
    }
    if (!changed) break;
  }
  r.centres = PointMatrix(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(d));
  std::copy(c.begin(), c.end(), r.centres.data());
  r.assignment = std::move(a);
  r.sizes.assign(k, 0);
  r.inertia = 0;
  for (std::size_t i = 0; i < n; ++i) {
    ++r.sizes[r.assignment[i]];
    r.inertia += dist2(i, static_cast<std::size_t>(r.assignment[i]));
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
  // On large data the restarts compete on a seeded sample; the winner is then refined on
  // all points.
  const PointMatrix* pool = &points;
  PointMatrix sample;
  if (points.rows() > kRestartSample && options.restarts > 1) {
    std::vector<Eigen::Index> order(static_cast<std::size_t>(points.rows()));
    std::iota(order.begin(), order.end(), 0);
    Rng pick(stream_seed(options.seed, "kmeans-sample"));
    for (Eigen::Index i = 0; i < kRestartSample; ++i) {
      std::swap(order[i], order[pick.uniform_int(i, points.rows() - 1)]);
    }
    std::sort(order.begin(), order.begin() + kRestartSample);
    sample.resize(kRestartSample, points.cols());
    for (Eigen::Index i = 0; i < kRestartSample; ++i) sample.row(i) = points.row(order[i]);
    pool = &sample;
  }
  KMeansResult best;
  bool have = false;
  for (int restart = 0; restart < std::max(1, options.restarts); ++restart) {
    KMeansResult r = lloyd(*pool, seed_centres(*pool, options.k, rng), options.max_iterations);
    if (!have || r.inertia < best.inertia) {
      best = std::move(r);
      have = true;
    }
  }
  if (pool != &points) best = lloyd(points, best.centres, options.max_iterations);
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
    const double* xi = all_points.data() + i * all_points.cols();
    for (std::size_t b = 0; b < n; ++b) {
      const Eigen::Index j = chosen[b];
      const double* xj = all_points.data() + j * all_points.cols();
      double s2 = 0;
      for (Eigen::Index t = 0; t < all_points.cols(); ++t) {
        const double diff = xi[t] - xj[t];
        s2 += diff * diff;
      }
      sum[all_assignment[j]] += std::sqrt(s2);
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
