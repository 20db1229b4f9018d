// Where the learners tests find their data: tests/learners/testdata in the source tree.
#pragma once

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "autoexp/build_info.h"

namespace autoexp::learners::testing {

inline std::filesystem::path testdata() {
  return std::filesystem::path(autoexp::kSourceDir) / "tests" / "learners" / "testdata";
}

inline std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The data set names (file stems) of the ARFF copies of Weka's examples.
inline std::vector<std::string> arff_names() {
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(testdata() / "arff")) {
    if (entry.path().extension() == ".arff") names.push_back(entry.path().stem().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace autoexp::learners::testing
