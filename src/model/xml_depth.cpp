#include "model/xml_depth.hpp"

namespace wmr {

namespace {

bool ascii_letter(unsigned char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); }
bool digit(unsigned char c) { return c >= '0' && c <= '9'; }
bool hex_digit(unsigned char c) {
  return digit(c) || (c >= 'a' && c <= 'f') || (c >= 'A' && c <= 'F');
}
// TinyXML's IsWhiteSpace: isspace() in the C locale.
bool white(char c) { return c == ' ' || (c >= '\t' && c <= '\r'); }

// TinyXML's IsAlpha takes every byte from 127 up as a letter, 0x7f included: it cannot tell
// the letters of other scripts, so it takes them all.
bool name_start(unsigned char c) { return ascii_letter(c) || c == '_' || c >= 0x7f; }
bool name_char(unsigned char c) {
  return name_start(c) || digit(c) || c == '-' || c == '.' || c == ':';
}

char lower(char c) { return c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c; }

// A cursor over the text that counts lines as it goes.
class Scanner {
 public:
  explicit Scanner(std::string_view text) : text_(text) {}
  bool done() const { return at_ >= text_.size(); }
  char peek(std::size_t ahead = 0) const {
    return at_ + ahead < text_.size() ? text_[at_ + ahead] : '\0';
  }
  bool starts(std::string_view s) const { return text_.substr(at_).starts_with(s); }
  // `s` in lower case, matched without regard to case.
  bool starts_ignoring_case(std::string_view s) const {
    if (text_.size() - at_ < s.size()) return false;
    for (std::size_t i = 0; i < s.size(); ++i) {
      if (lower(text_[at_ + i]) != s[i]) return false;
    }
    return true;
  }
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
  void skip_white() {
    while (!done() && white(peek())) advance();
  }
  std::size_t line() const { return line_; }

  // Past one character of text or of a quoted value, as TinyXML's GetChar reads it. A numeric
  // character reference runs to the first `;` after `&#`, whatever lies between, as long as
  // the characters just before that `;`, back to the nearest `x` (or `#`), are hex (or
  // decimal) digits: so `&#x"<!--x;` is one character to TinyXML, and the `<!--` in it opens
  // no comment. A reference that fails those rules is an error to TinyXML, which then reads
  // no further; the scan reads on as if `&` were a plain character.
  void advance_character() {
    if (peek() == '&' && peek(1) == '#' && peek(2) != '\0') {
      const bool hex = peek(2) == 'x';
      const std::size_t semicolon = text_.find(';', at_ + (hex ? 3 : 2));
      if (semicolon != std::string_view::npos && !(hex && peek(3) == '\0')) {
        const char stop = hex ? 'x' : '#';
        std::size_t i = semicolon;
        while (text_[i - 1] != stop && (hex ? hex_digit(text_[i - 1]) : digit(text_[i - 1]))) --i;
        if (text_[i - 1] == stop) {
          advance(semicolon + 1 - at_);
          return;
        }
      }
    }
    advance();
  }

 private:
  std::string_view text_;
  std::size_t at_ = 0;
  std::size_t line_ = 1;
};

// Past a name, at whatever follows it. Returns false if there is none.
bool read_name(Scanner& s) {
  if (!name_start(static_cast<unsigned char>(s.peek()))) return false;
  while (!s.done() && name_char(static_cast<unsigned char>(s.peek()))) s.advance();
  return true;
}

// Past one attribute, `name = "value"`, as TiXmlAttribute::Parse reads it: a quoted value
// runs to its own quote, whatever it holds (`/>`, `>` and `<!--` included). Returns false
// where TinyXML fails, and so reads no further.
bool read_attribute(Scanner& s) {
  s.skip_white();
  if (!read_name(s)) return false;
  s.skip_white();
  if (s.peek() != '=') return false;
  s.advance();
  s.skip_white();
  const char quote = s.peek();
  if (quote == '"' || quote == '\'') {
    s.advance();
    while (!s.done() && s.peek() != quote) s.advance_character();
    s.advance();
    return true;
  }
  // Unquoted, up to white space, `/` or `>`.
  while (!s.done() && !white(s.peek()) && s.peek() != '/' && s.peek() != '>') {
    if (s.peek() == '"' || s.peek() == '\'') return false;
    s.advance();
  }
  return !s.done();
}

// Past a start tag, from its `<`. Returns whether it has content to come (is not `<a/>`).
// Where TinyXML fails inside the tag, the tag is counted as open and the scan reads on from
// there: it may then see more depth than TinyXML, never less.
bool read_start_tag(Scanner& s) {
  s.advance();  // the `<`
  read_name(s);
  while (true) {
    s.skip_white();
    if (s.done()) return true;
    if (s.peek() == '/') {
      s.advance();
      if (s.peek() != '>') return true;
      s.advance();
      return false;
    }
    if (s.peek() == '>') {
      s.advance();
      return true;
    }
    if (!read_attribute(s)) return true;
  }
}

// Past an XML declaration, from its `<?xml` (in any case), as TiXmlDeclaration::Parse reads
// it: up to the first `>` outside the quoted values of `version`, `encoding` and
// `standalone`, which may hold a `>`. Other words are read up to white space or `>`.
void read_declaration(Scanner& s) {
  s.advance(5);
  while (!s.done()) {
    if (s.peek() == '>') {
      s.advance();
      return;
    }
    s.skip_white();
    if (s.starts_ignoring_case("version") || s.starts_ignoring_case("encoding") ||
        s.starts_ignoring_case("standalone")) {
      if (!read_attribute(s)) return;
    } else {
      while (!s.done() && s.peek() != '>' && !white(s.peek())) s.advance();
    }
  }
}

}  // namespace

std::optional<std::size_t> line_nested_deeper_than(std::string_view xml, std::size_t max_depth) {
  Scanner s(xml);
  std::size_t depth = 0;
  while (!s.done()) {
    if (s.peek() != '<') {
      s.advance_character();
      continue;
    }
    // The order is TiXmlNode::Identify's.
    if (s.starts("</")) {
      depth = depth > 0 ? depth - 1 : 0;
      s.skip_past(">");
    } else if (s.starts_ignoring_case("<?xml")) {
      read_declaration(s);
    } else if (s.starts("<!--")) {
      s.advance(4);  // `<!-->` does not end the comment it opens
      s.skip_past("-->");
    } else if (s.starts("<![CDATA[")) {
      s.skip_past("]]>");
    } else if (name_start(static_cast<unsigned char>(s.peek(1)))) {
      // An element is one level below its parent whether or not it has content: TinyXML
      // recurses into it either way.
      if (depth + 1 > max_depth) return s.line();
      if (read_start_tag(s)) ++depth;
    } else {
      // Other `<!` nodes (`<!DOCTYPE`) and TinyXML's "unknown" ones, `<?...>` other than
      // `<?xml` among them, run to the first `>`.
      s.skip_past(">");
    }
  }
  return std::nullopt;
}

}  // namespace wmr
