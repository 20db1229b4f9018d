// Tests of the tablesetter program (a real child process): tasks, sample-problems, render and
// the errors for bad input.
#include <catch2/catch.hpp>

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "autoexp/build_info.h"

namespace {

struct Run {
  int code = -1;
  std::string out;
};

/// Runs tablesetter with `args` (a shell-quoted string of fixed test arguments).
Run tablesetter(const std::string& args) {
  const std::string command =
      std::string(autoexp::kBuildDir) + "/bin/tablesetter " + args + " 2>&1";
  Run r;
  FILE* pipe = popen(command.c_str(), "r");
  REQUIRE(pipe != nullptr);
  std::array<char, 4096> buffer{};
  while (fgets(buffer.data(), buffer.size(), pipe)) r.out += buffer.data();
  const int status = pclose(pipe);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

}  // namespace

TEST_CASE("world: tablesetter tasks prints the tasks of Table 7.1", "[world][cli]") {
  const Run r = tablesetter("tasks --attendants mary --day wednesday --meal breakfast");
  REQUIRE(r.code == 0);
  CHECK(r.out.find("(an object (:type \"Plate\"))\t(a location (:centerof :seat)") !=
        std::string::npos);
  CHECK(r.out.find("(an object (:type \"ButterKnife\"))\t(a location (:leftof :seat)") !=
        std::string::npos);
  CHECK(r.out.find("(an object (:type \"Cup\"))\t(a location (:rightof :seat) (:behind :seat)") !=
        std::string::npos);
  const Run json = tablesetter("tasks --attendants tim --day monday --meal lunch --json");
  REQUIRE(json.code == 0);
  CHECK(nlohmann::json::parse(json.out)["tasks"].empty());  // Tim eats out
}

TEST_CASE("world: tablesetter sample-problems is seeded", "[world][cli]") {
  const Run a = tablesetter("sample-problems --count 20 --seed 5 --json");
  const Run b = tablesetter("sample-problems --count 20 --seed 5 --json");
  REQUIRE(a.code == 0);
  CHECK(a.out == b.out);
  const auto problems = nlohmann::json::parse(a.out);
  REQUIRE(problems.size() == 20);
  for (const auto& p : problems) {
    CHECK_FALSE(p["attendants"].empty());
    CHECK(p.contains("tasks"));
  }
  CHECK(tablesetter("sample-problems --count 20 --seed 6 --json").out != a.out);
}

TEST_CASE("world: tablesetter render writes a PNG", "[world][cli]") {
  const auto file = std::filesystem::temp_directory_path() / "autoexp_world_render_test.png";
  std::filesystem::remove(file);
  const Run r = tablesetter("render --out " + file.string() +
                            " --width 160 --height 120 --no-shadows --seed 2");
  INFO(r.out);
  REQUIRE(r.code == 0);
  CHECK(std::filesystem::file_size(file) > 1000);
}

TEST_CASE("world: tablesetter rejects bad input with exit code 2", "[world][cli]") {
  const Run person = tablesetter("tasks --attendants bob --day monday --meal lunch");
  CHECK(person.code == 2);
  CHECK(person.out.find("attendant 'bob' is unknown") != std::string::npos);
  const Run day = tablesetter("tasks --attendants mary --day funday --meal lunch");
  CHECK(day.code == 2);
  CHECK(day.out.find("funday") != std::string::npos);
  const Run variance = tablesetter("render --out /tmp/x.png --variance '{\"mealtime\": 3}'");
  CHECK(variance.code == 2);
  CHECK(variance.out.find("variance.mealtime") != std::string::npos);
  const Run json = tablesetter("render --out /tmp/x.png --variance '{oops'");
  CHECK(json.code == 2);
  CHECK(json.out.find("not valid JSON") != std::string::npos);
}
