// Costmaps (thesis 5.6, 6.x): a function over a 2-D grid of (x, y) cells — for example an
// MMVG over robot-to-object relative positions — that a plan samples poses from, seeded.
#pragma once

#include <array>
#include <functional>
#include <string>
#include <vector>

#include "learners/mmvg.h"
#include "learners/random.h"

namespace autoexp::learners {

/// The grid: cell centres from (x_min, y_min) in steps of `resolution` (same unit as x, y)
/// up to (x_max, y_max) inclusive.
struct GridSpec {
  double x_min = -1, x_max = 1, y_min = -1, y_max = 1;
  double resolution = 0.05;
};

/// Non-negative values on a grid.
class Costmap {
 public:
  /// Evaluates `f(x, y)` at every cell centre (negative or non-finite values become 0).
  /// Throws std::invalid_argument for an empty or inverted grid.
  static Costmap evaluate(const GridSpec& grid, const std::function<double(double, double)>& f);

  int width() const { return width_; }
  int height() const { return height_; }
  const GridSpec& grid() const { return grid_; }
  double value(int ix, int iy) const { return values_[static_cast<std::size_t>(iy) * width_ + ix]; }
  double x(int ix) const { return grid_.x_min + ix * grid_.resolution; }
  double y(int iy) const { return grid_.y_min + iy * grid_.resolution; }
  double max() const;
  /// The centre of the best cell (first in row order among equals).
  std::array<double, 2> argmax() const;
  /// Draws a position: a cell with probability proportional to its value, then uniformly
  /// within the cell. Throws std::logic_error if every cell is 0.
  std::array<double, 2> sample(Rng& rng) const;
  /// Writes the map as an 8-bit PGM image (white = max), row 0 = y_max at the top.
  void write_pgm(const std::string& path) const;

 private:
  GridSpec grid_;
  int width_ = 0, height_ = 0;
  std::vector<double> values_;
  std::vector<double> cumulative_;
};

/// An MMVG costmap over dimensions `x_dim` and `y_dim` of `model`, the other dimensions held
/// at the values in `fixed` (one per dimension; those at x_dim, y_dim are ignored).
/// `normalised` chooses the density, otherwise the thesis's unnormalised form.
Costmap mmvg_costmap(const Mmvg& model, int x_dim, int y_dim, std::vector<double> fixed,
                     const GridSpec& grid, bool normalised = true);

/// A success costmap: P(success | x, y) by Bayes' rule from an MMVG of the successful and
/// one of the failed attempts, with the prior success rate `prior` (0..1).
Costmap success_costmap(const Mmvg& successes, const Mmvg& failures, double prior, int x_dim,
                        int y_dim, std::vector<double> fixed, const GridSpec& grid);

}  // namespace autoexp::learners
