// Small inline-SVG charts for `autoexp report`: per-batch curves with confidence intervals,
// bar charts with intervals, Table 7.2 histograms, travel paths over a map and grasp-pose
// scatter plots over a density heatmap. Every label is escaped; the output is one <svg>
// element with a <title>, readable without JavaScript.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace autoexp::experimenter {

/// A value with a 95% interval.
struct Estimate {
  double value = 0, low = 0, high = 0;
  long long n = 0;  ///< sample size (shown in labels)
};

/// One line of a per-batch chart: an estimate per x position (nullopt = no data there).
struct CurveSeries {
  std::string name;
  std::vector<std::optional<Estimate>> points;
  bool hollow = false;  ///< hollow markers (control episodes)
};

/// Lines with interval whiskers over labelled x positions (batches). `y_max` nullopt =
/// from the data.
std::string svg_curves(const std::string& title, const std::vector<std::string>& x_labels,
                       const std::vector<CurveSeries>& series, const std::string& y_label,
                       std::optional<double> y_max = std::nullopt, bool percent = false);

/// A labelled bar per category with an interval whisker and "n=" under it (rates 0..1).
struct Bar {
  std::string label;
  Estimate estimate;
};
std::string svg_bars(const std::string& title, const std::vector<Bar>& bars,
                     const std::string& y_label, bool percent = true);

/// Table 7.2's 10-step time histogram as a small bar strip (fractions 0..1).
std::string svg_histogram(const std::array<double, 10>& fractions);

/// A 2-D point in metres.
struct MapPoint {
  double x = 0, y = 0;
};
/// A labelled place on the map.
struct MapMarker {
  MapPoint at;
  std::string label;
};
/// Aggregated travel paths (Figure 1.7 left): every polyline drawn faintly so that
/// frequent routes darken, with the places marked; equal scale on both axes (metres).
std::string svg_paths(const std::string& title, const std::vector<std::vector<MapPoint>>& paths,
                      const std::vector<MapMarker>& markers);

/// A grasp attempt: the base relative to the object (metres, radians) and its outcome.
struct GraspPoint {
  double x = 0, y = 0, yaw = 0;
  bool success = false;
};
/// A density over the plane sampled on a regular grid (row-major, rows from y_min up).
struct DensityGrid {
  double x_min = 0, x_max = 0, y_min = 0, y_max = 0;
  int columns = 0, rows = 0;
  std::vector<double> values;  ///< any non-negative scale; normalised for display
};
/// Figure 5.12 in one plot: the density as a heatmap (if given), successful attempts
/// green, failed ones red, each with a short heading tick; the object at the origin.
std::string svg_grasps(const std::string& title, const std::vector<GraspPoint>& points,
                       const std::optional<DensityGrid>& density, const std::string& caption);

}  // namespace autoexp::experimenter
