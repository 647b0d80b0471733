#include "model/xml_depth.hpp"

namespace wmr {

namespace {

bool name_start(unsigned char c) {
  // TinyXML takes every byte past ASCII as a letter.
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_' || c >= 0x80;
}

// A cursor over the text that counts lines as it goes.
class Scanner {
 public:
  explicit Scanner(std::string_view text) : text_(text) {}
  bool done() const { return at_ >= text_.size(); }
  char peek(std::size_t ahead = 0) const {
    return at_ + ahead < text_.size() ? text_[at_ + ahead] : '\0';
  }
  bool starts(std::string_view s) const { return text_.substr(at_).starts_with(s); }
  void advance(std::size_t n = 1) {
    for (std::size_t i = 0; i < n && at_ < text_.size(); ++i) {
      if (text_[at_++] == '\n') ++line_;
    }
  }
  // Moves past the next `end`, or to the end of the text.
  void skip_past(std::string_view end) {
    const std::size_t found = text_.find(end, at_);
    advance(found == std::string_view::npos ? text_.size() - at_ : found - at_ + end.size());
  }
  std::size_t line() const { return line_; }

 private:
  std::string_view text_;
  std::size_t at_ = 0;
  std::size_t line_ = 1;
};

// Past the attributes of a start tag, at its `>` or `/>`. Returns whether it closes itself.
bool skip_attributes(Scanner& s) {
  while (!s.done()) {
    const char c = s.peek();
    if (c == '>') {
      s.advance();
      return false;
    }
    if (c == '/' && s.peek(1) == '>') {
      s.advance(2);
      return true;
    }
    if (c == '"' || c == '\'') {
      // A quoted value runs to its own quote, whatever it holds (`/>` and `>` included).
      s.advance();
      s.skip_past(std::string_view(&c, 1));
      continue;
    }
    if (c == '<') return false;  // malformed: count the tag as open and read on from here
    s.advance();
  }
  return false;
}

}  // namespace

std::optional<std::size_t> line_nested_deeper_than(std::string_view xml, std::size_t max_depth) {
  Scanner s(xml);
  std::size_t depth = 0;
  while (!s.done()) {
    if (s.peek() != '<') {
      s.advance();
      continue;
    }
    if (s.starts("</")) {
      depth = depth > 0 ? depth - 1 : 0;
      s.skip_past(">");
    } else if (s.starts("<!--")) {
      s.skip_past("-->");
    } else if (s.starts("<![CDATA[")) {
      s.skip_past("]]>");
    } else if (!s.starts("<!") && !s.starts("<?") &&
               name_start(static_cast<unsigned char>(s.peek(1)))) {
      const std::size_t line = s.line();
      s.advance();
      if (!skip_attributes(s)) {
        if (++depth > max_depth) return line;
      }
    } else {
      s.skip_past(">");  // a declaration, a <!...> node, or TinyXML's "unknown" node
    }
  }
  return std::nullopt;
}

}  // namespace wmr
