// J48 parity with Weka 3.6.14: for every nominal-class example data set, the printed tree and
// the training-set predictions equal Weka's reference output byte for byte.
#include <catch2/catch.hpp>

#include <filesystem>

#include "learners/arff.h"
#include "learners/evaluation.h"
#include "learners/j48.h"
#include "test_data.h"

using namespace autoexp::learners;
using autoexp::learners::testing::read_text;
using autoexp::learners::testing::testdata;

namespace {

std::vector<std::string> j48_reference_names() {
  std::vector<std::string> names;
  for (const auto& name : testing::arff_names()) {
    if (std::filesystem::exists(testdata() / "weka-3.6.14" / "j48" / (name + ".tree.txt"))) {
      names.push_back(name);
    }
  }
  return names;
}

}  // namespace

TEST_CASE("every nominal-class example has a J48 reference", "[j48][parity]") {
  int nominal = 0;
  for (const auto& name : testing::arff_names()) {
    const Dataset data = read_arff_file((testdata() / "arff" / (name + ".arff")).string());
    if (data.class_attribute().is_nominal()) {
      ++nominal;
      CHECK(std::filesystem::exists(testdata() / "weka-3.6.14" / "j48" / (name + ".tree.txt")));
    }
  }
  CHECK(nominal == 16);
}

TEST_CASE("J48 trees equal Weka's byte for byte", "[j48][parity]") {
  for (const auto& name : j48_reference_names()) {
    SECTION(name) {
      const Dataset data = read_arff_file((testdata() / "arff" / (name + ".arff")).string());
      const J48 tree = J48::train(data);
      const std::string expected =
          read_text(testdata() / "weka-3.6.14" / "j48" / (name + ".tree.txt"));
      CHECK(tree.to_string() == expected);
    }
  }
}

TEST_CASE("J48 training predictions equal Weka's", "[j48][parity]") {
  for (const auto& name : j48_reference_names()) {
    SECTION(name) {
      const Dataset data = read_arff_file((testdata() / "arff" / (name + ".arff")).string());
      const J48 tree = J48::train(data);
      const std::string expected =
          read_text(testdata() / "weka-3.6.14" / "j48" / (name + ".train-predictions.txt"));
      CHECK(weka_predictions(tree, data) + "\n" == expected);
    }
  }
}
