// The project's one font (DejaVu Sans, found at run time) and its glyph atlases. Pure CPU: the GL
// backend uploads the atlases as textures; layout code only needs advances (text_width()).
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <string_view>
#include <vector>

namespace clogbox::render {

// One glyph of an atlas: its box in the atlas and where it sits relative to the pen, in pixels.
struct Glyph {
  uint16_t x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // atlas rectangle
  float xoff = 0, yoff = 0;                 // top-left offset from the pen (y down)
  float xoff2 = 0, yoff2 = 0;               // bottom-right offset from the pen
  float advance = 0;
};

// Every glyph of the supported ranges rasterised at one pixel size, as 8-bit coverage.
struct GlyphAtlas {
  int size_px = 0;
  int width = 0, height = 0;
  std::vector<uint8_t> coverage;                // width * height, row 0 at the top
  std::map<uint32_t, Glyph> glyphs;             // by Unicode code point
  const Glyph* find(uint32_t codepoint) const;  // nullptr when not on this page
};

class Font {
 public:
  // The shared font, loaded on first use. Throws std::runtime_error naming the path tried and the
  // package to install when the file is missing.
  static Font& shared();
  explicit Font(const std::string& path);
  ~Font();

  // Horizontal advance of `text` (UTF-8) at `size_px` (ascender-to-descender height).
  float width(std::string_view text, float size_px) const;
  // The em size in pixels of text `size_px` high (ascender to descender).
  float em_px(float size_px) const;
  // Glyphs come in two pages: 0 holds printable ASCII (nearly all text, so its atlas is small
  // and quick to upload), 1 the rest of the supported ranges. page_of() says which.
  static int page_of(uint32_t codepoint) { return codepoint >= 0x20 && codepoint <= 0x7E ? 0 : 1; }
  // The atlas of one page at one integer pixel size, built on first use and kept.
  const GlyphAtlas& atlas(int size_px, int page = 0);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::mutex mutex_;
  std::map<std::pair<int, int>, std::unique_ptr<GlyphAtlas>> atlases_;  // (size, page)
};

// The font file used: $CLOGBOX_FONT if set, else DejaVuSans.ttf from fonts-dejavu-core.
std::string font_path();

// Decodes UTF-8 into code points; invalid bytes become U+FFFD.
std::vector<uint32_t> decode_utf8(std::string_view text);

}  // namespace clogbox::render
