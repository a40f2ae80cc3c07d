// DrawList shapes -> SVG 1.1. The raster path draws a grain as an inset fill plus the band
// between the inset and the true outline; here that is one element whose stroke, centred on the
// band's midline and as wide as the band, covers exactly the band, so both outputs agree on every
// edge. Strokes use the raster path's joins: mitred up to a limit of 4, bevelled beyond.
#include "clogbox/render/svg.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "clogbox/file_io.h"
#include "font.h"

namespace clogbox::render {
namespace {

// A coordinate or length: two decimals (a hundredth of a pixel), no trailing zeros.
std::string num(float v) {
  if (!std::isfinite(v)) v = 0;
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", static_cast<double>(v));
  std::string s = buf;
  while (s.back() == '0') s.pop_back();
  if (s.back() == '.') s.pop_back();
  return s == "-0" ? "0" : s;
}

std::string hex(Color c) {
  auto ch = [](float v) { return static_cast<int>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255)); };
  char buf[8];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", ch(c.r), ch(c.g), ch(c.b));
  return buf;
}

// fill="#rrggbb" (and fill-opacity when translucent); `what` is "fill" or "stroke".
std::string paint(const char* what, Color c) {
  std::string s = std::string(" ") + what + "=\"" + hex(c) + "\"";
  if (c.a < 1) s += std::string(" ") + what + "-opacity=\"" + num(std::max(0.0f, c.a)) + "\"";
  return s;
}

// Text as valid XML: markup characters escaped, control characters and broken UTF-8 as U+FFFD.
std::string xml_text(const std::string& text) {
  std::string out;
  for (uint32_t cp : decode_utf8(text)) {
    if (cp == '&')
      out += "&amp;";
    else if (cp == '<')
      out += "&lt;";
    else if (cp == '>')
      out += "&gt;";
    else if (cp == '"')
      out += "&quot;";
    else {
      if (cp < 0x20 || (cp >= 0x7F && cp < 0xA0) || (cp >= 0xD800 && cp < 0xE000) || cp > 0x10FFFF)
        cp = 0xFFFD;
      if (cp < 0x80) {
        out += static_cast<char>(cp);
      } else if (cp < 0x800) {
        out += static_cast<char>(0xC0 | (cp >> 6));
        out += static_cast<char>(0x80 | (cp & 0x3F));
      } else if (cp < 0x10000) {
        out += static_cast<char>(0xE0 | (cp >> 12));
        out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
        out += static_cast<char>(0x80 | (cp & 0x3F));
      } else {
        out += static_cast<char>(0xF0 | (cp >> 18));
        out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
        out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
        out += static_cast<char>(0x80 | (cp & 0x3F));
      }
    }
  }
  return out;
}

std::string points(const Point* p, size_t n) {
  // Appended piece by piece: `const char* + std::string&&` makes GCC 12 warn falsely
  // (-Wrestrict, GCC bug 105651).
  std::string s;
  for (size_t i = 0; i < n; ++i) {
    if (i) s += ' ';
    s += num(p[i].x);
    s += ',';
    s += num(p[i].y);
  }
  return s;
}

std::string class_attr(const DrawList& list, int tag) {
  const std::string& t = list.tags()[static_cast<size_t>(tag)];
  return t.empty() ? std::string() : " class=\"" + xml_text(t) + "\"";
}

std::string stroke_attrs(Color c, float width) {
  return " fill=\"none\"" + paint("stroke", c) + " stroke-width=\"" + num(width) +
         "\" stroke-linejoin=\"miter\" stroke-miterlimit=\"4\"";
}

