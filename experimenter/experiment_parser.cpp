// Strict parser of experiment descriptions. Every rule names the YAML position it checks;
// problems are collected so that one run of `autoexp validate` lists all of them.
#include "experimenter/experiment_parser.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <fstream>
#include <set>
#include <sstream>

#include "experimenter/internal/yaml_checker.h"

namespace autoexp::experimenter {

ExperimentError::ExperimentError(std::vector<std::string> problems)
    : std::runtime_error(problems.empty() ? "invalid experiment" : problems.front()),
      problems_(std::move(problems)) {}

const char* to_string(MatchMode mode) {
  switch (mode) {
    case MatchMode::kMatch:
      return "match";
    case MatchMode::kContains:
      return "contains";
    case MatchMode::kBeginsWith:
      return "beginswith";
  }
  return "?";
}

const char* to_string(VarianceType type) {
  switch (type) {
    case VarianceType::kMultipleChoice:
      return "multiple-choice";
    case VarianceType::kChoice:
      return "choice";
    case VarianceType::kPercentageRange:
      return "[percentage, range]";
    case VarianceType::kIntegerRange:
      return "[integer, range]";
  }
  return "?";
}

namespace {

using internal::YamlChecker;

// --- checklist / quithook items -------------------------------------------------------

std::vector<MatchItem> parse_match_items(YamlChecker& c, const YAML::Node& list,
                                         const std::string& what) {
  std::vector<MatchItem> items;
  if (!c.expect_sequence(list, what, /*allow_empty=*/false)) return items;
  std::set<std::string> names;
  for (const auto& node : list) {
    if (!c.expect_map(node, what + " item")) continue;
    c.check_keys(node, {"name", "matchmode", "template", "message"}, what + " item");
    MatchItem item;
    item.name = c.required_string(node, "name", what + " item");
    item.pattern = c.required_string(node, "template", what + " item");
    item.message = c.optional_string(node, "message", "");
    if (c.require(node, "matchmode", what + " item")) {
      const std::string mode = c.scalar_string(node["matchmode"], "matchmode");
      if (mode == "match")
        item.mode = MatchMode::kMatch;
      else if (mode == "contains")
        item.mode = MatchMode::kContains;
      else if (mode == "beginswith")
        item.mode = MatchMode::kBeginsWith;
      else
        c.error(node["matchmode"],
                "unknown matchmode '" + mode + "'; expected one of match, contains, beginswith");
    }
    if (!item.name.empty() && !names.insert(item.name).second)
      c.error(node["name"], "duplicate " + what + " name '" + item.name +
                                "'; expected names unique within one worker");
    items.push_back(std::move(item));
  }
  return items;
}

// --- workers and cleaners ---------------------------------------------------------------

WorkerSpec parse_worker(YamlChecker& c, const YAML::Node& node, bool is_cleaner) {
  WorkerSpec w;
  const std::string what = is_cleaner ? "cleaner" : "worker";
  if (!c.expect_map(node, what)) return w;
  if (is_cleaner)
    c.check_keys(node, {"command", "parameters", "checklist", "timeout"}, what);
  else
    c.check_keys(node,
                 {"command", "parameters", "checklist", "quithooks", "timeout", "append-variance"},
                 what);
  w.command = c.required_string(node, "command", what);
  if (w.command.empty() && node["command"])
    c.error(node["command"], "empty command; expected an executable");
  if (node["parameters"]) {
    const YAML::Node& params = node["parameters"];
    if (c.expect_sequence(params, "parameters", /*allow_empty=*/true))
      for (const auto& p : params) w.parameters.push_back(c.scalar_string(p, "parameter"));
  }
  if (node["checklist"]) {
    w.has_checklist = true;
    w.checklist = parse_match_items(c, node["checklist"], "checklist");
  }
  if (node["quithooks"]) w.quithooks = parse_match_items(c, node["quithooks"], "quithooks");
  if (node["timeout"]) {
    w.timeout_s = c.scalar_double(node["timeout"], "timeout");
    if (w.timeout_s < 0)
      c.error(node["timeout"], "negative timeout; expected seconds >= 0 (0 = none)");
  }
  if (node["append-variance"])
    w.append_variance = c.scalar_bool(node["append-variance"], "append-variance");
  return w;
}

std::vector<WorkerSpec> parse_workers(YamlChecker& c, const YAML::Node& list, bool is_cleaner) {
  std::vector<WorkerSpec> workers;
  if (!c.expect_sequence(list, is_cleaner ? "cleaners" : "workers", /*allow_empty=*/false))
    return workers;
  for (const auto& node : list) workers.push_back(parse_worker(c, node, is_cleaner));
  return workers;
}

// --- task variances ---------------------------------------------------------------------

std::optional<VarianceType> parse_value_type(YamlChecker& c, const YAML::Node& node) {
  std::vector<std::string> words;
  if (node.IsScalar()) {
    words.push_back(node.Scalar());
  } else if (node.IsSequence()) {
    for (const auto& w : node) words.push_back(c.scalar_string(w, "value-type"));
  }
  std::string joined;
  for (const auto& w : words) joined += (joined.empty() ? "" : ", ") + w;
  if (joined == "multiple-choice") return VarianceType::kMultipleChoice;
  if (joined == "choice") return VarianceType::kChoice;
  if (joined == "percentage, range") return VarianceType::kPercentageRange;
  if (joined == "integer, range") return VarianceType::kIntegerRange;
  c.error(node, "unknown value-type [" + joined +
                    "]; expected [multiple-choice], [choice], [percentage, range] or "
                    "[integer, range]");
  return std::nullopt;
}

// An item is [label, symbol], the thesis's {label, symbol} (a map of two null values),
// or a bare symbol.
std::vector<VarianceItem> parse_variance_items(YamlChecker& c, const YAML::Node& list) {
  std::vector<VarianceItem> items;
  if (!c.expect_sequence(list, "items", /*allow_empty=*/false)) return items;
  std::set<std::string> symbols;
  for (const auto& node : list) {
    VarianceItem item;
    if (node.IsSequence() && node.size() == 2) {
      item.label = c.scalar_string(node[0], "item label");
      item.symbol = c.scalar_string(node[1], "item symbol");
    } else if (node.IsMap() && node.size() == 2) {
      auto it = node.begin();
      item.label = c.scalar_string(it->first, "item label");
      ++it;
      item.symbol = c.scalar_string(it->first, "item symbol");
    } else if (node.IsScalar()) {
      item.label = item.symbol = node.Scalar();
    } else {
      c.error(node, "malformed item; expected [\"Label\", symbol]");
      continue;
    }
    if (item.symbol.empty()) c.error(node, "empty item symbol; expected a non-empty symbol");
    if (!symbols.insert(item.symbol).second)
      c.error(node, "duplicate item symbol '" + item.symbol + "'; expected unique symbols");
    items.push_back(std::move(item));
  }
  return items;
}

void parse_choice_default(YamlChecker& c, const YAML::Node& node, TaskVariance& v) {
  std::vector<std::string> symbols;
  if (node.IsScalar()) {
    symbols.push_back(node.Scalar());
  } else if (c.expect_sequence(node, "default", /*allow_empty=*/true)) {
    for (const auto& s : node) symbols.push_back(c.scalar_string(s, "default symbol"));
  }
  std::string known;
  for (const auto& item : v.items) known += (known.empty() ? "" : ", ") + item.symbol;
  for (const auto& s : symbols) {
    const bool found = std::any_of(v.items.begin(), v.items.end(),
                                   [&](const VarianceItem& i) { return i.symbol == s; });
    if (!found) c.error(node, "default '" + s + "' is not an item; expected one of " + known);
  }
  if (v.type == VarianceType::kChoice && symbols.size() != 1)
    c.error(node, "a choice default must name exactly one item; expected e.g. [" +
                      (v.items.empty() ? std::string("symbol") : v.items.front().symbol) + "]");
  if (v.type == VarianceType::kMultipleChoice && symbols.empty() && !v.allow_empty)
    c.error(node, "empty default but allow-empty is false; expected at least one item");
  v.default_symbols = symbols;
}

void parse_range_default(YamlChecker& c, const YAML::Node& node, TaskVariance& v) {
  if (node.IsScalar()) {
    v.default_lo = v.default_hi = c.scalar_double(node, "default");
  } else if (node.IsSequence() && node.size() == 2) {
    v.default_lo = c.scalar_double(node[0], "default");
    v.default_hi = c.scalar_double(node[1], "default");
  } else {
    c.error(node, "malformed default; expected a number or [lo, hi]");
    return;
  }
  if (v.default_lo > v.default_hi)
    c.error(node, "default range has lo > hi; expected [lo, hi] with lo <= hi");
  if (v.default_lo < v.range_lo || v.default_hi > v.range_hi)
    c.error(node, "default lies outside value-range; expected values within [" +
                      YamlChecker::number(v.range_lo) + ", " + YamlChecker::number(v.range_hi) +
                      "]");
  if (v.type == VarianceType::kIntegerRange &&
      (v.default_lo != static_cast<long long>(v.default_lo) ||
       v.default_hi != static_cast<long long>(v.default_hi)))
    c.error(node, "non-integer default for an integer range; expected integers");
}

TaskVariance parse_variance(YamlChecker& c, const std::string& name, const YAML::Node& node) {
  TaskVariance v;
  v.name = name;
  if (!c.expect_map(node, "task variance '" + name + "'")) return v;
  c.check_keys(node,
               {"label", "value-type", "items", "allow-empty", "mean-amount", "value-range",
                "distribution", "default"},
               "task variance");
  v.label = c.required_string(node, "label", "task variance '" + name + "'");
  if (!c.require(node, "value-type", "task variance '" + name + "'")) return v;
  const auto type = parse_value_type(c, node["value-type"]);
  if (!type) return v;
  v.type = *type;
  const bool is_choice = v.type == VarianceType::kChoice || v.type == VarianceType::kMultipleChoice;

  // Fields that belong to the other family of types are errors, not silently ignored.
  const auto forbid = [&](const char* key, const char* for_what) {
    if (node[key])
      c.error(node[key], std::string("'") + key + "' does not apply to " + to_string(v.type) +
                             "; expected it only for " + for_what);
  };
  if (is_choice) {
    forbid("value-range", "range types");
    forbid("distribution", "range types");
    if (v.type == VarianceType::kChoice) {
      forbid("allow-empty", "multiple-choice");
      forbid("mean-amount", "multiple-choice");
    }
    if (c.require(node, "items", "task variance '" + name + "'"))
      v.items = parse_variance_items(c, node["items"]);
    if (node["allow-empty"]) v.allow_empty = c.scalar_bool(node["allow-empty"], "allow-empty");
    if (node["mean-amount"]) {
      v.mean_amount = c.scalar_double(node["mean-amount"], "mean-amount");
      if (*v.mean_amount <= 0 || *v.mean_amount > static_cast<double>(v.items.size()))
        c.error(node["mean-amount"], "mean-amount out of range; expected a number in (0, " +
                                         std::to_string(v.items.size()) + "]");
    }
  } else {
    forbid("items", "choice types");
    forbid("allow-empty", "multiple-choice");
    forbid("mean-amount", "multiple-choice");
    if (c.require(node, "value-range", "task variance '" + name + "'")) {
      const YAML::Node& range = node["value-range"];
      if (range.IsSequence() && range.size() == 2) {
        v.range_lo = c.scalar_double(range[0], "value-range");
        v.range_hi = c.scalar_double(range[1], "value-range");
        if (v.range_lo > v.range_hi)
          c.error(range, "value-range has lo > hi; expected [lo, hi] with lo <= hi");
        if (v.type == VarianceType::kIntegerRange &&
            (v.range_lo != static_cast<long long>(v.range_lo) ||
             v.range_hi != static_cast<long long>(v.range_hi)))
          c.error(range, "non-integer bounds for an integer range; expected integers");
      } else {
        c.error(range, "malformed value-range; expected [lo, hi]");
      }
    }
    if (node["distribution"]) {
      const std::string d = c.scalar_string(node["distribution"], "distribution");
      if (d == "uniform")
        v.distribution = Distribution::kUniform;
      else if (d == "normal")
        v.distribution = Distribution::kNormal;
      else
        c.error(node["distribution"],
                "unknown distribution '" + d + "'; expected uniform or normal");
    }
  }
  if (c.require(node, "default", "task variance '" + name + "'")) {
    if (is_choice)
      parse_choice_default(c, node["default"], v);
    else
      parse_range_default(c, node["default"], v);
  }
  return v;
}

std::vector<TaskVariance> parse_variances(YamlChecker& c, const YAML::Node& node) {
  std::vector<TaskVariance> variances;
  if (!c.expect_map(node, "task-variances")) return variances;
  std::set<std::string> names;
  for (const auto& kv : node) {
    const std::string name = c.scalar_string(kv.first, "task variance name");
    if (!names.insert(name).second)
      c.error(kv.first, "duplicate task variance '" + name + "'; expected unique names");
    variances.push_back(parse_variance(c, name, kv.second));
  }
  return variances;
}

// --- meta-information, changelog, campaign ----------------------------------------------

MetaInformation parse_meta(YamlChecker& c, const YAML::Node& node) {
  MetaInformation m;
  if (!c.expect_map(node, "meta-information")) return m;
  c.check_keys(node, {"author", "email", "website", "version"}, "meta-information");
  m.author = c.optional_string(node, "author", "");
  m.email = c.optional_string(node, "email", "");
  m.website = c.optional_string(node, "website", "");
  m.version = c.optional_string(node, "version", "");
  return m;
}

ChangelogEntry parse_changelog_entry(YamlChecker& c, const YAML::Node& node) {
  ChangelogEntry e;
  if (!c.expect_map(node, "changelog entry")) return e;
  c.check_keys(node, {"author", "email", "date", "changeset"}, "changelog entry");
  e.author = c.optional_string(node, "author", "");
  e.email = c.optional_string(node, "email", "");
  e.date = c.optional_string(node, "date", "");
  if (node["changeset"] && c.expect_sequence(node["changeset"], "changeset", true))
    for (const auto& s : node["changeset"]) e.changeset.push_back(c.scalar_string(s, "changeset"));
  return e;
}

std::vector<ChangelogEntry> parse_changelog(YamlChecker& c, const YAML::Node& node) {
  std::vector<ChangelogEntry> entries;
  if (node.IsMap()) {  // the thesis's text shows a single entry as a map
    entries.push_back(parse_changelog_entry(c, node));
  } else if (c.expect_sequence(node, "changelog", /*allow_empty=*/true)) {
    for (const auto& e : node) entries.push_back(parse_changelog_entry(c, e));
  }
  return entries;
}

LearningSchedule parse_learning(YamlChecker& c, const YAML::Node& node) {
  LearningSchedule l;
  if (!c.expect_map(node, "campaign.learning")) return l;
  c.check_keys(node, {"batch-episodes", "nightly-at", "command", "control-share", "timeout"},
               "campaign.learning");
  if (node["control-share"]) {
    l.control_share = c.scalar_double(node["control-share"], "control-share");
    if (l.control_share < 0 || l.control_share > 1)
      c.error(node["control-share"], "control-share out of range; expected a number in [0, 1]");
  }
  if (node["timeout"]) {
    l.timeout_s = c.scalar_double(node["timeout"], "timeout");
    if (l.timeout_s <= 0) c.error(node["timeout"], "learner timeout must be > 0 seconds");
  }
  if (node["batch-episodes"])
    l.batch_episodes = c.scalar_int(node["batch-episodes"], "batch-episodes", 0);
  if (node["nightly-at"]) {
    l.nightly_at = c.scalar_string(node["nightly-at"], "nightly-at");
    const auto& t = l.nightly_at;
    const bool ok = t.size() == 5 && t[2] == ':' && std::isdigit(t[0]) && std::isdigit(t[1]) &&
                    std::isdigit(t[3]) && std::isdigit(t[4]) && std::stoi(t.substr(0, 2)) < 24 &&
                    std::stoi(t.substr(3, 2)) < 60;
    if (!ok) c.error(node["nightly-at"], "malformed time '" + t + "'; expected local time HH:MM");
  }
  if (node["command"] && c.expect_sequence(node["command"], "command", false))
    for (const auto& s : node["command"]) l.command.push_back(c.scalar_string(s, "command"));
  return l;
}

SlurmSettings parse_slurm(YamlChecker& c, const YAML::Node& node) {
  SlurmSettings s;
  if (!c.expect_map(node, "campaign.slurm")) return s;
  c.check_keys(
      node, {"partition", "array-parallelism", "episodes-per-task", "sbatch-args", "poll-interval"},
      "campaign.slurm");
  s.partition = c.optional_string(node, "partition", "");
  if (node["array-parallelism"])
    s.array_parallelism = c.scalar_int(node["array-parallelism"], "array-parallelism", 0);
  if (node["episodes-per-task"])
    s.episodes_per_task = c.scalar_int(node["episodes-per-task"], "episodes-per-task", 1);
  if (node["sbatch-args"] && c.expect_sequence(node["sbatch-args"], "sbatch-args", true))
    for (const auto& a : node["sbatch-args"])
      s.sbatch_args.push_back(c.scalar_string(a, "sbatch-args"));
  if (node["poll-interval"]) {
    s.poll_interval_s = c.scalar_double(node["poll-interval"], "poll-interval");
    if (s.poll_interval_s <= 0) c.error(node["poll-interval"], "poll-interval must be > 0 seconds");
  }
  return s;
}

CampaignConfig parse_campaign(YamlChecker& c, const YAML::Node& node) {
  CampaignConfig cc;
  if (!c.expect_map(node, "campaign")) return cc;
  c.check_keys(node,
               {"episodes", "jobs", "seed", "archive", "retries", "grace-period", "cleaner-timeout",
                "max-cleaner-failures", "output-tail-lines", "backend", "learning", "slurm"},
               "campaign");
  if (node["episodes"]) cc.episodes = c.scalar_int(node["episodes"], "episodes", 1);
  if (node["jobs"]) cc.jobs = c.scalar_int(node["jobs"], "jobs", 1);
  if (node["seed"]) cc.seed = c.scalar_uint64(node["seed"], "seed");
  if (node["archive"]) cc.archive = c.scalar_string(node["archive"], "archive");
  if (node["retries"]) cc.retries = c.scalar_int(node["retries"], "retries", 0);
  if (node["grace-period"]) {
    cc.grace_period_s = c.scalar_double(node["grace-period"], "grace-period");
    if (cc.grace_period_s < 0)
      c.error(node["grace-period"], "negative grace-period; expected seconds >= 0");
  }
  if (node["cleaner-timeout"]) {
    cc.cleaner_timeout_s = c.scalar_double(node["cleaner-timeout"], "cleaner-timeout");
    if (cc.cleaner_timeout_s < 0)
      c.error(node["cleaner-timeout"],
              "negative cleaner-timeout; expected seconds >= 0 (0 = none)");
  }
  if (node["max-cleaner-failures"])
    cc.max_cleaner_failures = c.scalar_int(node["max-cleaner-failures"], "max-cleaner-failures", 1);
  if (node["output-tail-lines"])
    cc.output_tail_lines = c.scalar_int(node["output-tail-lines"], "output-tail-lines", 0);
  if (node["backend"]) {
    cc.backend = c.scalar_string(node["backend"], "backend");
    if (cc.backend != "local" && cc.backend != "slurm")
      c.error(node["backend"], "unknown backend '" + cc.backend + "'; expected local or slurm");
  }
  if (node["learning"]) cc.learning = parse_learning(c, node["learning"]);
  if (node["slurm"]) cc.slurm = parse_slurm(c, node["slurm"]);
  return cc;
}

}  // namespace

Experiment parse_experiment(const std::string& text, const std::filesystem::path& file) {
  YamlChecker c(file.string());
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    c.error_at(e.mark, "YAML syntax error: " + e.msg + "; expected well-formed YAML");
    throw ExperimentError(c.problems());
  }
  Experiment ex;
  ex.file = file;
  ex.text = text;
  if (!root || root.IsNull()) {
    c.error_at(YAML::Mark(), "empty experiment description; expected at least 'workers'");
    throw ExperimentError(c.problems());
  }
  if (c.expect_map(root, "experiment description")) {
    c.check_keys(
        root,
        {"meta-information", "changelog", "task-variances", "workers", "cleaners", "campaign"},
        "top level");
    if (root["meta-information"]) ex.meta = parse_meta(c, root["meta-information"]);
    if (root["changelog"]) ex.changelog = parse_changelog(c, root["changelog"]);
    if (root["task-variances"]) ex.variances = parse_variances(c, root["task-variances"]);
    if (c.require(root, "workers", "experiment description"))
      ex.workers = parse_workers(c, root["workers"], /*is_cleaner=*/false);
    if (root["cleaners"]) ex.cleaners = parse_workers(c, root["cleaners"], /*is_cleaner=*/true);
    if (root["campaign"]) ex.campaign = parse_campaign(c, root["campaign"]);
  }
  if (!c.problems().empty()) throw ExperimentError(c.problems());
  return ex;
}

Experiment load_experiment(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in)
    throw ExperimentError(
        {file.string() +
         ": cannot read the file; expected a readable YAML experiment description"});
  std::ostringstream text;
  text << in.rdbuf();
  Experiment ex = parse_experiment(text.str(), file);  // messages name the path as given
  std::error_code ec;
  const auto absolute = std::filesystem::absolute(file, ec);
  if (!ec) ex.file = absolute.lexically_normal();
  return ex;
}

}  // namespace autoexp::experimenter
