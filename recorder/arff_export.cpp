// export_arff: task instances as a Weka ARFF relation, active parameters -> outcome class.
#include <fmt/format.h>

#include <cctype>
#include <cmath>
#include <map>
#include <set>

#include "recorder/export.h"
#include "recorder/internal/text.h"

namespace autoexp::recorder {

namespace {

// A name or nominal value as ARFF text: bare when plain, else single-quoted with
// backslash escapes (Weka's own quoting rules).
std::string arff_quote(std::string_view raw) {
  const std::string text = internal::printable(raw);
  bool plain = !text.empty();
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (!(std::isalnum(u) || c == '_' || c == '-' || c == '.')) plain = false;
  }
  if (plain) return text;
  std::string out = "'";
  for (const char c : text) {
    if (c == '\\' || c == '\'') out += '\\';
    out += c;
  }
  return out + "'";
}

std::string arff_number(double v) { return std::isfinite(v) ? format_double(v) : std::string("?"); }

enum class Column { kNumeric, kBool, kPose, kNominal };

struct Attribute {
  std::string name;
  Column column = Column::kNumeric;
  bool first = true;
  std::set<std::string> nominal_values;  // kNominal and the frames of kPose
};

Column column_of(const Value& v) {
  switch (v.index()) {
    case 0:
      return Column::kNumeric;
    case 2:
      return Column::kBool;
    case 3:
      return Column::kPose;
    default:
      return Column::kNominal;
  }
}

}  // namespace

std::string export_arff(const std::vector<TaskInstance>& instances, const std::string& relation) {
  // Attribute types across all instances, in order of first appearance.
  std::vector<Attribute> attributes;
  std::map<std::string, std::size_t> index;
  std::vector<std::vector<ActiveParameter>> rows;
  std::set<std::string> outcomes;
  for (const auto& instance : instances) {
    if (instance.outcome.empty()) continue;
    outcomes.insert(instance.outcome);
    rows.push_back(active_parameters(instance));
    for (const auto& p : rows.back()) {
      auto [it, inserted] = index.emplace(p.name, attributes.size());
      if (inserted) attributes.push_back(Attribute{p.name, Column::kNumeric, true, {}});
      Attribute& a = attributes[it->second];
      const Column c = column_of(p.value);
      if (a.first) {
        a.column = c;
        a.first = false;
      } else if (a.column != c) {
        a.column = Column::kNominal;  // mixed types: compare as text
      }
      a.nominal_values.insert(c == Column::kPose ? std::get<Pose>(p.value).frame
                                                 : value_to_text(p.value));
    }
  }
  // A mixed column lists the text of every value it holds.
  for (auto& a : attributes) {
    if (a.column != Column::kNominal) continue;
    a.nominal_values.clear();
    for (const auto& row : rows) {
      for (const auto& p : row) {
        if (p.name == a.name) a.nominal_values.insert(value_to_text(p.value));
      }
    }
  }
  const std::string class_name = index.count("outcome") ? "task_outcome" : "outcome";

  // Header.
  std::string out = "% autoexp task instances: active parameters -> outcome class\n";
  out += "@relation " + arff_quote(relation) + "\n\n";
  const auto nominal = [](const std::set<std::string>& values) {
    std::string text = "{";
    bool first = true;
    for (const auto& v : values) {
      if (!first) text += ",";
      text += arff_quote(v);
      first = false;
    }
    return text + "}";
  };
  for (const auto& a : attributes) {
    switch (a.column) {
      case Column::kNumeric:
        out += "@attribute " + arff_quote(a.name) + " numeric\n";
        break;
      case Column::kBool:
        out += "@attribute " + arff_quote(a.name) + " {false,true}\n";
        break;
      case Column::kPose:
        for (const char* axis : {"x", "y", "z", "qx", "qy", "qz", "qw"}) {
          out += "@attribute " + arff_quote(a.name + "_" + axis) + " numeric\n";
        }
        out +=
            "@attribute " + arff_quote(a.name + "_frame") + " " + nominal(a.nominal_values) + "\n";
        break;
      case Column::kNominal:
        out += "@attribute " + arff_quote(a.name) + " " + nominal(a.nominal_values) + "\n";
        break;
    }
  }
  out += "@attribute " + class_name + " " + nominal(outcomes) + "\n\n@data\n";

  // One line per instance.
  std::size_t row_index = 0;
  for (const auto& instance : instances) {
    if (instance.outcome.empty()) continue;
    const auto& row = rows[row_index++];
    std::map<std::string, const Value*> values;
    for (const auto& p : row) values[p.name] = &p.value;
    std::string line;
    for (const auto& a : attributes) {
      const auto it = values.find(a.name);
      const Value* v = it == values.end() ? nullptr : it->second;
      switch (a.column) {
        case Column::kNumeric:
          line += v ? arff_number(std::get<double>(*v)) : "?";
          break;
        case Column::kBool:
          line += v ? (std::get<bool>(*v) ? "true" : "false") : "?";
          break;
        case Column::kPose:
          if (v) {
            const auto& pose = std::get<Pose>(*v);
            for (const double x : {pose.x, pose.y, pose.z, pose.qx, pose.qy, pose.qz, pose.qw}) {
              line += arff_number(x) + ",";
            }
            line += arff_quote(pose.frame);
          } else {
            line += "?,?,?,?,?,?,?,?";
          }
          break;
        case Column::kNominal:
          line += v ? arff_quote(value_to_text(*v)) : "?";
          break;
      }
      line += ",";
    }
    out += line + arff_quote(instance.outcome) + "\n";
  }
  return out;
}

}  // namespace autoexp::recorder
