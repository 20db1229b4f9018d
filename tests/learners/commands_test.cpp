// `autoexp tree` and `autoexp mmvg`: the command output equals Weka's text (model, cross-
// validation, test-set error, predictions), models save and reload, bad input is refused.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "learners/commands.h"
#include "learners/model_file.h"
#include "test_data.h"

using namespace autoexp::learners;
using autoexp::learners::testing::read_text;
using autoexp::learners::testing::testdata;

namespace {

std::string arff(const std::string& name) {
  return (testdata() / "arff" / (name + ".arff")).string();
}

std::string weka_cli(const std::string& file) {
  return read_text(testdata() / "weka-3.6.14" / "cli" / file);
}

std::filesystem::path scratch(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / "autoexp-learners-tests";
  std::filesystem::create_directories(dir);
  return dir / name;
}

}  // namespace

TEST_CASE("tree --cv prints Weka's cross-validation text", "[cli][tree]") {
  for (const std::string name : {"vote", "soybean", "credit-g", "iris"}) {
    SECTION(name + " j48") {
      TreeCommand c;
      c.arff = arff(name);
      c.weka_options = {"-C", "0.25", "-M", "2"};
      c.cv_folds = 10;
      CHECK(run_tree_command(c) == "\n" + weka_cli(name + ".j48.cv.txt"));
    }
  }
  for (const std::string name : {"cpu", "labor", "glass"}) {
    SECTION(name + " reptree") {
      TreeCommand c;
      c.algorithm = "reptree";
      c.arff = arff(name);
      c.cv_folds = 10;
      CHECK(run_tree_command(c) == "\n" + weka_cli(name + ".reptree.cv.txt"));
    }
  }
}

TEST_CASE("tree --test prints Weka's test-set error", "[cli][tree]") {
  TreeCommand c;
  c.arff = arff("segment-challenge");
  c.test_arff = arff("segment-test");
  CHECK(run_tree_command(c) == "\n" + weka_cli("segment.j48.test.txt"));
}

TEST_CASE("tree prints the model and predictions, --save and --model round-trip", "[cli][tree]") {
  TreeCommand c;
  c.arff = arff("labor");
  CHECK(run_tree_command(c) == read_text(testdata() / "weka-3.6.14" / "j48" / "labor.tree.txt"));
  c.predictions = true;
  const std::string predictions = run_tree_command(c);
  CHECK(predictions ==
        "\n=== Predictions on training data ===\n\n" +
            read_text(testdata() / "weka-3.6.14" / "j48" / "labor.train-predictions.txt"));
  const auto path = scratch("cli-labor.json");
  c.predictions = false;
  c.save = path.string();
  CHECK(run_tree_command(c).find("Saved the j48 model") != std::string::npos);
  TreeCommand reuse;
  reuse.model = path.string();
  reuse.arff = arff("labor");
  reuse.predictions = true;
  CHECK(run_tree_command(reuse) == predictions);

  TreeCommand rep;
  rep.algorithm = "reptree";
  rep.arff = arff("weather.numeric");
  rep.weka_options = {"-M", "2", "-V", "0.001", "-P"};
  CHECK(run_tree_command(rep) == "\n" + read_text(testdata() / "weka-3.6.14" / "reptree" /
                                                  "weather.numeric.unpruned.tree.txt"));
}

