// parse_owl / import_owl: the semantic layer of the OWL importer. Walks each
// RobotExperiment's task tree and turns every property into rows, rejecting anything the
// format does not define.
#include "recorder/owl_import.h"

#include <fmt/format.h>

#include <algorithm>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "recorder/error.h"
#include "recorder/ingest.h"
#include "recorder/internal/owl_document.h"
#include "recorder/internal/owl_format.h"
#include "recorder/internal/owl_names.h"
#include "recorder/internal/sqlite.h"
#include "recorder/internal/text.h"

namespace autoexp::recorder {

namespace {

using namespace internal;

std::string knowrob(std::string_view local) { return std::string(kKnowrobNs) + std::string(local); }

std::optional<std::string> local_in(const std::string& iri, std::string_view ns) {
  if (iri.size() <= ns.size() || iri.compare(0, ns.size(), ns) != 0) return std::nullopt;
  return iri.substr(ns.size());
}

bool is_number_type(const std::string& datatype) {
  for (const char* t : {"double", "float", "decimal", "int", "integer", "long"}) {
    if (datatype == std::string(kXsdNs) + t) return true;
  }
  return false;
}

// Reads the experiments of one document; individuals reached are recorded in `reached`.
class Reader {
 public:
  Reader(const OwlDocument& doc, std::set<std::string>& reached) : doc_(doc), reached_(reached) {}

  EpisodeData read(const OwlIndividual& experiment);

 private:
  // --- small accessors -----------------------------------------------------------------
  std::string log_name(const std::string& iri, std::size_t offset) const {
    auto local = local_in(iri, doc_.log_namespace());
    if (!local)
      doc_.fail(offset,
                fmt::format("{} is not in the memory's namespace {}", iri, doc_.log_namespace()));
    return *local;
  }
  const OwlIndividual& target(const OwlProperty& p) const {
    if (!p.resource) doc_.fail(p.offset, fmt::format("<{}> needs rdf:resource", p.qualified));
    const auto* individual = doc_.find(*p.resource);
    if (!individual) {
      doc_.fail(p.offset, fmt::format("<{}> refers to {}, which is not defined in the file",
                                      p.qualified, *p.resource));
    }
    return *individual;
  }
  // The one class of an individual besides owl:NamedIndividual, as a decoded knowrob name.
  std::string class_of(const OwlIndividual& individual) const {
    std::vector<std::string> classes;
    for (const auto& type : individual.types) {
      if (type == std::string(kOwlNs) + "NamedIndividual") continue;
      const auto local = local_in(type, kKnowrobNs);
      if (!local)
        doc_.fail(individual.offset, fmt::format("class {} is not a KnowRob class", type));
      classes.push_back(decode_name(*local));
    }
    if (classes.size() != 1) {
      doc_.fail(individual.offset, fmt::format("individual {} has {} classes, expected one",
                                               individual.iri, classes.size()));
    }
    return classes.front();
  }
  std::string text_of(const OwlProperty& p) const {
    if (p.resource) doc_.fail(p.offset, fmt::format("<{}> must be a literal", p.qualified));
    if (p.datatype == std::string(kXsdNs) + "base64Binary") {
      auto bytes = base64_decode(p.text);
      if (!bytes) doc_.fail(p.offset, fmt::format("<{}>: invalid base64", p.qualified));
      return *bytes;
    }
    return p.text;
  }
  double time_of(const OwlProperty& p) const {
    if (!p.resource) doc_.fail(p.offset, fmt::format("<{}> needs rdf:resource", p.qualified));
    const auto seconds = parse_timepoint_name(log_name(*p.resource, p.offset));
    if (!seconds) {
      doc_.fail(p.offset, fmt::format("<{}>: {} is not a time point (timepoint_SECONDS)",
                                      p.qualified, *p.resource));
    }
    reached_.insert(*p.resource);
    return *seconds;
  }
  bool bool_of(const OwlProperty& p) const {
    const auto text = text_of(p);
    if (text == "true" || text == "1") return true;
    if (text == "false" || text == "0") return false;
    doc_.fail(p.offset, fmt::format("<{}>: expected true or false, found \"{}\"", p.qualified,
                                    printable(text)));
  }
  [[noreturn]] void unknown(const OwlProperty& p, const std::string& owner) const {
    doc_.fail(p.offset, fmt::format("unknown property <{}> of {}", p.qualified, owner));
  }

