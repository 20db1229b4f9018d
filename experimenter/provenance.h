// Provenance of a campaign: what exactly was run, from which commit, with which libraries.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

namespace autoexp::experimenter {

/// Facts recorded with every campaign (DESIGN.md "Provenance").
struct Provenance {
  std::string experiment_sha256;          ///< hex SHA-256 of the description's text
  std::optional<std::string> git_commit;  ///< HEAD of the repository holding the file
  std::optional<bool> git_dirty;          ///< working tree had changes (untracked included)
  std::string git_note;                   ///< why git facts are missing, if they are
  std::string autoexp_version, mujoco_version, ompl_version, host;
};

/// Lower-case hex SHA-256 of `data` (OpenSSL).
std::string sha256_hex(const std::string& data);

/// Collects the provenance of an experiment file and its text. Never throws for a missing
/// repository: git fields stay empty and git_note says why.
Provenance collect_provenance(const std::filesystem::path& experiment_file,
                              const std::string& experiment_text);

}  // namespace autoexp::experimenter
