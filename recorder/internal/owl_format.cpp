// The OWL header and the reserved-name rules of the KnowRob format.
#include "recorder/internal/owl_format.h"

#include <algorithm>

#include <fmt/format.h>

namespace autoexp::recorder::internal {

const char* const kOwlHeader = R"(<?xml version="1.0" encoding="utf-8"?>

<!DOCTYPE rdf:RDF [
    <!ENTITY owl "http://www.w3.org/2002/07/owl#">
    <!ENTITY xsd "http://www.w3.org/2001/XMLSchema#">
    <!ENTITY knowrob "http://knowrob.org/kb/knowrob.owl#">
    <!ENTITY rdfs "http://www.w3.org/2000/01/rdf-schema#">
    <!ENTITY rdf "http://www.w3.org/1999/02/22-rdf-syntax-ns#">
    <!ENTITY log "http://knowrob.org/kb/cram_log.owl#">
]>

<rdf:RDF xmlns="http://knowrob.org/kb/cram_log.owl#"
     xml:base="http://knowrob.org/kb/cram_log.owl"
     xmlns:owl="http://www.w3.org/2002/07/owl#"
     xmlns:xsd="http://www.w3.org/2001/XMLSchema#"
     xmlns:knowrob="http://knowrob.org/kb/knowrob.owl#"
     xmlns:rdfs="http://www.w3.org/2000/01/rdf-schema#"
     xmlns:rdf="http://www.w3.org/1999/02/22-rdf-syntax-ns#"
     xmlns:log="http://knowrob.org/kb/cram_log.owl#">

    <owl:Ontology rdf:about="http://knowrob.org/kb/cram_log.owl">
        <owl:imports rdf:resource="package://knowrob_common/owl/knowrob.owl"/>
    </owl:Ontology>

)";

const std::vector<std::string_view>& reserved_context_properties() {
  static const std::vector<std::string_view> kNames = {
      "taskContext",   "taskSuccess",     "startTime",    "endTime",
      "subAction",     "previousAction",  "nextAction",   "eventFailure",
      "caughtFailure", "rethrownFailure", "failureClass", "annotatedParameterType",
      "capturedImage"};
  return kNames;
}

const std::vector<std::string_view>& reserved_experiment_properties() {
  static const std::vector<std::string_view> kNames = {"subAction", "startTime", "endTime"};
  return kNames;
}

namespace {

std::string escape_if_reserved(const std::string& encoded,
                               const std::vector<std::string_view>& reserved) {
  if (encoded.empty() || std::find(reserved.begin(), reserved.end(), encoded) == reserved.end()) {
    return encoded;
  }
  return fmt::format("_x{:02X}_", static_cast<unsigned char>(encoded[0])) + encoded.substr(1);
}

}  // namespace

std::string context_property_name(const std::string& encoded) {
  return escape_if_reserved(encoded, reserved_context_properties());
}

std::string experiment_property_name(const std::string& encoded) {
  return escape_if_reserved(encoded, reserved_experiment_properties());
}

std::string derived_failure_class(const ContextRecord& context,
                                  const std::vector<const FailureRecord*>& thrown) {
  if (!context.success || *context.success || thrown.empty()) return "";
  return thrown.back()->failure_class;
}

}  // namespace autoexp::recorder::internal
