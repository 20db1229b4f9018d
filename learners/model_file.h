// Model files: versioned, human-readable JSON holding one trained model (J48, REPTree or
// MMVG) with the header it was trained on. Loading a wrong, truncated or newer file gives
// one clear error naming the file and what is wrong; saving replaces the file atomically.
#pragma once

#include <stdexcept>
#include <string>
#include <variant>

#include <nlohmann/json.hpp>

#include "learners/j48.h"
#include "learners/mmvg.h"
#include "learners/reptree.h"

namespace autoexp::learners {

/// The value of the "format" field of every model file.
inline constexpr const char* kModelFormat = "autoexp-model";
/// The model file version this build writes and the newest it reads.
inline constexpr int kModelFormatVersion = 1;

/// A model file that cannot be used; what() reads "PATH: message".
class ModelFileError : public std::runtime_error {
 public:
  ModelFileError(const std::string& path, const std::string& message)
      : std::runtime_error(path + ": " + message) {}
};

/// Any model a file can hold.
using AnyModel = std::variant<J48, RepTree, Mmvg>;

/// The "kind" field for a model: "j48", "reptree" or "mmvg".
std::string model_kind(const AnyModel& model);

/// The whole file content for a model (format, version, kind, autoexp version, model).
nlohmann::json model_document(const AnyModel& model);
/// Reads a model back from a document (throws ModelFileError with `source` as the path).
AnyModel model_from_document(const nlohmann::json& document, const std::string& source);

/// Writes the model to `path` (pretty-printed JSON), via a temporary file and a rename so
/// an existing file is either kept or fully replaced. Throws ModelFileError.
void save_model(const std::string& path, const AnyModel& model);
/// Loads any model (throws ModelFileError).
AnyModel load_model(const std::string& path);
/// Loads a model of one kind (throws ModelFileError if the file holds another kind).
J48 load_j48(const std::string& path);
RepTree load_reptree(const std::string& path);
Mmvg load_mmvg(const std::string& path);

}  // namespace autoexp::learners
