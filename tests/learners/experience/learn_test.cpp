// Tests of `autoexp learn` (learners/learn.h): a model version from a real recorder archive,
// byte-identical when learned twice, with residence priors, costmaps, failure strategies and
// expectation models that load again, and clear errors for bad input.
#include <catch2/catch.hpp>

#include <fstream>
#include <sstream>

#include "learners/expectation_model.h"
#include "learners/learn.h"
#include "learners/model_file.h"
#include "learners/model_version.h"
#include "tests/learners/experience/experience_archives.h"

namespace fs = std::filesystem;
using namespace autoexp::learners;

namespace {

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

TEST_CASE("learn builds a complete, deterministic model version from an archive") {
  test::ScratchDir dir;
  test::write_tablesetting_archive(dir / "archive.db", 40, 7);
  LearnOptions o;
  o.archive = (dir / "archive.db").string();
  o.out = (dir / "a").string();
  const auto manifest = learn_models(o);
  o.out = (dir / "b").string();
  learn_models(o);

  // Same archive → byte-identical files, the manifest included.
  std::size_t files = 0;
  for (const auto& entry : fs::recursive_directory_iterator(dir / "a")) {
    if (!entry.is_regular_file()) continue;
    const fs::path rel = fs::relative(entry.path(), dir / "a");
    INFO(rel.string());
    REQUIRE(fs::exists(dir / "b" / rel));
    CHECK(slurp(entry.path()) == slurp(dir / "b" / rel));
    ++files;
  }
  CHECK(files == manifest.at("files").size() + 1);

  // Counts and cross-validated accuracies.
  const auto& c = manifest.at("counts");
  CHECK(c.at("episodes") == 40);
  CHECK(c.at("costmaps").get<int>() >= 2);
  CHECK(manifest.at("source_episodes").size() == 40);
  const auto& pick = manifest.at("expectation").at("PickingUpAnObject");
  CHECK(pick.at("cv_folds") == 10);
  CHECK(pick.at("outcome_accuracy").is_number());

  const ModelDirectory version = ModelDirectory::open(dir / "a");
  CHECK(version.name() == "a");

  // Residence priors: cups are found in the cupboard most often, plates in the drawer.
  const auto priors = ResidencePriors::from_json(version.json("residence_priors.json"));
  const auto cup = priors.lookup("cup", {});
  REQUIRE(cup.size() == 3);
  CHECK(cup[0].location == "cupboard");
  CHECK(cup[0].found > cup[0].searches / 2);
  CHECK(priors.lookup("plate", {})[0].location == "drawer");
  CHECK(priors.lookup("plate", {{"meal", "lunch"}})[0].location == "drawer");
  CHECK(priors.lookup("spoon", {}).empty());

  // Costmaps: the successful base poses lie in the ring 0.5..0.8 m in front of the place.
  const auto index = version.json("costmaps/index.json");
  bool found = false;
  for (const auto& e : index.at("costmaps")) {
    if (e.at("key") != "cup@cupboard") continue;
    found = true;
    const Mmvg m = std::get<Mmvg>(version.model(e.at("model").get<std::string>()));
    const std::vector<double> good = {0.65, 0.0, 0.0}, bad = {1.0, 3.0, 0.0};
    CHECK(m.density(good) > 10 * m.density(bad));
    autoexp::Rng rng(3);
    for (int i = 0; i < 20; ++i) {
      const auto s = m.sample(rng);
      CHECK(s[0] > 0.3);
      CHECK(s[0] < 1.0);
    }
  }
  CHECK(found);

  // Learned failure handling: retrying from another base pose recovered some grasps.
  const auto strategies = version.json("failure_strategies.json").at("strategies");
  REQUIRE(strategies.size() == 1);
  CHECK(strategies[0].at("task") == "FetchingAnObject");
  CHECK(strategies[0].at("failure") == "ManipulationPoseUnreachable");
  CHECK(strategies[0].at("strategies")[0].at("strategy") == "next-base-pose");
  CHECK(strategies[0].at("strategies")[0].at("recoveries").get<int>() > 0);

  // The expectation models load again and know the grasp's task.
  const ExpectationModel model = ExpectationModel::load(version);
  REQUIRE(model.model("PickingUpAnObject") != nullptr);
  CHECK(model.model("PickingUpAnObject")->outcome.has_value());
  CHECK(fs::exists(dir / "a" / "expectation" / "PickingUpAnObject.outcome.txt"));
}

TEST_CASE("learn reports bad input and leaves no manifest") {
  test::ScratchDir dir;
  LearnOptions o;
  o.archive = (dir / "missing.db").string();
  o.out = (dir / "out").string();
  CHECK_THROWS_WITH(learn_models(o), Catch::Contains("missing.db"));
  CHECK_FALSE(fs::exists(dir / "out" / "manifest.json"));

  test::write_fetch_archive(dir / "fetch.db", 5, 1);
  o.archive = (dir / "fetch.db").string();
  o.selection.until_episode = 3;
  CHECK_THROWS_WITH(learn_models(o), Catch::Contains("--until-episode needs --campaign"));
  o.selection.until_episode.reset();
  o.selection.campaign = 1;
  CHECK_THROWS_WITH(learn_models(o), Catch::Contains("no supervisor tables"));
  CHECK_FALSE(fs::exists(dir / "out" / "manifest.json"));
}

TEST_CASE("a model version detects edited and truncated files") {
  test::ScratchDir dir;
  test::write_tablesetting_archive(dir / "archive.db", 12, 2);
  LearnOptions o;
  o.archive = (dir / "archive.db").string();
  o.out = (dir / "v").string();
  learn_models(o);
  {
    std::ofstream f(dir / "v" / "residence_priors.json", std::ios::binary | std::ios::in);
    f.seekp(3);
    f << "X";
  }
  const ModelDirectory v = ModelDirectory::open(dir / "v");
  CHECK_THROWS_WITH(v.json("residence_priors.json"), Catch::Contains("SHA-256"));
  fs::resize_file(dir / "v" / "costmaps" / "index.json", 10);
  CHECK_THROWS_WITH(ModelDirectory::open(dir / "v"), Catch::Contains("truncated"));
}