  // --- the parts of a memory -----------------------------------------------------------
  void collect_tree(const OwlIndividual& experiment);
  void read_context(std::int64_t id, const OwlIndividual& individual);
  std::int64_t designator(const OwlIndividual& individual);
  void read_designators();
  Value parameter_value(const OwlProperty& p) const;

  const OwlDocument& doc_;
  std::set<std::string>& reached_;
  EpisodeData data_;
  std::vector<const OwlIndividual*> contexts_;  // by id - 1
  std::map<std::string, std::int64_t> context_ids_;
  std::map<std::int64_t, std::vector<std::int64_t>> children_;  // parent id -> child ids
  std::vector<std::int64_t> depth_;
  std::map<std::string, std::int64_t> failure_ids_;
  std::map<std::string, std::int64_t> designator_ids_;
  std::vector<const OwlIndividual*> designator_individuals_;
  struct Handling {
    FailureHandlingRecord record;
    std::int64_t depth, order;
  };
  std::vector<Handling> handling_;
};

void Reader::collect_tree(const OwlIndividual& experiment) {
  // Depth-first pre-order over subAction, in document order: the ids of begin order.
  struct Frame {
    const OwlIndividual* individual;
    std::int64_t parent, sibling, depth;
  };
  std::vector<Frame> stack;
  std::vector<const OwlProperty*> top;
  for (const auto& p : experiment.properties) {
    if (p.iri == knowrob("subAction")) top.push_back(&p);
  }
  const auto push_children = [&](const std::vector<const OwlProperty*>& subs, std::int64_t parent,
                                 std::int64_t depth) {
    for (std::size_t i = subs.size(); i-- > 0;) {
      stack.push_back(Frame{&target(*subs[i]), parent, static_cast<std::int64_t>(i), depth});
    }
  };
  push_children(top, 0, 0);
  while (!stack.empty()) {
    const Frame frame = stack.back();
    stack.pop_back();
    const auto& individual = *frame.individual;
    if (!context_ids_.emplace(individual.iri, contexts_.size() + 1).second ||
        reached_.count(individual.iri)) {
      doc_.fail(individual.offset,
                fmt::format("task context {} has more than one parent", individual.iri));
    }
    reached_.insert(individual.iri);
    contexts_.push_back(&individual);
    depth_.push_back(frame.depth);
    ContextRecord c;
    c.id = static_cast<std::int64_t>(contexts_.size());
    c.parent_id = frame.parent;
    c.sibling_index = frame.sibling;
    c.individual = log_name(individual.iri, individual.offset);
    children_[c.parent_id].push_back(c.id);
    data_.contexts.push_back(std::move(c));
    std::vector<const OwlProperty*> subs;
    for (const auto& p : individual.properties) {
      if (p.iri == knowrob("subAction")) subs.push_back(&p);
    }
    push_children(subs, data_.contexts.back().id, frame.depth + 1);
  }
}

std::int64_t Reader::designator(const OwlIndividual& individual) {
  const auto it = designator_ids_.find(individual.iri);
  if (it != designator_ids_.end()) return it->second;
  designator_individuals_.push_back(&individual);
  const auto id = static_cast<std::int64_t>(designator_individuals_.size());
  designator_ids_.emplace(individual.iri, id);
  reached_.insert(individual.iri);
  // Successors are designators too, reachable only through this one.
  for (const auto& p : individual.properties) {
    if (p.iri == knowrob("successorDesignator")) designator(target(p));
  }
  return id;
}

Value Reader::parameter_value(const OwlProperty& p) const {
  const std::string text = text_of(p);
  const std::string& type = p.datatype;
  if (type.empty() || type == std::string(kXsdNs) + "string" ||
      type == std::string(kXsdNs) + "base64Binary") {
    return text;
  }
  if (type == std::string(kXsdNs) + "boolean") return bool_of(p);
  if (is_number_type(type)) {
    if (auto v = value_from_text("number", text)) return *v;
  } else if (type == knowrob("Pose")) {
    if (auto v = value_from_text("pose", text)) return *v;
  } else {
    doc_.fail(p.offset, fmt::format("<{}>: unsupported datatype {}", p.qualified, type));
  }
  doc_.fail(p.offset,
            fmt::format("<{}>: \"{}\" is not a valid {}", p.qualified, printable(text), type));
}

void Reader::read_context(std::int64_t id, const OwlIndividual& individual) {
  ContextRecord& c = data_.contexts[static_cast<std::size_t>(id - 1)];
  c.owl_class = class_of(individual);
  const std::string owner = "task context " + c.individual;
  bool has_type = false, has_start = false;
  std::optional<std::string> failure_class;
  std::set<std::string> annotated;
  std::vector<const OwlProperty*> literals;
  std::vector<const FailureRecord*> thrown;
  std::int64_t order = 0;

  // Siblings, for the next/previous checks.
  const auto sibling_iri = [&](std::int64_t step) -> std::string {
    const auto& siblings = children_[c.parent_id];
    const auto index = c.sibling_index + step;
    if (index < 0 || index >= static_cast<std::int64_t>(siblings.size())) return "";
    return contexts_[static_cast<std::size_t>(siblings[static_cast<std::size_t>(index)] - 1)]->iri;
  };

  for (const auto& p : individual.properties) {
    const auto local = local_in(p.iri, kKnowrobNs);
    if (!local) unknown(p, owner);
    const std::string& name = *local;
    if (name == "taskContext") {
      c.task_type = text_of(p);
      has_type = true;
    } else if (name == "taskSuccess") {
      c.success = bool_of(p);
    } else if (name == "startTime") {
      c.start_sim = time_of(p);
      has_start = true;
    } else if (name == "endTime") {
      c.end_sim = time_of(p);
    } else if (name == "subAction") {
      // Read by collect_tree.
    } else if (name == "nextAction" || name == "previousAction") {
      const auto expected = sibling_iri(name == "nextAction" ? 1 : -1);
      target(p);  // must name a defined individual
      if (*p.resource != expected) {
        doc_.fail(p.offset,
                  fmt::format("<{}> of {} names {}, but its {} sibling is {}", p.qualified,
                              c.individual, *p.resource, name == "nextAction" ? "next" : "previous",
                              expected.empty() ? "none" : expected));
      }
    } else if (name == "eventFailure") {
      const auto& f = target(p);
      const auto it = failure_ids_.find(f.iri);  // registered by read() before
      auto& record = data_.failures[static_cast<std::size_t>(it->second - 1)];
      if (record.context_id != 0)
        doc_.fail(p.offset, fmt::format("failure {} is thrown twice", f.iri));
      record.context_id = id;
      thrown.push_back(&record);
    } else if (name == "caughtFailure" || name == "rethrownFailure") {
      const auto& f = target(p);
      const auto it = failure_ids_.find(f.iri);
      if (it == failure_ids_.end()) {
        doc_.fail(p.offset, fmt::format("{} is not a failure of this experiment", f.iri));
      }
      FailureHandlingRecord h;
      h.failure_id = it->second;
      h.context_id = id;
      h.action = name == "caughtFailure" ? FailureAction::kCaught : FailureAction::kRethrown;
      handling_.push_back(Handling{h, depth_[static_cast<std::size_t>(id - 1)], order++});
    } else if (name == "failureClass") {
      failure_class = text_of(p);
    } else if (name == "annotatedParameterType") {
      annotated.insert(text_of(p));
    } else if (name == "capturedImage") {
      const auto& image = target(p);
      if (class_of(image) != "CameraImage") {
        doc_.fail(p.offset, fmt::format("{} is not a knowrob:CameraImage", image.iri));
      }
      if (reached_.count(image.iri))
        doc_.fail(p.offset, fmt::format("image {} is used twice", image.iri));
      reached_.insert(image.iri);
      ImageRecord record;
      record.context_id = id;
      record.individual = log_name(image.iri, image.offset);
      for (const auto& q : image.properties) {
        const auto qlocal = local_in(q.iri, kKnowrobNs).value_or("");
        if (qlocal == "linkToImageFile") {
          record.file = text_of(q);
        } else if (qlocal == "cameraName") {
          record.camera = text_of(q);
        } else if (qlocal == "startTime") {
          record.time_sim = time_of(q);
        } else {
          unknown(q, "image " + record.individual);
        }
      }
      record.seq = static_cast<std::int64_t>(image.offset);  // document order, renumbered later
      data_.images.push_back(std::move(record));
    } else if (p.resource) {
      // A designator or an object used for a purpose named by the property.
      const auto& used = target(p);
      const std::string purpose = decode_name(name);
      const bool is_object =
          std::any_of(used.properties.begin(), used.properties.end(),
                      [](const OwlProperty& q) { return q.iri == knowrob("objectName"); });
      if (context_ids_.count(used.iri) || failure_ids_.count(used.iri)) {
        doc_.fail(p.offset, fmt::format("<{}> of {} refers to {}, which is not a designator or "
                                        "object",
                                        p.qualified, c.individual, used.iri));
      }
      if (is_object) {
        if (reached_.count(used.iri))
          doc_.fail(p.offset, fmt::format("object {} is used twice", used.iri));
        reached_.insert(used.iri);
        ObjectRecord o;
        o.context_id = id;
        o.purpose = purpose;
        o.object_type = class_of(used);
        o.individual = log_name(used.iri, used.offset);
        for (const auto& q : used.properties) {
          const auto qlocal = local_in(q.iri, kKnowrobNs).value_or("");
          if (qlocal == "objectName") {
            o.name = text_of(q);
          } else if (qlocal == "objectProperties") {
            o.properties = text_of(q);
          } else if (qlocal == "startTime") {
            o.time_sim = time_of(q);
          } else {
            unknown(q, "object " + o.individual);
          }
        }
        o.seq = static_cast<std::int64_t>(used.offset);  // document order, renumbered later
        data_.objects.push_back(std::move(o));
      } else {
        DesignatorUseRecord u;
        u.designator_id = designator(used);
        u.context_id = id;
        u.purpose = purpose;
        u.seq = static_cast<std::int64_t>(data_.designator_uses.size()) + 1;
        data_.designator_uses.push_back(std::move(u));
      }
    } else {
      literals.push_back(&p);
    }
  }

  // Literal properties are parameters when annotatedParameterType names them.
  for (const auto* p : literals) {
    const std::string local = *local_in(p->iri, kKnowrobNs);
    if (!annotated.count(local)) {
      doc_.fail(p->offset, fmt::format("unknown property <{}> of {} (a literal that "
                                       "annotatedParameterType does not list)",
                                       p->qualified, owner));
    }
    ParameterRecord r;
    r.context_id = id;
    std::tie(r.kind, r.name) = parse_parameter_property(local);
    r.value = parameter_value(*p);
    r.latest_context = id;
    r.seq = static_cast<std::int64_t>(data_.parameters.size()) + 1;
    data_.parameters.push_back(std::move(r));
  }

  if (!has_type) doc_.fail(individual.offset, owner + " has no knowrob:taskContext");
  if (!has_start) doc_.fail(individual.offset, owner + " has no knowrob:startTime");
  if (c.success.has_value() != c.end_sim.has_value()) {
    doc_.fail(individual.offset, owner + " needs both taskSuccess and endTime, or neither");
  }
  c.failure_class = failure_class ? *failure_class : derived_failure_class(c, thrown);
}

void Reader::read_designators() {
  for (std::size_t i = 0; i < designator_individuals_.size(); ++i) {
    const auto& individual = *designator_individuals_[i];
    DesignatorRecord d;
    d.id = static_cast<std::int64_t>(i) + 1;
    d.owl_class = class_of(individual);
    d.individual = log_name(individual.iri, individual.offset);
    for (const auto& p : individual.properties) {
      const auto local = local_in(p.iri, kKnowrobNs).value_or("");
      if (local == "creationTime") {
        d.time_sim = time_of(p);
      } else if (local == "designatorContent") {
        d.body = text_of(p);
      } else if (local == "successorDesignator") {
        data_.designator_links.push_back(DesignatorLinkRecord{
            d.id, designator_ids_.at(target(p).iri), std::nullopt, std::nullopt});
      } else {
        unknown(p, "designator " + d.individual);
      }
    }
    data_.designators.push_back(std::move(d));
  }
}

EpisodeData Reader::read(const OwlIndividual& experiment) {
  reached_.insert(experiment.iri);
  data_.individual = log_name(experiment.iri, experiment.offset);
  collect_tree(experiment);

  // Failures, numbered in document order, each thrown by exactly one context.
  std::vector<const OwlIndividual*> failures;
  for (const auto* individual : contexts_) {
    for (const auto& p : individual->properties) {
      if (p.iri == knowrob("eventFailure")) failures.push_back(&target(p));
    }
  }
  std::sort(failures.begin(), failures.end(),
            [](const OwlIndividual* a, const OwlIndividual* b) { return a->offset < b->offset; });
  failures.erase(std::unique(failures.begin(), failures.end()), failures.end());
  for (const auto* f : failures) {
    FailureRecord record;
    record.id = static_cast<std::int64_t>(data_.failures.size()) + 1;
    record.failure_class = class_of(*f);
    record.individual = log_name(f->iri, f->offset);
    for (const auto& p : f->properties) {
      if (p.iri == std::string(kRdfsNs) + "label") {
        record.message = text_of(p);
      } else if (p.iri == knowrob("startTime")) {
        record.time_sim = time_of(p);
      } else {
        unknown(p, "failure " + record.individual);
      }
    }
    failure_ids_.emplace(f->iri, record.id);
    reached_.insert(f->iri);
    data_.failures.push_back(std::move(record));
  }

  // Designators are numbered in document order too: collect them first.
  for (std::size_t i = 0; i < contexts_.size(); ++i) {
    read_context(static_cast<std::int64_t>(i) + 1, *contexts_[i]);
  }
  {
    // Renumber designators by document order, then fix the references.
    std::vector<std::size_t> order(designator_individuals_.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      return designator_individuals_[a]->offset < designator_individuals_[b]->offset;
    });
    std::vector<std::int64_t> new_id(order.size());
    std::vector<const OwlIndividual*> sorted;
    for (std::size_t k = 0; k < order.size(); ++k) {
      new_id[order[k]] = static_cast<std::int64_t>(k) + 1;
      sorted.push_back(designator_individuals_[order[k]]);
    }
    designator_individuals_ = sorted;
    for (auto& [iri, id] : designator_ids_) id = new_id[static_cast<std::size_t>(id - 1)];
    for (auto& u : data_.designator_uses)
      u.designator_id = new_id[static_cast<std::size_t>(u.designator_id - 1)];
  }
  read_designators();
  std::sort(data_.designator_links.begin(), data_.designator_links.end(),
            [](const auto& a, const auto& b) {
              return std::tie(a.earlier_id, a.later_id) < std::tie(b.earlier_id, b.later_id);
            });

