#include "model/urdf_xml.hpp"

#include <tinyxml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <optional>
#include <string_view>
#include <vector>

#include "core/text.hpp"
#include "model/robot_description.hpp"
#include "model/xml_depth.hpp"

namespace wmr {

ElementLines::ElementLines(const TiXmlDocument& doc) {
  const TiXmlElement* robot = doc.RootElement();
  for (const TiXmlElement* e = robot->FirstChildElement(); e; e = e->NextSiblingElement()) {
    links_ += std::string_view(e->Value()) == "link";
    const char* name = e->Attribute("name");
    if (name) lines_[std::string(e->Value()) + ":" + name] = e->Row();
  }
}

namespace {

// urdfdom reads a number it cannot parse (nan, 1e400, abc) as a missing element, so that a
// bad mass surfaces as "mass must be positive, got 0". Every numeric attribute of the URDF
// elements is checked first, against the text as written.
void check_numbers(const TiXmlDocument& doc, const std::string& file) {
  static const std::map<std::string, std::vector<std::string>> kNumeric = {
      {"mass", {"value"}},
      {"inertia", {"ixx", "ixy", "ixz", "iyy", "iyz", "izz"}},
      {"origin", {"xyz", "rpy"}},
      {"axis", {"xyz"}},
      {"box", {"size"}},
      {"cylinder", {"radius", "length"}},
      {"sphere", {"radius"}},
      {"limit", {"effort", "velocity", "lower", "upper"}},
      {"dynamics", {"damping", "friction"}},
      {"color", {"rgba"}}};
  std::vector<const TiXmlElement*> stack{doc.RootElement()};  // nesting is bounded already
  while (!stack.empty()) {
    const TiXmlElement* e = stack.back();
    stack.pop_back();
    for (const TiXmlElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
      stack.push_back(c);
    }
    const auto numeric = kNumeric.find(e->Value());
    if (numeric == kNumeric.end()) continue;
    for (const std::string& attribute : numeric->second) {
      const char* text = e->Attribute(attribute.c_str());
      if (!text) continue;
      std::string_view rest = text;
      while (!rest.empty()) {
        const std::size_t start = rest.find_first_not_of(" \t\r\n");
        if (start == std::string_view::npos) break;
        rest.remove_prefix(start);
        const std::size_t end = std::min(rest.find_first_of(" \t\r\n"), rest.size());
        std::string_view token = rest.substr(0, end);
        rest.remove_prefix(end);
        if (!token.empty() && token.front() == '+') token.remove_prefix(1);
        double value = 0.0;
        const auto [at, error] = std::from_chars(token.data(), token.data() + token.size(), value);
        if (error != std::errc() || at != token.data() + token.size() || !std::isfinite(value)) {
          throw InputError(shown(file, 200) + ":" + std::to_string(e->Row()) + ": <" + e->Value() +
                           "> " + attribute + ": \"" + shown(text) +
                           "\" is not a list of finite numbers");
        }
      }
    }
  }
}

// The line of the first element, in document order, that lies deeper than `max_depth` in the
// tree TinyXML built, walked without recursion.
std::optional<int> row_nested_deeper_than(const TiXmlDocument& doc, std::size_t max_depth) {
  const TiXmlElement* e = doc.FirstChildElement();
  std::size_t depth = 1;
  while (e) {
    if (depth > max_depth) return e->Row();
    if (const TiXmlElement* child = e->FirstChildElement()) {
      e = child;
      ++depth;
      continue;
    }
    while (e && !e->NextSiblingElement()) {
      const TiXmlNode* parent = e->Parent();
      e = parent ? parent->ToElement() : nullptr;  // the document itself is no element
      --depth;
    }
    if (e) e = e->NextSiblingElement();
  }
  return std::nullopt;
}

// A xacro file (macros, ${...} and $(...) substitutions) is a program that writes a URDF, not
// one: say so, rather than fail on the first number it has not expanded. A namespace
// declaration alone is no xacro (TurtleBot3's published URDFs keep xmlns:xacro).
void refuse_xacro(const TiXmlDocument& doc, const std::string& name) {
  const auto refuse = [&](const TiXmlElement& e, const std::string& what) {
    throw InputError(name + ":" + std::to_string(e.Row()) + ": " + what +
                     " is xacro, not URDF: expand it first (xacro robot.urdf.xacro > robot.urdf)");
  };
  // In document order, so that the first is named; without recursion (the nesting is held to
  // kMaxXmlDepth before this, but a walk needs no stack at all).
  for (const TiXmlElement* e = doc.RootElement(); e;) {
    const std::string_view element = e->Value();
    if (element.starts_with("xacro:")) refuse(*e, "<" + shown(element) + ">");
    for (const TiXmlAttribute* a = e->FirstAttribute(); a; a = a->Next()) {
      const std::string_view value = a->Value();
      if (value.find("${") != std::string_view::npos ||
          value.find("$(") != std::string_view::npos) {
        refuse(*e, "the value \"" + shown(value) + "\"");
      }
    }
    if (const TiXmlElement* child = e->FirstChildElement()) {
      e = child;
      continue;
    }
    while (e && !e->NextSiblingElement()) {
      const TiXmlNode* parent = e->Parent();
      e = parent ? parent->ToElement() : nullptr;  // the document itself is no element
    }
    if (e) e = e->NextSiblingElement();
  }
}

}  // namespace

InputError nested_too_deep(const std::string& name, long line) {
  return InputError(name + ":" + std::to_string(line) + ": XML nested deeper than " +
                    std::to_string(kMaxXmlDepth) + " elements");
}

ElementLines checked_xml(const std::string& urdf_text, const std::string& display_name) {
  const std::string name = shown(display_name, 200);
  TiXmlDocument doc;
  doc.Parse(urdf_text.c_str());
  // TinyXML's own tree, whatever the scan made of the text: past this check nothing (this
  // loader, urdfdom's second parse of the same text) meets more than kMaxXmlDepth levels.
  if (const auto row = row_nested_deeper_than(doc, kMaxXmlDepth)) {
    throw nested_too_deep(name, *row);
  }
  if (doc.Error()) {
    throw InputError(name + ":" + std::to_string(std::max(1, doc.ErrorRow())) +
                     ": XML error: " + doc.ErrorDesc());
  }
  if (!doc.RootElement() || std::string(doc.RootElement()->Value()) != "robot") {
    throw InputError(name + ": expected a <robot> element at the top");
  }
  refuse_xacro(doc, name);
  check_numbers(doc, display_name);
  return ElementLines(doc);
}

}  // namespace wmr
