// OwlDocument: pugixml parse, DTD entity and namespace expansion, individual collection.
#include "recorder/internal/owl_document.h"

#include <fmt/format.h>

#include <algorithm>
#include <pugixml.hpp>
#include <regex>

#include "recorder/error.h"
#include "recorder/internal/owl_format.h"

namespace autoexp::recorder::internal {

namespace {

// Entity declarations of the internal DTD subset: <!ENTITY name "value">.
std::map<std::string, std::string> read_entities(const pugi::xml_document& doc) {
  std::map<std::string, std::string> entities;
  for (const auto& node : doc.children()) {
    if (node.type() != pugi::node_doctype) continue;
    static const std::regex kEntity(R"re(<!ENTITY\s+([A-Za-z_][\w.-]*)\s+"([^"]*)"\s*>)re");
    const std::string value = node.value();
    for (std::sregex_iterator it(value.begin(), value.end(), kEntity), end; it != end; ++it) {
      entities[(*it)[1]] = (*it)[2];
    }
  }
  return entities;
}

}  // namespace

OwlDocument::OwlDocument(std::string text, std::string file)
    : text_(std::move(text)), file_(std::move(file)) {
  pugi::xml_document doc;
  const auto result =
      doc.load_buffer(text_.data(), text_.size(),
                      pugi::parse_default | pugi::parse_doctype | pugi::parse_ws_pcdata_single,
                      pugi::encoding_utf8);
  if (!result) fail(static_cast<std::size_t>(result.offset), result.description());

  // Entities from the DTD, with the standard ones as fallback.
  auto entities = read_entities(doc);
  for (const auto& [name, value] : std::map<std::string, std::string_view>{{"owl", kOwlNs},
                                                                           {"xsd", kXsdNs},
                                                                           {"knowrob", kKnowrobNs},
                                                                           {"rdfs", kRdfsNs},
                                                                           {"rdf", kRdfNs},
                                                                           {"log", kLogNs}}) {
    entities.emplace(name, std::string(value));
  }
  log_namespace_ = entities["log"];
  const auto expand = [&](const pugi::xml_node& node, std::string_view value) {
    std::string out;
    for (std::size_t i = 0; i < value.size(); ++i) {
      if (value[i] == '&') {
        const auto end = value.find(';', i);
        const auto name =
            std::string(value.substr(i + 1, end == std::string_view::npos ? 0 : end - i - 1));
        const auto it = entities.find(name);
        if (end == std::string_view::npos || it == entities.end()) {
          fail(static_cast<std::size_t>(node.offset_debug()),
               fmt::format("unknown entity in \"{}\"", value));
        }
        out += it->second;
        i = end;
      } else {
        out += value[i];
      }
    }
    return out;
  };

  // The root and its namespace prefixes.
  const auto root = doc.document_element();
  if (std::string_view(root.name()) != "rdf:RDF") {
    fail(static_cast<std::size_t>(root.offset_debug()),
         fmt::format("expected <rdf:RDF> as the root element, found <{}>", root.name()));
  }
  std::map<std::string, std::string> prefixes;
  for (const auto& attr : root.attributes()) {
    const std::string_view name = attr.name();
    if (name.substr(0, 6) == "xmlns:") prefixes[std::string(name.substr(6))] = attr.value();
  }
  const auto resolve = [&](const pugi::xml_node& node) {
    const std::string_view qualified = node.name();
    const auto colon = qualified.find(':');
    const auto it = colon == std::string_view::npos
                        ? prefixes.end()
                        : prefixes.find(std::string(qualified.substr(0, colon)));
    if (it == prefixes.end()) {
      fail(static_cast<std::size_t>(node.offset_debug()),
           fmt::format("element <{}> has no declared namespace prefix", qualified));
    }
    return it->second + std::string(qualified.substr(colon + 1));
  };

  // Individuals; definitions and the ontology header are skipped.
  for (const auto& node : root.children()) {
    if (node.type() != pugi::node_element) continue;
    const std::string_view name = node.name();
    if (name == "owl:Ontology" || name == "owl:ObjectProperty" || name == "owl:Class" ||
        name == "owl:DatatypeProperty" || name == "owl:AnnotationProperty") {
      continue;
    }
    const auto offset = static_cast<std::size_t>(node.offset_debug());
    if (name != "owl:NamedIndividual") {
      fail(offset, fmt::format("unexpected element <{}> (expected owl:NamedIndividual, "
                               "owl:ObjectProperty, owl:Class or owl:Ontology)",
                               name));
    }
    OwlIndividual individual;
    individual.offset = offset;
    const auto about = node.attribute("rdf:about");
    if (!about) fail(offset, "owl:NamedIndividual without rdf:about");
    individual.iri = expand(node, about.value());

    for (const auto& child : node.children()) {
      if (child.type() == pugi::node_comment) continue;
      if (child.type() != pugi::node_element) {
        if (child.type() == pugi::node_pcdata &&
            std::string_view(child.value()).find_first_not_of(" \t\r\n") ==
                std::string_view::npos) {
          continue;
        }
        fail(static_cast<std::size_t>(child.offset_debug()),
             fmt::format("unexpected text inside individual {}", individual.iri));
      }
      OwlProperty property;
      property.offset = static_cast<std::size_t>(child.offset_debug());
      property.qualified = child.name();
      property.iri = resolve(child);
      for (const auto& attr : child.attributes()) {
        const std::string_view attr_name = attr.name();
        if (attr_name == "rdf:resource") {
          property.resource = expand(child, attr.value());
        } else if (attr_name == "rdf:datatype") {
          property.datatype = expand(child, attr.value());
        } else if (attr_name != "xml:lang") {
          fail(property.offset,
               fmt::format("unexpected attribute {} on <{}>", attr_name, property.qualified));
        }
      }
      for (const auto& grandchild : child.children()) {
        if (grandchild.type() == pugi::node_element) {
          fail(static_cast<std::size_t>(grandchild.offset_debug()),
               fmt::format("nested element <{}> inside <{}> is not supported", grandchild.name(),
                           property.qualified));
        }
      }
      property.text = child.text().get();
      if (property.iri == std::string(kRdfNs) + "type") {
        if (!property.resource) fail(property.offset, "rdf:type without rdf:resource");
        individual.types.push_back(*property.resource);
        continue;
      }
      individual.properties.push_back(std::move(property));
    }
    if (!by_iri_.emplace(individual.iri, individuals_.size()).second) {
      fail(offset, fmt::format("individual {} is defined twice", individual.iri));
    }
    individuals_.push_back(std::move(individual));
  }
}

const OwlIndividual* OwlDocument::find(const std::string& iri) const {
  const auto it = by_iri_.find(iri);
  return it == by_iri_.end() ? nullptr : &individuals_[it->second];
}

std::string OwlDocument::position(std::size_t offset) const {
  offset = std::min(offset, text_.size());
  // pugixml reports an element at its name; point at its '<'.
  if (offset > 0 && text_[offset - 1] == '<') --offset;
  const auto line = 1 + std::count(text_.begin(), text_.begin() + static_cast<long>(offset), '\n');
  const auto line_start = text_.rfind('\n', offset == 0 ? 0 : offset - 1);
  const auto column =
      line_start == std::string::npos || offset == 0 ? offset + 1 : offset - line_start;
  return fmt::format("line {}, column {}", line, column);
}

void OwlDocument::fail(std::size_t offset, const std::string& what) const {
  throw RecorderError(file_, fmt::format("{}: {}", position(offset), what));
}

}  // namespace autoexp::recorder::internal