  // Objects and images: seq by document order.
  const auto renumber = [](auto& rows) {
    std::stable_sort(rows.begin(), rows.end(),
                     [](const auto& a, const auto& b) { return a.seq < b.seq; });
    for (std::size_t i = 0; i < rows.size(); ++i) rows[i].seq = static_cast<std::int64_t>(i) + 1;
  };
  renumber(data_.objects);
  renumber(data_.images);

  // Catches and rethrows: a failure travels upward, so deeper handlers come first.
  std::stable_sort(handling_.begin(), handling_.end(),
                   [](const Handling& a, const Handling& b) { return a.depth > b.depth; });
  for (std::size_t i = 0; i < handling_.size(); ++i) {
    handling_[i].record.seq = static_cast<std::int64_t>(i) + 1;
    data_.failure_handling.push_back(handling_[i].record);
  }

  // The experiment's own properties: times and metadata.
  std::set<std::string> keys;
  for (const auto& p : experiment.properties) {
    const auto local = local_in(p.iri, kKnowrobNs);
    if (!local) unknown(p, "experiment " + data_.individual);
    if (*local == "subAction") continue;
    if (*local == "startTime") {
      data_.start_sim = time_of(p);
    } else if (*local == "endTime") {
      data_.end_sim = time_of(p);
    } else if (!p.resource) {
      const std::string key = decode_name(*local);
      if (!keys.insert(key).second)
        doc_.fail(p.offset, fmt::format("metadata {} given twice", key));
      data_.metadata.emplace_back(key, text_of(p));
    } else {
      unknown(p, "experiment " + data_.individual);
    }
  }
  std::sort(data_.metadata.begin(), data_.metadata.end());
  for (const auto& [key, value] : data_.metadata) {
    if (key == "outcome") data_.outcome = value;
  }
  data_.complete = std::all_of(data_.contexts.begin(), data_.contexts.end(),
                               [](const ContextRecord& c) { return c.end_sim.has_value(); });
  return std::move(data_);
}

}  // namespace

