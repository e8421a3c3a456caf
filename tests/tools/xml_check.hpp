// A small XML 1.0 well-formedness checker for the SVG tests: one root element, properly nested and
// matched tags, quoted attributes without duplicates, known entities only, no stray '<' or '&'.
// It also collects each element's attributes so tests can read the path data back.
#pragma once

#include <map>
#include <string>
#include <vector>

struct XmlElement {
  std::string name;
  std::map<std::string, std::string> attributes;  // values with entities decoded
  std::string text;                               // character data directly inside (decoded)
};

struct XmlCheck {
  bool ok = false;
  std::string error;                 // first problem, with its byte offset
  std::vector<XmlElement> elements;  // in document order
};

XmlCheck check_xml(const std::string& text);
