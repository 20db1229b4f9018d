// The report's inline SVG charts.
#include "experimenter/report_svg.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "experimenter/report_html.h"

namespace autoexp::experimenter {

namespace {

constexpr const char* kPalette[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd",
                                    "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf"};

const char* colour(std::size_t i) { return kPalette[i % std::size(kPalette)]; }

std::string open_svg(double width, double height, const std::string& title) {
  return fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"chart\" width=\"{0}\" height=\"{1}\" "
      "viewBox=\"0 0 {0} {1}\" role=\"img\"><title>{2}</title>"
      "<rect x=\"0\" y=\"0\" width=\"{0}\" height=\"{1}\" fill=\"#ffffff\"/>",
      width, height, html_escape(title));
}

std::string text_at(double x, double y, const std::string& text, const char* anchor = "middle",
                    int size = 11, const char* extra = "") {
  return fmt::format(
      "<text x=\"{:.1f}\" y=\"{:.1f}\" font-size=\"{}\" text-anchor=\"{}\" {}>{}</text>", x, y,
      size, anchor, extra, html_escape(text));
}

// A "nice" upper bound for an axis.
double nice_max(double v) {
  if (v <= 0) return 1;
  const double p = std::pow(10.0, std::floor(std::log10(v)));
  for (const double m : {1.0, 2.0, 2.5, 5.0, 10.0})
    if (m * p >= v) return m * p;
  return 10 * p;
}

std::string axis_label(double v, bool percent) {
  if (std::abs(v) < 1e-12) v = 0;
  return percent ? fmt::format("{:.0f}%", v * 100) : fmt::format("{:g}", v);
}

// Plot frame with horizontal grid lines; returns the SVG and sets the y mapping.
struct Frame {
  double left = 56, right = 16, top = 28, bottom = 44, width = 0, height = 0, y_max = 1;
  double px(double fraction) const { return left + fraction * (width - left - right); }
  double py(double v) const { return top + (1 - v / y_max) * (height - top - bottom); }
  std::string grid(const std::string& y_label, bool percent) const {
    std::string out;
    for (int i = 0; i <= 4; ++i) {
      const double v = y_max * i / 4;
      out += fmt::format(
          "<line x1=\"{:.1f}\" y1=\"{:.1f}\" x2=\"{:.1f}\" y2=\"{:.1f}\" stroke=\"#dddddd\"/>",
          left, py(v), width - right, py(v));
      out += text_at(left - 4, py(v) + 4, axis_label(v, percent), "end", 10);
    }
    out += fmt::format(
        "<text x=\"12\" y=\"{:.1f}\" font-size=\"11\" text-anchor=\"middle\" "
        "transform=\"rotate(-90 12 {:.1f})\">{}</text>",
        (top + height - bottom) / 2, (top + height - bottom) / 2, html_escape(y_label));
    return out;
  }
};

}  // namespace

