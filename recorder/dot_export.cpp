// export_dot: the task tree as a Graphviz digraph in the style of thesis Figure 5.2.
#include <fmt/format.h>

#include <map>

#include "recorder/export.h"
#include "recorder/internal/text.h"

namespace autoexp::recorder {

namespace {

constexpr std::size_t kMaxValueLength = 40;
constexpr std::size_t kMaxParameters = 8;

// Text for a record label: printable, then every character records treat specially
// escaped with a backslash.
std::string record_text(std::string_view text) {
  std::string out;
  for (const char c : internal::printable(text)) {
    if (c == '{' || c == '}' || c == '|' || c == '<' || c == '>' || c == '"' || c == '\\') {
      out += '\\';
    }
    out += c;
  }
  return out;
}

// Text for a plain (non-record) label in double quotes.
std::string quoted_text(std::string_view text) {
  std::string out;
  for (const char c : internal::printable(text)) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out;
}

std::string shorten(std::string text) {
  if (text.size() > kMaxValueLength) {
    // Cut at a UTF-8 boundary.
    std::size_t cut = kMaxValueLength;
    while (cut > 0 && (static_cast<unsigned char>(text[cut]) & 0xC0) == 0x80) --cut;
    text = text.substr(0, cut) + "...";
  }
  return text;
}

std::string seconds(double s) { return fmt::format("{:.3f}", s); }

}  // namespace

std::string export_dot(const EpisodeData& data) {
  std::map<std::int64_t, std::vector<const ParameterRecord*>> params;
  for (const auto& p : data.parameters) params[p.context_id].push_back(&p);

  // Times read relative to the start of the memory.
  double origin = data.start_sim.value_or(0);
  if (!data.start_sim && !data.contexts.empty()) origin = data.contexts.front().start_sim;

  std::string out = "digraph episode {\n";
  out += "  graph [rankdir=TB, fontname=\"Helvetica\", label=\"" + quoted_text(data.source_key) +
         "\\ntimes in simulated seconds from " + quoted_text(format_double(origin)) +
         "\", labelloc=t];\n";
  out += "  node [shape=record, style=filled, fontname=\"Helvetica\", fontsize=10];\n";
  out += "  edge [fontname=\"Helvetica\", fontsize=9];\n";

  // One record per context: type | times | parameters.
  for (const auto& c : data.contexts) {
    std::string times = "start " + seconds(c.start_sim - origin) + " s";
    if (c.end_sim) {
      times += "\\lend " + seconds(*c.end_sim - origin) + " s\\lduration " +
               seconds(*c.end_sim - c.start_sim) + " s\\l";
    } else {
      times += "\\lnever ended\\l";
    }
    std::string parameters;
    const auto it = params.find(c.id);
    if (it != params.end()) {
      std::size_t shown = 0;
      for (const auto* p : it->second) {
        if (shown++ == kMaxParameters) {
          parameters +=
              record_text(fmt::format("... {} more", it->second.size() - kMaxParameters)) + "\\l";
          break;
        }
        parameters += record_text(fmt::format("{} {} = {}", to_string(p->kind), p->name,
                                              shorten(value_to_text(p->value)))) +
                      "\\l";
      }
    }
    std::string outcome;
    const char* fill = "#e0e0e0";
    const char* line = "#616161";
    if (c.success && *c.success) {
      outcome = "success";
      fill = "#c8e6c9";
      line = "#2e7d32";
    } else if (c.success) {
      outcome = "failed: " + c.failure_class;
      fill = "#ffcdd2";
      line = "#c62828";
    }
    std::string label = "{" + record_text(c.task_type) + "|" + times;
    if (!outcome.empty()) label += "|" + record_text(outcome);
    if (!parameters.empty()) label += "|" + parameters;
    label += "}";
    out += fmt::format("  c{} [label=\"{}\", fillcolor=\"{}\", color=\"{}\"];\n", c.id, label, fill,
                       line);
  }

  // Tree edges in sibling order.
  for (const auto& c : data.contexts) {
    if (c.parent_id != 0) out += fmt::format("  c{} -> c{};\n", c.parent_id, c.id);
  }

  // Failures: thrown by one context, caught or rethrown by others.
  for (const auto& f : data.failures) {
    out += fmt::format(
        "  f{} [shape=octagon, fillcolor=\"#ef9a9a\", color=\"#b71c1c\", label=\"{}\"];\n", f.id,
        quoted_text(f.failure_class) +
            (f.message.empty() ? "" : "\\n" + quoted_text(shorten(f.message))));
    out += fmt::format("  c{} -> f{} [color=\"#b71c1c\", label=\"throws\"];\n", f.context_id, f.id);
  }
  for (const auto& h : data.failure_handling) {
    out +=
        fmt::format("  f{} -> c{} [color=\"#b71c1c\", style=dashed, label=\"{}\"];\n", h.failure_id,
                    h.context_id, h.action == FailureAction::kCaught ? "caught" : "rethrown");
  }

  // Objects and images as notes beside their contexts.
  for (const auto& o : data.objects) {
    out += fmt::format("  o{} [shape=ellipse, fillcolor=\"#bbdefb\", label=\"{}\"];\n", o.seq,
                       quoted_text(o.object_type + " " + o.name));
    out += fmt::format("  c{} -> o{} [style=dotted, label=\"{}\"];\n", o.context_id, o.seq,
                       quoted_text(o.purpose));
  }
  for (const auto& i : data.images) {
    out += fmt::format("  i{} [shape=note, fillcolor=\"#fff9c4\", label=\"{}\"];\n", i.seq,
                       quoted_text(i.camera) + "\\n" + quoted_text(shorten(i.file)));
    out += fmt::format("  c{} -> i{} [style=dotted];\n", i.context_id, i.seq);
  }
  out += "}\n";
  return out;
}

}  // namespace autoexp::recorder
