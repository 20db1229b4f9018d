// Tests of the recorder's `autoexp` sub-commands (recorder/cli.h) run in-process on a
// CLI11 app: import-owl, episodes, stats, export in every format, and their errors.
#include "recorder/cli.h"

#include <catch2/catch.hpp>

#include <fcntl.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "autoexp/build_info.h"
#include "test_util.h"

using autoexp::recorder::test::ScratchDir;

namespace {

const std::string kCramLog =
    (std::filesystem::path(autoexp::kSourceDir) / "tests/recorder/testdata/cram_log.owl").string();

struct Run {
  int code = 0;
  std::string out, err;
};

std::string slurp(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// Runs `autoexp ARGS...` with the recorder's commands, capturing stdout and stderr.
Run run(const ScratchDir& dir, std::vector<std::string> args) {
  CLI::App app{"autoexp"};
  app.require_subcommand(1);
  autoexp::recorder::add_commands(app);
  args.insert(args.begin(), "autoexp");
  std::vector<const char*> argv;
  for (const auto& a : args) argv.push_back(a.c_str());

  std::fflush(stdout);
  std::fflush(stderr);
  const int saved_out = ::dup(1), saved_err = ::dup(2);
  const auto out_file = dir / "stdout.txt", err_file = dir / "stderr.txt";
  const int out_fd = ::open(out_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  const int err_fd = ::open(err_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  ::dup2(out_fd, 1);
  ::dup2(err_fd, 2);
  Run result;
  try {
    app.parse(static_cast<int>(argv.size()), argv.data());
  } catch (const CLI::ParseError& e) {
    result.code = e.get_exit_code();
  }
  std::fflush(stdout);
  std::fflush(stderr);
  ::dup2(saved_out, 1);
  ::dup2(saved_err, 2);
  for (const int fd : {saved_out, saved_err, out_fd, err_fd}) ::close(fd);
  result.out = slurp(out_file);
  result.err = slurp(err_file);
  return result;
}

}  // namespace

TEST_CASE("recorder cli: import-owl, episodes and stats on the thesis memory", "[recorder][cli]") {
  ScratchDir dir;
  const std::string archive = (dir / "archive.db").string();
  const auto imported = run(dir, {"import-owl", kCramLog, "--archive", archive});
  REQUIRE(imported.code == 0);
  CHECK_THAT(imported.out, Catch::Contains("imported as episode 1: 205 task contexts, 7 failures"));
  const auto again = run(dir, {"import-owl", kCramLog, "--archive", archive});
  CHECK_THAT(again.out, Catch::Contains("already imported as episode 1"));

  const auto episodes = run(dir, {"episodes", "--archive", archive});
  REQUIRE(episodes.code == 0);
  CHECK_THAT(episodes.out, Catch::Contains("complete"));
  CHECK_THAT(episodes.out, Catch::Contains("823.740"));

  const auto stats = run(dir, {"stats", "--archive", archive});
  REQUIRE(stats.code == 0);
  CHECK_THAT(stats.out, Catch::Contains("1 episodes, 205 task contexts"));
  CHECK_THAT(stats.out, Catch::Contains("ObjectNotFound"));
  CHECK_THAT(stats.out, Catch::Contains("REPLACEABLE-FUNCTION-NAVIGATE"));

  const auto json = run(
      dir, {"stats", "--archive", archive, "--json", "--task", "REPLACEABLE-FUNCTION-PERCEIVE"});
  REQUIRE(json.code == 0);
  const auto j = nlohmann::json::parse(json.out);
  CHECK(j["tasks"][0]["occurrences"] == 16);
  CHECK(j["tasks"][0]["failures"]["ObjectNotFound"] == 7);
}

TEST_CASE("recorder cli: export in every format", "[recorder][cli]") {
  ScratchDir dir;
  const std::string archive = (dir / "archive.db").string();
  REQUIRE(run(dir, {"import-owl", kCramLog, "--archive", archive}).code == 0);

  const auto owl = run(dir, {"export", "--archive", archive, "--episode", "1", "--format", "owl"});
  REQUIRE(owl.code == 0);
  CHECK_THAT(owl.out, Catch::StartsWith("<?xml"));
  const auto dot_file = (dir / "episode.dot").string();
  REQUIRE(run(dir, {"export", "--archive", archive, "--episode", "1", "--format", "dot", "--out",
                    dot_file})
              .code == 0);
  CHECK_THAT(slurp(dot_file), Catch::StartsWith("digraph episode {"));

  const auto json =
      run(dir, {"export", "--archive", archive, "--episode", "1", "--format", "json"});
  REQUIRE(json.code == 0);
  const auto j = nlohmann::json::parse(json.out);
  CHECK(j["logged_designators"].size() == 195);
  CHECK(j["tf"].empty());
  const auto json_dir = dir / "json";
  REQUIRE(run(dir, {"export", "--archive", archive, "--episode", "1", "--format", "json", "--out",
                    json_dir.string()})
              .code == 0);
  CHECK(std::filesystem::exists(json_dir / "tf.json"));
  CHECK(std::filesystem::exists(json_dir / "logged_designators.json"));

  const auto arff = run(dir, {"export", "--archive", archive, "--format", "arff", "--task",
                              "REPLACEABLE-FUNCTION-PERCEIVE", "--kinds", "argument"});
  REQUIRE(arff.code == 0);
  CHECK_THAT(arff.out, Catch::Contains("@attribute outcome {ObjectNotFound,Success}"));
  const auto arff_dir = dir / "arff";
  REQUIRE(run(dir, {"export", "--archive", archive, "--format", "arff", "--kinds", "rtp,argument",
                    "--out", arff_dir.string()})
              .code == 0);
  CHECK(std::filesystem::exists(arff_dir / "WITH-FAILURE-HANDLING.arff"));
  CHECK(std::filesystem::exists(arff_dir / "REPLACEABLE-FUNCTION-NAVIGATE.arff"));
}

TEST_CASE("recorder cli: bad input gives one error line and exit code 2", "[recorder][cli]") {
  ScratchDir dir;
  const std::string archive = (dir / "archive.db").string();
  REQUIRE(run(dir, {"import-owl", kCramLog, "--archive", archive}).code == 0);

  const auto missing = run(dir, {"stats", "--archive", (dir / "nope.db").string()});
  CHECK(missing.code == 2);
  CHECK_THAT(missing.err, Catch::Contains("nope.db: does not exist"));

  const auto episode =
      run(dir, {"export", "--archive", archive, "--episode", "9", "--format", "owl"});
  CHECK(episode.code == 2);
  CHECK_THAT(episode.err, Catch::Contains("has no episode 9"));

  const auto no_episode = run(dir, {"export", "--archive", archive, "--format", "dot"});
  CHECK(no_episode.code == 2);
  CHECK_THAT(no_episode.err, Catch::Contains("--episode is required"));

  const auto kinds = run(dir, {"export", "--archive", archive, "--format", "arff", "--task", "X",
                               "--kinds", "rtp,colour"});
  CHECK(kinds.code == 2);
  CHECK_THAT(kinds.err, Catch::Contains("unknown parameter kind 'colour'"));

  std::ofstream(dir / "broken.owl") << "<rdf:RDF><owl:NamedIndividual";
  const auto broken = run(dir, {"import-owl", (dir / "broken.owl").string(), "--archive", archive});
  CHECK(broken.code == 2);
  CHECK_THAT(broken.err, Catch::Contains("broken.owl: line 1, column"));

  const auto task = run(dir, {"stats", "--archive", archive, "--task", "NO-SUCH-TASK"});
  CHECK(task.code == 2);

  const auto format =
      run(dir, {"export", "--archive", archive, "--episode", "1", "--format", "pdf"});
  CHECK(format.code != 0);
}
