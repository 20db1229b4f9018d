// Per-task-type J48 and REPTree models from the generalized task tree.
#include "learners/expectation_training.h"

#include <algorithm>
#include <cmath>
#include <memory>

#include <fmt/format.h>

#include "learners/evaluation.h"
#include "learners/internal/json_fields.h"

namespace autoexp::learners {

namespace {

constexpr const char* kIndexFormat = "autoexp-expectation-models";
constexpr int kIndexVersion = 1;

// Evenly spaced rows of `data`, at most `limit`.
Dataset spread_rows(const Dataset& data, std::size_t limit) {
  if (limit == 0 || data.num_rows() <= limit) return data;
  std::vector<std::size_t> rows;
  rows.reserve(limit);
  for (std::size_t k = 0; k < limit; ++k) rows.push_back(k * data.num_rows() / limit);
  return data.subset(rows);
}

RepTreeOptions reptree_for(const RepTreeOptions& base, std::size_t rows) {
  RepTreeOptions o = base;
  if (rows < static_cast<std::size_t>(std::max(2, o.num_folds))) o.no_pruning = true;
  return o;
}

// Cross-validated J48 accuracy; nullopt with too few rows.
void cross_validate_outcome(TaskTypeModel& m, const Dataset& data,
                            const ExpectationTrainingOptions& options) {
  const Dataset cv = spread_rows(data.without_missing_class(), options.cv_max_rows);
  const int folds = static_cast<int>(std::min<std::size_t>(options.cv_folds, cv.num_rows()));
  if (folds < 2) return;
  const J48Options j48 = options.j48;
  const Evaluation e = cross_validate(
      [&](const Dataset& train) -> std::unique_ptr<Classifier> {
        return std::make_unique<J48>(J48::train(train, j48));
      },
      cv, folds, options.cv_seed);
  m.cv_folds = folds;
  m.outcome_accuracy = e.pct_correct();
}

void cross_validate_duration(TaskTypeModel& m, const Dataset& data,
                             const ExpectationTrainingOptions& options) {
  const Dataset cv = spread_rows(data, options.cv_max_rows);
  const int folds = static_cast<int>(std::min<std::size_t>(options.cv_folds, cv.num_rows()));
  if (folds < 2) return;
  const RepTreeOptions base = options.reptree;
  const Evaluation e = cross_validate(
      [&](const Dataset& train) -> std::unique_ptr<Classifier> {
        return std::make_unique<RepTree>(
            RepTree::train(train, reptree_for(base, train.num_rows())));
      },
      cv, folds, options.cv_seed);
  const double r = e.correlation();
  if (std::isfinite(r)) m.duration_correlation = r;
  m.duration_mae = e.mean_absolute_error();
}

nlohmann::json optional_number(const std::optional<double>& v) {
  return v && std::isfinite(*v) ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

}  // namespace

Dataset task_type_dataset(const GeneralizedTaskTree& tree, const std::string& task_type,
                          bool outcome) {
  std::vector<FeatureRow> rows;
  std::vector<Feature> classes;
  for (const GttNode* node : tree.nodes_of(task_type)) {
    for (std::size_t i = 0; i < node->individuals.size(); ++i) {
      const Individual& ind = node->individuals[i];
      if (outcome) {
        classes.emplace_back(ind.outcome);
      } else {
        if (!ind.duration) continue;
        classes.emplace_back(*ind.duration);
      }
      rows.push_back(node->features(i));
    }
  }
  return feature_dataset(task_type, rows, outcome ? "outcome" : "duration", classes);
}

std::map<std::string, TaskTypeModel> train_expectation_models(
    const GeneralizedTaskTree& tree, const ExpectationTrainingOptions& options) {
  std::map<std::string, TaskTypeModel> models;
  for (const std::string& type : tree.task_types()) {
    TaskTypeModel m;
    m.task_type = type;
    // Outcome: J48.
    const Dataset outcomes = task_type_dataset(tree, type, true);
    m.instances = static_cast<std::int64_t>(outcomes.num_rows());
    if (outcomes.num_rows() == 0) continue;
    m.outcome = J48::train(outcomes, options.j48);
    std::vector<double> counts(outcomes.num_classes(), 0.0);
    for (std::size_t r = 0; r < outcomes.num_rows(); ++r) {
      if (!outcomes.missing(r, outcomes.class_index())) {
        counts[static_cast<int>(outcomes.class_value(r))] += outcomes.weight(r);
      }
    }
    m.outcome_baseline =
        100.0 * *std::max_element(counts.begin(), counts.end()) / outcomes.sum_of_weights();
    for (int a = 0; a < outcomes.num_attributes(); ++a) {
      if (a == outcomes.class_index() || !outcomes.attribute(a).is_numeric()) continue;
      bool any = false;
      AttributeRange range;
      for (double v : outcomes.column(a)) {
        if (is_missing(v)) continue;
        range.min = any ? std::min(range.min, v) : v;
        range.max = any ? std::max(range.max, v) : v;
        any = true;
      }
      if (any) m.ranges[outcomes.attribute(a).name] = range;
    }
    cross_validate_outcome(m, outcomes, options);
    // Duration: REPTree.
    const Dataset durations = task_type_dataset(tree, type, false);
    if (durations.num_rows() > 0) {
      m.duration = RepTree::train(durations, reptree_for(options.reptree, durations.num_rows()));
      cross_validate_duration(m, durations, options);
    }
    models.emplace(type, std::move(m));
  }
  return models;
}

nlohmann::json expectation_summary(const std::map<std::string, TaskTypeModel>& models) {
  nlohmann::json out = nlohmann::json::object();
  for (const auto& [type, m] : models) {
    out[type] = {{"instances", m.instances},
                 {"cv_folds", m.cv_folds},
                 {"outcome_accuracy", optional_number(m.outcome_accuracy)},
                 {"outcome_baseline", m.outcome_baseline},
                 {"outcome_leaves", m.outcome ? m.outcome->num_leaves() : 0},
                 {"duration_correlation", optional_number(m.duration_correlation)},
                 {"duration_mae", optional_number(m.duration_mae)}};
  }
  return out;
}

void write_expectation_models(ModelDirectoryWriter& out, const GeneralizedTaskTree& tree,
                              const std::map<std::string, TaskTypeModel>& models,
                              std::size_t max_individuals) {
  out.write_json("expectation/task_tree.json", tree.to_json(max_individuals));
  nlohmann::json types = nlohmann::json::array();
  for (const auto& [type, m] : models) {
    const std::string slug = file_slug(type);
    nlohmann::json entry = {{"task", type}, {"instances", m.instances}};
    if (m.outcome) {
      const std::string file = "expectation/" + slug + ".outcome.json";
      out.write_model(file, *m.outcome);
      out.write_text("expectation/" + slug + ".outcome.txt", m.outcome->to_string());
      entry["outcome_model"] = file;
    }
    if (m.duration) {
      const std::string file = "expectation/" + slug + ".duration.json";
      out.write_model(file, *m.duration);
      out.write_text("expectation/" + slug + ".duration.txt", m.duration->to_string());
      entry["duration_model"] = file;
    }
    nlohmann::json ranges = nlohmann::json::object();
    for (const auto& [name, r] : m.ranges) ranges[name] = {r.min, r.max};
    entry["ranges"] = std::move(ranges);
    entry["cv_folds"] = m.cv_folds;
    entry["outcome_accuracy"] = optional_number(m.outcome_accuracy);
    entry["outcome_baseline"] = m.outcome_baseline;
    entry["duration_correlation"] = optional_number(m.duration_correlation);
    entry["duration_mae"] = optional_number(m.duration_mae);
    types.push_back(std::move(entry));
  }
  out.write_json("expectation/models.json",
                 {{"format", kIndexFormat}, {"version", kIndexVersion}, {"types", types}});
}

// --- loading (ExpectationModel::load lives here, next to the writer it mirrors) -------

ExpectationModel ExpectationModel::load(const ModelDirectory& dir) {
  using namespace internal;
  const std::string tree_file = "expectation/task_tree.json";
  GeneralizedTaskTree tree;
  try {
    tree = GeneralizedTaskTree::from_json(dir.json(tree_file));
  } catch (const std::invalid_argument& e) {
    throw ModelFileError((dir.directory() / tree_file).string(), e.what());
  }
  const std::string index_file = "expectation/models.json";
  const nlohmann::json index = dir.json(index_file);
  const std::string source = (dir.directory() / index_file).string();
  std::map<std::string, TaskTypeModel> models;
  try {
    if (index.value("format", "") != kIndexFormat) {
      throw std::invalid_argument(fmt::format(
          "not an expectation-model index (expected \"format\": \"{}\")", kIndexFormat));
    }
    if (integer_field(index, "version", "index") > kIndexVersion) {
      throw std::invalid_argument("index version not supported by this autoexp");
    }
    const auto& types = array_field(index, "types", "index");
    for (std::size_t i = 0; i < types.size(); ++i) {
      const std::string where = fmt::format("types[{}]", i);
      const auto& t = types[i];
      TaskTypeModel m;
      m.task_type = string_field(t, "task", where);
      m.instances = integer_field(t, "instances", where);
      if (t.contains("outcome_model")) {
        auto any = dir.model(string_field(t, "outcome_model", where));
        if (!std::holds_alternative<J48>(any)) {
          throw std::invalid_argument(where + ".outcome_model: not a J48 model");
        }
        m.outcome = std::get<J48>(std::move(any));
      }
      if (t.contains("duration_model")) {
        auto any = dir.model(string_field(t, "duration_model", where));
        if (!std::holds_alternative<RepTree>(any)) {
          throw std::invalid_argument(where + ".duration_model: not a REPTree model");
        }
        m.duration = std::get<RepTree>(std::move(any));
      }
      const auto& ranges = field(t, "ranges", where);
      for (const auto& [name, r] : ranges.items()) {
        if (!r.is_array() || r.size() != 2 || !r[0].is_number() || !r[1].is_number()) {
          throw std::invalid_argument(where + ".ranges." + name + ": expected [min, max]");
        }
        m.ranges[name] = {r[0].get<double>(), r[1].get<double>()};
      }
      m.cv_folds = static_cast<int>(integer_field(t, "cv_folds", where));
      auto opt = [&](const char* key) -> std::optional<double> {
        const auto& v = field(t, key, where);
        if (v.is_null()) return std::nullopt;
        if (!v.is_number()) throw std::invalid_argument(where + "." + key + ": expected a number");
        return v.get<double>();
      };
      m.outcome_accuracy = opt("outcome_accuracy");
      m.outcome_baseline = number_field(t, "outcome_baseline", where);
      m.duration_correlation = opt("duration_correlation");
      m.duration_mae = opt("duration_mae");
      const std::string type = m.task_type;
      models.emplace(type, std::move(m));
    }
  } catch (const std::invalid_argument& e) {
    throw ModelFileError(source, e.what());
  }
  return ExpectationModel(std::move(tree), std::move(models));
}

}  // namespace autoexp::learners
