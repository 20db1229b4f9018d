// Tests of Prototypical Experiences (learners/prototypical_experience.h) on the thesis's real
// memory (cram_log.owl, imported by the recorder): the node structure, invocation counts,
// outcomes and optional nodes of the original tool's output (deduced_experiences.json, built
// from the same file), 2^optional reconstructed paths ranked by OSPT/LPFO, and Equation
// 5.10's intervals computed in floating point (non-zero where durations vary).
#include <catch2/catch.hpp>

#include <cctype>
#include <fstream>
#include <functional>

#include "learners/prototypical_experience.h"
#include "recorder/internal/sqlite.h"
#include "recorder/owl_import.h"
#include "tests/learners/experience/experience_archives.h"

using namespace autoexp::learners;

namespace {

// "ObjectNotFound" → "OBJECT-NOT-FOUND", "Success" → "SUCCESS" (the original tool's names).
std::string lisp_name(const std::string& s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (i > 0 && std::isupper(static_cast<unsigned char>(s[i]))) out += '-';
    out += static_cast<char>(std::toupper(static_cast<unsigned char>(s[i])));
  }
  return out;
}

struct Expected {
  std::string name;
  std::int64_t instances = 0;
  nlohmann::json outcomes;
  bool optional = false;
  int parent = -1;  // the node whose child chain holds it
};

// Every node of the original's reconstructed paths, by node number.
std::map<int, Expected> original_nodes() {
  std::ifstream in("testdata/experience/deduced_experiences.json");
  REQUIRE(in);
  const nlohmann::json paths = nlohmann::json::parse(in);
  std::map<int, Expected> out;
  std::function<void(const nlohmann::json&, int)> walk = [&](const nlohmann::json& n, int parent) {
    Expected e{n.at("name"), n.at("instances"), n.at("outcomes"), n.at("optional") == "true",
               parent};
    out[n.at("node").get<int>()] = e;
    if (n.contains("child")) walk(n.at("child"), n.at("node").get<int>());
    if (n.contains("next-action")) walk(n.at("next-action"), parent);
  };
  for (const auto& p : paths) walk(p, -1);
  return out;
}

const PrototypicalExperience& cram_pe() {
  static const PrototypicalExperience pe = [] {
    test::ScratchDir dir;
    const std::string archive = (dir / "owl.db").string();
    {
      auto db = autoexp::recorder::internal::open_database(
          archive, autoexp::recorder::internal::OpenMode::kCreate);
      autoexp::recorder::import_owl(db.get(), "testdata/experience/cram_log.owl");
    }
    return PrototypicalExperience::build(load_experience(archive, {}));
  }();
  return pe;
}

}  // namespace

TEST_CASE("the PE of cram_log.owl has the original tool's nodes, counts and outcomes") {
  const PrototypicalExperience& pe = cram_pe();
  const auto expected = original_nodes();
  REQUIRE(expected.size() == 20);  // nodes 2..21
  for (const auto& [id, e] : expected) {
    INFO("node " << id << " " << e.name);
    const PeNode* n = pe.node(id);
    REQUIRE(n != nullptr);
    CHECK(n->task_type == e.name);
    CHECK(n->instances == e.instances);
    CHECK(static_cast<std::int64_t>(n->invocations.size()) == e.instances);
    nlohmann::json outcomes = nlohmann::json::object();
    for (const auto& [o, c] : n->outcomes) outcomes[lisp_name(o)] = c;
    CHECK(outcomes == e.outcomes);
    CHECK(n->optional == e.optional);
    if (e.parent >= 0) {
      const PeNode* parent = pe.node(e.parent);
      REQUIRE(parent != nullptr);
      CHECK(std::any_of(parent->children.begin(), parent->children.end(),
                        [&](const auto& c) { return c.get() == n; }));
    }
  }
  // Above node 2: the top-level FETCH-AND-PLACE and its failure handler.
  CHECK(pe.node(0)->task_type == "FETCH-AND-PLACE");
  CHECK(pe.node(1)->task_type == "WITH-FAILURE-HANDLING");
  CHECK(pe.node(2)->task_type == "REPLACEABLE-FUNCTION-FETCH-AND-PLACE");
  CHECK(pe.optional_count() == 6);
  // Invocations carry the plan parameters.
  CHECK(pe.node(2)->invocations[0].count("OBJECT") == 1);
}

