// Readable text for the answers of `autoexp ask` (the JSON answers are the reference).
#include <fmt/format.h>

#include <string>

#include "experimenter/ask.h"

namespace autoexp::experimenter {

namespace {

using nlohmann::json;

std::string text(const json& v) {
  if (v.is_string()) return v.get<std::string>();
  if (v.is_object() && v.contains("frame") && v.contains("yaw"))
    return fmt::format("({:.2f}, {:.2f}) m, {:.0f} deg in {}", v["x"].get<double>(),
                       v["y"].get<double>(), v["yaw"].get<double>() * 57.29577951308232,
                       v["frame"].get<std::string>());
  if (v.is_null()) return "-";
  if (v.is_number_float()) return fmt::format("{:.3g}", v.get<double>());
  return v.dump();
}

std::string percent(const json& rate) { return fmt::format("{:.0f}%", rate.get<double>() * 100); }
std::string interval(const json& ci) {
  return fmt::format("[{:.0f}%, {:.0f}%]", ci[0].get<double>() * 100, ci[1].get<double>() * 100);
}

std::string parameters(const json& p) {
  std::string out;
  for (const auto& [k, v] : p.items()) join_to(out, ", ", k + "=" + text(v));
  return out.empty() ? "" : " (" + out + ")";
}

std::string header(const json& a) {
  std::string variance;
  for (const auto& [k, v] : a["variance"].items())
    join_to(variance, ", ", k + "=" + (v.is_string() ? v.get<std::string>() : v.dump()));
  return fmt::format(
      "episode {} (campaign {}, index {}, seed {}): {} / {}{}\n  variance: {}\n  model version: "
      "{}\n",
      text(a["episode"]), text(a["campaign"]), text(a["index"]), text(a["seed"]),
      text(a["run_status"]), a["success"].get<bool>() ? "table set" : "not successful",
      a["duration_s"].is_null()
          ? ""
          : fmt::format(" after {:.1f} s simulated", a["duration_s"].get<double>()),
      variance.empty() ? "-" : variance,
      a["model_version"].get<std::string>().empty() ? "none (batch 0)" : text(a["model_version"]));
}

std::string where_to_stand(const json& a) {
  std::string out = fmt::format(
      "Where to stand to grasp {}{} ({} tasks of campaign {}; poses in the object's frame):\n",
      text(a["object_type"]), a["location"].is_null() ? "" : " from the " + text(a["location"]),
      text(a["task"]), text(a["campaign"]));
  const auto& all = a["overall"];
  out += fmt::format("  {} attempts, {} succeeded ({}).\n", text(all["attempts"]),
                     text(all["successes"]), percent(all["success_rate"]));
  out += fmt::format("  {:>4}  {:>7}  {:>7}  {:>7}  {:>7}  {:>8}  {:>8}  {}\n", "spot", "x m",
                     "y m", "dist m", "yaw deg", "spread m", "attempts", "success (95% CI)");
  int i = 0;
  for (const auto& s : a["clusters"])
    out += fmt::format("  {:>4}  {:>7.2f}  {:>7.2f}  {:>7.2f}  {:>7.0f}  {:>8.2f}  {:>8}  {} {}\n",
                       ++i, s["x"].get<double>(), s["y"].get<double>(), s["distance"].get<double>(),
                       s["yaw_deg"].get<double>(), s["spread_m"].get<double>(), text(s["attempts"]),
                       percent(s["success_rate"]), interval(s["ci95"]));
  if (!a["clusters"].empty())
    out += "  Best spot first (ranked by the lower end of its interval).\n";
  return out;
}

std::string hardest(const json& a) {
  std::string by;
  for (const auto& d : a["by"]) join_to(by, ", ", d.get<std::string>());
  std::string out =
      fmt::format("Failure rates of {} by {} ({} tasks, campaign {}), hardest first:\n",
                  text(a["task"]), by, text(a["attempts"]), text(a["campaign"]));
  for (const auto& g : a["groups"]) {
    std::string key, classes;
    for (const auto& [k, v] : g["group"].items()) join_to(key, ", ", k + "=" + text(v));
    for (const auto& [k, v] : g["by_class"].items()) join_to(classes, ", ", k + " " + text(v));
    out += fmt::format("  {:<45} {:>4}/{:<4} failed  {:>4} {}{}\n", key, text(g["failures"]),
                       text(g["attempts"]), percent(g["failure_rate"]), interval(g["ci95"]),
                       classes.empty() ? "" : "  (" + classes + ")");
  }
  return out;
}

std::string where_found(const json& a) {
  std::string out = fmt::format(
      "Where {} was found (campaign {}, {} episodes, {} places searched, found {} times):\n",
      text(a["object_type"]), text(a["campaign"]), text(a["episodes"]), text(a["searches"]),
      text(a["found"]));
  for (const auto& l : a["locations"])
    out += fmt::format("  {:<16} {:>5}  {}\n", text(l["location"]), text(l["count"]),
                       percent(l["share"]));
  for (const auto& [dimension, values] : a["by_context"].items()) {
    out += "  by " + dimension + ":\n";
    for (const auto& [value, places] : values.items()) {
      std::string list;
      for (const auto& [where, n] : places.items()) join_to(list, ", ", where + " " + text(n));
      out += fmt::format("    {:<18} {}\n", value, list);
    }
  }
  return out;
}

std::string what_happened(const json& a) {
  std::string out = header(a);
  out += fmt::format("  {} tasks, {} failures thrown. In order:\n", text(a["tasks"]),
                     text(a["failures"]));
  for (const auto& s : a["steps"]) {
    const std::string indent(2 + 2 * s["depth"].get<std::size_t>(), ' ');
    const std::string outcome = s["outcome"];
    out += fmt::format(
        "{}{:>7.2f} s  {}{} — {}{}\n", indent, s["start_s"].get<double>(), text(s["task"]),
        parameters(s["parameters"]),
        outcome == "Success" ? "done" : (outcome == "open" ? "never ended" : "FAILED: " + outcome),
        s["duration_s"].is_null() ? "" : fmt::format(" ({:.2f} s)", s["duration_s"].get<double>()));
    for (const auto& o : s["objects"])
      out +=
          fmt::format("{}            {} {} ({})\n", indent,
                      text(o["purpose"]) == "objectActedOn" ? "acted on" : text(o["purpose"]) + ":",
                      text(o["name"]), text(o["type"]));
    for (const auto& f : s["failures"])
      out += fmt::format("{}            ! {}: {} — {}\n", indent, text(f["class"]),
                         text(f["message"]), text(f["fate"]));
  }
  return out;
}

void chain(const json& node, int depth, std::string& out) {
  const std::string indent(4 + 2 * static_cast<std::size_t>(depth), ' ');
  out += fmt::format("{}{} failed: {}{}\n", indent, text(node["path"]), text(node["failure_class"]),
                     parameters(node["parameters"]));
  for (const auto& f : node["thrown_here"]) {
    out += fmt::format("{}  threw {} \"{}\": {}\n", indent, text(f["class"]), text(f["message"]),
                       text(f["fate"]));
  }
  for (const auto& f : node["rethrown_here"])
    out += fmt::format("{}  rethrew {} \"{}\" from {}\n", indent, text(f["class"]),
                       text(f["message"]), text(f["thrown_in"]));
  for (const auto& c : node["failed_subtasks"]) chain(c, depth + 1, out);
}

std::string why_failed(const json& a) {
  std::string out = header(a);
  int failed = 0, recovered = 0;
  for (const auto& c : a["failed_tasks"]) (c["recovered"].get<bool>() ? recovered : failed)++;
  if (failed == 0) out += "  No task failed without being recovered from.\n";
  for (const auto& c : a["failed_tasks"]) {
    if (c["recovered"].get<bool>()) continue;
    out += "  Failure chain:\n";
    chain(c, 0, out);
  }
  if (recovered > 0) {
    out += fmt::format("  {} failed sub-tasks were recovered from by their parents:\n", recovered);
    for (const auto& [what, n] : a["recovered"].items())
      out += fmt::format("    {:>4} x {}\n", text(n), what);
  }
  return out;
}

}  // namespace

std::string format_answer(const json& answer) {
  const std::string q = answer.value("question", "");
  if (q == "where-to-stand") return where_to_stand(answer);
  if (q == "hardest") return hardest(answer);
  if (q == "where-found") return where_found(answer);
  if (q == "what-happened") return what_happened(answer);
  if (q == "why-failed") return why_failed(answer);
  return answer.dump(2) + "\n";
}

}  // namespace autoexp::experimenter
