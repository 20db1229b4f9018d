// REPTree parity with Weka 3.6.14: unpruned trees equal Weka's byte for byte on every example
// data set; pruned trees too (Weka's shuffle is reproduced), and 10-fold cross-validation
// matches Weka's summary.tsv (accuracy for nominal classes, correlation for numeric ones).
#include <catch2/catch.hpp>

#include <cmath>
#include <map>
#include <sstream>

#include "learners/arff.h"
#include "learners/evaluation.h"
#include "learners/j48.h"
#include "learners/reptree.h"
#include "test_data.h"

using namespace autoexp::learners;
using autoexp::learners::testing::read_text;
using autoexp::learners::testing::testdata;

namespace {

// summary.tsv rows keyed by "dataset/classifier/options".
std::map<std::string, std::vector<std::string>> summary() {
  std::map<std::string, std::vector<std::string>> rows;
  std::istringstream in(read_text(testdata() / "weka-3.6.14" / "summary.tsv"));
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    std::vector<std::string> fields;
    std::string field;
    std::istringstream fs(line);
    while (std::getline(fs, field, '\t')) fields.push_back(field);
    if (fields.size() == 6) fields.push_back("");
    rows[fields[0] + "/" + fields[1] + "/" + fields[2]] = fields;
  }
  return rows;
}

Dataset load(const std::string& name) {
  return read_arff_file((testdata() / "arff" / (name + ".arff")).string());
}

// Weka's toString starts with a newline; the reference files end with one instead.
std::string as_file(const std::string& weka_text) { return weka_text.substr(1) + "\n"; }

double value_of(const std::string& field) {
  return std::stod(field.rfind("corr=", 0) == 0 ? field.substr(5) : field);
}

}  // namespace

TEST_CASE("REPTree -P trees equal Weka's byte for byte", "[reptree][parity]") {
  const auto names = testing::arff_names();
  REQUIRE(names.size() == 18);
  for (const auto& name : names) {
    SECTION(name) {
      const RepTree tree = RepTree::train(
          load(name), RepTreeOptions::from_weka_args({"-M", "2", "-V", "0.001", "-P"}));
      CHECK(as_file(tree.to_string()) ==
            read_text(testdata() / "weka-3.6.14" / "reptree" / (name + ".unpruned.tree.txt")));
    }
  }
}

TEST_CASE("pruned REPTree trees equal Weka's byte for byte", "[reptree][parity]") {
  for (const auto& name : testing::arff_names()) {
    SECTION(name) {
      const RepTree tree = RepTree::train(load(name));
      CHECK(as_file(tree.to_string()) ==
            read_text(testdata() / "weka-3.6.14" / "reptree" / (name + ".pruned.tree.txt")));
    }
  }
}

TEST_CASE("10-fold cross-validation agrees with Weka's summary", "[reptree][j48][cv]") {
  const auto rows = summary();
  for (const auto& [key, fields] : rows) {
    SECTION(key) {
      const Dataset data = load(fields[0]);
      std::vector<std::string> args;
      std::istringstream os(fields[2]);
      for (std::string a; os >> a;) args.push_back(a);
      Trainer trainer;
      if (fields[1] == "J48") {
        const J48Options options = J48Options::from_weka_args(args);
        trainer = [options](const Dataset& d) {
          return std::make_unique<J48>(J48::train(d, options));
        };
      } else {
        const RepTreeOptions options = RepTreeOptions::from_weka_args(args);
        trainer = [options](const Dataset& d) {
          return std::make_unique<RepTree>(RepTree::train(d, options));
        };
      }
      const Evaluation cv = cross_validate(trainer, data, 10, 1);
      const double expected = value_of(fields[6]);
      if (data.class_attribute().is_nominal()) {
        // Weka's folds are reproduced, so the figure is the same to its 4 printed decimals.
        CHECK(std::fabs(cv.pct_correct() - expected) < 1e-3);
      } else {
        CHECK(std::fabs(cv.correlation() - expected) < 1e-3);
      }
    }
  }
}
