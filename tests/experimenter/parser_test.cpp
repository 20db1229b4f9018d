// Experiment description parsing: the thesis format, our campaign additions, and every
// kind of error reported with its line and column.
#include <catch2/catch.hpp>

#include <filesystem>

#include "autoexp/build_info.h"
#include "experimenter/experiment_parser.h"
#include "test_support.h"

using namespace autoexp::experimenter;
using autoexp::experimenter::testing::testdata;

namespace {

// The problems of an invalid description (fails the test if it parses).
std::vector<std::string> problems_of(const std::string& yaml) {
  try {
    parse_experiment(yaml, "x.yaml");
  } catch (const ExperimentError& e) {
    return e.problems();
  }
  FAIL("expected the description to be rejected:\n" << yaml);
  return {};
}

bool has_problem(const std::vector<std::string>& problems, const std::string& prefix,
                 const std::string& text) {
  for (const auto& p : problems)
    if (p.rfind(prefix, 0) == 0 && p.find(text) != std::string::npos) return true;
  return false;
}

const char* const kWorker =
    "workers:\n"
    "  - command: ok.sh\n"
    "    checklist:\n"
    "      - {name: done, matchmode: contains, template: done}\n";

}  // namespace

TEST_CASE("the original thesis experiment file loads unchanged", "[parser]") {
  const Experiment ex = load_experiment(testdata() / "original-tablesetting-experiment.yaml");
  REQUIRE(ex.workers.size() == 9);
  REQUIRE(ex.cleaners.size() == 1);
  REQUIRE(ex.variances.size() == 6);
  CHECK(ex.meta.author == "Jan Winkler");
  CHECK(ex.meta.website.empty());
  REQUIRE(ex.changelog.size() == 1);
  CHECK(ex.changelog[0].changeset.size() == 2);

  const WorkerSpec& main = ex.workers[7];
  CHECK(main.command == "rosrun");
  CHECK(main.parameters ==
        std::vector<std::string>{"ltfnp_executive", "start.sh", "((:headless t))"});
  CHECK(main.append_variance);
  CHECK(main.timeout_s == 7200);
  REQUIRE(main.checklist.size() == 3);
  CHECK(main.checklist[1].name == "running");
  CHECK(main.checklist[1].mode == MatchMode::kContains);
  REQUIRE(main.quithooks.size() == 1);
  CHECK(main.quithooks[0].pattern == "unhandled condition in --disable-debugger mode, quitting");
  CHECK(ex.workers[0].checklist[0].mode == MatchMode::kMatch);
  CHECK(ex.workers[1].parameters == std::vector<std::string>{"semrec", "semrec", "-q", "-s"});

  // Task variances keep file order and their type-specific fields.
  CHECK(ex.variances[0].name == "meal-seat-amount");
  CHECK(ex.variances[0].type == VarianceType::kIntegerRange);
  CHECK(ex.variances[0].distribution == Distribution::kNormal);
  CHECK(ex.variances[0].default_lo == 1);
  CHECK(ex.variances[0].default_hi == 2);
  CHECK(ex.variances[1].type == VarianceType::kPercentageRange);
  CHECK(ex.variances[1].range_hi == 3);
  const TaskVariance& attendants = ex.variances[3];
  CHECK(attendants.type == VarianceType::kMultipleChoice);
  REQUIRE(attendants.items.size() == 2);
  CHECK(attendants.items[0].label == "Mary");
  CHECK(attendants.items[0].symbol == "mary");
  CHECK(attendants.mean_amount == 1.0);
  CHECK_FALSE(attendants.allow_empty);
  CHECK(attendants.default_symbols == std::vector<std::string>{"tim"});
  CHECK(ex.variances[4].items.size() == 7);
  CHECK(ex.variances[5].default_symbols == std::vector<std::string>{"breakfast"});
}