// One shape as one element.
std::string element(const DrawList& list, const DrawList::Shape& s) {
  using Kind = DrawList::ShapeKind;
  const Point* p = list.shape_points().data() + s.first;
  const std::string cls = class_attr(list, s.tag);
  switch (s.kind) {
    case Kind::kPolygon:
      return "<polygon" + cls + " points=\"" + points(p, s.count) + "\"" + paint("fill", s.fill) +
             "/>";
    case Kind::kCircle:
      return "<circle" + cls + " cx=\"" + num(s.centre.x) + "\" cy=\"" + num(s.centre.y) +
             "\" r=\"" + num(s.radius) + "\"" + paint("fill", s.fill) + "/>";
    case Kind::kRing:
      return "<path" + cls + " d=\"M" + points(p, s.count) + "Z M" + points(p + s.count, s.count) +
             "Z\" fill-rule=\"evenodd\"" + paint("fill", s.fill) + "/>";
    case Kind::kStrokeClosed:
      return "<polygon" + cls + " points=\"" + points(p, s.count) + "\"" +
             stroke_attrs(s.fill, s.width) + "/>";
    case Kind::kPolyline:
      if (s.count == 2)
        return "<line" + cls + " x1=\"" + num(p[0].x) + "\" y1=\"" + num(p[0].y) + "\" x2=\"" +
               num(p[1].x) + "\" y2=\"" + num(p[1].y) + "\"" + paint("stroke", s.fill) +
               " stroke-width=\"" + num(s.width) + "\"/>";
      return "<polyline" + cls + " points=\"" + points(p, s.count) + "\"" +
             stroke_attrs(s.fill, s.width) + "/>";
    case Kind::kOutlined: {
      std::vector<Point> mid(s.count);
      for (uint32_t i = 0; i < s.count; ++i)
        mid[i] = {(p[i].x + p[s.count + i].x) / 2, (p[i].y + p[s.count + i].y) / 2};
      return "<polygon" + cls + " points=\"" + points(mid.data(), mid.size()) + "\"" +
             paint("fill", s.fill) + paint("stroke", s.stroke) + " stroke-width=\"" + num(s.width) +
             "\" stroke-linejoin=\"miter\" stroke-miterlimit=\"10\"/>";
    }
    case Kind::kOutlinedCircle:
      return "<circle" + cls + " cx=\"" + num(s.centre.x) + "\" cy=\"" + num(s.centre.y) +
             "\" r=\"" + num(s.radius - s.width / 2) + "\"" + paint("fill", s.fill) +
             paint("stroke", s.stroke) + " stroke-width=\"" + num(s.width) + "\"/>";
  }
  return {};
}

std::string text_element(const DrawList& list, const TextItem& t, int tag) {
  const char* anchor = t.anchor == TextAnchor::kLeft     ? "start"
                       : t.anchor == TextAnchor::kCenter ? "middle"
                                                         : "end";
  std::string e = "<text" + class_attr(list, tag) + " x=\"" + num(t.pos.x) + "\" y=\"" +
                  num(t.pos.y) + "\" font-size=\"" + num(font_em_px(t.size_px)) +
                  "\" text-anchor=\"" + anchor + "\"" + paint("fill", t.color);
  if (t.vertical) e += " transform=\"rotate(-90 " + num(t.pos.x) + " " + num(t.pos.y) + ")\"";
  return e + ">" + xml_text(t.text) + "</text>";
}

}  // namespace

std::string svg_document(const DrawList& list, int width, int height, Color background) {
  if (width <= 0 || height <= 0)
    throw std::invalid_argument("image size must be positive, got " + std::to_string(width) + "x" +
                                std::to_string(height));
  const std::string w = std::to_string(width), h = std::to_string(height);
  std::string out =
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" +
      w + "\" height=\"" + h + "\" viewBox=\"0 0 " + w + " " + h + "\">\n";
  if (!list.clips().empty()) {
    out += "<defs>\n";
    for (size_t i = 0; i < list.clips().size(); ++i) {
      const auto& [lo, hi] = list.clips()[i];
      out += "<clipPath id=\"clip" + std::to_string(i) + "\"><rect x=\"" + num(lo.x) + "\" y=\"" +
             num(lo.y) + "\" width=\"" + num(std::max(0.0f, hi.x - lo.x)) + "\" height=\"" +
             num(std::max(0.0f, hi.y - lo.y)) + "\"/></clipPath>\n";
    }
    out += "</defs>\n";
  }
  out += "<rect class=\"clear\" width=\"" + w + "\" height=\"" + h + "\"" +
         paint("fill", background) + "/>\n";
  // Runs of shapes sharing a clip rectangle go into one clipped group.
  int open_clip = -1;
  for (const DrawList::Shape& s : list.shapes()) {
    if (s.clip != open_clip) {
      if (open_clip >= 0) out += "</g>\n";
      if (s.clip >= 0) out += "<g clip-path=\"url(#clip" + std::to_string(s.clip) + ")\">\n";
      open_clip = s.clip;
    }
    out += element(list, s) + "\n";
  }
  if (open_clip >= 0) out += "</g>\n";
  // Text last and unclipped, as the GL backend draws it.
  if (!list.texts().empty()) {
    out += "<g font-family=\"DejaVu Sans, Verdana, sans-serif\">\n";
    for (size_t i = 0; i < list.texts().size(); ++i)
      out += text_element(list, list.texts()[i], list.text_tags()[i]) + "\n";
    out += "</g>\n";
  }
  return out + "</svg>\n";
}

void write_svg(const DrawList& list, int width, int height, const std::string& path,
               Color background) {
  write_file_atomically(path, svg_document(list, width, height, background));
}

}  // namespace clogbox::render