TEST_CASE("tree refuses bad input with one clear message", "[cli][tree]") {
  TreeCommand c;
  CHECK_THROWS_WITH(run_tree_command(c), Catch::Contains("--arff FILE is required"));
  c.arff = arff("labor");
  c.algorithm = "id3";
  CHECK_THROWS_WITH(run_tree_command(c), Catch::Contains("expected j48 or reptree"));
  c.algorithm = "j48";
  c.weka_options = {"-U", "-R"};
  CHECK_THROWS_WITH(run_tree_command(c), Catch::Contains("can't be selected simultaneously"));
  c.weka_options = {};
  c.test_arff = arff("iris");
  CHECK_THROWS_WITH(run_tree_command(c), Catch::Contains("does not fit the training data"));
  c.test_arff = "";
  c.class_attribute = "nope";
  CHECK_THROWS_WITH(run_tree_command(c), Catch::Contains("--class 'nope'"));
  c.class_attribute = "";
  c.arff = arff("cpu");
  CHECK_THROWS_WITH(run_tree_command(c), Catch::Contains("J48 needs a nominal class"));
  const auto saved = scratch("should-not-exist.json");
  std::filesystem::remove(saved);
  c.save = saved.string();
  CHECK_THROWS(run_tree_command(c));
  CHECK_FALSE(std::filesystem::exists(saved));
}

TEST_CASE("mmvg command: compatibility mode, costmap, samples, model file", "[cli][mmvg]") {
  MmvgCommand c;
  c.csv = (testdata() / "thesis" / "grasp_clusters.csv").string();
  c.columns = {"REL-X", "REL-Y", "REL-THETA:angle-deg"};
  c.original_tool = true;
  const std::string out = run_mmvg_command(c);
  CHECK(out.find("k = 2 (kmax 5)") != std::string::npos);
  CHECK(out.find("k=2: 0.700 k=3: 0.596 k=4: 0.665 k=5: 0.645") != std::string::npos);
  CHECK(out.find("8 points") != std::string::npos);
  CHECK(out.find("32 points") != std::string::npos);

  MmvgCommand g;
  g.jsonl = (testdata() / "thesis" / "grasp_positions.json").string();
  g.names = {"success", "x", "y", "z"};
  g.columns = {"x", "y"};
  g.where = {"success=True"};
  g.costmap = scratch("grasp.pgm").string();
  g.grid = "-1.2,1.2,-1.2,1.2,0.02";
  g.samples = 3;
  g.save = scratch("grasp-mmvg.json").string();
  const std::string map = run_mmvg_command(g);
  CHECK(map.find("MMVG over 551 rows") != std::string::npos);
  CHECK(map.find("costmap: ") != std::string::npos);
  CHECK(read_text(g.costmap).rfind("P5\n121 121\n255\n", 0) == 0);
  CHECK(std::holds_alternative<Mmvg>(load_model(g.save)));
  CHECK(run_mmvg_command(g) == map);  // seeded: the same output again

  MmvgCommand bad = g;
  bad.columns = {"x", "nope"};
  CHECK_THROWS_WITH(run_mmvg_command(bad), Catch::Contains("no column 'nope'"));
  bad = g;
  bad.where = {"success=Maybe"};
  CHECK_THROWS_WITH(run_mmvg_command(bad), Catch::Contains("no rows left"));
  bad = c;
  bad.columns = {"REL-X", "OBJECT"};
  CHECK_THROWS_WITH(run_mmvg_command(bad), Catch::Contains("is not a number"));
}

TEST_CASE("the autoexp binary runs the learners commands", "[cli][binary]") {
  const char* build = std::getenv("AUTOEXP_BUILD_DIR");
  const auto binary = std::filesystem::path(build ? build : "") / "bin" / "autoexp";
  if (!build || !std::filesystem::exists(binary)) {
    WARN("autoexp binary not built; skipping the end-to-end run");
    return;
  }
  const auto out = scratch("binary-out.txt");
  const std::string run = binary.string() + " tree --algorithm j48 --arff " +
                          arff("weather.numeric") + " -C 0.25 -M 2 > " + out.string();
  REQUIRE(std::system(run.c_str()) == 0);
  CHECK(read_text(out) ==
        read_text(testdata() / "weka-3.6.14" / "j48" / "weather.numeric.tree.txt"));
  const std::string fail = binary.string() + " tree --arff /no/such.arff 2> " + out.string();
  CHECK(WEXITSTATUS(std::system(fail.c_str())) == 2);
  CHECK(read_text(out).find("autoexp tree: error: /no/such.arff") == 0);
}
