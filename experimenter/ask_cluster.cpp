// K-means with k-means++ seeding and silhouette choice of k (thesis 5.6.2), deterministic.
#include "experimenter/ask_cluster.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "learners/random.h"

namespace autoexp::experimenter {

namespace {

using Point = std::array<double, 3>;

double distance2(const Point& a, const Point& b) {
  double d = 0;
  for (int i = 0; i < 3; ++i) d += (a[i] - b[i]) * (a[i] - b[i]);
  return d;
}

Clustering kmeans(const std::vector<Point>& points, int k, std::uint64_t seed) {
  Clustering c;
  c.k = k;
  c.labels.assign(points.size(), 0);
  Rng rng(seed);
  // k-means++ seeding.
  c.centres.push_back(points[static_cast<std::size_t>(
      rng.uniform_int(0, static_cast<std::int64_t>(points.size()) - 1))]);
  std::vector<double> best(points.size(), std::numeric_limits<double>::infinity());
  while (static_cast<int>(c.centres.size()) < k) {
    double total = 0;
    for (std::size_t i = 0; i < points.size(); ++i) {
      best[i] = std::min(best[i], distance2(points[i], c.centres.back()));
      total += best[i];
    }
    std::size_t pick = 0;
    if (total > 0) {
      double target = rng.uniform01() * total;
      for (pick = 0; pick + 1 < points.size(); ++pick) {
        target -= best[pick];
        if (target < 0) break;
      }
    }
    c.centres.push_back(points[pick]);
  }
  // Lloyd iterations.
  for (int iteration = 0; iteration < 100; ++iteration) {
    bool changed = iteration == 0;
    for (std::size_t i = 0; i < points.size(); ++i) {
      int label = 0;
      for (int j = 1; j < k; ++j)
        if (distance2(points[i], c.centres[j]) < distance2(points[i], c.centres[label])) label = j;
      if (label != c.labels[i]) changed = true;
      c.labels[i] = label;
    }
    if (!changed) break;
    std::vector<Point> sum(static_cast<std::size_t>(k), Point{0, 0, 0});
    std::vector<int> count(static_cast<std::size_t>(k), 0);
    for (std::size_t i = 0; i < points.size(); ++i) {
      for (int d = 0; d < 3; ++d) sum[c.labels[i]][d] += points[i][d];
      ++count[c.labels[i]];
    }
    for (int j = 0; j < k; ++j)
      if (count[j] > 0)
        for (int d = 0; d < 3; ++d) c.centres[j][d] = sum[j][d] / count[j];
  }
  return c;
}

double mean_silhouette(const std::vector<Point>& points, const Clustering& c) {
  double total = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    std::vector<double> sum(static_cast<std::size_t>(c.k), 0);
    std::vector<int> count(static_cast<std::size_t>(c.k), 0);
    for (std::size_t j = 0; j < points.size(); ++j) {
      if (i == j) continue;
      sum[c.labels[j]] += std::sqrt(distance2(points[i], points[j]));
      ++count[c.labels[j]];
    }
    const int own = c.labels[i];
    if (count[own] == 0) continue;  // a singleton scores 0
    const double a = sum[own] / count[own];
    double b = std::numeric_limits<double>::infinity();
    for (int j = 0; j < c.k; ++j)
      if (j != own && count[j] > 0) b = std::min(b, sum[j] / count[j]);
    if (std::isfinite(b) && std::max(a, b) > 0) total += (b - a) / std::max(a, b);
  }
  return points.empty() ? 0 : total / static_cast<double>(points.size());
}

}  // namespace

Clustering cluster_points(const std::vector<Point>& points, int max_k, std::uint64_t seed) {
  Clustering best;
  if (points.empty()) return best;
  best = kmeans(points, 1, seed);
  const int limit = std::min(max_k, static_cast<int>(points.size() / 2));
  for (int k = 2; k <= limit; ++k) {
    Clustering c = kmeans(points, k, seed + static_cast<std::uint64_t>(k));
    c.silhouette = mean_silhouette(points, c);
    if (c.silhouette > best.silhouette) best = std::move(c);
  }
  return best;
}

}  // namespace autoexp::experimenter
