// Shared helpers of the experimenter tests.
#include "test_support.h"

#include <unistd.h>

#include <atomic>

#include "autoexp/build_info.h"
#include "experimenter/experiment_parser.h"

namespace autoexp::experimenter::testing {

std::filesystem::path testdata() {
  return std::filesystem::path(kSourceDir) / "tests" / "experimenter" / "testdata";
}

std::filesystem::path scratch_dir(const std::string& name) {
  static std::atomic<int> counter{0};
  const auto dir = std::filesystem::path(kBuildDir) / "test-scratch" / "experimenter" /
                   (name + "-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

Experiment experiment_from(const std::string& yaml) {
  return parse_experiment(yaml, testdata() / "inline.yaml");
}

std::filesystem::path autoexp_binary() {
  return std::filesystem::path(kBuildDir) / "bin" / "autoexp";
}

}  // namespace autoexp::experimenter::testing
