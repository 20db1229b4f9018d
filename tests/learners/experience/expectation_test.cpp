// Tests of the expectation models on the thesis's fetch example (Algorithm 5.1 plans, Table
// 5.2 data, Algorithm 5.4 rules): the generalized task tree (Algorithm 5.3), prediction over
// a subtree (Algorithm 5.6) with tracking and virtual branches (Figure 5.6), inverted trees
// (Algorithm 5.7) and choose with tolerances (Algorithm 5.5).
#include <catch2/catch.hpp>

#include "learners/choose.h"
#include "learners/expectation_model.h"
#include "learners/expectation_training.h"
#include "learners/experience_source.h"
#include "learners/generalized_task_tree.h"
#include "learners/inverted_tree.h"
#include "learners/model_version.h"
#include "tests/learners/experience/experience_archives.h"

using namespace autoexp::learners;

namespace {

// One model over 300 fetches, built once for all test cases.
const ExpectationModel& fetch_model() {
  static const ExpectationModel model = [] {
    test::ScratchDir dir;
    test::write_fetch_archive(dir / "fetch.db", 300, 11);
    const ExperienceSet set = load_experience((dir / "fetch.db").string(), {});
    GeneralizedTaskTree tree = GeneralizedTaskTree::build(set);
    auto models = train_expectation_models(tree);
    return ExpectationModel(std::move(tree), std::move(models));
  }();
  return model;
}

ParameterValues at(double x, double y, double dist) {
  return {{"x", x}, {"y", y}, {"obj-dist", dist}};
}

}  // namespace

TEST_CASE("the generalized task tree merges every fetch under Toplevel") {
  const auto& tree = fetch_model().tree();
  CHECK(tree.root().instances == 300);
  const GttNode* fetch = tree.root().child("Fetch");
  REQUIRE(fetch != nullptr);
  CHECK(fetch->instances == 300);
  REQUIRE(fetch->child("Search") != nullptr);
  REQUIRE(fetch->child("Approach") != nullptr);
  const GttNode* grasp = fetch->child("Grasp");
  REQUIRE(grasp != nullptr);
  // Grasps ran only when search and approach succeeded, but no fetch succeeded without one:
  // not optional. Children run in the order Search, Approach, Grasp.
  CHECK(grasp->instances < 150);
  CHECK(grasp->presence == Approx(1.0));
  const auto order = fetch->ordered_children();
  REQUIRE(order.size() == 3);
  CHECK(order[0]->task_type == "Search");
  CHECK(order[1]->task_type == "Approach");
  CHECK(order[2]->task_type == "Grasp");
  // Grasp individuals carry the inherited x, y and their own obj-dist.
  CHECK(grasp->columns == std::vector<std::string>{"obj-dist", "x", "y"});
  CHECK(grasp->outcomes.count("ManipulationFailure") == 1);
  CHECK(fetch->escalation.at("ObjectNotFound") == Approx(1.0));
}

TEST_CASE("Algorithm 5.6 predicts the failures of Algorithm 5.4 over the fetch subtree") {
  const ExpectationModel& m = fetch_model();
  const GttNode& fetch = *m.tree().root().child("Fetch");
  const auto good = m.predict(fetch, at(3, 3, 2));
  REQUIRE(good.known);
  CHECK(good.success() > 0.8);
  CHECK(m.predict(fetch, at(3, 3, 4.5)).most_likely() == "ManipulationFailure");
  CHECK(m.predict(fetch, at(9, 3, 2)).most_likely() == "ObjectNotFound");
  CHECK(m.predict(fetch, at(3, 6, 2)).most_likely() == "LocationNotReached");
  // Probabilities of a prediction sum to one.
  double sum = 0;
  for (const auto& [o, p] : m.predict(fetch, at(3, 6, 4.5)).probabilities) sum += p;
  CHECK(sum == Approx(1.0));
  // The grasp node alone knows nothing of x > 7 (it never saw it) but of obj-dist.
  const GttNode& grasp = *fetch.child("Grasp");
  CHECK(m.predict(grasp, at(3, 3, 4.5)).probability("ManipulationFailure") > 0.8);
  CHECK(m.predict(grasp, at(3, 3, 1)).success() > 0.8);
  // Durations: about 1.5 s per step.
  const auto d = m.expected_duration(grasp, at(3, 3, 1));
  REQUIRE(d.has_value());
  CHECK(*d > 1.0);
  CHECK(*d < 2.0);
}

TEST_CASE("the tracker follows execution and opens virtual branches for unknown tasks") {
  ExpectationTracker t(fetch_model());
  CHECK(t.node() == &fetch_model().tree().root());
  t.enter("Fetch");
  CHECK(t.predict_subtask("Grasp", at(3, 3, 4.5)).most_likely() == "ManipulationFailure");
  CHECK_FALSE(t.predict_subtask("Dance", at(3, 3, 1)).known);
  t.enter("Wiggle");
  CHECK_FALSE(t.known());
  t.enter("Search");  // known type, but inside the virtual branch
  CHECK_FALSE(t.known());
  CHECK_FALSE(t.predict(at(9, 9, 1)).known);
  CHECK(t.virtual_branch() == std::vector<std::string>{"Wiggle", "Search"});
  t.leave();
  t.leave();
  REQUIRE(t.known());
  CHECK(t.path() == std::vector<std::string>{"Fetch"});
  t.enter("Search");
  CHECK(t.predict(at(9, 3, 1)).most_likely() == "ObjectNotFound");
  t.leave();
  t.leave();
  CHECK_THROWS_AS(t.leave(), std::logic_error);
}

