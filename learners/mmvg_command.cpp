// `autoexp mmvg`: fit an MMVG on table columns, report clusters, write costmaps and samples.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <stdexcept>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "learners/commands.h"
#include "learners/costmap.h"
#include "learners/csv.h"
#include "learners/model_file.h"

namespace autoexp::learners {

namespace {

// The input table as text cells, from CSV or JSON lines.
CsvTable load_table(const MmvgCommand& c) {
  if (!c.csv.empty() && !c.jsonl.empty())
    throw std::invalid_argument("give --csv or --jsonl, not both");
  if (!c.csv.empty()) return read_csv_file(c.csv);
  if (c.jsonl.empty())
    throw std::invalid_argument("--csv FILE (or --jsonl FILE --names …) is required");
  if (c.names.empty()) throw std::invalid_argument("--jsonl needs --names for its columns");
  std::ifstream in(c.jsonl, std::ios::binary);
  if (!in) throw std::invalid_argument(c.jsonl + ": cannot open the file");
  CsvTable t;
  t.header = c.names;
  int number = 0;
  for (std::string line; std::getline(in, line);) {
    ++number;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    nlohmann::json j;
    try {
      j = nlohmann::json::parse(line);
    } catch (const nlohmann::json::parse_error& e) {
      throw std::invalid_argument(
          fmt::format("{}:{}: invalid JSON ({})", c.jsonl, number, e.what()));
    }
    if (!j.is_array() || j.size() != c.names.size()) {
      throw std::invalid_argument(
          fmt::format("{}:{}: expected an array of {} values", c.jsonl, number, c.names.size()));
    }
    std::vector<std::string> row;
    for (const auto& v : j) row.push_back(v.is_string() ? v.get<std::string>() : v.dump());
    t.rows.push_back(std::move(row));
    t.lines.push_back(number);
  }
  return t;
}

std::pair<std::string, std::string> split_assignment(const std::string& text, const char* option) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw std::invalid_argument(fmt::format("{} '{}': expected NAME=VALUE", option, text));
  }
  return {text.substr(0, eq), text.substr(eq + 1)};
}

double parse_double(const std::string& text, const std::string& what) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0') {
    throw std::invalid_argument(fmt::format("{}: '{}' is not a number", what, text));
  }
  return v;
}

struct Column {
  int index;
  MmvgDimension dimension;
};

std::vector<Column> parse_columns(const MmvgCommand& c, const CsvTable& table) {
  if (c.columns.empty()) throw std::invalid_argument("--columns is required");
  std::vector<Column> columns;
  for (const auto& spec : c.columns) {
    const auto colon = spec.find(':');
    const std::string name = spec.substr(0, colon);
    const std::string kind = colon == std::string::npos ? "linear" : spec.substr(colon + 1);
    Column col{table.column(name), MmvgDimension::linear(name)};
    if (kind == "angle") {
      col.dimension = MmvgDimension::angle(name, false);
    } else if (kind == "angle-deg") {
      col.dimension = MmvgDimension::angle(name, true);
    } else if (kind == "nominal") {
      col.dimension = MmvgDimension::nominal(name, {});
    } else if (kind != "linear") {
      throw std::invalid_argument(fmt::format(
          "--columns '{}': kind '{}' should be linear, angle, angle-deg or nominal", spec, kind));
    }
    columns.push_back(std::move(col));
  }
  return columns;
}

std::string dimension_text(const MmvgDimension& d) {
  switch (d.kind) {
    case MmvgDimension::Kind::kLinear:
      return d.name;
    case MmvgDimension::Kind::kAngle:
      return d.name + (d.degrees ? " (angle, degrees)" : " (angle)");
    case MmvgDimension::Kind::kNominal:
      return d.name + " (nominal)";
  }
  return d.name;
}

}  // namespace

