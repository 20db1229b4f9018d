// Tests of the exporters on recorded memories: determinism, hostile strings through OWL,
// DOT rendered by the real Graphviz, the JSON parts and ARFF.
#include <catch2/catch.hpp>

#include <sys/wait.h>

#include <cstdio>
#include <fstream>
#include <pugixml.hpp>

#include "recorder/episode_data.h"
#include "recorder/export.h"
#include "recorder/ingest.h"
#include "recorder/owl_import.h"
#include "recorder/query.h"
#include "recorder/recorder.h"
#include "test_util.h"

using namespace autoexp::recorder;
using autoexp::recorder::test::ManualClock;
using autoexp::recorder::test::ScratchDir;

namespace {

// Bytes XML, JSON and terminals all dislike.
const std::string kHostile = std::string("a<b&c>\"d'e\nf\r\tg ]]> \xff\xfe end") + '\x01';

// A scripted plan with every kind of record; identical calls and clock each time.
void record_script(const std::filesystem::path& file, const std::string& s) {
  ManualClock clock;
  RecorderOptions options;
  options.episode_db = file;
  options.clock = clock.function();
  options.metadata = {{"seed", "7"}, {"key " + s, "value " + s}};
  Recorder rec(std::move(options));
  auto top = rec.begin_context("SET-TABLE " + s);
  top.argument("meal " + s, "breakfast " + s);
  top.rtp("guests", 2);
  for (int i = 0; i < 3; ++i) {
    clock.now += 0.25;
    auto nav = top.child("NAVIGATE", "BaseMovement");
    nav.rtp("x", 0.5 * i).rtp("arm", i % 2 ? "left" : "right").rtp("fast", i == 1);
    nav.rtp("goal", Pose{"map " + s, 1.0 * i, 2, 0, 0, 0, 0, 1});
    nav.annotate(ParameterKind::kAnnotation, "taskContext", "a note named like a property");
    nav.annotate(ParameterKind::kAnnotation, "rtp-like " + s, s);
    rec.record_transform("base_link", Pose{"map", 0.1 * i, 0, 0, 0, 0, 0, 1});
    clock.now += 0.5;
    if (i == 1) {
      const auto f = nav.fail("LocationNotReached " + s, "message " + s);
      top.catch_failure(f);
    }
  }
  {
    auto perceive = rec.begin_context("PERCEIVE");
    const auto d1 = perceive.add_designator({{"type", "cup " + s}, {"at", {{"on", "table"}}}},
                                            "perceptionRequest " + s);
    clock.now += 1;
    const auto d2 =
        perceive.add_designator({{"type", "cup"}}, "perceptionResult", "CRAMObjectDesignator");
    rec.equate_designators(d1, d2);
    perceive.add_object("cup " + s, "Cup " + s, "objectActedOn " + s, {{"colour", s}});
    perceive.add_image("images/" + s + ".png", "camera " + s);
    perceive.result("found", true);
  }
  rec.set_outcome("success " + s);
}

EpisodeData load_last(const std::filesystem::path& file) {
  auto db = internal::open_database(file, internal::OpenMode::kReadOnly);
  const auto episodes = list_episodes(db.get());
  return load_episode(db.get(), episodes.back().id);
}

// Runs a shell-free child process; returns its exit status.
int run(const std::vector<std::string>& argv) {
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::execvp(args[0], args.data());
    ::_exit(127);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128;
}

}  // namespace

