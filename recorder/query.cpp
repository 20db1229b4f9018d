// query_task_instances: finds the contexts of a task type and walks up their ancestors,
// reading each memory's tree either whole (many matches) or node by node (few matches).
#include "recorder/query.h"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <unordered_map>

#include "recorder/episode_data.h"
#include "recorder/error.h"
#include "recorder/internal/schema.h"
#include "recorder/internal/sqlite.h"

namespace autoexp::recorder {

namespace {

using internal::Statement;

struct Node {
  std::int64_t parent_id = 0;
  std::string task_type;
};

struct Param {
  ParameterKind kind;
  std::string name;
  Value value;
  std::int64_t latest_context;
};

Value read_value(const Statement& stmt, int type_column, int value_column) {
  const auto type = stmt.column_text(type_column);
  if (type == "number") return stmt.column_double(value_column);
  if (type == "bool") return stmt.column_int64(value_column) != 0;
  if (type == "pose") {
    if (auto pose = pose_from_json(stmt.column_text(value_column))) return *pose;
  }
  return stmt.column_text(value_column);
}

// The kind filter as SQL "kind IN (...)" with literal names (kinds are a closed set).
std::string kind_filter(const std::vector<ParameterKind>& kinds) {
  std::string sql = "kind IN (";
  for (std::size_t i = 0; i < kinds.size(); ++i) {
    if (i > 0) sql += ',';
    sql += '\'';
    sql += to_string(kinds[i]);
    sql += '\'';
  }
  return sql + ")";
}

// The task tree of one memory, read on demand or all at once.
class TreeCache {
 public:
  TreeCache(sqlite3* db, const std::string& kinds_sql)
      : node_stmt_(db,
                   "SELECT parent_id, task_type FROM em_contexts WHERE episode_id = ? AND id = ?"),
        all_nodes_stmt_(db,
                        "SELECT id, parent_id, task_type FROM em_contexts WHERE episode_id = ?"),
        param_stmt_(db,
                    "SELECT kind, name, value_type, value, latest_context FROM em_parameters "
                    "WHERE episode_id = ? AND context_id = ? AND " +
                        kinds_sql + " ORDER BY seq"),
        all_params_stmt_(db,
                         "SELECT context_id, kind, name, value_type, value, latest_context FROM "
                         "em_parameters WHERE episode_id = ? AND " +
                             kinds_sql + " ORDER BY seq") {}

  // Switches to memory `episode`; `whole` reads its whole tree now.
  void reset(std::int64_t episode, bool whole) {
    episode_ = episode;
    whole_ = whole;
    nodes_.clear();
    params_.clear();
    if (!whole) return;
    all_nodes_stmt_.bind(1, episode);
    while (all_nodes_stmt_.step()) {
      nodes_[all_nodes_stmt_.column_int64(0)] =
          Node{all_nodes_stmt_.column_int64(1), all_nodes_stmt_.column_text(2)};
    }
    all_nodes_stmt_.reset();
    all_params_stmt_.bind(1, episode);
    while (all_params_stmt_.step()) {
      const auto& s = all_params_stmt_;
      params_[s.column_int64(0)].push_back(Param{*parse_parameter_kind(s.column_text(1)),
                                                 s.column_text(2), read_value(s, 3, 4),
                                                 s.column_int64(5)});
    }
    all_params_stmt_.reset();
  }

  const Node& node(std::int64_t id) {
    auto it = nodes_.find(id);
    if (it != nodes_.end()) return it->second;
    node_stmt_.bind(1, episode_).bind(2, id);
    Node node;
    if (node_stmt_.step()) {
      node = Node{node_stmt_.column_int64(0), node_stmt_.column_text(1)};
    }
    node_stmt_.reset();
    return nodes_.emplace(id, std::move(node)).first->second;
  }

  const std::vector<Param>& params(std::int64_t id) {
    auto it = params_.find(id);
    if (it != params_.end()) return it->second;
    static const std::vector<Param> kNone;
    if (whole_) return kNone;
    std::vector<Param> list;
    param_stmt_.bind(1, episode_).bind(2, id);
    while (param_stmt_.step()) {
      const auto& s = param_stmt_;
      list.push_back(Param{*parse_parameter_kind(s.column_text(0)), s.column_text(1),
                           read_value(s, 2, 3), s.column_int64(4)});
    }
    param_stmt_.reset();
    return params_.emplace(id, std::move(list)).first->second;
  }

