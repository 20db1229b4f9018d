// Writing and reading model-version directories with their manifest.
#include "learners/model_version.h"

#include <openssl/evp.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "autoexp/build_info.h"

namespace autoexp::learners {

namespace fs = std::filesystem;

std::string sha256_hex(const std::string& data) {
  unsigned char digest[EVP_MAX_MD_SIZE];
  unsigned int length = 0;
  if (EVP_Digest(data.data(), data.size(), digest, &length, EVP_sha256(), nullptr) != 1) {
    throw std::runtime_error("SHA-256 failed");
  }
  std::string out;
  for (unsigned int i = 0; i < length; ++i) out += fmt::format("{:02x}", digest[i]);
  return out;
}

std::string file_slug(const std::string& label) {
  std::string out;
  bool replaced = label.empty();
  for (char c : label) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '.' || c == '_' || c == '-';
    out += ok ? c : '_';
    replaced = replaced || !ok;
  }
  if (out.rfind('.', 0) == 0) {
    out[0] = '_';
    replaced = true;
  }
  if (replaced) {
    const std::string hash = sha256_hex(label);
    out.push_back('-');
    out.append(hash, 0, 8);
  }
  return out;
}

// --- writing ---------------------------------------------------------------------------

ModelDirectoryWriter::ModelDirectoryWriter(fs::path dir) : dir_(std::move(dir)) {
  std::error_code ec;
  fs::create_directories(dir_, ec);
  if (ec || !fs::is_directory(dir_)) {
    throw ModelFileError(dir_.string(), "cannot create the directory: " + ec.message());
  }
  fs::remove(dir_ / "manifest.json", ec);
  if (ec) throw ModelFileError((dir_ / "manifest.json").string(), "cannot remove: " + ec.message());
}

void ModelDirectoryWriter::write_text(const std::string& relative, const std::string& text) {
  const fs::path target = dir_ / relative;
  std::error_code ec;
  fs::create_directories(target.parent_path(), ec);
  const fs::path temporary = target.string() + ".tmp";
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out << text;
    out.flush();
    if (!out) {
      fs::remove(temporary, ec);
      throw ModelFileError(target.string(), "cannot write the file");
    }
  }
  fs::rename(temporary, target, ec);
  if (ec) throw ModelFileError(target.string(), "cannot rename into place: " + ec.message());
  for (auto& f : files_) {
    if (f.path == relative) {
      f.bytes = text.size();
      f.sha256 = sha256_hex(text);
      return;
    }
  }
  files_.push_back({relative, text.size(), sha256_hex(text)});
}

void ModelDirectoryWriter::write_json(const std::string& relative, const nlohmann::json& json) {
  write_text(relative, json.dump(1) + "\n");
}

void ModelDirectoryWriter::write_model(const std::string& relative, const AnyModel& model) {
  write_json(relative, model_document(model));
}

void ModelDirectoryWriter::finish(nlohmann::json manifest) {
  std::vector<ManifestFile> sorted = files_;
  std::sort(sorted.begin(), sorted.end(),
            [](const ManifestFile& a, const ManifestFile& b) { return a.path < b.path; });
  nlohmann::json list = nlohmann::json::array();
  for (const auto& f : sorted) {
    list.push_back({{"path", f.path}, {"bytes", f.bytes}, {"sha256", f.sha256}});
  }
  manifest["format"] = kModelSetFormat;
  manifest["version"] = kModelSetVersion;
  manifest["files"] = std::move(list);
  const std::string text = manifest.dump(1) + "\n";
  const fs::path target = dir_ / "manifest.json";
  const fs::path temporary = dir_ / "manifest.json.tmp";
  std::error_code ec;
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out << text;
    out.flush();
    if (!out) throw ModelFileError(target.string(), "cannot write the file");
  }
  fs::rename(temporary, target, ec);
  if (ec) throw ModelFileError(target.string(), "cannot rename into place: " + ec.message());
}

// --- reading ---------------------------------------------------------------------------

