// DrawList -> OpenGL 1.1. Projection maps draw-list pixels straight onto the framebuffer (scale and
// origin for supersampling and tiles), so the vertex arrays are handed to GL as they are, without
// copying. Text is drawn last from per-size glyph atlases uploaded as GL_ALPHA textures.
#include "clogbox/render/gl_backend.h"

// Prototypes of the GL 1.5-3.0 binding calls used to step out of a shader-based caller's state
// (ImGui's OpenGL3 backend); both libGL and libOSMesa export them.
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>

#include <cmath>
#include <vector>

#include "font.h"

namespace clogbox::render {
namespace {

// Saves every piece of state the backend touches, so the viewer's own drawing (ImGui) is
// unaffected, and steps out of a shader-based caller's state: with a program or a vertex buffer
// bound, fixed-function client arrays would not be used (or would read from the buffer).
class SavedState {
 public:
  SavedState() {
    const auto* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
    modern_ = version && version[0] >= '3' && version[0] <= '9';
    if (modern_) {
      glGetIntegerv(GL_CURRENT_PROGRAM, &program_);
      glGetIntegerv(GL_VERTEX_ARRAY_BINDING, &vertex_array_);
      glGetIntegerv(GL_ARRAY_BUFFER_BINDING, &array_buffer_);
      glUseProgram(0);
      glBindVertexArray(0);
      glBindBuffer(GL_ARRAY_BUFFER, 0);
    }
    glPushAttrib(GL_ALL_ATTRIB_BITS);
    glPushClientAttrib(GL_CLIENT_ALL_ATTRIB_BITS);
    glMatrixMode(GL_TEXTURE);
    glPushMatrix();
    glMatrixMode(GL_PROJECTION);
    glPushMatrix();
    glMatrixMode(GL_MODELVIEW);
    glPushMatrix();
  }
  ~SavedState() {
    glMatrixMode(GL_TEXTURE);
    glPopMatrix();
    glMatrixMode(GL_PROJECTION);
    glPopMatrix();
    glMatrixMode(GL_MODELVIEW);
    glPopMatrix();
    glPopClientAttrib();
    glPopAttrib();
    if (modern_) {
      glBindBuffer(GL_ARRAY_BUFFER, static_cast<GLuint>(array_buffer_));
      glBindVertexArray(static_cast<GLuint>(vertex_array_));
      glUseProgram(static_cast<GLuint>(program_));
    }
  }
  SavedState(const SavedState&) = delete;
  SavedState& operator=(const SavedState&) = delete;

 private:
  bool modern_ = false;
  GLint program_ = 0, vertex_array_ = 0, array_buffer_ = 0;
};

struct TexVertex {
  float x, y, u, v;
};

}  // namespace

GlRenderer::~GlRenderer() {
  // Only safe while some context is current; OSMesa and GLFW callers release() explicitly before
  // destroying theirs, after which textures_ is empty and nothing is called here.
  release();
}

void GlRenderer::release() {
  for (auto& [size, tex] : textures_) {
    GLuint t = tex;
    glDeleteTextures(1, &t);
  }
  textures_.clear();
}

unsigned GlRenderer::texture_for(int size_px, int page) {
  if (auto it = textures_.find({size_px, page}); it != textures_.end()) return it->second;
  const GlyphAtlas& atlas = Font::shared().atlas(size_px, page);
  GLuint tex = 0;
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_2D, tex);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_ALPHA, atlas.width, atlas.height, 0, GL_ALPHA, GL_UNSIGNED_BYTE,
               atlas.coverage.data());
  textures_[{size_px, page}] = tex;
  return tex;
}

