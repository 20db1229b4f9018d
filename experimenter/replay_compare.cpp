// Field-by-field comparison of two episodic memories for `autoexp replay`.
#include <map>

#include "experimenter/replay.h"
#include "recorder/value.h"

namespace autoexp::experimenter {

namespace {

using recorder::EpisodeData;
using recorder::format_double;

constexpr const char* kAbsent = "<absent>";

std::string text(const std::optional<double>& v) { return v ? format_double(*v) : "none"; }
std::string text(const std::optional<bool>& v) { return v ? (*v ? "true" : "false") : "none"; }
std::string text(double v) { return format_double(v); }
std::string text(std::int64_t v) { return std::to_string(v); }
std::string text(const std::string& v) { return v; }
std::string text(const recorder::Value& v) {
  return std::string(recorder::value_type_name(v)) + " " + recorder::value_to_text(v);
}
std::string text(const recorder::Pose& p) { return recorder::pose_to_json(p); }

class Comparer {
 public:
  Comparer(const EpisodeData& a, const EpisodeData& b) : a_(a), b_(b) {
    for (const auto& c : a.contexts) by_id_[c.id] = &c;
  }

  std::optional<Divergence> run() {
    // Contexts in begin order, each with everything attached to it.
    const std::size_t n = std::max(a_.contexts.size(), b_.contexts.size());
    for (std::size_t i = 0; i < n && !found_; ++i) {
      if (i >= a_.contexts.size() || i >= b_.contexts.size()) {
        const bool extra = i >= a_.contexts.size();
        const auto& c = extra ? b_.contexts[i] : a_.contexts[i];
        where_ = extra ? "(replay) " + c.task_type : path(c.id);
        differ("context " + std::to_string(c.id), extra ? kAbsent : c.task_type,
               extra ? c.task_type : kAbsent);
        break;
      }
      compare_context(a_.contexts[i], b_.contexts[i]);
    }
    if (found_) return result_;
    // The memory as a whole.
    where_ = "episode";
    check("outcome", a_.outcome, b_.outcome);
    check("complete", std::string(a_.complete ? "true" : "false"), b_.complete ? "true" : "false");
    check("start_sim", text(a_.start_sim), text(b_.start_sim));
    check("end_sim", text(a_.end_sim), text(b_.end_sim));
    where_ = "metadata";
    list(a_.metadata, b_.metadata, "metadata", [&](const auto& x, const auto& y) {
      check("key", x.first, y.first);
      check(x.first, x.second, y.second);
    });
    where_ = "designators";
    list(a_.designators, b_.designators, "designator", [&](const auto& x, const auto& y) {
      check("designator " + text(x.id) + " class", x.owl_class, y.owl_class);
      check("designator " + text(x.id) + " body", x.body, y.body);
      check("designator " + text(x.id) + " time", text(x.time_sim), text(y.time_sim));
    });
    list(a_.designator_links, b_.designator_links, "designator link",
         [&](const auto& x, const auto& y) {
           check("designator link", text(x.earlier_id) + "=" + text(x.later_id),
                 text(y.earlier_id) + "=" + text(y.later_id));
         });
    where_ = "transforms";
    list(a_.transforms, b_.transforms, "transform", [&](const auto& x, const auto& y) {
      const std::string at = "transform " + text(x.seq) + " (" + x.child_frame_id + ")";
      check(at + " frame", x.child_frame_id, y.child_frame_id);
      check(at + " time", text(x.time_sim), text(y.time_sim));
      check(at + " pose", text(x.pose), text(y.pose));
    });
    return found_ ? std::optional<Divergence>(result_) : std::nullopt;
  }

 private:
  std::string path(std::int64_t id) const {
    std::string out;
    for (auto it = by_id_.find(id); it != by_id_.end(); it = by_id_.find(it->second->parent_id))
      out = it->second->task_type + "[" + std::to_string(it->second->sibling_index) + "]" +
            (out.empty() ? "" : "/") + out;
    return out;
  }