std::string svg_curves(const std::string& title, const std::vector<std::string>& x_labels,
                       const std::vector<CurveSeries>& series, const std::string& y_label,
                       std::optional<double> y_max, bool percent) {
  Frame f;
  f.width = std::max(series.size() > 4 ? 480.0 : 400.0,
                     120.0 + 70.0 * static_cast<double>(x_labels.size()));
  f.height = 260;
  f.bottom = 44 + 16 * static_cast<double>((series.size() + 1) / 2);
  double top = 0;
  for (const auto& s : series)
    for (const auto& p : s.points)
      if (p) top = std::max(top, std::max(p->high, p->value));
  f.y_max = y_max ? *y_max : nice_max(top * 1.05);
  std::string out = open_svg(f.width, f.height, title);
  out += text_at(f.width / 2, 16, title, "middle", 13, "font-weight=\"bold\"");
  out += f.grid(y_label, percent);
  const std::size_t n = x_labels.size();
  auto x_of = [&](std::size_t i) {
    return f.px((static_cast<double>(i) + 0.5) / static_cast<double>(n));
  };
  for (std::size_t i = 0; i < n; ++i)
    out += text_at(x_of(i), f.height - f.bottom + 14, x_labels[i], "middle", 10);
  for (std::size_t s = 0; s < series.size(); ++s) {
    const char* c = colour(s);
    const double shift =
        (static_cast<double>(s) - (static_cast<double>(series.size()) - 1) / 2) * 5;
    std::string line;
    for (std::size_t i = 0; i < series[s].points.size() && i < n; ++i) {
      const auto& p = series[s].points[i];
      if (!p) continue;
      const double x = x_of(i) + shift;
      line += fmt::format("{}{:.1f},{:.1f}", line.empty() ? "" : " ", x, f.py(p->value));
      out += fmt::format(
          "<line x1=\"{0:.1f}\" y1=\"{1:.1f}\" x2=\"{0:.1f}\" y2=\"{2:.1f}\" stroke=\"{3}\"/>", x,
          f.py(std::min(p->high, f.y_max)), f.py(std::max(p->low, 0.0)), c);
      out += fmt::format(
          "<circle cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"4\" fill=\"{}\" stroke=\"{}\" "
          "stroke-width=\"1.5\"><title>{}: {} (95% CI {} to {}, n={})</title></circle>",
          x, f.py(p->value), series[s].hollow ? "#ffffff" : c, c,
          html_escape(series[s].name + " " + x_labels[i]), axis_label(p->value, percent),
          axis_label(p->low, percent), axis_label(p->high, percent), p->n);
    }
    if (!line.empty())
      out += fmt::format(
          "<polyline points=\"{}\" fill=\"none\" stroke=\"{}\" stroke-width=\"1.5\"{}/>", line, c,
          series[s].hollow ? " stroke-dasharray=\"4 3\"" : "");
    // Legend.
    const double lx = f.left + static_cast<double>(s % 2) * (f.width - f.left - f.right) / 2;
    const double ly = f.height - f.bottom + 30 + 16 * static_cast<double>(s / 2);
    out += fmt::format("<circle cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"4\" fill=\"{}\" stroke=\"{}\"/>",
                       lx, ly - 4, series[s].hollow ? "#ffffff" : c, c);
    out += text_at(lx + 8, ly, series[s].name, "start", 10);
  }
  return out + "</svg>";
}

std::string svg_bars(const std::string& title, const std::vector<Bar>& bars,
                     const std::string& y_label, bool percent) {
  Frame f;
  f.width = std::max(300.0, 90.0 + 64.0 * static_cast<double>(bars.size()));
  f.height = 230;
  f.bottom = 48;
  double top = 0;
  for (const auto& b : bars) top = std::max(top, b.estimate.high);
  f.y_max = percent ? 1.0 : nice_max(top * 1.05);
  std::string out = open_svg(f.width, f.height, title);
  out += text_at(f.width / 2, 16, title, "middle", 13, "font-weight=\"bold\"");
  out += f.grid(y_label, percent);
  const double slot =
      (f.width - f.left - f.right) / std::max<double>(1, static_cast<double>(bars.size()));
  for (std::size_t i = 0; i < bars.size(); ++i) {
    const auto& e = bars[i].estimate;
    const double x = f.left + slot * static_cast<double>(i) + slot * 0.2;
    const double w = slot * 0.6;
    out += fmt::format(
        "<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"{:.1f}\" fill=\"{}\">"
        "<title>{}: {} (95% CI {} to {}, n={})</title></rect>",
        x, f.py(e.value), w, std::max(0.0, f.py(0) - f.py(e.value)), colour(0),
        html_escape(bars[i].label), axis_label(e.value, percent), axis_label(e.low, percent),
        axis_label(e.high, percent), e.n);
    out += fmt::format(
        "<line x1=\"{0:.1f}\" y1=\"{1:.1f}\" x2=\"{0:.1f}\" y2=\"{2:.1f}\" stroke=\"#333333\"/>",
        x + w / 2, f.py(std::min(e.high, f.y_max)), f.py(std::max(e.low, 0.0)));
    out += text_at(x + w / 2, f.height - f.bottom + 14, bars[i].label, "middle", 10);
    out += text_at(x + w / 2, f.height - f.bottom + 27, fmt::format("n={}", e.n), "middle", 9,
                   "fill=\"#666666\"");
  }
  return out + "</svg>";
}

