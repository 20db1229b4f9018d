// export_owl: writes a memory in the KnowRob OWL layout of the original SEMREC exporter
// (header with entities, property and class definitions, then event, object, image,
// designator, failure, time-point, experiment and annotation individuals).
#include <fmt/format.h>

#include <map>
#include <set>

#include "recorder/export.h"
#include "recorder/internal/owl_format.h"
#include "recorder/internal/owl_names.h"
#include "recorder/internal/text.h"

namespace autoexp::recorder {

namespace {

using namespace internal;

// Collects the body of the document while remembering every property, class and time
// point used, for the definitions and the time-point section.
class OwlWriter {
 public:
  void begin_individual(const std::string& name, const std::string& owl_class) {
    out_ +=
        fmt::format("    <owl:NamedIndividual rdf:about=\"&log;{}\">\n", xml_escape(name, true));
    use_class(owl_class);
    out_ += fmt::format("        <rdf:type rdf:resource=\"&knowrob;{}\"/>\n", owl_class);
  }
  void end_individual() { out_ += "    </owl:NamedIndividual>\n    \n"; }

  // <knowrob:NAME rdf:resource="&log;TARGET"/>
  void resource(const std::string& property, const std::string& target) {
    use_property("&knowrob;" + property);
    out_ += fmt::format("        <knowrob:{} rdf:resource=\"&log;{}\"/>\n", property,
                        xml_escape(target, true));
  }
  void time(const std::string& property, double seconds) {
    note_time(seconds);
    resource(property, timepoint_name(seconds));
  }
  void note_time(double seconds) { timepoints_.emplace(seconds, timepoint_name(seconds)); }
  // A literal; `datatype` is "" (plain), or an entity-qualified type such as "&xsd;string".
  // Text XML cannot carry is written as xsd:base64Binary instead.
  void literal(const std::string& qualified, std::string_view text, std::string_view datatype) {
    use_property(qualified.rfind("rdfs:", 0) == 0 ? "&rdfs;" + qualified.substr(5)
                                                  : "&knowrob;" + qualified.substr(8));
    if (!is_xml_safe(text)) {
      out_ += fmt::format("        <{0} rdf:datatype=\"{1}\">{2}</{0}>\n", qualified, kXsdBase64,
                          base64_encode(text));
    } else if (datatype.empty()) {
      out_ += fmt::format("        <{0}>{1}</{0}>\n", qualified, xml_escape(text, false));
    } else {
      out_ += fmt::format("        <{0} rdf:datatype=\"{1}\">{2}</{0}>\n", qualified, datatype,
                          xml_escape(text, false));
    }
  }
  void section(const char* title) { out_ += fmt::format("    <!-- {} -->\n\n", title); }

  void use_class(const std::string& owl_class) {
    if (classes_seen_.insert(owl_class).second) classes_.push_back(owl_class);
  }
  void use_property(const std::string& iri) {
    if (properties_seen_.insert(iri).second) properties_.push_back(iri);
  }

  std::string& body() { return out_; }
  const std::vector<std::string>& properties() const { return properties_; }
  const std::vector<std::string>& classes() const { return classes_; }
  const std::map<double, std::string>& timepoints() const { return timepoints_; }

