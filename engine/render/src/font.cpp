// stb_truetype over DejaVu Sans. The font is read once; atlases are packed per pixel size so text
// drawn at 3x (supersampling) is rasterised at 3x rather than magnified.
#include "font.h"

#include <cmath>
#include <cstdlib>
#include <optional>
#include <stdexcept>

#include "clogbox/file_io.h"
#include "clogbox/render/draw_list.h"
#include "stb_truetype.h"

namespace clogbox::render {
namespace {

constexpr const char* kDefaultFont = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

// Latin-1, Greek, sub/superscripts and a few mathematical signs: what axis labels and
// annotations in this project use (d, tau, mu, J_15, >=, x, minus).
struct Range {
  uint32_t first, last;
};
constexpr Range kRanges[] = {{0x20, 0x7E},     {0xA0, 0xFF},     {0x391, 0x3C9},   {0x2070, 0x209C},
                             {0x2212, 0x2212}, {0x2248, 0x2248}, {0x2264, 0x2265}, {0x2013, 0x2014},
                             {0x2022, 0x2022}, {0xFFFD, 0xFFFD}};

}  // namespace

struct Font::Impl {
  std::vector<unsigned char> data;
  stbtt_fontinfo info{};
};

std::string font_path() {
  if (const char* env = std::getenv("CLOGBOX_FONT"); env && *env) return env;
  return kDefaultFont;
}

std::vector<uint32_t> decode_utf8(std::string_view s) {
  std::vector<uint32_t> out;
  for (size_t i = 0; i < s.size();) {
    const auto b = static_cast<unsigned char>(s[i]);
    int len = b < 0x80 ? 1 : (b >> 5) == 6 ? 2 : (b >> 4) == 14 ? 3 : (b >> 3) == 30 ? 4 : 0;
    if (len == 0 || i + static_cast<size_t>(len) > s.size()) {
      out.push_back(0xFFFD);
      ++i;
      continue;
    }
    uint32_t cp = len == 1 ? b : b & (0x7F >> len);
    bool ok = true;
    for (int k = 1; k < len; ++k) {
      const auto c = static_cast<unsigned char>(s[i + static_cast<size_t>(k)]);
      if ((c >> 6) != 2) ok = false;
      cp = (cp << 6) | (c & 0x3F);
    }
    out.push_back(ok ? cp : 0xFFFD);
    i += ok ? static_cast<size_t>(len) : 1;
  }
  return out;
}

const Glyph* GlyphAtlas::find(uint32_t codepoint) const {
  auto it = glyphs.find(codepoint);
  return it == glyphs.end() ? nullptr : &it->second;
}

Font& Font::shared() {
  static Font font(font_path());
  return font;
}

Font::Font(const std::string& path) : impl_(std::make_unique<Impl>()) {
  const std::optional<std::string> file = read_file(path);
  if (!file) {
    throw std::runtime_error("font not found: " + path +
                             " (install the Debian package fonts-dejavu-core, or set "
                             "CLOGBOX_FONT to a TrueType file)");
  }
  impl_->data.assign(file->begin(), file->end());
  const int offset = stbtt_GetFontOffsetForIndex(impl_->data.data(), 0);
  if (offset < 0 || !stbtt_InitFont(&impl_->info, impl_->data.data(), offset)) {
    throw std::runtime_error("not a TrueType font: " + path);
  }
}

Font::~Font() = default;

float Font::width(std::string_view text, float size_px) const {
  const float scale = stbtt_ScaleForPixelHeight(&impl_->info, size_px);
  float w = 0;
  for (uint32_t cp : decode_utf8(text)) {
    int advance = 0, lsb = 0;
    int glyph = stbtt_FindGlyphIndex(&impl_->info, static_cast<int>(cp));
    if (glyph == 0) glyph = stbtt_FindGlyphIndex(&impl_->info, '?');
    stbtt_GetGlyphHMetrics(&impl_->info, glyph, &advance, &lsb);
    w += static_cast<float>(advance) * scale;
  }
  return w;
}

float Font::em_px(float size_px) const {
  return stbtt_ScaleForPixelHeight(&impl_->info, size_px) /
         stbtt_ScaleForMappingEmToPixels(&impl_->info, 1);
}

const GlyphAtlas& Font::atlas(int size_px, int page) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (size_px < 1) size_px = 1;
  auto& slot = atlases_[{size_px, page}];
  if (slot) return *slot;

  std::vector<int> codepoints;
  for (const Range& r : kRanges)
    for (uint32_t cp = r.first; cp <= r.last; ++cp)
      if (page_of(cp) == page && (stbtt_FindGlyphIndex(&impl_->info, static_cast<int>(cp)) != 0))
        codepoints.push_back(static_cast<int>(cp));

  auto atlas = std::make_unique<GlyphAtlas>();
  atlas->size_px = size_px;
  std::vector<stbtt_packedchar> packed(codepoints.size());
  // Grow a power-of-two atlas (any GL 1.1 accepts it), doubling width and height in turn, until
  // every glyph fits: the smallest texture is the quickest to upload.
  for (int step = 0; step < 14; ++step) {
    const int w = 128 << ((step + 1) / 2), h = 128 << (step / 2);
    atlas->width = w;
    atlas->height = h;
    atlas->coverage.assign(static_cast<size_t>(w) * static_cast<size_t>(h), 0);
    stbtt_pack_context pc;
    if (!stbtt_PackBegin(&pc, atlas->coverage.data(), w, h, 0, 1, nullptr)) continue;
    stbtt_pack_range range{};
    range.font_size = static_cast<float>(size_px);
    range.array_of_unicode_codepoints = codepoints.data();
    range.num_chars = static_cast<int>(codepoints.size());
    range.chardata_for_range = packed.data();
    const int ok = stbtt_PackFontRanges(&pc, impl_->data.data(), 0, &range, 1);
    stbtt_PackEnd(&pc);
    if (ok) break;
    if (step == 13)
      throw std::runtime_error("font atlas too large for size " + std::to_string(size_px));
  }
  for (size_t i = 0; i < codepoints.size(); ++i) {
    const stbtt_packedchar& p = packed[i];
    atlas->glyphs[static_cast<uint32_t>(codepoints[i])] =
        Glyph{p.x0, p.y0, p.x1, p.y1, p.xoff, p.yoff, p.xoff2, p.yoff2, p.xadvance};
  }
  slot = std::move(atlas);
  return *slot;
}

float text_width(const std::string& text, float size_px) {
  return Font::shared().width(text, size_px);
}

float font_em_px(float size_px) { return Font::shared().em_px(size_px); }

}  // namespace clogbox::render
