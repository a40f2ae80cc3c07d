// SVG files read back with libxml2 (Debian's libxml2-dev): a strict XML parse, then the elements
// by name and class, for the vector-output tests.
#pragma once

#include <libxml/parser.h>
#include <libxml/tree.h>

#include <map>
#include <string>
#include <vector>

namespace clogbox::test {

struct SvgElement {
  std::string name;  // "polygon", "circle", "text", ...
  std::map<std::string, std::string> attributes;
  std::string text;  // the content of a <text>
  std::string attr(const std::string& key) const {
    const auto it = attributes.find(key);
    return it == attributes.end() ? std::string() : it->second;
  }
};

struct SvgDocument {
  bool ok = false;
  std::string error;
  std::string root;  // the root element's name
  std::map<std::string, std::string> root_attributes;
  std::vector<SvgElement> elements;  // every element below the root, in document order

  // Elements named `name` (empty: any) whose class list holds `cls` (empty: any).
  std::vector<const SvgElement*> find(const std::string& name, const std::string& cls = "") const {
    std::vector<const SvgElement*> out;
    for (const auto& e : elements) {
      if (!name.empty() && e.name != name) continue;
      if (!cls.empty()) {
        const std::string c = " " + e.attr("class") + " ";
        if (c.find(" " + cls + " ") == std::string::npos) continue;
      }
      out.push_back(&e);
    }
    return out;
  }
};

inline void collect(xmlNode* node, std::vector<SvgElement>& out) {
  for (xmlNode* n = node; n; n = n->next) {
    if (n->type != XML_ELEMENT_NODE) continue;
    SvgElement e;
    e.name = reinterpret_cast<const char*>(n->name);
    for (xmlAttr* a = n->properties; a; a = a->next) {
      xmlChar* v = xmlNodeListGetString(n->doc, a->children, 1);
      e.attributes[reinterpret_cast<const char*>(a->name)] = v ? reinterpret_cast<char*>(v) : "";
      xmlFree(v);
    }
    if (e.name == "text") {
      xmlChar* t = xmlNodeGetContent(n);
      e.text = t ? reinterpret_cast<char*>(t) : "";
      xmlFree(t);
    }
    out.push_back(std::move(e));
    collect(n->children, out);
  }
}

// Parses `content` strictly (no recovery, no network, no entity expansion from outside).
inline SvgDocument parse_svg(const std::string& content) {
  SvgDocument d;
  xmlDoc* doc = xmlReadMemory(content.data(), static_cast<int>(content.size()), "picture.svg",
                              nullptr, XML_PARSE_NONET | XML_PARSE_NOERROR | XML_PARSE_NOWARNING);
  if (!doc) {
    const xmlError* err = xmlGetLastError();
    d.error = err && err->message ? err->message : "not well-formed XML";
    return d;
  }
  xmlNode* root = xmlDocGetRootElement(doc);
  if (root) {
    d.root = reinterpret_cast<const char*>(root->name);
    for (xmlAttr* a = root->properties; a; a = a->next) {
      xmlChar* v = xmlNodeListGetString(doc, a->children, 1);
      d.root_attributes[reinterpret_cast<const char*>(a->name)] =
          v ? reinterpret_cast<char*>(v) : "";
      xmlFree(v);
    }
    collect(root->children, d.elements);
  }
  xmlFreeDoc(doc);
  d.ok = root != nullptr;
  return d;
}

}  // namespace clogbox::test
