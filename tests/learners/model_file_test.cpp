// Model files: every model round-trips through its versioned JSON file unchanged, and wrong,
// truncated, newer or mismatched files fail with one clear message.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include "learners/arff.h"
#include "learners/evaluation.h"
#include "learners/model_file.h"
#include "test_data.h"

using namespace autoexp::learners;
using autoexp::learners::testing::read_text;
using autoexp::learners::testing::testdata;

namespace {

std::filesystem::path scratch(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / "autoexp-learners-tests";
  std::filesystem::create_directories(dir);
  return dir / name;
}

void write(const std::filesystem::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
}

}  // namespace

TEST_CASE("J48 and REPTree models round-trip through files", "[model]") {
  for (const std::string name : {"soybean", "labor", "weather.numeric", "cpu"}) {
    SECTION(name) {
      const Dataset data = read_arff_file((testdata() / "arff" / (name + ".arff")).string());
      const auto path = scratch(name + ".json");
      if (data.class_attribute().is_nominal()) {
        const J48 tree = J48::train(data);
        save_model(path.string(), tree);
        const J48 back = load_j48(path.string());
        CHECK(back.to_string() == tree.to_string());
        CHECK(weka_predictions(back, data) == weka_predictions(tree, data));
        CHECK(back.header() == data.header());
      }
      const RepTree rep = RepTree::train(data);
      save_model(path.string(), rep);
      const RepTree back = load_reptree(path.string());
      CHECK(back.to_string() == rep.to_string());
      CHECK(weka_predictions(back, data) == weka_predictions(rep, data));
    }
  }
}

TEST_CASE("model files are versioned, readable JSON", "[model]") {
  const Dataset data = read_arff_file((testdata() / "arff" / "weather.nominal.arff").string());
  const auto path = scratch("weather.json");
  save_model(path.string(), J48::train(data));
  const auto doc = nlohmann::json::parse(read_text(path));
  CHECK(doc["format"] == "autoexp-model");
  CHECK(doc["version"] == 1);
  CHECK(doc["kind"] == "j48");
  CHECK(doc["model"]["tree"]["attribute"] == "outlook");
  CHECK(read_text(path).find('\n') != std::string::npos);  // pretty-printed
}

TEST_CASE("bad model files give clear errors", "[model]") {
  const Dataset data = read_arff_file((testdata() / "arff" / "iris.arff").string());
  const auto good = scratch("iris.json");
  save_model(good.string(), J48::train(data));
  const std::string text = read_text(good);
  const auto bad = scratch("bad.json");

  write(bad, text.substr(0, text.size() / 2));
  CHECK_THROWS_WITH(load_model(bad.string()),
                    Catch::Contains("truncated file") && Catch::Contains("bad.json"));
  write(bad, "");
  CHECK_THROWS_WITH(load_model(bad.string()), Catch::Contains("empty"));
  write(bad, "{\"hello\": 1}");
  CHECK_THROWS_WITH(load_model(bad.string()), Catch::Contains("not an autoexp model file"));
  write(bad, "{\n  \"format\": \"autoexp-model\",\n  oops\n}");
  CHECK_THROWS_WITH(load_model(bad.string()), Catch::Contains("line 3"));

  auto doc = nlohmann::json::parse(text);
  doc["version"] = 7;
  write(bad, doc.dump());
  CHECK_THROWS_WITH(load_model(bad.string()), Catch::Contains("version 7 is not supported"));

  doc = nlohmann::json::parse(text);
  doc["model"]["tree"]["children"][0].erase("distribution");
  write(bad, doc.dump());
  CHECK_THROWS_WITH(load_model(bad.string()),
                    Catch::Contains("model.tree.children[0].distribution"));

  doc = nlohmann::json::parse(text);
  doc["model"]["tree"]["attribute"] = "no-such-attribute";
  write(bad, doc.dump());
  CHECK_THROWS_WITH(load_model(bad.string()), Catch::Contains("no-such-attribute"));

  CHECK_THROWS_WITH(load_reptree(good.string()), Catch::Contains("holds a j48 model"));
  CHECK_THROWS_WITH(load_model(scratch("missing.json").string()), Catch::Contains("cannot open"));
}

TEST_CASE("saving replaces a model file atomically", "[model]") {
  const Dataset data = read_arff_file((testdata() / "arff" / "iris.arff").string());
  const auto path = scratch("atomic.json");
  save_model(path.string(), J48::train(data));
  save_model(path.string(), RepTree::train(data));
  CHECK(std::holds_alternative<RepTree>(load_model(path.string())));
  CHECK_FALSE(std::filesystem::exists(path.string() + ".tmp"));
  CHECK_THROWS_AS(save_model((scratch("no-such-dir") / "x" / "m.json").string(), J48::train(data)),
                  ModelFileError);
}