std::vector<EpisodeData> parse_owl(std::string text, const std::string& file) {
  const OwlDocument doc(std::move(text), file);
  std::set<std::string> reached;
  std::vector<EpisodeData> out;
  for (const auto& individual : doc.individuals()) {
    const bool experiment = std::find(individual.types.begin(), individual.types.end(),
                                      knowrob("RobotExperiment")) != individual.types.end();
    if (!experiment) continue;
    Reader reader(doc, reached);
    EpisodeData data = reader.read(individual);
    data.source_key = "owl:" + file + "#" + data.individual;
    data.origin = file;
    validate_episode(data, file);
    out.push_back(std::move(data));
  }
  if (out.empty()) throw RecorderError(file, "holds no knowrob:RobotExperiment individual");

  // Everything else must have been reached, or be a time point or annotation information.
  for (const auto& individual : doc.individuals()) {
    if (reached.count(individual.iri)) continue;
    const auto& types = individual.types;
    const bool harmless = std::any_of(types.begin(), types.end(), [](const std::string& t) {
      return t == knowrob("TimePoint") || t == knowrob("AnnotationInformation");
    });
    if (!harmless) {
      doc.fail(
          individual.offset,
          fmt::format("individual {} is not reachable from any RobotExperiment", individual.iri));
    }
    for (const auto& p : individual.properties) {
      if (p.iri != knowrob("annotatedParameterType")) {
        doc.fail(p.offset, fmt::format("unknown property <{}> of {}", p.qualified, individual.iri));
      }
    }
  }
  return out;
}

std::vector<EpisodeData> read_owl(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in)
    throw RecorderError(file.string(),
                        std::filesystem::exists(file) ? "cannot be read" : "does not exist");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_owl(text.str(), file.string());
}

std::vector<OwlImportResult> import_owl(sqlite3* archive, const std::filesystem::path& file) {
  std::error_code ec;
  auto absolute = std::filesystem::weakly_canonical(file, ec);
  if (ec) absolute = std::filesystem::absolute(file);
  const auto memories = read_owl(absolute);

  Savepoint savepoint(archive, "recorder_import_owl");
  ensure_schema(archive);
  std::vector<OwlImportResult> results;
  for (const auto& data : memories) {
    OwlImportResult r;
    r.source_key = data.source_key;
    r.task_count = static_cast<std::int64_t>(data.contexts.size());
    r.failure_count = static_cast<std::int64_t>(data.failures.size());
    if (const auto existing = find_episode(archive, data.source_key)) {
      r.em_episode_id = *existing;
      r.already_present = true;
    } else {
      r.em_episode_id = store_episode(archive, data);
    }
    results.push_back(r);
  }
  savepoint.release();
  return results;
}

}  // namespace autoexp::recorder
