// Provenance: SHA-256 via OpenSSL, git commit and dirty flag via libgit2, versions, host.
#include "experimenter/provenance.h"

#include <git2.h>
#include <mujoco/mujoco.h>
#include <ompl/config.h>
#include <openssl/evp.h>
#include <unistd.h>

#include <memory>

#include "autoexp/build_info.h"

#define AUTOEXP_STRINGIFY2(x) #x
#define AUTOEXP_STRINGIFY(x) AUTOEXP_STRINGIFY2(x)

namespace autoexp::experimenter {

std::string sha256_hex(const std::string& data) {
  unsigned char digest[EVP_MAX_MD_SIZE];
  unsigned int length = 0;
  if (EVP_Digest(data.data(), data.size(), digest, &length, EVP_sha256(), nullptr) != 1)
    throw std::runtime_error("SHA-256 failed (OpenSSL)");
  static const char* hex = "0123456789abcdef";
  std::string out;
  for (unsigned int i = 0; i < length; ++i) {
    out.push_back(hex[digest[i] >> 4]);
    out.push_back(hex[digest[i] & 15]);
  }
  return out;
}

namespace {

struct GitLibrary {
  GitLibrary() {
    git_libgit2_init();
    // Repositories owned by another uid (CI checkouts) are still ours to describe.
    git_libgit2_opts(GIT_OPT_SET_OWNER_VALIDATION, 0);
  }
  ~GitLibrary() { git_libgit2_shutdown(); }
};

using RepoPtr = std::unique_ptr<git_repository, decltype(&git_repository_free)>;
using StatusPtr = std::unique_ptr<git_status_list, decltype(&git_status_list_free)>;

std::string git_error_text() {
  const git_error* e = git_error_last();
  return e && e->message ? e->message : "unknown libgit2 error";
}

void collect_git(const std::filesystem::path& file, Provenance& p) {
  GitLibrary library;
  git_repository* raw = nullptr;
  const auto dir = std::filesystem::absolute(file).parent_path();
  if (git_repository_open_ext(&raw, dir.c_str(), 0, nullptr) != 0) {
    p.git_note = "not in a git repository (" + git_error_text() + ")";
    return;
  }
  RepoPtr repo(raw, &git_repository_free);
  git_oid oid;
  if (git_reference_name_to_id(&oid, repo.get(), "HEAD") == 0) {
    char text[GIT_OID_HEXSZ + 1];
    git_oid_tostr(text, sizeof text, &oid);
    p.git_commit = text;
  } else {
    p.git_note = "repository has no commit yet";
  }
  git_status_options options = GIT_STATUS_OPTIONS_INIT;
  options.show = GIT_STATUS_SHOW_INDEX_AND_WORKDIR;
  options.flags = GIT_STATUS_OPT_INCLUDE_UNTRACKED | GIT_STATUS_OPT_RECURSE_UNTRACKED_DIRS |
                  GIT_STATUS_OPT_EXCLUDE_SUBMODULES;
  git_status_list* status_raw = nullptr;
  if (git_status_list_new(&status_raw, repo.get(), &options) == 0) {
    StatusPtr status(status_raw, &git_status_list_free);
    p.git_dirty = git_status_list_entrycount(status.get()) > 0;
  } else {
    p.git_note += (p.git_note.empty() ? "" : "; ") + ("status failed: " + git_error_text());
  }
}

}  // namespace

Provenance collect_provenance(const std::filesystem::path& experiment_file,
                              const std::string& experiment_text) {
  Provenance p;
  p.experiment_sha256 = sha256_hex(experiment_text);
  collect_git(experiment_file, p);
  p.autoexp_version = kVersion;
  p.mujoco_version = mj_versionString();
  // OMPL_VERSION is empty in Debian's 1.5.2 config.h; the numeric parts are right.
  p.ompl_version = AUTOEXP_STRINGIFY(OMPL_MAJOR_VERSION) "." AUTOEXP_STRINGIFY(
      OMPL_MINOR_VERSION) "." AUTOEXP_STRINGIFY(OMPL_PATCH_VERSION);
  char host[256] = {0};
  if (::gethostname(host, sizeof host - 1) == 0) p.host = host;
  return p;
}

}  // namespace autoexp::experimenter