  void differ(const std::string& field, const std::string& old_value,
              const std::string& new_value) {
    if (found_) return;
    found_ = true;
    result_ = {where_, field, old_value, new_value};
  }
  template <typename T>
  void check(const std::string& field, const T& x, const T& y) {
    if (!found_ && !(x == y)) differ(field, text(x), text(y));
  }
  void check(const std::string& field, const std::string& x, const char* y) {
    check(field, x, std::string(y));
  }

  // Compares two lists element by element with `each`, then their lengths.
  template <typename List, typename F>
  void list(const List& x, const List& y, const std::string& what, F each) {
    const std::size_t n = std::min(x.size(), y.size());
    for (std::size_t i = 0; i < n && !found_; ++i) each(x[i], y[i]);
    if (!found_ && x.size() != y.size())
      differ(what + " count", std::to_string(x.size()), std::to_string(y.size()));
  }

  template <typename Vector>
  static Vector of(const Vector& all, std::int64_t context) {
    Vector out;
    for (const auto& item : all)
      if (item.context_id == context) out.push_back(item);
    return out;
  }

  void compare_context(const recorder::ContextRecord& x, const recorder::ContextRecord& y) {
    where_ = path(x.id);
    check("task_type", x.task_type, y.task_type);
    check("parent", text(x.parent_id), text(y.parent_id));
    check("sibling_index", text(x.sibling_index), text(y.sibling_index));
    check("owl_class", x.owl_class, y.owl_class);
    check("start_sim", text(x.start_sim), text(y.start_sim));
    // Parameters by annotation order.
    list(of(a_.parameters, x.id), of(b_.parameters, y.id), "parameter",
         [&](const auto& p, const auto& q) {
           check("parameter name", p.name, q.name);
           check("parameter " + p.name + " kind", std::string(recorder::to_string(p.kind)),
                 std::string(recorder::to_string(q.kind)));
           check("parameter " + p.name, text(p.value), text(q.value));
           check("parameter " + p.name + " time", text(p.time_sim), text(q.time_sim));
         });
    list(of(a_.failures, x.id), of(b_.failures, y.id), "failure",
         [&](const auto& f, const auto& g) {
           check("failure class", f.failure_class, g.failure_class);
           check("failure " + f.failure_class + " message", f.message, g.message);
           check("failure " + f.failure_class + " time", text(f.time_sim), text(g.time_sim));
         });
    list(of(a_.failure_handling, x.id), of(b_.failure_handling, y.id), "failure handling",
         [&](const auto& f, const auto& g) {
           check("failure handling",
                 std::string(f.action == recorder::FailureAction::kCaught ? "caught #"
                                                                          : "rethrown #") +
                     text(f.failure_id),
                 std::string(g.action == recorder::FailureAction::kCaught ? "caught #"
                                                                          : "rethrown #") +
                     text(g.failure_id));
         });
    list(of(a_.objects, x.id), of(b_.objects, y.id), "object", [&](const auto& o, const auto& p) {
      check("object", o.purpose + " " + o.name + " (" + o.object_type + ")",
            p.purpose + " " + p.name + " (" + p.object_type + ")");
      check("object " + o.name + " properties", o.properties, p.properties);
    });
    list(of(a_.designator_uses, x.id), of(b_.designator_uses, y.id), "designator use",
         [&](const auto& u, const auto& v) {
           check("designator use", u.purpose + " #" + text(u.designator_id),
                 v.purpose + " #" + text(v.designator_id));
         });
    list(of(a_.images, x.id), of(b_.images, y.id), "image", [&](const auto& i, const auto& j) {
      check("image", i.camera + " " + i.file, j.camera + " " + j.file);
    });
    // The end last: a different end is the consequence of what happened inside.
    check("end_sim", text(x.end_sim), text(y.end_sim));
    check("success", text(x.success), text(y.success));
    check("failure_class", x.failure_class, y.failure_class);
  }

  const EpisodeData& a_;
  const EpisodeData& b_;
  std::map<std::int64_t, const recorder::ContextRecord*> by_id_;
  std::string where_;
  bool found_ = false;
  Divergence result_;
};

}  // namespace

std::optional<Divergence> compare_memories(const recorder::EpisodeData& archived,
                                           const recorder::EpisodeData& replayed) {
  return Comparer(archived, replayed).run();
}

}  // namespace autoexp::experimenter