 private:
  std::string out_;
  std::vector<std::string> properties_, classes_;
  std::set<std::string> properties_seen_, classes_seen_;
  std::map<double, std::string> timepoints_;
};

// The literal of a parameter value with its datatype.
std::pair<std::string, const char*> value_literal(const Value& value) {
  switch (value.index()) {
    case 0:
      return {value_to_text(value), kXsdDouble};
    case 1:
      return {std::get<std::string>(value), ""};
    case 2:
      return {value_to_text(value), kXsdBoolean};
    default:
      return {value_to_text(value), kKnowrobPose};
  }
}

}  // namespace

std::string export_owl(const EpisodeData& data) {
  const IndividualNames names(data);
  OwlWriter w;

  // Per-context lists, in table order.
  const std::size_t n = data.contexts.size();
  std::vector<std::vector<std::int64_t>> children(n + 1);
  for (const auto& c : data.contexts)
    children[static_cast<std::size_t>(c.parent_id)].push_back(c.id);
  const auto index = [](std::int64_t id) { return static_cast<std::size_t>(id - 1); };
  std::vector<std::vector<const FailureRecord*>> thrown(n);
  for (const auto& f : data.failures) thrown[index(f.context_id)].push_back(&f);
  std::vector<std::vector<const FailureHandlingRecord*>> handled(n);
  for (const auto& h : data.failure_handling) handled[index(h.context_id)].push_back(&h);
  std::vector<std::vector<const ParameterRecord*>> params(n);
  for (const auto& p : data.parameters) params[index(p.context_id)].push_back(&p);
  std::vector<std::vector<const DesignatorUseRecord*>> uses(n);
  for (const auto& u : data.designator_uses) uses[index(u.context_id)].push_back(&u);
  std::vector<std::vector<const ObjectRecord*>> objects(n);
  for (const auto& o : data.objects) objects[index(o.context_id)].push_back(&o);
  std::vector<std::vector<const ImageRecord*>> images(n);
  for (const auto& i : data.images) images[index(i.context_id)].push_back(&i);
  std::vector<std::string> annotated;  // annotatedParameterType names, first use first
  std::set<std::string> annotated_seen;

  // Event individuals: the task contexts.
  w.section("Event Individuals");
  for (const auto& c : data.contexts) {
    const std::size_t i = index(c.id);
    w.begin_individual(names.context(c.id), encode_name(c.owl_class));
    w.literal("knowrob:taskContext", c.task_type, kXsdString);
    if (c.success) w.literal("knowrob:taskSuccess", *c.success ? "true" : "false", kXsdBoolean);
    w.time("startTime", c.start_sim);
    if (c.end_sim) w.time("endTime", *c.end_sim);
    for (const auto child : children[static_cast<std::size_t>(c.id)]) {
      w.resource("subAction", names.context(child));
    }
    const auto& siblings = children[static_cast<std::size_t>(c.parent_id)];
    const auto position = static_cast<std::size_t>(c.sibling_index);
    if (position > 0) w.resource("previousAction", names.context(siblings[position - 1]));
    if (position + 1 < siblings.size()) {
      w.resource("nextAction", names.context(siblings[position + 1]));
    }
    for (const auto* f : thrown[i]) w.resource("eventFailure", names.failure(f->id));
    for (const auto* h : handled[i]) {
      w.resource(h->action == FailureAction::kCaught ? "caughtFailure" : "rethrownFailure",
                 names.failure(h->failure_id));
    }
    if (c.failure_class != derived_failure_class(c, thrown[i])) {
      w.literal("knowrob:failureClass", c.failure_class, kXsdString);
    }
    for (const auto* p : params[i]) {
      const std::string property = context_property_name(parameter_property(p->kind, p->name));
      const auto [text, datatype] = value_literal(p->value);
      w.literal("knowrob:" + property, text, datatype);
      w.literal("knowrob:annotatedParameterType", property, kXsdString);
      if (annotated_seen.insert(property).second) annotated.push_back(property);
    }
    for (const auto* u : uses[i]) {
      w.resource(context_property_name(encode_name(u->purpose)),
                 names.designator(u->designator_id));
    }
    for (const auto* o : objects[i]) {
      w.resource(context_property_name(encode_name(o->purpose)), names.object(o->seq));
    }
    for (const auto* im : images[i]) w.resource("capturedImage", names.image(im->seq));
    w.end_individual();
  }

  // Objects and images.
  w.section("Object Individuals");
  for (const auto& o : data.objects) {
    w.begin_individual(names.object(o.seq), encode_name(o.object_type));
    w.literal("knowrob:objectName", o.name, kXsdString);
    if (o.properties != "{}") w.literal("knowrob:objectProperties", o.properties, kXsdString);
    if (o.time_sim) w.time("startTime", *o.time_sim);
    w.end_individual();
  }
  w.section("Image Individuals");
  for (const auto& im : data.images) {
    w.begin_individual(names.image(im.seq), "CameraImage");
    w.literal("knowrob:linkToImageFile", im.file, kXsdString);
    w.literal("knowrob:cameraName", im.camera, kXsdString);
    if (im.time_sim) w.time("startTime", *im.time_sim);
    w.end_individual();
  }

  // Designators, with their equations.
  w.section("Designator Individuals");
  for (const auto& d : data.designators) {
    w.begin_individual(names.designator(d.id), encode_name(d.owl_class));
    if (d.time_sim) w.time("creationTime", *d.time_sim);
    if (d.body != "{}") w.literal("knowrob:designatorContent", d.body, kXsdString);
    for (const auto& l : data.designator_links) {
      if (l.earlier_id == d.id) w.resource("successorDesignator", names.designator(l.later_id));
    }
    w.end_individual();
  }

  // Failures.
  w.section("Failure Individuals");
  for (const auto& f : data.failures) {
    w.begin_individual(names.failure(f.id), encode_name(f.failure_class));
    if (!f.message.empty()) w.literal("rdfs:label", f.message, kXsdString);
    if (f.time_sim) w.time("startTime", *f.time_sim);
    w.end_individual();
  }

  // Time points: every one referred to, the experiment's own included.
  if (data.start_sim) w.note_time(*data.start_sim);
  if (data.end_sim) w.note_time(*data.end_sim);
  w.section("Timepoint Individuals");
  for (const auto& [seconds, name] : w.timepoints()) {
    w.begin_individual(name, "TimePoint");
    w.end_individual();
  }

  // The experiment: top-level contexts, metadata, times.
  w.section("Meta Data Individual");
  w.begin_individual(names.experiment(), "RobotExperiment");
  for (const auto top : children[0]) w.resource("subAction", names.context(top));
  for (const auto& [key, value] : data.metadata) {
    w.literal("knowrob:" + experiment_property_name(encode_name(key)), value, kXsdString);
  }
  if (data.end_sim) w.time("endTime", *data.end_sim);
  if (data.start_sim) w.time("startTime", *data.start_sim);
  w.end_individual();

  // Every parameter name used.
  w.section("Parameter Annotation Information Individual");
  w.begin_individual(names.annotation_information(), "AnnotationInformation");
  for (const auto& name : annotated) w.literal("knowrob:annotatedParameterType", name, kXsdString);
  w.end_individual();

  // Header, definitions, body.
  std::string doc = kOwlHeader;
  doc += "    <!-- Property Definitions -->\n\n";
  for (const auto& p : w.properties()) {
    doc += fmt::format("    <owl:ObjectProperty rdf:about=\"{}\"/>\n\n", p);
  }
  doc += "    <!-- Class Definitions -->\n\n";
  for (const auto& c : w.classes()) {
    doc += fmt::format("    <owl:Class rdf:about=\"&knowrob;{}\"/>\n\n", c);
  }
  doc += w.body();
  doc += "</rdf:RDF>\n";
  return doc;
}

}  // namespace autoexp::recorder
