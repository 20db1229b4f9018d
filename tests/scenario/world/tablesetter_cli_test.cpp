// Tests of the tablesetter program (a real child process): tasks, sample-problems, render and
// the errors for bad input.
#include <catch2/catch.hpp>

#include <png.h>
#include <sys/wait.h>

#include <array>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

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
  // read it back with libpng: the right size and a picture, not one flat colour
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  REQUIRE(png_image_begin_read_from_file(&image, file.string().c_str()) != 0);
  image.format = PNG_FORMAT_RGB;
  CHECK(image.width == 160);
  CHECK(image.height == 120);
  std::vector<unsigned char> rgb(PNG_IMAGE_SIZE(image));
  REQUIRE(png_image_finish_read(&image, nullptr, rgb.data(), 0, nullptr) != 0);
  std::set<std::uint32_t> colours;
  for (std::size_t i = 0; i + 2 < rgb.size(); i += 3) {
    colours.insert(rgb[i] << 16 | rgb[i + 1] << 8 | rgb[i + 2]);
  }
  CHECK(colours.size() > 200);
}

TEST_CASE("world: tablesetter render --set-table looks at the meal table", "[world][cli]") {
  const auto dir = std::filesystem::temp_directory_path();
  const auto by_default = dir / "autoexp_world_set_table_default.png";
  const auto table_view = dir / "autoexp_world_set_table_view.png";
  const auto overview = dir / "autoexp_world_set_table_overview.png";
  const std::string size = " --width 64 --height 48 --no-shadows --set-table";
  REQUIRE(tablesetter("render --out " + by_default.string() + size).code == 0);
  REQUIRE(tablesetter("render --out " + table_view.string() + size + " --camera meal_table_view")
              .code == 0);
  REQUIRE(tablesetter("render --out " + overview.string() + size + " --camera overview").code == 0);
  const auto bytes = [](const std::filesystem::path& f) {
    std::ifstream in(f, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  CHECK(bytes(by_default) == bytes(table_view));
  CHECK(bytes(by_default) != bytes(overview));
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
  // Frames at no interval: refused before any episode runs (CLI11's own exit code).
  const Run period = tablesetter("run --out /tmp/x --frames /tmp/x --frames-period 0");
  CHECK(period.code != 0);
  CHECK(period.out.find("--frames-period") != std::string::npos);
  CHECK(period.out.find("world ready") == std::string::npos);
}