std::string svg_histogram(const std::array<double, 10>& fractions) {
  std::string out =
      "<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"hist\" width=\"80\" height=\"20\" "
      "viewBox=\"0 0 80 20\"><title>time histogram</title>"
      "<rect x=\"0\" y=\"0\" width=\"80\" height=\"20\" fill=\"#f4f4f4\"/>";
  double top = 0;
  for (const double v : fractions) top = std::max(top, v);
  for (std::size_t i = 0; i < fractions.size(); ++i) {
    const double h = top > 0 ? 18 * fractions[i] / top : 0;
    out += fmt::format(
        "<rect x=\"{}\" y=\"{:.1f}\" width=\"7\" height=\"{:.1f}\" fill=\"#1f77b4\">"
        "<title>{:.0f}%</title></rect>",
        i * 8, 19 - h, std::max(h, 0.5), fractions[i] * 100);
  }
  return out + "</svg>";
}

namespace {

// A square-pixel map transform for points in metres.
struct MapFrame {
  double x_min, x_max, y_min, y_max, scale, width, height, margin = 30;
  MapFrame(double x0, double x1, double y0, double y1, double max_width) {
    const double pad = 0.1 * std::max(x1 - x0, y1 - y0) + 0.05;
    x_min = x0 - pad, x_max = x1 + pad, y_min = y0 - pad, y_max = y1 + pad;
    scale = (max_width - 2 * margin) / std::max(x_max - x_min, 1e-6);
    scale = std::min(scale, 420.0 / std::max(y_max - y_min, 1e-6));
    width = 2 * margin + (x_max - x_min) * scale;
    height = 2 * margin + (y_max - y_min) * scale;
  }
  double px(double x) const { return margin + (x - x_min) * scale; }
  double py(double y) const { return margin + (y_max - y) * scale; }
  std::string axes() const {
    std::string out;
    const double step = nice_max((x_max - x_min) / 6);
    for (double v = std::ceil(x_min / step) * step; v <= x_max; v += step)
      out += fmt::format(
                 "<line x1=\"{0:.1f}\" y1=\"{1:.1f}\" x2=\"{0:.1f}\" y2=\"{2:.1f}\" "
                 "stroke=\"#eeeeee\"/>",
                 px(v), py(y_min), py(y_max)) +
             text_at(px(v), height - 8, axis_label(v, false), "middle", 9, "fill=\"#888888\"");
    for (double v = std::ceil(y_min / step) * step; v <= y_max; v += step)
      out += fmt::format(
                 "<line x1=\"{1:.1f}\" y1=\"{0:.1f}\" x2=\"{2:.1f}\" y2=\"{0:.1f}\" "
                 "stroke=\"#eeeeee\"/>",
                 py(v), px(x_min), px(x_max)) +
             text_at(margin - 4, py(v) + 3, axis_label(v, false), "end", 9, "fill=\"#888888\"");
    return out;
  }
};

}  // namespace

std::string svg_paths(const std::string& title, const std::vector<std::vector<MapPoint>>& paths,
                      const std::vector<MapMarker>& markers) {
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  auto extend = [&](const MapPoint& p) {
    x0 = std::min(x0, p.x), x1 = std::max(x1, p.x), y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
  };
  for (const auto& path : paths)
    for (const auto& p : path) extend(p);
  for (const auto& m : markers) extend(m.at);
  if (x0 > x1) x0 = y0 = 0, x1 = y1 = 1;
  const MapFrame f(x0, x1, y0, y1, 720);
  std::string out = open_svg(f.width, f.height + 10, title);
  out += text_at(f.width / 2, 16, title, "middle", 13, "font-weight=\"bold\"");
  out += f.axes();
  const double opacity =
      std::clamp(3.0 / std::max<double>(1, static_cast<double>(paths.size())), 0.06, 0.6);
  for (const auto& path : paths) {
    if (path.size() < 2) continue;
    // Straight runs become one segment: points are dropped while every one of them lies
    // within 0.7 px of the line from the last kept point to the current one.
    using Pixel = std::pair<double, double>;
    std::vector<Pixel> kept = {{f.px(path[0].x), f.py(path[0].y)}}, run;
    auto off_line = [](const Pixel& k, const Pixel& q, const Pixel& p) {
      const double dx = q.first - k.first, dy = q.second - k.second;
      const double length = std::hypot(dx, dy);
      return length > 0 ? std::abs(dy * (p.first - k.first) - dx * (p.second - k.second)) / length
                        : std::hypot(p.first - k.first, p.second - k.second);
    };
    for (std::size_t i = 1; i < path.size(); ++i) {
      const Pixel q = {f.px(path[i].x), f.py(path[i].y)};
      bool straight = true;
      for (const auto& p : run) straight = straight && off_line(kept.back(), q, p) <= 0.7;
      if (!straight) {
        kept.push_back(run.back());
        run.clear();
      }
      run.push_back(q);
    }
    if (!run.empty()) kept.push_back(run.back());
    std::string points;
    for (const auto& [x, y] : kept) points += fmt::format("{:.0f},{:.0f} ", x, y);
    out += fmt::format(
        "<polyline points=\"{}\" fill=\"none\" stroke=\"#1f3f9f\" stroke-width=\"2\" "
        "stroke-opacity=\"{:.3f}\" stroke-linejoin=\"round\"/>",
        points, opacity);
  }
  for (const auto& m : markers) {
    out += fmt::format(
        "<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"10\" height=\"10\" fill=\"#ff7f0e\" "
        "stroke=\"#333333\"><title>{}</title></rect>",
        f.px(m.at.x) - 5, f.py(m.at.y) - 5, html_escape(m.label));
    out += text_at(f.px(m.at.x) + 8, f.py(m.at.y) - 7, m.label, "start", 11);
  }
  out += text_at(f.width - 8, f.height + 4, "x, y in metres (map frame)", "end", 9,
                 "fill=\"#666666\"");
  return out + "</svg>";
}

