// write_text_file: all-or-nothing file output for the exporters.
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "recorder/error.h"
#include "recorder/export.h"

namespace autoexp::recorder {

void write_text_file(const std::filesystem::path& file, const std::string& text) {
  const auto temporary = file.string() + ".tmp" + std::to_string(::getpid());
  std::FILE* out = std::fopen(temporary.c_str(), "wb");
  if (!out)
    throw RecorderError(file.string(), std::string("cannot write: ") + std::strerror(errno));
  const bool written = std::fwrite(text.data(), 1, text.size(), out) == text.size();
  const bool closed = std::fclose(out) == 0;
  if (!written || !closed || std::rename(temporary.c_str(), file.c_str()) != 0) {
    const std::string reason = std::strerror(errno);
    std::remove(temporary.c_str());
    throw RecorderError(file.string(), "cannot write: " + reason);
  }
}

}  // namespace autoexp::recorder
