// One row per task instance of a campaign, written as CSV, ARFF or JSON.
#include "experimenter/campaign_export.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <set>

#include <nlohmann/json.hpp>

namespace autoexp::experimenter {

namespace {

using recorder::format_double;

std::string variance_text(const nlohmann::json& v) {
  if (v.is_string()) return v.get<std::string>();
  if (v.is_array()) {
    std::string out;
    for (const auto& item : v) join_to(out, "+", variance_text(item));
    return out;
  }
  if (v.is_number_float()) return format_double(v.get<double>());
  return v.dump();
}

class Builder {
 public:
  explicit Builder(ExportTable& t) : t_(t) {}
  // Index of column `name`, added with `type` if new; a numeric column that meets a
  // non-number turns nominal.
  std::size_t column(const std::string& name, ColumnType type) {
    const auto it = index_.find(name);
    if (it != index_.end()) {
      if (t_.types[it->second] == ColumnType::kNumeric && type != ColumnType::kNumeric)
        t_.types[it->second] = type;
      return it->second;
    }
    index_[name] = t_.columns.size();
    t_.columns.push_back(name);
    t_.types.push_back(type);
    return t_.columns.size() - 1;
  }
  void set(std::vector<std::optional<std::string>>& row, const std::string& name, ColumnType type,
           std::optional<std::string> value) {
    const auto c = column(name, type);
    if (row.size() <= c) row.resize(c + 1);
    row[c] = std::move(value);
  }

