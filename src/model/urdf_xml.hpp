#pragma once

// The URDF's XML as TinyXML reads it, before urdfdom does: the guards (nesting held to
// kMaxXmlDepth, XML errors, a <robot> at the top, no xacro, every number finite) and the
// lines of the elements for messages.

#include <map>
#include <string>

#include "core/error.hpp"

class TiXmlDocument;

namespace wmr {

/// Line numbers of the <link> and <joint> elements, for messages.
class ElementLines {
 public:
  explicit ElementLines(const TiXmlDocument& doc);
  std::size_t links() const { return links_; }
  int line(const std::string& kind, const std::string& name) const {
    const auto it = lines_.find(kind + ":" + name);
    return it == lines_.end() ? 0 : it->second;
  }

 private:
  std::map<std::string, int> lines_;
  std::size_t links_ = 0;
};

/// The refusal of XML nested deeper than kMaxXmlDepth from `line` of the file shown as `name`.
InputError nested_too_deep(const std::string& name, long line);

/// TinyXML's reading of `urdf_text` (shown as `display_name`): its checks, and the elements'
/// lines for the messages. The tree goes before urdfdom parses the text again, which so reuses
/// its memory (fresh pages are what a short run's start-up mostly pays for). Throws
/// InputError naming the file, the line and the element.
ElementLines checked_xml(const std::string& urdf_text, const std::string& display_name);

}  // namespace wmr
