// Costmap grids: evaluation, maximum, seeded sampling, PGM output.
#include "learners/costmap.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <stdexcept>

#include <fmt/format.h>

namespace autoexp::learners {

Costmap Costmap::evaluate(const GridSpec& grid, const std::function<double(double, double)>& f) {
  if (!(grid.resolution > 0) || !(grid.x_max >= grid.x_min) || !(grid.y_max >= grid.y_min)) {
    throw std::invalid_argument("costmap: the grid needs resolution > 0 and min <= max");
  }
  Costmap map;
  map.grid_ = grid;
  map.width_ = static_cast<int>(std::floor((grid.x_max - grid.x_min) / grid.resolution + 1e-9)) + 1;
  map.height_ =
      static_cast<int>(std::floor((grid.y_max - grid.y_min) / grid.resolution + 1e-9)) + 1;
  if (static_cast<long long>(map.width_) * map.height_ > 50'000'000LL) {
    throw std::invalid_argument("costmap: more than 50 million cells");
  }
  map.values_.resize(static_cast<std::size_t>(map.width_) * map.height_);
  map.cumulative_.resize(map.values_.size());
  double total = 0;
  for (int iy = 0; iy < map.height_; ++iy) {
    for (int ix = 0; ix < map.width_; ++ix) {
      double v = f(map.x(ix), map.y(iy));
      if (!std::isfinite(v) || v < 0) v = 0;
      const std::size_t i = static_cast<std::size_t>(iy) * map.width_ + ix;
      map.values_[i] = v;
      total += v;
      map.cumulative_[i] = total;
    }
  }
  return map;
}

double Costmap::max() const {
  double m = 0;
  for (double v : values_) m = std::max(m, v);
  return m;
}

std::array<double, 2> Costmap::argmax() const {
  std::size_t best = 0;
  for (std::size_t i = 1; i < values_.size(); ++i) {
    if (values_[i] > values_[best]) best = i;
  }
  return {x(static_cast<int>(best % width_)), y(static_cast<int>(best / width_))};
}

std::array<double, 2> Costmap::sample(Rng& rng) const {
  const double total = cumulative_.empty() ? 0 : cumulative_.back();
  if (!(total > 0)) throw std::logic_error("costmap: cannot sample a map that is 0 everywhere");
  const double target = rng.uniform01() * total;
  auto it = std::upper_bound(cumulative_.begin(), cumulative_.end(), target);
  if (it == cumulative_.end()) --it;
  const std::size_t i = static_cast<std::size_t>(it - cumulative_.begin());
  const double half = grid_.resolution / 2;
  return {x(static_cast<int>(i % width_)) + rng.uniform(-half, half),
          y(static_cast<int>(i / width_)) + rng.uniform(-half, half)};
}

void Costmap::write_pgm(const std::string& path) const {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw std::runtime_error(fmt::format("{}: cannot write the file", path));
  out << "P5\n" << width_ << ' ' << height_ << "\n255\n";
  const double m = max();
  for (int iy = height_ - 1; iy >= 0; --iy) {
    for (int ix = 0; ix < width_; ++ix) {
      const double v = m > 0 ? value(ix, iy) / m : 0;
      out.put(static_cast<char>(static_cast<unsigned char>(std::lround(v * 255))));
    }
  }
  if (!out) throw std::runtime_error(fmt::format("{}: write failed", path));
}

Costmap mmvg_costmap(const Mmvg& model, int x_dim, int y_dim, std::vector<double> fixed,
                     const GridSpec& grid, bool normalised) {
  const int n = static_cast<int>(model.dimensions().size());
  if (x_dim < 0 || x_dim >= n || y_dim < 0 || y_dim >= n || x_dim == y_dim) {
    throw std::invalid_argument("costmap: x and y must be two different dimensions of the model");
  }
  if (static_cast<int>(fixed.size()) != n) {
    throw std::invalid_argument(fmt::format(
        "costmap: {} fixed values given, the model has {} dimensions", fixed.size(), n));
  }
  return Costmap::evaluate(grid, [&](double x, double y) {
    fixed[x_dim] = x;
    fixed[y_dim] = y;
    return normalised ? model.density(fixed) : model.unnormalised(fixed);
  });
}

Costmap success_costmap(const Mmvg& successes, const Mmvg& failures, double prior, int x_dim,
                        int y_dim, std::vector<double> fixed, const GridSpec& grid) {
  if (!(prior >= 0 && prior <= 1)) throw std::invalid_argument("costmap: prior must be in [0, 1]");
  if (successes.dimensions().size() != failures.dimensions().size()) {
    throw std::invalid_argument("costmap: the two models have different dimensions");
  }
  const Costmap s = mmvg_costmap(successes, x_dim, y_dim, fixed, grid, true);
  const Costmap f = mmvg_costmap(failures, x_dim, y_dim, fixed, grid, true);
  return Costmap::evaluate(grid, [&](double x, double y) {
    const int ix = static_cast<int>(std::lround((x - grid.x_min) / grid.resolution));
    const int iy = static_cast<int>(std::lround((y - grid.y_min) / grid.resolution));
    const double a = prior * s.value(ix, iy);
    const double b = (1 - prior) * f.value(ix, iy);
    return a + b > 0 ? a / (a + b) : 0.0;
  });
}

}  // namespace autoexp::learners