 private:
  ExportTable& t_;
  std::map<std::string, std::size_t> index_;
};

std::string arff_quote(const std::string& raw) {
  bool plain = !raw.empty();
  for (const char c : raw) {
    const auto u = static_cast<unsigned char>(c);
    if (!(std::isalnum(u) || c == '_' || c == '-' || c == '.')) plain = false;
  }
  if (plain) return raw;
  std::string out = "'";
  for (const char c : raw) {
    if (c == '\\' || c == '\'') {
      out += '\\';
      out += c;
    } else if (c == '\n') {
      out += "\\n";
    } else if (c == '\r') {
      out += "\\r";
    } else if (c == '\t') {
      out += "\\t";
    } else {
      out += c;
    }
  }
  return out + "'";
}

std::string csv_quote(const std::string& raw) {
  if (raw.find_first_of(",\"\r\n") == std::string::npos) return raw;
  std::string out = "\"";
  for (const char c : raw) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

}  // namespace

ExportTable campaign_table(const AskArchive& archive, const CampaignExportOptions& options) {
  const CampaignInfo campaign = archive.campaign(options.campaign);
  ExportTable t;
  t.relation = "autoexp-campaign-" + std::to_string(campaign.id) +
               (options.task_type.empty() ? "" : "-" + options.task_type);
  Builder b(t);
  const auto episodes = archive.episodes_by_memory(campaign.id);
  // Fixed columns first, so that their order does not depend on the data.
  for (const char* name : {"campaign", "episode", "index"}) b.column(name, ColumnType::kNumeric);
  b.column("seed", ColumnType::kString);
  b.column("model_version", ColumnType::kNominal);
  b.column("is_control", ColumnType::kNominal);
  b.column("run_status", ColumnType::kNominal);
  b.column("episode_success", ColumnType::kNominal);
  std::set<std::string> variance_names;
  for (const auto& [memory, e] : episodes)
    for (const auto& [name, value] : e.variance.items()) variance_names.insert(name);
  for (const auto& name : variance_names) b.column("variance_" + name, ColumnType::kNominal);
  b.column("task", ColumnType::kNominal);
  b.column("path", ColumnType::kString);
  for (const char* name : {"context", "depth", "start_s", "duration_s"})
    b.column(name, ColumnType::kNumeric);

  recorder::TaskQuery query;
  query.task_type = options.task_type;
  query.kinds = options.kinds;
  for (const auto& [memory, e] : episodes) query.episodes.push_back(memory);
  std::vector<recorder::TaskInstance> instances;
  if (archive.has_memories() && !query.episodes.empty())
    instances = recorder::query_task_instances(archive.db(), query);
  if (instances.empty() && !options.task_type.empty())
    throw AskError("campaign " + std::to_string(campaign.id) + " has no '" + options.task_type +
                   "' tasks");

  std::vector<std::vector<std::optional<std::string>>> rows;
  for (const auto& instance : instances) {
    const EpisodeInfo& e = episodes.at(instance.episode_id);
    std::vector<std::optional<std::string>> row;
    b.set(row, "campaign", ColumnType::kNumeric, std::to_string(campaign.id));
    b.set(row, "episode", ColumnType::kNumeric, std::to_string(e.id));
    b.set(row, "index", ColumnType::kNumeric, std::to_string(e.index));
    b.set(row, "seed", ColumnType::kString, std::to_string(e.seed));
    b.set(row, "model_version", ColumnType::kNominal,
          e.model_version.empty() ? std::optional<std::string>() : e.model_version);
    b.set(row, "is_control", ColumnType::kNominal, e.is_control ? "true" : "false");
    b.set(row, "run_status", ColumnType::kNominal, e.status);
    b.set(row, "episode_success", ColumnType::kNominal, e.success ? "true" : "false");
    for (const auto& [name, value] : e.variance.items())
      b.set(row, "variance_" + name, ColumnType::kNominal, variance_text(value));
    b.set(row, "task", ColumnType::kNominal, instance.task_type);
    std::string path;
    for (const auto& p : instance.path) join_to(path, "/", p);
    b.set(row, "path", ColumnType::kString, path);
    b.set(row, "context", ColumnType::kNumeric, std::to_string(instance.context_id));
    b.set(row, "depth", ColumnType::kNumeric, std::to_string(instance.path.size() - 1));
    b.set(row, "start_s", ColumnType::kNumeric, format_double(instance.start_sim));
    if (instance.duration_s)
      b.set(row, "duration_s", ColumnType::kNumeric, format_double(*instance.duration_s));
    for (const auto& p : recorder::active_parameters(instance)) {
      if (const auto* pose = std::get_if<recorder::Pose>(&p.value)) {
        b.set(row, p.name + "_x", ColumnType::kNumeric, format_double(pose->x));
        b.set(row, p.name + "_y", ColumnType::kNumeric, format_double(pose->y));
        b.set(row, p.name + "_z", ColumnType::kNumeric, format_double(pose->z));
        const double yaw = std::atan2(2 * (pose->qw * pose->qz + pose->qx * pose->qy),
                                      1 - 2 * (pose->qy * pose->qy + pose->qz * pose->qz));
        b.set(row, p.name + "_yaw", ColumnType::kNumeric, format_double(yaw));
        b.set(row, p.name + "_frame", ColumnType::kNominal, pose->frame);
      } else if (const auto* number = std::get_if<double>(&p.value)) {
        b.set(row, p.name, ColumnType::kNumeric, format_double(*number));
      } else {
        b.set(row, p.name, ColumnType::kNominal, recorder::value_to_text(p.value));
      }
    }
    rows.push_back(std::move(row));
  }
  // The outcome last (it may have been named as a parameter: keep the parameter's column).
  const std::string outcome_column =
      std::find(t.columns.begin(), t.columns.end(), "outcome") == t.columns.end() ? "outcome"
                                                                                  : "task_outcome";
  const auto outcome = b.column(outcome_column, ColumnType::kNominal);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    rows[i].resize(t.columns.size());
    rows[i][outcome] = instances[i].outcome;
  }
  t.rows = std::move(rows);
  return t;
}

std::string table_to_csv(const ExportTable& table) {
  std::string out;
  for (std::size_t c = 0; c < table.columns.size(); ++c)
    join_to(out, c ? "," : "", csv_quote(table.columns[c]));
  out += "\r\n";
  for (const auto& row : table.rows) {
    for (std::size_t c = 0; c < table.columns.size(); ++c) {
      if (c) out += ',';
      if (c < row.size() && row[c]) out += csv_quote(*row[c]);
    }
    out += "\r\n";
  }
  return out;
}

std::string table_to_arff(const ExportTable& table) {
  std::string out = "@relation " + arff_quote(table.relation) + "\n\n";
  for (std::size_t c = 0; c < table.columns.size(); ++c) {
    out += "@attribute " + arff_quote(table.columns[c]) + " ";
    if (table.types[c] == ColumnType::kNumeric) {
      out += "numeric\n";
    } else if (table.types[c] == ColumnType::kString) {
      out += "string\n";
    } else {
      std::set<std::string> labels;
      for (const auto& row : table.rows)
        if (c < row.size() && row[c]) labels.insert(*row[c]);
      std::string list;
      for (const auto& l : labels) join_to(list, ",", arff_quote(l));
      out += "{" + list + "}\n";
    }
  }
  out += "\n@data\n";
  for (const auto& row : table.rows) {
    for (std::size_t c = 0; c < table.columns.size(); ++c) {
      if (c) out += ',';
      if (c >= row.size() || !row[c]) {
        out += '?';
      } else if (table.types[c] == ColumnType::kNumeric) {
        out += *row[c];
      } else {
        out += arff_quote(*row[c]);
      }
    }
    out += '\n';
  }
  return out;
}

std::string table_to_json(const ExportTable& table) {
  nlohmann::json columns = nlohmann::json::array();
  for (std::size_t c = 0; c < table.columns.size(); ++c)
    columns.push_back({{"name", table.columns[c]},
                       {"type", table.types[c] == ColumnType::kNumeric   ? "numeric"
                                : table.types[c] == ColumnType::kNominal ? "nominal"
                                                                         : "string"}});
  nlohmann::json rows = nlohmann::json::array();
  for (const auto& row : table.rows) {
    nlohmann::json r = nlohmann::json::object();
    for (std::size_t c = 0; c < table.columns.size() && c < row.size(); ++c) {
      if (!row[c]) continue;
      if (table.types[c] == ColumnType::kNumeric)
        r[table.columns[c]] = std::stod(*row[c]);
      else
        r[table.columns[c]] = *row[c];
    }
    rows.push_back(std::move(r));
  }
  return nlohmann::json{{"relation", table.relation}, {"columns", columns}, {"rows", rows}}.dump(
             1, ' ', false, nlohmann::json::error_handler_t::replace) +
         "\n";
}

}  // namespace autoexp::experimenter