 private:
  Statement node_stmt_, all_nodes_stmt_, param_stmt_, all_params_stmt_;
  std::int64_t episode_ = 0;
  bool whole_ = false;
  std::unordered_map<std::int64_t, Node> nodes_;
  std::unordered_map<std::int64_t, std::vector<Param>> params_;
};

struct Match {
  std::int64_t episode_id, context_id, parent_id;
  std::string task_type;
  double start_sim;
  std::optional<double> end_sim;
  std::optional<bool> success;
  std::string failure_class;
};

}  // namespace

std::vector<TaskInstance> query_task_instances(sqlite3* db, const TaskQuery& query) {
  internal::ReadTransaction transaction(db);
  internal::require_schema(db);
  if (query.kinds.empty()) throw RecorderError(internal::database_name(db), "no parameter kinds");

  // Matching contexts, with the size of their memory.
  std::string sql =
      "SELECT c.episode_id, c.id, c.parent_id, c.task_type, c.start_sim, c.end_sim, c.success, "
      "c.failure_class, e.task_count FROM em_contexts c JOIN em_episodes e ON e.id = "
      "c.episode_id WHERE 1";
  if (!query.task_type.empty()) sql += " AND c.task_type = ?1";
  if (!query.include_incomplete_episodes) sql += " AND e.complete = 1";
  if (!query.include_open_contexts) sql += " AND c.end_sim IS NOT NULL";
  if (!query.episodes.empty()) sql += " AND c.episode_id = ?2";
  sql += " ORDER BY c.episode_id, c.id";
  Statement select(db, sql);

  std::vector<Match> matches;
  std::map<std::int64_t, std::int64_t> episode_sizes;
  const auto collect = [&](std::optional<std::int64_t> episode) {
    if (!query.task_type.empty()) select.bind(1, std::string_view(query.task_type));
    if (episode) select.bind(2, *episode);
    while (select.step()) {
      Match m;
      m.episode_id = select.column_int64(0);
      m.context_id = select.column_int64(1);
      m.parent_id = select.column_int64(2);
      m.task_type = select.column_text(3);
      m.start_sim = select.column_double(4);
      m.end_sim = select.column_optional_double(5);
      if (!select.column_is_null(6)) m.success = select.column_int64(6) != 0;
      m.failure_class = select.column_text(7);
      episode_sizes[m.episode_id] = select.column_int64(8);
      matches.push_back(std::move(m));
    }
    select.reset();
  };
  if (query.episodes.empty()) {
    collect(std::nullopt);
  } else {
    auto episodes = query.episodes;
    std::sort(episodes.begin(), episodes.end());
    episodes.erase(std::unique(episodes.begin(), episodes.end()), episodes.end());
    for (const auto e : episodes) collect(e);
  }

  // Count matches per memory to choose between whole-tree and node-by-node reading.
  std::map<std::int64_t, std::int64_t> matches_per_episode;
  for (const auto& m : matches) ++matches_per_episode[m.episode_id];

  TreeCache tree(db, kind_filter(query.kinds));
  std::vector<TaskInstance> out;
  out.reserve(matches.size());
  std::int64_t current_episode = -1;
  for (const auto& m : matches) {
    if (m.episode_id != current_episode) {
      current_episode = m.episode_id;
      const auto size = std::max<std::int64_t>(episode_sizes[m.episode_id], 1);
      tree.reset(m.episode_id, matches_per_episode[m.episode_id] * 8 >= size);
    }
    TaskInstance t;
    t.episode_id = m.episode_id;
    t.context_id = m.context_id;
    t.task_type = m.task_type;
    t.start_sim = m.start_sim;
    if (m.end_sim) t.duration_s = *m.end_sim - m.start_sim;
    if (m.success) {
      t.outcome = *m.success ? kSuccessOutcome
                             : (m.failure_class.empty() ? kUnnamedFailure : m.failure_class);
    }
    for (const auto& p : tree.params(m.context_id)) {
      t.own.push_back(ActiveParameter{p.kind, p.name, p.value, m.context_id, m.task_type, 0});
    }
    // Walk up: each ancestor's parameters annotated before this context began are active.
    t.path.push_back(m.task_type);
    std::int64_t ancestor = m.parent_id;
    int depth = 1;
    while (ancestor != 0) {
      const Node& node = tree.node(ancestor);
      t.path.push_back(node.task_type);
      for (const auto& p : tree.params(ancestor)) {
        if (p.latest_context < m.context_id) {
          t.inherited.push_back(
              ActiveParameter{p.kind, p.name, p.value, ancestor, node.task_type, depth});
        }
      }
      if (node.parent_id >= ancestor) break;  // malformed tree; parents always begin first
      ancestor = node.parent_id;
      ++depth;
    }
    std::reverse(t.path.begin(), t.path.end());
    out.push_back(std::move(t));
  }
  return out;
}

std::vector<ActiveParameter> active_parameters(const TaskInstance& instance) {
  std::vector<ActiveParameter> out;
  std::map<std::string, std::size_t> index;
  for (const auto& p : instance.own) {
    auto [it, inserted] = index.emplace(p.name, out.size());
    if (inserted) {
      out.push_back(p);
    } else {
      out[it->second] = p;
    }
  }
  for (const auto& p : instance.inherited) {
    auto [it, inserted] = index.emplace(p.name, out.size());
    if (inserted) {
      out.push_back(p);
    } else if (out[it->second].depth == p.depth) {
      out[it->second] = p;  // the same ancestor annotated it again: the later value holds
    }
  }
  return out;
}

std::vector<TaskTypeCount> list_task_types(sqlite3* db) {
  internal::require_schema(db);
  Statement stmt(db,
                 "SELECT task_type, count(*) FROM em_contexts GROUP BY task_type ORDER BY "
                 "task_type");
  std::vector<TaskTypeCount> out;
  while (stmt.step()) out.push_back(TaskTypeCount{stmt.column_text(0), stmt.column_int64(1)});
  return out;
}

}  // namespace autoexp::recorder