std::string run_mmvg_command(const MmvgCommand& c) {
  const CsvTable table = load_table(c);
  const std::string source = c.csv.empty() ? c.jsonl : c.csv;
  std::vector<Column> columns = parse_columns(c, table);

  // Filter rows.
  std::vector<std::pair<int, std::string>> filters;
  for (const auto& w : c.where) {
    const auto [name, value] = split_assignment(w, "--where");
    filters.emplace_back(table.column(name), value);
  }
  std::vector<std::size_t> kept;
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    bool ok = true;
    for (const auto& [col, value] : filters) ok = ok && table.rows[r][col] == value;
    if (ok) kept.push_back(r);
  }
  if (kept.empty()) throw std::invalid_argument(source + ": no rows left after --where");

  // Nominal labels (sorted), then numeric rows.
  for (auto& col : columns) {
    if (col.dimension.kind != MmvgDimension::Kind::kNominal) continue;
    std::set<std::string> labels;
    for (std::size_t r : kept) labels.insert(table.rows[r][col.index]);
    col.dimension.labels.assign(labels.begin(), labels.end());
  }
  std::vector<std::vector<double>> rows;
  for (std::size_t r : kept) {
    std::vector<double> row;
    for (const auto& col : columns) {
      if (col.dimension.kind == MmvgDimension::Kind::kNominal) {
        const auto& labels = col.dimension.labels;
        row.push_back(static_cast<double>(
            std::find(labels.begin(), labels.end(), table.rows[r][col.index]) - labels.begin()));
      } else {
        row.push_back(csv_number(table, r, col.index, source));
      }
    }
    rows.push_back(std::move(row));
  }

  MmvgOptions options;
  options.original_tool = c.original_tool;
  options.kmax = c.kmax > 0 ? c.kmax : (c.original_tool ? 5 : 10);
  options.seed = c.seed;
  if (c.weights != "equal" && c.weights != "size") {
    throw std::invalid_argument("--weights must be equal or size");
  }
  options.weights_by_size = c.weights == "size";
  std::vector<MmvgDimension> dims;
  for (const auto& col : columns) dims.push_back(col.dimension);
  const Mmvg model = Mmvg::fit(rows, dims, options);

  // Report.
  std::string out = fmt::format("MMVG over {} rows of {}{}\n", rows.size(), source,
                                c.original_tool ? " (original tool compatibility mode)" : "");
  out += "dimensions:";
  for (const auto& d : dims) out += fmt::format(" {};", dimension_text(d));
  out.back() = '\n';
  for (const auto& m : model.mixtures()) {
    std::string labels;
    std::size_t n = 0;
    for (const auto& d : dims) {
      if (d.kind != MmvgDimension::Kind::kNominal) continue;
      labels += fmt::format(" {}={}", d.name, d.labels[m.labels[n++]]);
    }
    out += fmt::format("\nmixture{}: {} points, k = {} (kmax {})\n", labels, m.points, m.k,
                       options.kmax);
    out += "  silhouettes:";
    for (std::size_t k = 0; k < m.silhouettes.size(); ++k) {
      out += fmt::format(" k={}: {:.3f}", k + 1, m.silhouettes[k]);
    }
    out += "\n";
    for (std::size_t g = 0; g < m.gaussians.size(); ++g) {
      const auto& ga = m.gaussians[g];
      std::string mean;
      for (Eigen::Index i = 0; i < ga.mean.size(); ++i) mean += fmt::format(" {:.4g}", ga.mean[i]);
      out += fmt::format("  gaussian {}: {} points, weight {:.4g}, mean [{} ]\n", g + 1, ga.size,
                         ga.weight, mean);
    }
  }

  // Costmap over the first two non-nominal columns.
  if (!c.costmap.empty()) {
    std::vector<int> axes;
    for (std::size_t i = 0; i < dims.size(); ++i) {
      if (dims[i].kind != MmvgDimension::Kind::kNominal) axes.push_back(static_cast<int>(i));
    }
    if (axes.size() < 2) throw std::invalid_argument("--costmap needs two non-nominal columns");
    const int xd = axes[0], yd = axes[1];
    GridSpec grid;
    if (c.grid.empty()) {
      double x0 = std::numeric_limits<double>::infinity(), x1 = -x0, y0 = x0, y1 = -x0;
      for (const auto& r : rows) {
        x0 = std::min(x0, r[xd]);
        x1 = std::max(x1, r[xd]);
        y0 = std::min(y0, r[yd]);
        y1 = std::max(y1, r[yd]);
      }
      const double margin = 0.1 * std::max(x1 - x0, y1 - y0) + 1e-6;
      grid = {x0 - margin, x1 + margin, y0 - margin, y1 + margin,
              std::max(x1 - x0, y1 - y0) / 100 + 1e-9};
    } else {
      std::vector<double> g;
      std::size_t start = 0;
      while (start <= c.grid.size()) {
        const auto comma = c.grid.find(',', start);
        g.push_back(parse_double(c.grid.substr(start, comma - start), "--grid"));
        if (comma == std::string::npos) break;
        start = comma + 1;
      }
      if (g.size() != 5)
        throw std::invalid_argument("--grid: expected xmin,xmax,ymin,ymax,resolution");
      grid = {g[0], g[1], g[2], g[3], g[4]};
    }
    std::vector<double> fixed(dims.size(), 0.0);
    std::vector<bool> given(dims.size(), false);
    for (const auto& f : c.fixed) {
      const auto [name, value] = split_assignment(f, "--fixed");
      const auto it = std::find_if(dims.begin(), dims.end(),
                                   [&](const MmvgDimension& d) { return d.name == name; });
      if (it == dims.end())
        throw std::invalid_argument("--fixed: no column '" + name + "' in --columns");
      const std::size_t i = static_cast<std::size_t>(it - dims.begin());
      if (it->kind == MmvgDimension::Kind::kNominal) {
        const auto l = std::find(it->labels.begin(), it->labels.end(), value);
        if (l == it->labels.end())
          throw std::invalid_argument("--fixed: '" + value + "' is not a label of " + name);
        fixed[i] = static_cast<double>(l - it->labels.begin());
      } else {
        fixed[i] = parse_double(value, "--fixed " + name);
      }
      given[i] = true;
    }
    for (std::size_t i = 0; i < dims.size(); ++i) {
      if (static_cast<int>(i) != xd && static_cast<int>(i) != yd && !given[i]) {
        throw std::invalid_argument("--costmap: --fixed needs a value for " + dims[i].name);
      }
    }
    const Costmap map = mmvg_costmap(model, xd, yd, fixed, grid, !c.unnormalised);
    map.write_pgm(c.costmap);
    const auto best = map.argmax();
    out += fmt::format(
        "\ncostmap: {} ({} x {} cells over {} x {}), maximum {:.4g} at ({:.4g}, {:.4g})\n",
        c.costmap, map.width(), map.height(), dims[xd].name, dims[yd].name, map.max(), best[0],
        best[1]);
  }

  if (c.samples > 0) {
    Rng rng(stream_seed(c.seed, "mmvg-samples"));
    const std::vector<int> labels = model.mixtures().front().labels;
    out += fmt::format("\n{} samples:\n", c.samples);
    for (int i = 0; i < c.samples; ++i) {
      const auto s = model.sample(rng, labels);
      std::string line;
      for (double v : s) line += fmt::format(" {:.4f}", v);
      out += line + "\n";
    }
  }
  if (!c.save.empty()) {
    save_model(c.save, model);
    out += fmt::format("\nSaved the mmvg model to {}\n", c.save);
  }
  return out;
}

}  // namespace autoexp::learners
