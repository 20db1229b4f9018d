// export_tf_json / export_designators_json: the thesis's JSON parts of a memory.
#include <cmath>

#include <nlohmann/json.hpp>

#include "recorder/export.h"
#include "recorder/internal/owl_names.h"

namespace autoexp::recorder {

namespace {

// Simulated seconds as the milliseconds of a mongodb "date".
nlohmann::json stamp(double seconds) { return {{"date", seconds * 1000.0}}; }

std::string dump(const nlohmann::json& j) {
  // Names may hold invalid UTF-8; JSON cannot, so such bytes become U+FFFD.
  return j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

}  // namespace

std::string export_tf_json(const EpisodeData& data) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& t : data.transforms) {
    out.push_back({{"header", {{"frame_id", t.pose.frame}, {"stamp", stamp(t.time_sim)}}},
                   {"child_frame_id", t.child_frame_id},
                   {"transform",
                    {{"translation", {{"x", t.pose.x}, {"y", t.pose.y}, {"z", t.pose.z}}},
                     {"rotation",
                      {{"x", t.pose.qx}, {"y", t.pose.qy}, {"z", t.pose.qz}, {"w", t.pose.qw}}}}}});
  }
  return dump(out);
}

std::string export_designators_json(const EpisodeData& data) {
  const internal::IndividualNames names(data);
  nlohmann::json out = nlohmann::json::array();
  for (const auto& d : data.designators) {
    nlohmann::json entry;
    entry["_id"] = names.designator(d.id);
    entry["type"] = d.owl_class;
    if (d.time_sim) entry["stamp"] = stamp(*d.time_sim);
    auto body = nlohmann::json::parse(d.body, nullptr, /*allow_exceptions=*/false);
    entry["designator"] = body.is_discarded() ? nlohmann::json(d.body) : body;
    nlohmann::json uses = nlohmann::json::array();
    for (const auto& u : data.designator_uses) {
      if (u.designator_id != d.id) continue;
      uses.push_back({{"context", names.context(u.context_id)},
                      {"task", data.contexts[static_cast<std::size_t>(u.context_id - 1)].task_type},
                      {"purpose", u.purpose}});
    }
    entry["uses"] = uses;
    nlohmann::json equated = nlohmann::json::array();
    for (const auto& l : data.designator_links) {
      if (l.earlier_id == d.id) equated.push_back(names.designator(l.later_id));
    }
    entry["equated_to"] = equated;
    out.push_back(std::move(entry));
  }
  return dump(out);
}

}  // namespace autoexp::recorder