TEST_CASE("campaign settings and the thesis's {label, symbol} item form", "[parser]") {
  const Experiment ex =
      parse_experiment(std::string(kWorker) +
                           "task-variances:\n"
                           "  meal:\n"
                           "    label: Meal\n"
                           "    value-type: [choice]\n"
                           "    items: [{\"Breakfast\", breakfast}, {\"Lunch\", lunch}]\n"
                           "    default: lunch\n"
                           "campaign:\n"
                           "  episodes: 40\n"
                           "  jobs: 2\n"
                           "  seed: 18446744073709551615\n"
                           "  retries: 2\n"
                           "  grace-period: 1.5\n"
                           "  learning: {batch-episodes: 10, nightly-at: \"02:30\"}\n",
                       "x.yaml");
  CHECK(ex.campaign.episodes == 40);
  CHECK(ex.campaign.jobs == 2);
  CHECK(ex.campaign.seed == 18446744073709551615ULL);
  CHECK(ex.campaign.retries == 2);
  CHECK(ex.campaign.grace_period_s == 1.5);
  CHECK(ex.campaign.learning.batch_episodes == 10);
  CHECK(ex.campaign.learning.nightly_at == "02:30");
  REQUIRE(ex.variances[0].items.size() == 2);
  CHECK(ex.variances[0].items[1].label == "Lunch");
  CHECK(ex.variances[0].items[1].symbol == "lunch");
  CHECK(ex.variances[0].default_symbols == std::vector<std::string>{"lunch"});
  CHECK_FALSE(ex.workers[0].append_variance);
  CHECK(ex.workers[0].has_checklist);
}

TEST_CASE("a typo such as quithook: is an error with line and column", "[parser]") {
  const auto p = problems_of(
      "workers:\n"
      "  - command: w\n"
      "    quithook:\n"
      "      - {name: q, matchmode: contains, template: x}\n");
  CHECK(has_problem(p, "x.yaml:3:5:", "unknown key 'quithook'"));
  CHECK(has_problem(p, "x.yaml:3:5:", "did you mean 'quithooks'"));
}