TEST_CASE("the inverted grasp tree gives the obj-dist ranges of Algorithm 5.7") {
  const auto inverted = InvertedTree::of(fetch_model(), "Grasp");
  REQUIRE(inverted.has_value());
  const auto success = inverted->rules_for("Success");
  REQUIRE_FALSE(success.empty());
  const auto failure = inverted->rules_for("ManipulationFailure");
  REQUIRE_FALSE(failure.empty());
  for (const auto* r : failure) {
    const RangeCondition* c = r->condition("obj-dist");
    REQUIRE(c != nullptr);
    CHECK(c->lower > 2.7);
    CHECK(c->lower < 3.3);
  }
  CHECK_THAT(inverted->to_text(), Catch::Contains("obj-dist"));
  // Drawing for success stays at obj-dist <= about 3 and within the observed range.
  autoexp::Rng rng(5);
  for (int i = 0; i < 100; ++i) {
    const auto v = inverted->draw(rng, "Success", {{"x", 3.0}, {"y", 3.0}}, {"obj-dist"});
    REQUIRE(v.has_value());
    const double d = std::get<double>(v->at("obj-dist"));
    CHECK(d >= 0);
    CHECK(d < 3.3);
  }
  CHECK_FALSE(inverted->draw(rng, "NoSuchOutcome", {}, {"obj-dist"}).has_value());
}

TEST_CASE("choose rejects parametrizations predicted to fail beyond tolerance") {
  const ExpectationModel& m = fetch_model();
  const GttNode& grasp = *m.tree().root().child("Fetch")->child("Grasp");
  autoexp::Rng rng(9);
  ChooseRequest request;
  request.context = {{"x", 3.0}, {"y", 3.0}};
  request.tolerances = {{"ManipulationFailure", 0.2}};
  request.attempts = 20;

  // Hopeless: the only option is far away.
  request.generators = {any_of("obj-dist", {4.5})};
  const auto hopeless = choose(node_predictor(m, grasp), request, rng);
  CHECK_FALSE(hopeless.satisfied);
  CHECK(hopeless.chosen.empty());
  REQUIRE(hopeless.attempts.size() == 20);
  for (const auto& a : hopeless.attempts) CHECK(a.violated == "ManipulationFailure");

  // Uniform over 0..5: accepts only a distance the model expects to succeed.
  request.generators = {uniform_in("obj-dist", 0, 5)};
  for (int i = 0; i < 10; ++i) {
    const auto r = choose(node_predictor(m, grasp), request, rng);
    REQUIRE(r.satisfied);
    CHECK(std::get<double>(r.chosen.at("obj-dist")) < 3.3);
    for (std::size_t k = 0; k + 1 < r.attempts.size(); ++k) CHECK_FALSE(r.attempts[k].accepted);
  }

  // From the inverted tree: accepted at the first attempt.
  request.generators = {from_inverted_tree(*InvertedTree::of(m, "Grasp"), {"obj-dist"})};
  const auto direct = choose(node_predictor(m, grasp), request, rng);
  CHECK(direct.satisfied);
  CHECK(direct.attempts.size() == 1);

  // A tolerance of 1 accepts anything.
  request.generators = {any_of("obj-dist", {4.5})};
  request.tolerances = {{"ManipulationFailure", 1.0}};
  CHECK(choose(node_predictor(m, grasp), request, rng).satisfied);
}

TEST_CASE("a stored expectation model predicts as the one it was built from") {
  const ExpectationModel& m = fetch_model();
  test::ScratchDir dir;
  {
    ModelDirectoryWriter out(dir / "v");
    write_expectation_models(out, m.tree(), m.models());
    out.finish({});
  }
  const ExpectationModel loaded = ExpectationModel::load(ModelDirectory::open(dir / "v"));
  // 300 fetches, at most 200 individuals kept per node: the same ones predict() uses.
  CHECK(loaded.tree().root().child("Fetch")->individuals.size() == 200);
  CHECK(loaded.tree().root().child("Fetch")->instances == 300);
  for (const auto& p : {at(3, 3, 2), at(3, 3, 4.5), at(9, 3, 2), at(3, 6, 2)}) {
    const auto a = m.predict(*m.tree().root().child("Fetch"), p);
    const auto b = loaded.predict(*loaded.tree().root().child("Fetch"), p);
    REQUIRE(a.probabilities.size() == b.probabilities.size());
    for (const auto& [o, q] : a.probabilities) CHECK(b.probability(o) == Approx(q));
  }
}
