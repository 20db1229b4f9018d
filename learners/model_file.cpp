// Versioned JSON model files.
#include "learners/model_file.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "autoexp/build_info.h"

namespace autoexp::learners {

std::string model_kind(const AnyModel& model) {
  switch (model.index()) {
    case 0:
      return "j48";
    case 1:
      return "reptree";
    default:
      return "mmvg";
  }
}

nlohmann::json model_document(const AnyModel& model) {
  nlohmann::json payload =
      std::visit([](const auto& m) -> nlohmann::json { return m.to_json(); }, model);
  return {{"format", kModelFormat},
          {"version", kModelFormatVersion},
          {"kind", model_kind(model)},
          {"autoexp", autoexp::kVersion},
          {"model", std::move(payload)}};
}

AnyModel model_from_document(const nlohmann::json& doc, const std::string& source) {
  if (!doc.is_object() || !doc.contains("format") || doc["format"] != kModelFormat) {
    throw ModelFileError(
        source,
        fmt::format("not an autoexp model file (expected \"format\": \"{}\")", kModelFormat));
  }
  if (!doc.contains("version") || !doc["version"].is_number_integer()) {
    throw ModelFileError(source, "field 'version' is missing or not an integer");
  }
  const int version = doc["version"].get<int>();
  if (version > kModelFormatVersion || version < 1) {
    throw ModelFileError(source, fmt::format("model file version {} is not supported (this autoexp "
                                             "reads version 1..{})",
                                             version, kModelFormatVersion));
  }
  if (!doc.contains("kind") || !doc["kind"].is_string()) {
    throw ModelFileError(source, "field 'kind' is missing or not a string");
  }
  if (!doc.contains("model")) throw ModelFileError(source, "field 'model' is missing");
  const std::string kind = doc["kind"].get<std::string>();
  try {
    if (kind == "j48") return J48::from_json(doc["model"]);
    if (kind == "reptree") return RepTree::from_json(doc["model"]);
    if (kind == "mmvg") return Mmvg::from_json(doc["model"]);
  } catch (const std::exception& e) {
    throw ModelFileError(source, e.what());
  }
  throw ModelFileError(
      source, fmt::format("unknown model kind '{}' (expected j48, reptree or mmvg)", kind));
}

void save_model(const std::string& path, const AnyModel& model) {
  const std::string text = model_document(model).dump(1) + "\n";
  const std::filesystem::path target(path);
  const std::filesystem::path temporary = target.string() + ".tmp";
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) throw ModelFileError(path, "cannot write the file");
    out << text;
    out.flush();
    if (!out) {
      std::error_code ignored;
      std::filesystem::remove(temporary, ignored);
      throw ModelFileError(path, "write failed");
    }
  }
  std::error_code ec;
  std::filesystem::rename(temporary, target, ec);
  if (ec) {
    std::filesystem::remove(temporary, ec);
    throw ModelFileError(path, "cannot replace the file: " + ec.message());
  }
}

AnyModel load_model(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ModelFileError(path, "cannot open the file");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  if (text.find_first_not_of(" \t\r\n") == std::string::npos) {
    throw ModelFileError(path, "the file is empty");
  }
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    // Turn the byte offset into a line and column.
    const std::size_t at = std::min<std::size_t>(e.byte == 0 ? 0 : e.byte - 1, text.size());
    int line = 1, column = 1;
    for (std::size_t i = 0; i < at; ++i) {
      if (text[i] == '\n') {
        ++line;
        column = 1;
      } else {
        ++column;
      }
    }
    const bool truncated = e.byte >= text.size();
    throw ModelFileError(path, fmt::format("{}invalid JSON at line {}, column {}",
                                           truncated ? "truncated file: " : "", line, column));
  }
  return model_from_document(doc, path);
}

namespace {

template <typename T>
T load_as(const std::string& path, const char* kind) {
  AnyModel m = load_model(path);
  if (!std::holds_alternative<T>(m)) {
    throw ModelFileError(path, fmt::format("holds a {} model, expected {}", model_kind(m), kind));
  }
  return std::get<T>(std::move(m));
}

}  // namespace

J48 load_j48(const std::string& path) { return load_as<J48>(path, "j48"); }
RepTree load_reptree(const std::string& path) { return load_as<RepTree>(path, "reptree"); }
Mmvg load_mmvg(const std::string& path) { return load_as<Mmvg>(path, "mmvg"); }

}  // namespace autoexp::learners