namespace {

std::string read_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ModelFileError(path.string(), "cannot be read (missing?)");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

nlohmann::json parse(const std::string& text, const std::string& source) {
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw ModelFileError(source,
                         fmt::format("not valid JSON (truncated?): byte {}: {}", e.byte, e.what()));
  }
}

}  // namespace

ModelDirectory ModelDirectory::open(const fs::path& dir) {
  if (!fs::is_directory(dir)) throw ModelFileError(dir.string(), "no such model directory");
  const fs::path manifest_path = dir / "manifest.json";
  if (!fs::exists(manifest_path)) {
    throw ModelFileError(manifest_path.string(),
                         "missing: not a finished model version (autoexp learn writes it last)");
  }
  ModelDirectory d;
  d.dir_ = dir;
  const std::string source = manifest_path.string();
  d.manifest_ = parse(read_file(manifest_path), source);
  const auto& m = d.manifest_;
  if (!m.is_object() || m.value("format", "") != kModelSetFormat) {
    throw ModelFileError(source, fmt::format("not a model-version manifest (expected \"format\": "
                                             "\"{}\")",
                                             kModelSetFormat));
  }
  if (!m.contains("version") || !m["version"].is_number_integer()) {
    throw ModelFileError(source, "field 'version' is missing or not an integer");
  }
  const int version = m["version"].get<int>();
  if (version < 1 || version > kModelSetVersion) {
    throw ModelFileError(source, fmt::format("manifest version {} is not supported (this autoexp "
                                             "reads 1..{})",
                                             version, kModelSetVersion));
  }
  if (!m.contains("files") || !m["files"].is_array()) {
    throw ModelFileError(source, "field 'files' is missing or not an array");
  }
  for (std::size_t i = 0; i < m["files"].size(); ++i) {
    const auto& f = m["files"][i];
    if (!f.is_object() || !f.contains("path") || !f["path"].is_string() || !f.contains("bytes") ||
        !f["bytes"].is_number_unsigned() || !f.contains("sha256") || !f["sha256"].is_string()) {
      throw ModelFileError(source, fmt::format("files[{}]: expected {{\"path\", \"bytes\", "
                                               "\"sha256\"}}",
                                               i));
    }
    ManifestFile entry{f["path"].get<std::string>(), f["bytes"].get<std::uint64_t>(),
                       f["sha256"].get<std::string>()};
    if (entry.path.empty() || entry.path.find("..") != std::string::npos || entry.path[0] == '/') {
      throw ModelFileError(source, fmt::format("files[{}]: bad path '{}'", i, entry.path));
    }
    const fs::path file = dir / entry.path;
    std::error_code ec;
    const auto size = fs::file_size(file, ec);
    if (ec) throw ModelFileError(file.string(), "listed in the manifest but missing");
    if (size != entry.bytes) {
      throw ModelFileError(
          file.string(),
          fmt::format("{} bytes, the manifest says {} (truncated or replaced)", size, entry.bytes));
    }
    d.files_.emplace(entry.path, std::move(entry));
  }
  return d;
}

std::string ModelDirectory::name() const {
  return manifest_.value("name", dir_.filename().string());
}

std::string ModelDirectory::text(const std::string& relative) const {
  auto it = files_.find(relative);
  const fs::path file = dir_ / relative;
  if (it == files_.end()) throw ModelFileError(file.string(), "not listed in the manifest");
  std::string content = read_file(file);
  if (content.size() != it->second.bytes) {
    throw ModelFileError(file.string(), fmt::format("{} bytes, the manifest says {}",
                                                    content.size(), it->second.bytes));
  }
  if (sha256_hex(content) != it->second.sha256) {
    throw ModelFileError(file.string(),
                         "content differs from the manifest's SHA-256 (edited or "
                         "corrupted)");
  }
  return content;
}

nlohmann::json ModelDirectory::json(const std::string& relative) const {
  return parse(text(relative), (dir_ / relative).string());
}

AnyModel ModelDirectory::model(const std::string& relative) const {
  return model_from_document(json(relative), (dir_ / relative).string());
}

}  // namespace autoexp::learners