TEST_CASE("PE duration intervals follow Equation 5.10 and are not zero-width") {
  const PrototypicalExperience& pe = cram_pe();
  for (int id = 0; pe.node(id); ++id) {
    const PeNode& n = *pe.node(id);
    INFO(n.task_type << " node " << id);
    if (n.durations.size() < 2) continue;
    CHECK(n.duration_ci.second - n.duration_ci.first > 1e-6);
    double mean = 0;
    for (double d : n.durations) mean += d / static_cast<double>(n.durations.size());
    CHECK((n.duration_ci.first + n.duration_ci.second) / 2 == Approx(mean));
  }
  // The formula on numbers: mean 2, S² = 1, n = 4 → σ = 0.5; with N = 8: σ = 0.5·√0.5.
  const std::vector<double> x = {1, 2, 3, 2};
  const double s2 = 2.0 / 3.0;
  const auto ci = confidence_interval(x);
  CHECK(ci.first == Approx(2 - 1.96 * std::sqrt(s2 / 4)));
  CHECK(ci.second == Approx(2 + 1.96 * std::sqrt(s2 / 4)));
  const auto finite = confidence_interval(x, 1.96, 8.0);
  CHECK(finite.second - 2 == Approx(1.96 * std::sqrt(s2 / 4 * 0.5)));
  CHECK(confidence_interval(x, 1.96, 4.0).first == Approx(2));  // all of the population seen
}

TEST_CASE("the PE reconstructs 2^optional paths, ranked by OSPT then LPFO") {
  const PrototypicalExperience& pe = cram_pe();
  const auto& paths = pe.paths();
  REQUIRE(paths.size() == 64);
  for (std::size_t i = 1; i < paths.size(); ++i) CHECK(paths[i - 1].ospt <= paths[i].ospt);
  // The fastest strategy leaves out every optional step, e.g. it leaves containers open
  // (CLOSE-LOCATION after placing, node 21) — a strategy no source memory ran.
  const PePath& best = paths.front();
  CHECK(best.skipped.size() == 6);
  CHECK(std::find(best.steps.begin(), best.steps.end(), 21) == best.steps.end());
  CHECK_FALSE(best.seen);
  CHECK(std::any_of(paths.begin(), paths.end(), [](const PePath& p) { return p.seen; }));
  for (const auto& p : paths) {
    CHECK(p.pspt >= p.ospt);
    CHECK(p.lpfo >= 0.5);  // PERCEIVE (node 12) failed half of its first tries in every path
  }
  const auto json = pe.to_json(5);
  CHECK(json.at("paths").size() == 5);
  CHECK(json.at("path_count") == 64);
}

namespace {
/// Task types from the root down to the node with `id` in a PE's JSON form ({} when absent).
bool chain_to(const nlohmann::json& node, int id, std::vector<std::string>& chain) {
  for (const auto& c : node.at("children")) {
    chain.push_back(c.at("task").get<std::string>());
    if (c.at("node") == id || chain_to(c, id, chain)) return true;
    chain.pop_back();
  }
  return false;
}
}  // namespace

TEST_CASE("a PE strategy: leaving out an optional step ranks better when it saves time") {
  const nlohmann::json json = cram_pe().to_json();
  // CLOSE-LOCATION after placing (node 21) is optional and takes time: leaving the
  // container open ranks better (the thesis's example of a PE strategy).
  std::vector<std::string> close;
  REQUIRE(chain_to(json.at("root"), 21, close));
  CHECK(cram_pe().node(21)->optional);
  CHECK(skipping_ranks_better(json, close) == std::optional<bool>(true));
  // A step the robot never went on without has no strategy; nor has an unknown chain.
  std::vector<std::string> first{json.at("root").at("children").at(0).at("task")};
  CHECK_FALSE(cram_pe().node(json.at("root").at("children").at(0).at("node"))->optional);
  CHECK(skipping_ranks_better(json, first) == std::nullopt);
  CHECK(skipping_ranks_better(json, {"NO-SUCH-TASK"}) == std::nullopt);
  CHECK(skipping_ranks_better(json, {}) == std::nullopt);
}

TEST_CASE("a PE strategy: an optional step that costs nothing is kept") {
  // Parent P: a leaf A (2..3 s) and an optional leaf N that never failed and took no time.
  auto leaf = [](int id, const std::string& task, double lo, double hi, bool optional,
                 std::int64_t failures) {
    return nlohmann::json{{"node", id},
                          {"task", task},
                          {"instances", 4},
                          {"outcomes", {{"Success", 4 - failures}}},
                          {"duration-confidence", {lo, hi}},
                          {"optional", optional},
                          {"children", nlohmann::json::array()}};
  };
  nlohmann::json parent = leaf(0, "P", 0, 0, false, 0);
  parent["children"] =
      nlohmann::json::array({leaf(1, "A", 2, 3, false, 0), leaf(2, "N", 0, 0, true, 0)});
  nlohmann::json root = leaf(-1, "", 0, 0, false, 0);
  root["children"] = nlohmann::json::array({parent});
  nlohmann::json pe = {{"root", root}};
  CHECK(skipping_ranks_better(pe, {"P", "N"}) == std::optional<bool>(false));
  // Taking time, or failing, it ranks worse than leaving it out.
  pe["root"]["children"][0]["children"][1] = leaf(2, "N", 0.5, 1, true, 0);
  CHECK(skipping_ranks_better(pe, {"P", "N"}) == std::optional<bool>(true));
  pe["root"]["children"][0]["children"][1] = leaf(2, "N", 0, 0, true, 1);
  CHECK(skipping_ranks_better(pe, {"P", "N"}) == std::optional<bool>(true));
}