TEST_CASE("recorder export: the same calls with the same clock give byte-identical exports",
          "[recorder][export]") {
  ScratchDir dir;
  record_script(dir / "one.db", "x");
  record_script(dir / "two.db", "x");
  const auto a = load_last(dir / "one.db");
  const auto b = load_last(dir / "two.db");
  CHECK(export_owl(a) == export_owl(b));
  CHECK(export_dot(a) == export_dot(b));
  CHECK(export_tf_json(a) == export_tf_json(b));
  CHECK(export_designators_json(a) == export_designators_json(b));

  // The OWL of a memory does not depend on where it is stored.
  auto archive = internal::open_database(dir / "archive.db", internal::OpenMode::kCreate);
  ensure_schema(archive.get());
  const auto ingested = ingest_episode(archive.get(), dir / "one.db", "campaign 9 episode 9");
  CHECK(export_owl(load_episode(archive.get(), ingested.em_episode_id)) == export_owl(a));

  // A different recording gives a different document.
  record_script(dir / "three.db", "y");
  CHECK(export_owl(load_last(dir / "three.db")) != export_owl(a));
}

TEST_CASE("recorder export: hostile strings survive OWL export and import as valid XML",
          "[recorder][export][owl]") {
  ScratchDir dir;
  record_script(dir / "episode.db", kHostile);
  const EpisodeData original = load_last(dir / "episode.db");
  const std::string owl = export_owl(original);

  // Well-formed XML by libxml2's reading, not only ours.
  {
    std::ofstream(dir / "hostile.owl", std::ios::binary) << owl;
    CHECK(run({"xmllint", "--noout", (dir / "hostile.owl").string()}) == 0);
  }
  pugi::xml_document doc;
  CHECK(doc.load_string(owl.c_str()));

  const auto imported = parse_owl(owl, "hostile.owl");
  REQUIRE(imported.size() == 1);
  const EpisodeData& back = imported.front();
  REQUIRE(back.contexts.size() == original.contexts.size());
  for (std::size_t i = 0; i < back.contexts.size(); ++i) {
    CHECK(back.contexts[i].task_type == original.contexts[i].task_type);
    CHECK(back.contexts[i].failure_class == original.contexts[i].failure_class);
    CHECK(back.contexts[i].success == original.contexts[i].success);
    CHECK(back.contexts[i].start_sim == original.contexts[i].start_sim);
    CHECK(back.contexts[i].end_sim == original.contexts[i].end_sim);
    CHECK(back.contexts[i].owl_class == original.contexts[i].owl_class);
  }
  CHECK(back.contexts[0].task_type == "SET-TABLE " + kHostile);
  REQUIRE(back.parameters.size() == original.parameters.size());
  for (std::size_t i = 0; i < back.parameters.size(); ++i) {
    CHECK(back.parameters[i].kind == original.parameters[i].kind);
    CHECK(back.parameters[i].name == original.parameters[i].name);
    CHECK(back.parameters[i].value == original.parameters[i].value);
    CHECK(back.parameters[i].context_id == original.parameters[i].context_id);
  }
  REQUIRE(back.failures.size() == 1);
  CHECK(back.failures[0].failure_class == "LocationNotReached " + kHostile);
  CHECK(back.failures[0].message == "message " + kHostile);
  REQUIRE(back.failure_handling.size() == 1);
  CHECK(back.failure_handling[0].context_id == 1);
  CHECK(back.metadata == original.metadata);
  CHECK(back.outcome == "success " + kHostile);
  REQUIRE(back.objects.size() == 1);
  CHECK(back.objects[0].name == "cup " + kHostile);
  CHECK(back.objects[0].object_type == "Cup " + kHostile);
  CHECK(back.objects[0].purpose == "objectActedOn " + kHostile);
  CHECK(back.objects[0].properties == original.objects[0].properties);
  REQUIRE(back.images.size() == 1);
  CHECK(back.images[0].file == "images/" + kHostile + ".png");
  CHECK(back.images[0].camera == "camera " + kHostile);
  REQUIRE(back.designators.size() == 2);
  CHECK(back.designators[0].body == original.designators[0].body);
  CHECK(back.designators[1].owl_class == "CRAMObjectDesignator");
  REQUIRE(back.designator_uses.size() == 2);
  CHECK(back.designator_uses[0].purpose == "perceptionRequest " + kHostile);
  REQUIRE(back.designator_links.size() == 1);

  // And the document is a fixed point.
  CHECK(export_owl(back) == owl);
}