void GlRenderer::draw(const DrawList& list, const GlTarget& target) {
  if (target.framebuffer_width <= 0 || target.framebuffer_height <= 0 || !(target.scale > 0))
    return;
  SavedState saved;
  const int fbw = target.framebuffer_width, fbh = target.framebuffer_height;
  glViewport(0, 0, fbw, fbh);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  glDisable(GL_LIGHTING);
  glDisable(GL_TEXTURE_2D);
  glDisable(GL_SCISSOR_TEST);
  glDisable(GL_DITHER);  // keeps every pixel a pure function of coverage: deterministic bytes
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  if (target.clear) {
    glClearColor(target.clear_color.r, target.clear_color.g, target.clear_color.b,
                 target.clear_color.a);
    glClear(GL_COLOR_BUFFER_BIT);
  }
  glMatrixMode(GL_TEXTURE);
  glLoadIdentity();
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  const double w = fbw / target.scale, h = fbh / target.scale;
  glOrtho(target.origin.x, target.origin.x + w, target.origin.y + h, target.origin.y, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();

  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glDisableClientState(GL_TEXTURE_COORD_ARRAY);
  for (const DrawList::Batch& batch : list.batches()) {
    if (batch.triangles.empty()) continue;
    if (batch.clipped) {
      // Clip rectangle in framebuffer pixels; GL's scissor origin is the bottom-left corner.
      const long x0 = std::lround((batch.clip_min.x - target.origin.x) * target.scale);
      const long x1 = std::lround((batch.clip_max.x - target.origin.x) * target.scale);
      const long y0 = std::lround((batch.clip_min.y - target.origin.y) * target.scale);
      const long y1 = std::lround((batch.clip_max.y - target.origin.y) * target.scale);
      glEnable(GL_SCISSOR_TEST);
      glScissor(static_cast<GLint>(x0), static_cast<GLint>(fbh - y1),
                static_cast<GLsizei>(std::max(0L, x1 - x0)),
                static_cast<GLsizei>(std::max(0L, y1 - y0)));
    } else {
      glDisable(GL_SCISSOR_TEST);
    }
    const std::vector<DrawList::Vertex>& tris = batch.triangles;
    glVertexPointer(2, GL_FLOAT, sizeof(DrawList::Vertex), &tris[0].p);
    glColorPointer(4, GL_FLOAT, sizeof(DrawList::Vertex), &tris[0].c);
    // Blend only runs of triangles that are translucent: llvmpipe fills opaque ones much faster,
    // and almost everything in a scene is opaque. Order is kept, so the picture is the same.
    size_t start = 0;
    while (start < tris.size()) {
      const bool opaque =
          tris[start].c.a >= 1 && tris[start + 1].c.a >= 1 && tris[start + 2].c.a >= 1;
      size_t end = start + 3;
      while (end + 2 < tris.size() &&
             (tris[end].c.a >= 1 && tris[end + 1].c.a >= 1 && tris[end + 2].c.a >= 1) == opaque)
        end += 3;
      if (opaque)
        glDisable(GL_BLEND);
      else
        glEnable(GL_BLEND);
      glDrawArrays(GL_TRIANGLES, static_cast<GLint>(start), static_cast<GLsizei>(end - start));
      start = end;
    }
    glEnable(GL_BLEND);
  }
  glDisable(GL_SCISSOR_TEST);
  glDisableClientState(GL_COLOR_ARRAY);
  draw_texts(list, target);
}

void GlRenderer::draw_texts(const DrawList& list, const GlTarget& target) {
  if (list.texts().empty()) return;
  glEnable(GL_TEXTURE_2D);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  glEnableClientState(GL_TEXTURE_COORD_ARRAY);
  std::vector<TexVertex> quads[2];  // by font page
  const float s = target.scale;
  Font& font = Font::shared();
  for (const TextItem& item : list.texts()) {
    // Rasterise at the framebuffer's pixel size, and place glyphs on whole framebuffer pixels.
    const int px = std::max(1, static_cast<int>(std::lround(item.size_px * s)));
    const GlyphAtlas* pages[2] = {&font.atlas(px, 0), nullptr};
    struct Placed {
      const Glyph* glyph;
      int page;
    };
    std::vector<Placed> glyphs;
    float width = 0;  // in framebuffer pixels
    for (uint32_t cp : decode_utf8(item.text)) {
      const int page = Font::page_of(cp);
      if (page == 1 && !pages[1]) pages[1] = &font.atlas(px, 1);
      Placed g{pages[page]->find(cp), page};
      if (!g.glyph) g = {pages[0]->find('?'), 0};  // as Font::width() counts it
      if (!g.glyph) continue;
      glyphs.push_back(g);
      width += g.glyph->advance;
    }
    const float shift = item.anchor == TextAnchor::kLeft     ? 0
                        : item.anchor == TextAnchor::kCenter ? width / 2
                                                             : width;
    // Pen in framebuffer pixels, rounded; vertical text turns the offsets 90 degrees.
    const float px0 = std::round((item.pos.x - target.origin.x) * s);
    const float py0 = std::round((item.pos.y - target.origin.y) * s);
    auto to_list = [&](float fx, float fy) {  // framebuffer offset from the pen -> list point
      const float rx = item.vertical ? fy : fx, ry = item.vertical ? -fx : fy;
      return Point{target.origin.x + (px0 + rx) / s, target.origin.y + (py0 + ry) / s};
    };
    float pen = std::round(-shift);
    for (const Placed& pg : glyphs) {
      const Glyph* g = pg.glyph;
      const GlyphAtlas& atlas = *pages[pg.page];
      const float iw = 1.0f / atlas.width, ih = 1.0f / atlas.height;
      const float gx0 = std::round(pen) + g->xoff, gx1 = std::round(pen) + g->xoff2;
      const Point a = to_list(gx0, g->yoff), b = to_list(gx1, g->yoff), c = to_list(gx1, g->yoff2),
                  d = to_list(gx0, g->yoff2);
      const float u0 = g->x0 * iw, u1 = g->x1 * iw, v0 = g->y0 * ih, v1 = g->y1 * ih;
      quads[pg.page].insert(quads[pg.page].end(), {{a.x, a.y, u0, v0},
                                                   {b.x, b.y, u1, v0},
                                                   {c.x, c.y, u1, v1},
                                                   {a.x, a.y, u0, v0},
                                                   {c.x, c.y, u1, v1},
                                                   {d.x, d.y, u0, v1}});
      pen += g->advance;
    }
    glColor4f(item.color.r, item.color.g, item.color.b, item.color.a);
    for (int page = 0; page < 2; ++page) {
      if (quads[page].empty()) continue;
      glBindTexture(GL_TEXTURE_2D, texture_for(px, page));
      glVertexPointer(2, GL_FLOAT, sizeof(TexVertex), &quads[page][0].x);
      glTexCoordPointer(2, GL_FLOAT, sizeof(TexVertex), &quads[page][0].u);
      glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(quads[page].size()));
      quads[page].clear();
    }
  }
  glDisableClientState(GL_TEXTURE_COORD_ARRAY);
  glDisable(GL_TEXTURE_2D);
}

}  // namespace clogbox::render
