// Registration and implementation of the tablesetter's sub-commands on top of the world and
// knowledge libraries.
#include "scenario/tablesetter/commands.h"

#include <fmt/format.h>

#include <fstream>
#include <iostream>

#include "scenario/knowledge/knowledge.h"
#include "scenario/world/scene.h"

namespace autoexp::scenario::tablesetter {
namespace {

/// Prints `message` as the command's one-line error and exits with `code`.
[[noreturn]] void fail(const std::string& message, int code = 2) {
  std::cerr << "tablesetter: " << message << "\n";
  throw CLI::RuntimeError(code);
}

KnowledgeBase load_knowledge(const std::string& dir) {
  try {
    return KnowledgeBase::load(dir.empty() ? KnowledgeBase::default_dir()
                                           : std::filesystem::path(dir));
  } catch (const KnowledgeError& e) {
    fail(e.problems().front() +
         (e.problems().size() > 1 ? fmt::format(" (and {} more)", e.problems().size() - 1) : ""));
  }
}

void add_objects_xml(CLI::App& app) {
  auto* cmd = app.add_subcommand("objects-xml",
                                 "write the default scene's objects as MJCF (objects_default.xml)");
  auto out = std::make_shared<std::string>();
  auto knowledge = std::make_shared<std::string>();
  cmd->add_option("--out", *out, "output file (default: standard output)");
  cmd->add_option("--knowledge", *knowledge, "knowledge directory");
  cmd->callback([out, knowledge] {
    const KnowledgeBase kb = load_knowledge(*knowledge);
    const std::string xml = objects_xml(kb, default_scene_spec());
    if (out->empty()) {
      std::cout << xml;
      return;
    }
    std::ofstream file(*out);
    if (!(file << xml)) fail("cannot write " + *out, 1);
  });
}

}  // namespace

void add_commands(CLI::App& app) { add_objects_xml(app); }

}  // namespace autoexp::scenario::tablesetter
