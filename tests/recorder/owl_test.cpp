// Tests of the OWL import and export: the real thesis memory cram_log.owl with exact counts,
// its re-export compared triple by triple with the original, the export/import fixed point,
// and clear errors for malformed files.
#include <catch2/catch.hpp>

#include <pugixml.hpp>

#include <algorithm>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "autoexp/build_info.h"
#include "recorder/episode_data.h"
#include "recorder/error.h"
#include "recorder/export.h"
#include "recorder/ingest.h"
#include "recorder/owl_import.h"
#include "test_util.h"

using namespace autoexp::recorder;
using autoexp::recorder::test::query_int;
using autoexp::recorder::test::ScratchDir;

namespace {

const std::filesystem::path kCramLog =
    std::filesystem::path(autoexp::kSourceDir) / "tests/recorder/testdata/cram_log.owl";

std::string read_file(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

const EpisodeData& cram_log() {
  static const EpisodeData data = [] {
    auto memories = read_owl(kCramLog);
    REQUIRE(memories.size() == 1);
    return memories.front();
  }();
  return data;
}

// The RDF statements of a document as written (subject, predicate, object-or-literal),
// read independently of the importer. Definitions count as statements too.
std::multiset<std::string> triples(const std::string& text) {
  pugi::xml_document doc;
  REQUIRE(doc.load_buffer(text.data(), text.size(),
                          pugi::parse_default | pugi::parse_ws_pcdata_single));
  std::multiset<std::string> out;
  for (const auto& node : doc.document_element().children()) {
    if (node.type() != pugi::node_element) continue;
    const std::string subject = node.attribute("rdf:about").value();
    if (std::string(node.name()) != "owl:NamedIndividual") {
      out.insert(std::string(node.name()) + " " + subject);
      continue;
    }
    for (const auto& p : node.children()) {
      if (p.type() != pugi::node_element) continue;
      std::string object =
          p.attribute("rdf:resource")
              ? std::string("<") + p.attribute("rdf:resource").value() + ">"
              : std::string("\"") + p.text().get() + "\"^^" + p.attribute("rdf:datatype").value();
      for (const auto& sub : p.children()) {
        if (sub.type() == pugi::node_element) object += " nested";
      }
      out.insert(subject + " " + p.name() + " " + object);
    }
  }
  return out;
}

std::map<std::string, int> count_by(const std::vector<ContextRecord>& contexts, bool by_class) {
  std::map<std::string, int> counts;
  for (const auto& c : contexts) ++counts[by_class ? c.owl_class : c.task_type];
  return counts;
}

}  // namespace

TEST_CASE("recorder owl: cram_log.owl imports with the exact counts of the thesis memory",
          "[recorder][owl]") {
  const EpisodeData& data = cram_log();
  CHECK(data.contexts.size() == 205);
  const auto classes = count_by(data.contexts, true);
  CHECK(classes.at("CRAMAction") == 146);
  CHECK(classes.at("WithFailureHandling") == 30);
  CHECK(classes.at("BaseMovement") == 29);
  CHECK(classes.size() == 3);

  const auto types = count_by(data.contexts, false);
  const std::map<std::string, int> expected = {
      {"FETCH-AND-PLACE", 10},
      {"REPLACEABLE-FUNCTION-CLOSE-LOCATION", 18},
      {"REPLACEABLE-FUNCTION-FETCH", 10},
      {"REPLACEABLE-FUNCTION-FETCH-AND-PLACE", 10},
      {"REPLACEABLE-FUNCTION-FIND-OBJECT", 10},
      {"REPLACEABLE-FUNCTION-GENERATE-CANDIDATE-OBJECT-LOCATION", 10},
      {"REPLACEABLE-FUNCTION-INSPECT-OBJECT-LOCATION", 10},
      {"REPLACEABLE-FUNCTION-NAVIGATE", 29},
      {"REPLACEABLE-FUNCTION-OPEN-LOCATION", 13},
      {"REPLACEABLE-FUNCTION-PERCEIVE", 16},
      {"REPLACEABLE-FUNCTION-PICK", 9},
      {"REPLACEABLE-FUNCTION-PLACE", 10},
      {"REPLACEABLE-FUNCTION-PUTDOWN", 10},
      {"REPLACEABLE-FUNCTION-REPEATABLE-FETCH", 10},
      {"WITH-FAILURE-HANDLING", 30}};
  CHECK(types == expected);
  for (const auto& c : data.contexts) {
    if (c.task_type == "REPLACEABLE-FUNCTION-NAVIGATE") CHECK(c.owl_class == "BaseMovement");
    if (c.task_type == "WITH-FAILURE-HANDLING") CHECK(c.owl_class == "WithFailureHandling");
  }

  // Ten top-level fetch-and-place runs, in order; every context ended.
  std::vector<const ContextRecord*> top;
  for (const auto& c : data.contexts) {
    if (c.parent_id == 0) top.push_back(&c);
  }
  REQUIRE(top.size() == 10);
  for (const auto* c : top) CHECK(c->task_type == "FETCH-AND-PLACE");
  CHECK(top.front()->start_sim == Approx(1442310939.273).epsilon(1e-12));
  CHECK(*top.front()->end_sim == Approx(1442311035.891).epsilon(1e-12));
  CHECK(data.complete);
  int failed = 0;
  for (const auto& c : data.contexts) failed += !*c.success;
  CHECK(failed == 7);

  // Parameters: every annotated one, with its kind.
  std::map<std::string, int> params;
  for (const auto& p : data.parameters) {
    ++params[std::string(to_string(p.kind)) + " " + p.name];
  }
  CHECK(params == std::map<std::string, int>{{"annotation CALLPATTERN", 165},
                                             {"annotation _time_created", 165},
                                             {"argument DESTINATION", 59},
                                             {"argument LOCATION", 47},
                                             {"argument OBJECT", 105}});
  // Designators: 191 CRAMDesignator + 1 action + 3 object designators, each used once.
  std::map<std::string, int> designators;
  for (const auto& d : data.designators) ++designators[d.owl_class];
  CHECK(designators == std::map<std::string, int>{{"CRAMActionDesignator", 1},
                                                  {"CRAMDesignator", 191},
                                                  {"CRAMObjectDesignator", 3}});
  std::map<std::string, int> purposes;
  for (const auto& u : data.designator_uses) ++purposes[u.purpose];
  CHECK(purposes ==
        std::map<std::string, int>{{"failureHandlingClauses", 30}, {"parameterAnnotation", 165}});
  CHECK(data.metadata ==
        std::vector<std::pair<std::string, std::string>>{
            {"experimentName", "exp-2015-09-15_11-55-24"}, {"owlExporterVersion", "0.93"}});
}

TEST_CASE("recorder owl: the 7 ObjectNotFound failures keep their throwing and catching contexts",
          "[recorder][owl]") {
  const EpisodeData& data = cram_log();
  REQUIRE(data.failures.size() == 7);
  const auto& context = [&](std::int64_t id) -> const ContextRecord& {
    return data.contexts[static_cast<std::size_t>(id - 1)];
  };
  const auto is_ancestor = [&](std::int64_t ancestor, std::int64_t id) {
    for (auto p = context(id).parent_id; p != 0; p = context(p).parent_id) {
      if (p == ancestor) return true;
    }
    return false;
  };
  for (const auto& f : data.failures) {
    CHECK(f.failure_class == "ObjectNotFound");
    CHECK(f.message == "CRAM-PLAN-FAILURES:OBJECT-NOT-FOUND");
    const auto& thrower = context(f.context_id);
    CHECK(thrower.task_type == "REPLACEABLE-FUNCTION-PERCEIVE");
    CHECK_FALSE(*thrower.success);
    CHECK(thrower.failure_class == "ObjectNotFound");
    CHECK(f.individual == thrower.individual + "_failure_0");
    REQUIRE(f.time_sim);
    CHECK(*f.time_sim >= thrower.start_sim);
    CHECK(*f.time_sim <= *thrower.end_sim);
  }
  // Seven catches by WITH-FAILURE-HANDLING ancestors of the thrower; one failure is caught
  // twice on its way up, one (thrown before a retry succeeded) by none.
  REQUIRE(data.failure_handling.size() == 7);
  std::map<std::int64_t, int> catches;
  for (const auto& h : data.failure_handling) {
    CHECK(h.action == FailureAction::kCaught);
    CHECK(context(h.context_id).task_type == "WITH-FAILURE-HANDLING");
    const auto& f = data.failures[static_cast<std::size_t>(h.failure_id - 1)];
    CHECK(is_ancestor(h.context_id, f.context_id));
    ++catches[h.failure_id];
  }
  std::multiset<int> per_failure;
  for (const auto& f : data.failures) per_failure.insert(catches[f.id]);
  CHECK(per_failure == std::multiset<int>{0, 1, 1, 1, 1, 1, 2});
  // The failure caught twice: the deeper handler first.
  for (std::size_t i = 0; i + 1 < data.failure_handling.size(); ++i) {
    const auto& a = data.failure_handling[i];
    for (std::size_t k = i + 1; k < data.failure_handling.size(); ++k) {
      const auto& b = data.failure_handling[k];
      if (a.failure_id == b.failure_id) CHECK(is_ancestor(b.context_id, a.context_id));
    }
  }
}

TEST_CASE("recorder owl: re-export of cram_log.owl states the same triples as the original",
          "[recorder][owl]") {
  const std::string original = read_file(kCramLog);
  const std::string exported = export_owl(cram_log());
  auto expected = triples(original);
  auto actual = triples(exported);
  // The one name the memory does not keep: the AnnotationInformation individual's.
  const auto rename = [](std::multiset<std::string> in) {
    std::multiset<std::string> out;
    for (auto t : in) {
      const auto at = t.find("&log;AnnotationInformation_");
      if (at != std::string::npos)
        t = t.substr(0, at) + "&log;AnnotationInformation_X" + t.substr(t.find(' ', at));
      out.insert(t);
    }
    return out;
  };
  expected = rename(expected);
  actual = rename(actual);
  std::vector<std::string> missing, extra;
  std::set_difference(expected.begin(), expected.end(), actual.begin(), actual.end(),
                      std::back_inserter(missing));
  std::set_difference(actual.begin(), actual.end(), expected.begin(), expected.end(),
                      std::back_inserter(extra));
  INFO("first missing: " << (missing.empty() ? "" : missing.front()));
  INFO("first extra: " << (extra.empty() ? "" : extra.front()));
  CHECK(missing.empty());
  CHECK(extra.empty());
  CHECK(expected.size() > 3000);
}

TEST_CASE("recorder owl: export -> import -> export is a fixed point", "[recorder][owl]") {
  const std::string first = export_owl(cram_log());
  const auto again = parse_owl(first, "first.owl");
  REQUIRE(again.size() == 1);
  CHECK(export_owl(again.front()) == first);
}

TEST_CASE("recorder owl: import into an archive is idempotent and atomic", "[recorder][owl]") {
  ScratchDir dir;
  auto archive = internal::open_database(dir / "archive.db", internal::OpenMode::kCreate);
  const auto results = import_owl(archive.get(), kCramLog);
  REQUIRE(results.size() == 1);
  CHECK_FALSE(results[0].already_present);
  CHECK(results[0].task_count == 205);
  CHECK(results[0].failure_count == 7);
  CHECK_THAT(results[0].source_key,
             Catch::StartsWith("owl:") &&
                 Catch::EndsWith("cram_log.owl#RobotExperiment_LtKOD7FiPmVggEZ0"));
  const auto again = import_owl(archive.get(), kCramLog);
  CHECK(again[0].already_present);
  CHECK(again[0].em_episode_id == results[0].em_episode_id);
  CHECK(query_int(archive.get(), "SELECT count(*) FROM em_contexts") == 205);

  // The stored memory exports to the same document as the parsed one.
  const auto stored = load_episode(archive.get(), results[0].em_episode_id);
  CHECK(export_owl(stored) == export_owl(cram_log()));

  // A broken file changes nothing.
  std::string text = read_file(kCramLog);
  std::ofstream(dir / "broken.owl") << text.substr(0, text.size() / 2);
  CHECK_THROWS_AS(import_owl(archive.get(), dir / "broken.owl"), RecorderError);
  CHECK(query_int(archive.get(), "SELECT count(*) FROM em_episodes") == 1);
}

TEST_CASE("recorder owl: malformed files give one error with file, line and column",
          "[recorder][owl]") {
  const std::string good = read_file(kCramLog);
  const auto error_of = [](const std::string& text) -> std::string {
    try {
      parse_owl(text, "bad.owl");
    } catch (const RecorderError& e) {
      CHECK(e.file() == "bad.owl");
      return e.what();
    }
    FAIL("no error");
    return "";
  };
  const auto replace_first = [&good](const std::string& from, const std::string& to) {
    std::string text = good;
    const auto at = text.find(from);
    REQUIRE(at != std::string::npos);
    return text.replace(at, from.size(), to);
  };

  SECTION("truncated XML") {
    CHECK_THAT(error_of(good.substr(0, 20000)), Catch::Contains("bad.owl: line "));
  }
  SECTION("an unknown property") {
    const auto text = replace_first("<knowrob:CALLPATTERN>OBJECT</knowrob:CALLPATTERN>",
                                    "<knowrob:colour>red</knowrob:colour>");
    const auto message = error_of(text);
    CHECK_THAT(message, Catch::Contains("unknown property <knowrob:colour>"));
    CHECK_THAT(message, Catch::Contains("line 102, column 9"));
  }
  SECTION("a dangling reference") {
    const auto text = replace_first("rdf:resource=\"&log;BaseMovement_JqKwWprtzLPHkYVP\"",
                                    "rdf:resource=\"&log;Nowhere\"");
    CHECK_THAT(error_of(text), Catch::Contains("not defined in the file"));
  }
  SECTION("next/previous links that contradict the tree") {
    const auto text =
        replace_first("<knowrob:nextAction rdf:resource=\"&log;BaseMovement_JqKwWprtzLPHkYVP\"/>",
                      "<knowrob:nextAction rdf:resource=\"&log;CRAMAction_s7RwxzgzFitbI3Hq\"/>");
    CHECK_THAT(error_of(text), Catch::Contains("next sibling"));
  }
  SECTION("an unknown entity") {
    const auto text = replace_first("rdf:resource=\"&log;BaseMovement_JqKwWprtzLPHkYVP\"",
                                    "rdf:resource=\"&nope;x\"");
    CHECK_THAT(error_of(text), Catch::Contains("unknown entity"));
  }
  SECTION("no experiment") {
    CHECK_THAT(error_of("<rdf:RDF xmlns:rdf=\"x\"/>"),
               Catch::Contains("no knowrob:RobotExperiment"));
  }
  SECTION("a missing file") {
    CHECK_THROWS_WITH(read_owl("/nonexistent/x.owl"), Catch::Contains("does not exist"));
  }
}
