// `autoexp tree`: J48 / REPTree training, evaluation and printing in Weka's formats.
#include <cstdlib>
#include <memory>
#include <stdexcept>

#include <fmt/format.h>

#include "learners/arff.h"
#include "learners/commands.h"
#include "learners/evaluation.h"
#include "learners/model_file.h"

namespace autoexp::learners {

namespace {

// Applies --class (a name, a 1-based index, "first" or "last").
void select_class(Dataset& data, const std::string& which, const std::string& source) {
  if (which.empty() || which == "last") return;
  if (which == "first") {
    data.set_class_index(0);
    return;
  }
  const int by_name = data.header().index_of(which);
  if (by_name >= 0) {
    data.set_class_index(by_name);
    return;
  }
  char* end = nullptr;
  const long index = std::strtol(which.c_str(), &end, 10);
  if (*end == '\0' && index >= 1 && index <= data.num_attributes()) {
    data.set_class_index(static_cast<int>(index) - 1);
    return;
  }
  throw std::invalid_argument(
      fmt::format("{}: --class '{}' is neither an attribute name nor an index 1..{}", source, which,
                  data.num_attributes()));
}

// Why two headers are not compatible ("" if they are), as Weka's equalHeaders.
std::string header_mismatch(const Header& a, const Header& b) {
  if (a.num_attributes() != b.num_attributes()) {
    return fmt::format("{} attributes instead of {}", b.num_attributes(), a.num_attributes());
  }
  for (int i = 0; i < a.num_attributes(); ++i) {
    const Attribute& x = a.attributes[i];
    const Attribute& y = b.attributes[i];
    if (x.name != y.name)
      return fmt::format("attribute {} is '{}', expected '{}'", i + 1, y.name, x.name);
    if (x.type != y.type) return fmt::format("attribute '{}' has another type", x.name);
    if (x.values != y.values) return fmt::format("attribute '{}' has other labels", x.name);
  }
  if (a.class_index != b.class_index) return "the class attribute differs";
  return "";
}

// The model as a Classifier plus what is needed to train more of the same kind.
struct Trained {
  std::unique_ptr<Classifier> classifier;
  AnyModel model;
  Trainer trainer;
};

Trained train_or_load(const TreeCommand& c, const Dataset* data) {
  Trained t;
  std::string algorithm = c.algorithm;
  std::vector<std::string> options = c.weka_options;
  if (!c.model.empty()) {
    if (!c.weka_options.empty()) {
      throw std::invalid_argument(
          "Weka options cannot be combined with --model (the model has its own)");
    }
    t.model = load_model(c.model);
    if (std::holds_alternative<Mmvg>(t.model)) {
      throw ModelFileError(c.model, "holds an mmvg model, expected j48 or reptree");
    }
    if (std::holds_alternative<J48>(t.model)) {
      algorithm = "j48";
      options = std::get<J48>(t.model).options().to_weka_args();
    } else {
      algorithm = "reptree";
      options = std::get<RepTree>(t.model).options().to_weka_args();
    }
  }
  if (algorithm == "j48") {
    J48Options o = J48Options::from_weka_args(options);
    o.threads = c.threads;
    t.trainer = [o](const Dataset& d) { return std::make_unique<J48>(J48::train(d, o)); };
    if (c.model.empty()) t.model = J48::train(*data, o);
    t.classifier = std::make_unique<J48>(std::get<J48>(t.model));
  } else if (algorithm == "reptree") {
    const RepTreeOptions o = RepTreeOptions::from_weka_args(options);
    t.trainer = [o](const Dataset& d) { return std::make_unique<RepTree>(RepTree::train(d, o)); };
    if (c.model.empty()) t.model = RepTree::train(*data, o);
    t.classifier = std::make_unique<RepTree>(std::get<RepTree>(t.model));
  } else {
    throw std::invalid_argument(
        fmt::format("--algorithm '{}': expected j48 or reptree", algorithm));
  }
  return t;
}

std::string evaluation_text(const Evaluation& e, const std::string& title) {
  std::string text = "\n" + title + "\n\n" + e.summary_text();
  if (e.nominal()) text += "\n\n" + e.confusion_text();
  return text + "\n";
}

}  // namespace

std::string run_tree_command(const TreeCommand& c) {
  if (c.arff.empty() && c.model.empty()) {
    throw std::invalid_argument("--arff FILE is required (or --model MODEL.json)");
  }
  if (c.cv_folds == 1 || c.cv_folds < 0) {
    throw std::invalid_argument("--cv needs at least 2 folds");
  }
  if (c.threads < 1) throw std::invalid_argument("--threads must be at least 1");
  std::unique_ptr<Dataset> data;
  if (!c.arff.empty()) {
    data = std::make_unique<Dataset>(read_arff_file(c.arff));
    select_class(*data, c.class_attribute, c.arff);
  }
  if (c.cv_folds > 1 && !data) throw std::invalid_argument("--cv needs --arff data");
  if (c.predictions && !data && c.test_arff.empty()) {
    throw std::invalid_argument("--predictions needs --arff or --test data");
  }
  Trained t = train_or_load(c, data.get());
  const Header& header = t.classifier->header();
  if (data) {
    const std::string why = header_mismatch(header, data->header());
    if (!why.empty()) {
      throw std::invalid_argument(fmt::format("{}: does not fit the model: {}", c.arff, why));
    }
  }
  std::unique_ptr<Dataset> test;
  if (!c.test_arff.empty()) {
    test = std::make_unique<Dataset>(read_arff_file(c.test_arff));
    select_class(*test, c.class_attribute, c.test_arff);
    const std::string why = header_mismatch(header, test->header());
    if (!why.empty()) {
      throw std::invalid_argument(
          fmt::format("{}: the test set does not fit the training data: {}", c.test_arff, why));
    }
  }

  std::string out;
  const bool other = c.cv_folds > 1 || test || c.predictions || !c.save.empty();
  if (c.print || !other) {
    out += t.classifier->to_string();
    if (out.empty() || out.back() != '\n') out += '\n';
  }
  if (test) {
    Evaluation e(header);
    if (data) set_priors(e, *data);
    e.evaluate(*t.classifier, *test);
    out += evaluation_text(e, "=== Error on test data ===");
  }
  if (c.cv_folds > 1) {
    const Evaluation e = cross_validate(t.trainer, *data, c.cv_folds, c.seed);
    out += evaluation_text(e, header.class_attribute().is_nominal()
                                  ? "=== Stratified cross-validation ==="
                                  : "=== Cross-validation ===");
  }
  if (c.predictions) {
    const Dataset& on = test ? *test : *data;
    out += test ? "\n=== Predictions on test data ===\n\n"
                : "\n=== Predictions on training data ===\n\n";
    out += weka_predictions(*t.classifier, on) + "\n";
  }
  if (!c.save.empty()) {
    save_model(c.save, t.model);
    out += fmt::format("\nSaved the {} model to {}\n", model_kind(t.model), c.save);
  }
  return out;
}

}  // namespace autoexp::learners