std::string svg_grasps(const std::string& title, const std::vector<GraspPoint>& points,
                       const std::optional<DensityGrid>& density, const std::string& caption) {
  double x0 = 0, x1 = 0, y0 = 0, y1 = 0;
  for (const auto& p : points)
    x0 = std::min(x0, p.x), x1 = std::max(x1, p.x), y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
  if (density) {
    x0 = std::min(x0, density->x_min), x1 = std::max(x1, density->x_max);
    y0 = std::min(y0, density->y_min), y1 = std::max(y1, density->y_max);
  }
  if (x1 - x0 < 0.2) x0 -= 0.5, x1 += 0.5;
  if (y1 - y0 < 0.2) y0 -= 0.5, y1 += 0.5;
  const MapFrame f(x0, x1, y0, y1, 560);
  std::string out = open_svg(f.width, f.height + 14, title);
  out += text_at(f.width / 2, 16, title, "middle", 13, "font-weight=\"bold\"");
  if (density && density->columns > 0 && density->rows > 0) {
    double top = 0;
    for (const double v : density->values) top = std::max(top, v);
    const double cw = (density->x_max - density->x_min) / density->columns;
    const double ch = (density->y_max - density->y_min) / density->rows;
    for (int r = 0; r < density->rows; ++r)
      for (int c = 0; c < density->columns; ++c) {
        const double v =
            top > 0 ? density->values[static_cast<std::size_t>(r * density->columns + c)] / top : 0;
        if (v < 0.02) continue;
        // White → yellow → red.
        const int g = static_cast<int>(255 - 175 * v), b = static_cast<int>(220 * (1 - v));
        out += fmt::format(
            "<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.2f}\" height=\"{:.2f}\" "
            "fill=\"rgb(255,{},{})\"/>",
            f.px(density->x_min + c * cw), f.py(density->y_min + (r + 1) * ch), cw * f.scale + 0.3,
            ch * f.scale + 0.3, g, std::max(b, 0));
      }
  }
  out += f.axes();
  for (const auto& p : points) {
    const char* c = p.success ? "#2ca02c" : "#d62728";
    const double x = f.px(p.x), y = f.py(p.y);
    out +=
        fmt::format("<line x1=\"{:.1f}\" y1=\"{:.1f}\" x2=\"{:.1f}\" y2=\"{:.1f}\" stroke=\"{}\"/>",
                    x, y, x + 9 * std::cos(p.yaw), y - 9 * std::sin(p.yaw), c);
    out += fmt::format(
        "<circle cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"3\" fill=\"{}\" fill-opacity=\"0.8\"/>", x, y, c);
  }
  out += fmt::format(
      "<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"10\" height=\"10\" fill=\"#333333\"><title>the "
      "object</title></rect>",
      f.px(0) - 5, f.py(0) - 5);
  out += text_at(f.width - 8, f.height + 8, caption, "end", 9, "fill=\"#666666\"");
  return out + "</svg>";
}

}  // namespace autoexp::experimenter