TEST_CASE("recorder export: DOT renders with Graphviz", "[recorder][export]") {
  ScratchDir dir;
  record_script(dir / "episode.db", kHostile);
  const EpisodeData data = load_last(dir / "episode.db");
  const std::string dot = export_dot(data);
  CHECK_THAT(dot, Catch::Contains("fillcolor=\"#c8e6c9\""));  // a success
  CHECK_THAT(dot, Catch::Contains("fillcolor=\"#ffcdd2\""));  // a failure
  CHECK_THAT(dot, Catch::Contains("caught"));
  std::ofstream(dir / "episode.dot", std::ios::binary) << dot;
  REQUIRE(run({"dot", "-Tsvg", "-o", (dir / "episode.svg").string(),
               (dir / "episode.dot").string()}) == 0);
  pugi::xml_document svg;
  REQUIRE(svg.load_file((dir / "episode.svg").c_str()));
  CHECK(std::string(svg.document_element().name()) == "svg");
}

TEST_CASE("recorder export: tf.json and logged_designators.json", "[recorder][export]") {
  ScratchDir dir;
  record_script(dir / "episode.db", "x");
  const EpisodeData data = load_last(dir / "episode.db");
  const auto tf = nlohmann::json::parse(export_tf_json(data));
  REQUIRE(tf.size() == 3);  // 10 cm apart: every sample moved
  CHECK(tf[0]["header"]["frame_id"] == "map");
  CHECK(tf[0]["child_frame_id"] == "base_link");
  CHECK(tf[1]["transform"]["translation"]["x"] == 0.1);
  CHECK(tf[0]["transform"]["rotation"]["w"] == 1.0);
  CHECK(tf[1]["header"]["stamp"]["date"] == 1000.0);  // 1.0 s of simulated time

  const auto designators = nlohmann::json::parse(export_designators_json(data));
  REQUIRE(designators.size() == 2);
  CHECK(designators[0]["designator"]["at"]["on"] == "table");
  CHECK(designators[0]["uses"][0]["purpose"] == "perceptionRequest x");
  CHECK(designators[0]["uses"][0]["task"] == "PERCEIVE");
  CHECK(designators[0]["equated_to"][0] == designators[1]["_id"]);
}

TEST_CASE("recorder export: ARFF of task instances", "[recorder][export]") {
  ScratchDir dir;
  record_script(dir / "episode.db", "x");
  auto db = internal::open_database(dir / "episode.db", internal::OpenMode::kReadOnly);
  TaskQuery query;
  query.task_type = "NAVIGATE";
  query.kinds = {ParameterKind::kRtp, ParameterKind::kArgument};
  const auto instances = query_task_instances(db.get(), query);
  REQUIRE(instances.size() == 3);
  const std::string arff = export_arff(instances, "autoexp-NAVIGATE");
  CHECK_THAT(arff, Catch::Contains("@relation autoexp-NAVIGATE"));
  CHECK_THAT(arff, Catch::Contains("@attribute x numeric"));
  CHECK_THAT(arff, Catch::Contains("@attribute arm {left,right}"));
  CHECK_THAT(arff, Catch::Contains("@attribute fast {false,true}"));
  CHECK_THAT(arff, Catch::Contains("@attribute goal_qw numeric"));
  CHECK_THAT(arff, Catch::Contains("@attribute guests numeric"));            // inherited RTP
  CHECK_THAT(arff, Catch::Contains("@attribute 'meal x' {'breakfast x'}"));  // inherited argument
  CHECK_THAT(arff, Catch::Contains("@attribute outcome {'LocationNotReached x',Success}"));
  CHECK_THAT(arff,
             Catch::Contains("\n0,right,false,0,2,0,0,0,0,1,'map x','breakfast x',2,Success\n"));
  CHECK_THAT(arff, Catch::Contains("\n0.5,left,true,1,2,0,0,0,0,1,'map x','breakfast x',2,"
                                   "'LocationNotReached x'\n"));
}
