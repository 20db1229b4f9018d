// J48 parity with Weka 3.6.14: for every nominal-class example data set, the printed tree and
// the training-set predictions equal Weka's reference output byte for byte.
#include <catch2/catch.hpp>

#include <cctype>
#include <filesystem>

#include "learners/arff.h"
#include "learners/evaluation.h"
#include "learners/j48.h"
#include "learners/reptree.h"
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

TEST_CASE("J48 and REPTree under other options equal Weka's trees", "[j48][reptree][parity]") {
  const auto dir = testdata() / "weka-3.6.14" / "options";
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    const std::string file = entry.path().filename().string();
    // NAME.j48-U-M2.txt → data set NAME, algorithm, options "-U -M 2".
    const auto algo =
        file.find(".j48-") != std::string::npos ? file.find(".j48-") : file.find(".reptree-");
    REQUIRE(algo != std::string::npos);
    const std::string name = file.substr(0, algo);
    const bool j48 = file.compare(algo, 5, ".j48-") == 0;
    std::string tag = file.substr(algo + (j48 ? 4 : 8));
    tag = tag.substr(0, tag.size() - 4);
    std::vector<std::string> args;
    for (std::size_t i = 0; i < tag.size();) {
      std::size_t j = i + 2;  // "-X"
      args.push_back(tag.substr(i, 2));
      std::size_t k = j;
      while (k < tag.size() && tag[k] != '-') ++k;
      // A value follows the letter unless the next char starts another option; "-1" is a value.
      if (k > j) args.push_back(tag.substr(j, k - j));
      if (k + 1 < tag.size() && tag[k] == '-' &&
          std::isdigit(static_cast<unsigned char>(tag[k + 1])) && k == j) {
        std::size_t m = k + 1;
        while (m < tag.size() && tag[m] != '-') ++m;
        args.push_back(tag.substr(k, m - k));
        k = m;
      }
      i = k;
    }
    SECTION(file) {
      const Dataset data = read_arff_file((testdata() / "arff" / (name + ".arff")).string());
      const std::string expected = read_text(entry.path());
      if (j48) {
        CHECK(J48::train(data, J48Options::from_weka_args(args)).to_string() == expected);
      } else {
        CHECK(RepTree::train(data, RepTreeOptions::from_weka_args(args)).to_string().substr(1) +
                  "\n" ==
              expected);
      }
    }
  }
}
