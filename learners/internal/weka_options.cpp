// Weka option list handling.
#include "learners/internal/weka_options.h"

#include <cstdlib>
#include <stdexcept>

namespace autoexp::learners::internal {

std::string WekaOptions::take_option(char letter) {
  const std::string key = std::string("-") + letter;
  for (std::size_t i = 0; i < args_.size(); ++i) {
    if (args_[i] != key) continue;
    if (i + 1 >= args_.size()) {
      throw std::invalid_argument("No value given for -" + std::string(1, letter) + " option.");
    }
    std::string value = args_[i + 1];
    args_.erase(args_.begin() + static_cast<std::ptrdiff_t>(i),
                args_.begin() + static_cast<std::ptrdiff_t>(i + 2));
    return value;
  }
  return "";
}

bool WekaOptions::take_flag(char letter) {
  const std::string key = std::string("-") + letter;
  for (std::size_t i = 0; i < args_.size(); ++i) {
    if (args_[i] == key) {
      args_.erase(args_.begin() + static_cast<std::ptrdiff_t>(i));
      return true;
    }
  }
  return false;
}

int WekaOptions::to_int(const std::string& value, char letter) {
  char* end = nullptr;
  const long v = std::strtol(value.c_str(), &end, 10);
  if (value.empty() || *end != '\0') {
    throw std::invalid_argument("option -" + std::string(1, letter) + ": '" + value +
                                "' is not an integer");
  }
  return static_cast<int>(v);
}

double WekaOptions::to_double(const std::string& value, char letter) {
  char* end = nullptr;
  const double v = std::strtod(value.c_str(), &end);
  if (value.empty() || *end != '\0') {
    throw std::invalid_argument("option -" + std::string(1, letter) + ": '" + value +
                                "' is not a number");
  }
  return v;
}

void WekaOptions::check_empty() const {
  if (args_.empty()) return;
  std::string rest;
  for (const auto& a : args_) rest += (rest.empty() ? "" : " ") + a;
  throw std::invalid_argument("Illegal options: " + rest);
}

}  // namespace autoexp::learners::internal
