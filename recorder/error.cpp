// RecorderError construction.
#include "recorder/error.h"

#include <utility>

namespace autoexp::recorder {

RecorderError::RecorderError(std::string file, std::string detail)
    : std::runtime_error(file.empty() ? detail : file + ": " + detail),
      file_(std::move(file)),
      detail_(std::move(detail)) {}

}  // namespace autoexp::recorder
