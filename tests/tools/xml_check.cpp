#include "xml_check.hpp"

#include <cctype>

namespace {
bool name_start(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_' || c == ':'; }
bool name_char(char c) {
  return name_start(c) || std::isdigit(static_cast<unsigned char>(c)) || c == '-' || c == '.';
}

struct Parser {
  explicit Parser(const std::string& text) : s(text) {}
  const std::string& s;
  std::size_t i = 0;
  XmlCheck result;
  std::vector<std::size_t> open;  // indices into result.elements

  bool fail(const std::string& what) {
    if (result.error.empty()) result.error = what + " at byte " + std::to_string(i);
    return false;
  }
  bool starts(const char* p) const { return s.compare(i, std::char_traits<char>::length(p), p) == 0; }
  void skip_space() {
    while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
  }
  bool name(std::string* out) {
    if (i >= s.size() || !name_start(s[i])) return fail("expected a name");
    const std::size_t b = i;
    while (i < s.size() && name_char(s[i])) ++i;
    *out = s.substr(b, i - b);
    return true;
  }
  // Decodes text up to `stop`, checking entities; '<' is never allowed in it.
  bool chars(char stop, std::string* out) {
    while (i < s.size() && s[i] != stop) {
      if (s[i] == '<') return fail("'<' in text or attribute");
      if (s[i] == '&') {
        static const std::pair<const char*, char> entities[] = {
            {"&amp;", '&'}, {"&lt;", '<'}, {"&gt;", '>'}, {"&quot;", '"'}, {"&apos;", '\''}};
        bool found = false;
        for (const auto& e : entities)
          if (starts(e.first)) {
            *out += e.second;
            i += std::char_traits<char>::length(e.first);
            found = true;
            break;
          }
        if (!found) return fail("unknown entity");
        continue;
      }
      const unsigned char c = static_cast<unsigned char>(s[i]);
      if (c < 0x20 && c != '\t' && c != '\n' && c != '\r') return fail("control character");
      *out += s[i++];
    }
    return true;
  }
  bool run() {
    if (starts("<?xml")) {
      const std::size_t end = s.find("?>", i);
      if (end == std::string::npos) return fail("unterminated XML declaration");
      i = end + 2;
    }
    bool seen_root = false;
    while (true) {
      if (open.empty()) skip_space();
      if (i >= s.size()) break;
      if (starts("<!--")) {
        const std::size_t end = s.find("-->", i);
        if (end == std::string::npos) return fail("unterminated comment");
        i = end + 3;
        continue;
      }
      if (starts("</")) {
        i += 2;
        std::string n;
        if (!name(&n)) return false;
        skip_space();
        if (i >= s.size() || s[i] != '>') return fail("expected '>'");
        ++i;
        if (open.empty() || result.elements[open.back()].name != n) return fail("mismatched end tag </" + n + ">");
        open.pop_back();
        continue;
      }
      if (s[i] == '<') {
        ++i;
        if (open.empty() && seen_root) return fail("second root element");
        seen_root = true;
        XmlElement e;
        if (!name(&e.name)) return false;
        while (true) {
          const std::size_t before = i;
          skip_space();
          if (i >= s.size()) return fail("unterminated tag");
          if (s[i] == '>' || starts("/>")) break;
          if (i == before) return fail("expected space before attribute");
          std::string an;
          if (!name(&an)) return false;
          skip_space();
          if (i >= s.size() || s[i] != '=') return fail("expected '='");
          ++i;
          skip_space();
          if (i >= s.size() || (s[i] != '"' && s[i] != '\'')) return fail("unquoted attribute");
          const char q = s[i++];
          std::string value;
          if (!chars(q, &value)) return false;
          if (i >= s.size()) return fail("unterminated attribute");
          ++i;
          if (e.attributes.count(an)) return fail("duplicate attribute " + an);
          e.attributes[an] = value;
        }
        const bool empty = starts("/>");
        i += empty ? 2 : 1;
        result.elements.push_back(e);
        if (!empty) open.push_back(result.elements.size() - 1);
        continue;
      }
      if (open.empty()) return fail("text outside the root element");
      std::string text;
      if (!chars('<', &text)) return false;
      result.elements[open.back()].text += text;
    }
    if (!open.empty()) return fail("unclosed element <" + result.elements[open.back()].name + ">");
    if (!seen_root) return fail("no root element");
    return true;
  }
};
}  // namespace

XmlCheck check_xml(const std::string& text) {
  Parser p(text);
  p.result.ok = p.run();
  return p.result;
}
