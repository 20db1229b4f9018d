// The syntactic layer of the OWL importer: an RDF/XML file as a list of NamedIndividuals
// with their properties, IRIs expanded (DTD entities, namespace prefixes) and positions
// kept for error messages.
#pragma once

#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace autoexp::recorder::internal {

/// One property element of an individual.
struct OwlProperty {
  std::string iri;                      // namespace + local name, e.g. knowrob's "taskContext"
  std::string qualified;                // as written, e.g. "knowrob:taskContext"
  std::optional<std::string> resource;  // expanded rdf:resource, for object properties
  std::string datatype;                 // expanded rdf:datatype, "" for plain literals
  std::string text;                     // literal text (entities and references decoded)
  std::size_t offset = 0;               // byte offset in the file
};

/// One owl:NamedIndividual.
struct OwlIndividual {
  std::string iri;                 // expanded rdf:about
  std::vector<std::string> types;  // expanded rdf:type resources
  std::vector<OwlProperty> properties;
  std::size_t offset = 0;
};

/// A parsed file: its individuals in document order and a way to turn offsets into
/// "line L, column C".
class OwlDocument {
 public:
  /// Parses `text`; throws RecorderError(file, "line L, column C: ...") for malformed XML,
  /// unknown entities or prefixes, unexpected elements or attributes.
  OwlDocument(std::string text, std::string file);

  const std::vector<OwlIndividual>& individuals() const { return individuals_; }
  const OwlIndividual* find(const std::string& iri) const;
  /// "line L, column C" of a byte offset (1-based).
  std::string position(std::size_t offset) const;
  /// Throws RecorderError(file, "line L, column C: what").
  [[noreturn]] void fail(std::size_t offset, const std::string& what) const;
  const std::string& file() const { return file_; }
  /// The namespace of the memory's own individuals (the DTD's "log" entity).
  const std::string& log_namespace() const { return log_namespace_; }

 private:
  std::string text_;
  std::string log_namespace_;
  std::string file_;
  std::vector<OwlIndividual> individuals_;
  std::map<std::string, std::size_t> by_iri_;
};

}  // namespace autoexp::recorder::internal
