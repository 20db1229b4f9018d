// A model version on disk: the directory `autoexp learn --out DIR` writes — human-readable,
// versioned JSON files (and Weka text, PDDL) plus DIR/manifest.json, written last, which
// lists every file with its size and SHA-256 so that a wrong, truncated or edited file is
// reported by name when the plans load the models.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "learners/model_file.h"

namespace autoexp::learners {

/// The "format" of manifest.json.
inline constexpr const char* kModelSetFormat = "autoexp-models";
/// The manifest version this build writes and the newest it reads.
inline constexpr int kModelSetVersion = 1;

/// One file of a model version.
struct ManifestFile {
  std::string path;  ///< relative to the directory, '/' separated
  std::uint64_t bytes = 0;
  std::string sha256;  ///< lower-case hex
};

/// Lowercase hex SHA-256 of `data`.
std::string sha256_hex(const std::string& data);

/// Writes the files of a model version into a directory.
class ModelDirectoryWriter {
 public:
  /// Creates `dir` (and parents). A manifest.json already there is removed first, so that a
  /// build that stops half-way never looks complete. Throws ModelFileError.
  explicit ModelDirectoryWriter(std::filesystem::path dir);

  const std::filesystem::path& directory() const { return dir_; }
  /// Writes `text` to DIR/relative (subdirectories created) and records it.
  void write_text(const std::string& relative, const std::string& text);
  /// Writes JSON pretty-printed with one-space indents and a final newline.
  void write_json(const std::string& relative, const nlohmann::json& json);
  /// Writes a model file (learners/model_file.h format).
  void write_model(const std::string& relative, const AnyModel& model);
  /// The files written so far, in writing order.
  const std::vector<ManifestFile>& files() const { return files_; }
  /// Writes DIR/manifest.json: `manifest` plus "format", "version" and "files" (sorted by
  /// path). Call once, last.
  void finish(nlohmann::json manifest);

 private:
  std::filesystem::path dir_;
  std::vector<ManifestFile> files_;
};

/// A model version opened for reading.
class ModelDirectory {
 public:
  /// Reads and checks DIR/manifest.json and that every listed file exists with its size.
  /// Throws ModelFileError ("PATH: what is wrong") for a missing directory or manifest, a
  /// manifest of another format or a newer version, a missing or truncated file.
  static ModelDirectory open(const std::filesystem::path& dir);

  const std::filesystem::path& directory() const { return dir_; }
  const nlohmann::json& manifest() const { return manifest_; }
  /// The version's name (manifest "name"; the directory name when it was built).
  std::string name() const;
  /// True when the manifest lists `relative`.
  bool has(const std::string& relative) const { return files_.count(relative) > 0; }
  /// The content of a listed file, checked against its size and SHA-256 (ModelFileError).
  std::string text(const std::string& relative) const;
  /// A listed JSON file parsed (ModelFileError with the parser's position when malformed).
  nlohmann::json json(const std::string& relative) const;
  /// A listed model file (learners/model_file.h).
  AnyModel model(const std::string& relative) const;

 private:
  std::filesystem::path dir_;
  nlohmann::json manifest_;
  std::map<std::string, ManifestFile> files_;
};

/// A file name for a task type or other label: [A-Za-z0-9._-] kept, anything else '_', and
/// a hash suffix when something was replaced (distinct labels give distinct names).
std::string file_slug(const std::string& label);

}  // namespace autoexp::learners