TEST_CASE("every kind of error names its position and what was expected", "[parser]") {
  SECTION("unknown top-level key") {
    const auto p = problems_of(std::string(kWorker) + "cleanerz: []\n");
    CHECK(has_problem(p, "x.yaml:5:1:", "unknown key 'cleanerz'"));
    CHECK(has_problem(p, "x.yaml:5:1:", "did you mean 'cleaners'"));
  }
  SECTION("missing workers") {
    const auto p = problems_of("cleaners:\n  - command: c\n");
    CHECK(has_problem(p, "x.yaml:1:1:", "missing required field 'workers'"));
  }
  SECTION("empty item lists") {
    CHECK(has_problem(problems_of("workers: []\n"), "x.yaml:1:10:", "empty workers"));
    CHECK(has_problem(problems_of("workers:\n  - command: w\n    checklist: []\n"),
                      "x.yaml:3:16:", "empty checklist"));
    CHECK(has_problem(problems_of(std::string(kWorker) +
                                  "task-variances:\n  a:\n    label: A\n    value-type: [choice]\n"
                                  "    items: []\n    default: [x]\n"),
                      "x.yaml:9:12:", "empty items"));
  }
  SECTION("wrong types") {
    CHECK(has_problem(problems_of("workers:\n  - command: w\n    timeout: soon\n"),
                      "x.yaml:3:14:", "expected a number"));
    CHECK(has_problem(problems_of("workers:\n  - command: w\n    append-variance: maybe\n"),
                      "x.yaml:3:22:", "expected true or false"));
    CHECK(has_problem(problems_of("workers:\n  - command: [a, b]\n"),
                      "x.yaml:2:14:", "expected a single value"));
    CHECK(has_problem(problems_of("workers:\n  command: w\n"), "x.yaml:2:3:", "expected a list"));
    CHECK(has_problem(problems_of(std::string(kWorker) + "campaign:\n  episodes: -3\n"),
                      "x.yaml:6:13:", "expected an integer >= 1"));
    CHECK(has_problem(problems_of(std::string(kWorker) + "campaign:\n  seed: -1\n"),
                      "x.yaml:6:9:", "unsigned 64-bit"));
  }
  SECTION("missing required fields of items") {
    const auto p = problems_of("workers:\n  - command: w\n    checklist:\n      - name: a\n");
    CHECK(has_problem(p, "x.yaml:4:9:", "missing required field 'template'"));
    CHECK(has_problem(p, "x.yaml:4:9:", "missing required field 'matchmode'"));
  }
  SECTION("unknown matchmode") {
    CHECK(has_problem(problems_of("workers:\n  - command: w\n    checklist:\n"
                                  "      - {name: a, matchmode: regex, template: x}\n"),
                      "x.yaml:4:30:", "expected one of match, contains, beginswith"));
  }
  SECTION("duplicate names") {
    CHECK(has_problem(problems_of("workers:\n  - command: w\n    checklist:\n"
                                  "      - {name: a, matchmode: match, template: x}\n"
                                  "      - {name: a, matchmode: match, template: y}\n"),
                      "x.yaml:5:16:", "duplicate checklist name 'a'"));
    CHECK(has_problem(problems_of(std::string(kWorker) +
                                  "task-variances:\n  a:\n    label: A\n    value-type: [choice]\n"
                                  "    items: [[X, x], [Y, x]]\n    default: [x]\n"),
                      "x.yaml:9:21:", "duplicate item symbol 'x'"));
  }
  SECTION("ranges with lo > hi and defaults outside") {
    const auto p = problems_of(std::string(kWorker) +
                               "task-variances:\n  f:\n    label: F\n"
                               "    value-type: [percentage, range]\n"
                               "    value-range: [2, 1]\n    default: 5\n");
    CHECK(has_problem(p, "x.yaml:9:18:", "value-range has lo > hi"));
    CHECK(has_problem(
        problems_of(std::string(kWorker) + "task-variances:\n  f:\n    label: F\n"
                                           "    value-type: [integer, range]\n"
                                           "    value-range: [1, 3]\n    default: [2, 7]\n"),
        "x.yaml:10:14:", "default lies outside value-range"));
  }
  SECTION("fields of the wrong variance family and unknown defaults") {
    const auto p = problems_of(std::string(kWorker) +
                               "task-variances:\n  m:\n    label: M\n    value-type: [choice]\n"
                               "    items: [[A, a]]\n    distribution: normal\n    default: [b]\n");
    CHECK(has_problem(p, "x.yaml:10:19:", "'distribution' does not apply to choice"));
    CHECK(has_problem(p, "x.yaml:11:14:", "default 'b' is not an item; expected one of a"));
    CHECK(has_problem(problems_of(std::string(kWorker) +
                                  "task-variances:\n  m:\n    label: M\n    value-type: [rangey]\n"
                                  "    default: 1\n"),
                      "x.yaml:8:17:", "unknown value-type [rangey]"));
  }
  SECTION("YAML syntax") {
    CHECK(has_problem(problems_of("workers:\n  - command: [unclosed\n"),
                      "x.yaml:", "YAML syntax error"));
  }
  SECTION("cleaners have no quit hooks") {
    CHECK(has_problem(
        problems_of(std::string(kWorker) + "cleaners:\n  - command: c\n    quithooks: []\n"),
        "x.yaml:7:5:", "unknown key 'quithooks' in cleaner"));
  }
}

TEST_CASE("all problems are reported at once", "[parser]") {
  const auto p =
      problems_of("workers:\n  - command: w\n    timeout: x\n    quithook: []\nfoo: 1\n");
  CHECK(p.size() == 3);
}

TEST_CASE("an unreadable file is a clear error", "[parser]") {
  try {
    load_experiment("/nonexistent/x.yaml");
    FAIL("expected an error");
  } catch (const ExperimentError& e) {
    CHECK(std::string(e.what()).find("/nonexistent/x.yaml: cannot read") == 0);
  }
}

TEST_CASE("the experiment files shipped in experiments/ load, and the learning ones learn",
          "[parser]") {
  const std::filesystem::path dir = std::filesystem::path(autoexp::kSourceDir) / "experiments";
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".yaml") continue;
    ++files;
    INFO(entry.path().string());
    Experiment ex;
    REQUIRE_NOTHROW(ex = load_experiment(entry.path()));
    CHECK_FALSE(ex.workers.empty());
    const std::string name = entry.path().stem().string();
    if (name.rfind("tablesetting-learning", 0) == 0) {
      const LearningSchedule& l = ex.campaign.learning;
      REQUIRE(l.batch_episodes > 0);
      CHECK(ex.campaign.episodes % l.batch_episodes == 0);
      CHECK(ex.campaign.episodes / l.batch_episodes >= 3);
      CHECK(l.control_share > 0.0);
    }
  }
  CHECK(files >= 4);
}
