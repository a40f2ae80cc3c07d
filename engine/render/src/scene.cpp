// The picture of a silo. A grain is its fill inset by the outline width plus the band between
// the inset and the true shape in the outline colour: clean outlines at every corner, each grain
// inside its true boundary (touching grains show two outlines, as in the paper's snapshots).
#include "clogbox/render/scene.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <unordered_set>

namespace clogbox::render {
namespace {

constexpr float kPadPx = 12;

Color lerp(Color a, Color b, float t) {
  return {a.r + (b.r - a.r) * t, a.g + (b.g - a.g) * t, a.b + (b.b - a.b) * t,
          a.a + (b.a - a.a) * t};
}

std::string format_d(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

// Walls and base as slabs outside the silo. An end that meets another segment is extended by
// the thickness so corners are closed; a free end (the aperture's edges, the walls' tops) is cut
// square, so the aperture's gap keeps exactly its width.
void draw_walls(const Frame& frame, const Camera& cam, const Style& style, DrawList& list) {
  const double t = style.wall_thickness;
  const Vec2 inside{frame.width / 2,
                    frame.base_offset + std::max(frame.wall_top, frame.height) / 2};
  auto meets_other = [&](size_t self, Vec2 p) {
    for (size_t j = 0; j < frame.walls.size(); ++j) {
      if (j == self) continue;
      for (Vec2 q : {frame.walls[j].a, frame.walls[j].b})
        if (std::hypot(p.x - q.x, p.y - q.y) < 1e-6) return true;
    }
    return false;
  };
  for (size_t i = 0; i < frame.walls.size(); ++i) {
    Vec2 a = frame.walls[i].a, b = frame.walls[i].b;
    const double len = std::hypot(b.x - a.x, b.y - a.y);
    if (len <= 0) continue;
    const Vec2 u{(b.x - a.x) / len, (b.y - a.y) / len};
    Vec2 n{-u.y, u.x};
    const Vec2 mid{(a.x + b.x) / 2, (a.y + b.y) / 2};
    if (n.x * (inside.x - mid.x) + n.y * (inside.y - mid.y) > 0) n = {-n.x, -n.y};  // outward
    if (meets_other(i, a)) a = {a.x - u.x * t, a.y - u.y * t};
    if (meets_other(i, b)) b = {b.x + u.x * t, b.y + u.y * t};
    list.fill_convex(
        {cam.to_pixels(a.x, a.y), cam.to_pixels(b.x, b.y),
         cam.to_pixels(b.x + n.x * t, b.y + n.y * t), cam.to_pixels(a.x + n.x * t, a.y + n.y * t)},
        style.wall);
  }
}

void draw_grains(const Frame& frame, const Camera& cam, const Style& style, DrawList& list) {
  const GrainGeometry& geo = frame.geometry;
  const double r = geo.circumradius;
  const float r_px = static_cast<float>(r * cam.scale);
  const float outline = std::min(style.outline_px, static_cast<float>(0.08 * cam.scale));
  const double inset =
      geo.inradius > 0 ? std::max(0.0, 1.0 - outline / (geo.inradius * cam.scale)) : 1.0;
  const int segments = std::clamp(static_cast<int>(2 * 3.14159265 * r_px / 2.5), 12, 96);
  const double speed_max = scene_speed_max(frame, style);
  // Line-of-sight grains get a ring a third of the inradius wide, 2.5 to 8 px: it has to stand
  // out around an arch grain's red fill in a whole-silo view without swallowing it close up.
  const float sight_ring = std::max(
      outline, std::clamp(static_cast<float>(0.35 * geo.inradius * cam.scale), 2.5f, 8.0f));
  const double sight_inset =
      geo.inradius > 0 ? std::max(0.0, 1.0 - sight_ring / (geo.inradius * cam.scale)) : 1.0;
  std::unordered_set<int> arch(frame.arch.begin(), frame.arch.end());
  const std::unordered_set<int> live(frame.live_arch.begin(), frame.live_arch.end());
  const Viewport& vp = cam.viewport;
  std::vector<Point> outer, inner;
  for (const GrainState& g : frame.grains) {
    const Point c = cam.to_pixels(g.x, g.y);
    if (c.x + r_px < vp.x || c.x - r_px > vp.x + vp.width || c.y + r_px < vp.y ||
        c.y - r_px > vp.y + vp.height)
      continue;  // outside the picture
    const bool in_arch = g.in_arch || arch.count(g.id) > 0;
    const bool sight = g.line_of_sight && style.highlight_line_of_sight;
    const bool in_live = !in_arch && style.highlight_arch && live.count(g.id) > 0;
    const Color fill = in_live ? style.transient_arch : grain_color(g, in_arch, style, speed_max);
    const float ring = sight ? sight_ring : outline;
    const double k = sight ? sight_inset : inset;
    const Color band = sight ? style.line_of_sight : style.outline;
    list.set_tag(in_arch   ? "grain arch"
                 : in_live ? "grain transient-arch"
                 : sight   ? "grain line-of-sight"
                           : "grain");
    // The outline is the band between the shape and its inset copy, so no pixel is drawn twice
    // (big grains in the aperture view are mostly fill).
    if (geo.round) {
      list.fill_outlined_circle(c, r_px, ring, fill, band, segments);
      continue;
    }
    outer.clear();
    inner.clear();
    const double ca = std::cos(g.angle), sa = std::sin(g.angle);
    for (const Vec2& v : geo.local_vertices) {
      const double x = ca * v.x - sa * v.y, y = sa * v.x + ca * v.y;
      outer.push_back(cam.to_pixels(g.x + x, g.y + y));
      inner.push_back(cam.to_pixels(g.x + x * k, g.y + y * k));
    }
    list.fill_outlined(outer, inner, ring, fill, band);
  }
}

// A bar of a round number of d at the bottom-left, in the strip below the base.
void draw_scale_bar(const Camera& cam, const Style& style, DrawList& list) {
  const Viewport& vp = cam.viewport;
  double length = 1;
  for (double candidate : {1.0, 2.0, 5.0, 10.0, 20.0, 50.0, 100.0})
    if (candidate * cam.scale <= 0.3 * vp.width) length = candidate;
  const float len_px = static_cast<float>(length * cam.scale);
  const float y = vp.y + vp.height - style.annotation_px / 2;
  const float x0 = vp.x + kPadPx;
  const float thick = std::max(2.0f, style.font_px * 0.2f);
  list.fill_rect({x0, y - thick / 2}, {x0 + len_px, y + thick / 2}, style.text);
  list.fill_rect({x0, y - thick * 2}, {x0 + thick * 0.6f, y + thick * 2}, style.text);
  list.fill_rect({x0 + len_px - thick * 0.6f, y - thick * 2}, {x0 + len_px, y + thick * 2},
                 style.text);
  list.text({{x0 + len_px + style.font_px * 0.5f, y + style.font_px * 0.35f},
             format_d(length) + " d",
             style.font_px,
             style.text,
             TextAnchor::kLeft,
             false});
}

void draw_aperture_label(const Frame& frame, const Camera& cam, const Style& style,
                         DrawList& list) {
  const Viewport& vp = cam.viewport;
  const float y = vp.y + vp.height - style.annotation_px / 2 + style.font_px * 0.35f;
  list.text({{vp.x + vp.width - kPadPx, y},
             "D = " + format_d(frame.aperture) + " d",
             style.font_px,
             style.text,
             TextAnchor::kRight,
             false});
}

// A white box in the top-right corner holding the colour scale of the speed / contacts modes.
void draw_legend(const Frame& frame, const Camera& cam, const Style& style, DrawList& list) {
  const Viewport& vp = cam.viewport;
  const float f = style.font_px * 0.8f;
  const float box_w = std::min(vp.width - 2 * kPadPx, f * 9.5f);
  const float box_h = f * 3.6f;
  const Point tl{vp.x + vp.width - kPadPx - box_w, vp.y + kPadPx};
  list.fill_rect(tl, {tl.x + box_w, tl.y + box_h}, {1, 1, 1, 0.9f});
  const float x0 = tl.x + f * 0.6f, x1 = tl.x + box_w - f * 0.6f;
  const float bar_top = tl.y + f * 1.5f, bar_bottom = bar_top + f * 0.8f;
  if (style.color == ColorMode::kSpeed) {
    list.text({{tl.x + box_w / 2, tl.y + f * 1.1f},
               "speed (d/s)",
               f,
               style.text,
               TextAnchor::kCenter,
               false});
    constexpr int kSteps = 32;
    for (int i = 0; i < kSteps; ++i) {
      const float a = x0 + (x1 - x0) * i / kSteps, b = x0 + (x1 - x0) * (i + 1) / kSteps;
      list.fill_rect({a, bar_top}, {b, bar_bottom}, speed_color((i + 0.5) / kSteps));
    }
    char top[32];
    std::snprintf(top, sizeof top, "%.2g", scene_speed_max(frame, style));
    const float ty = bar_bottom + f * 1.0f;
    list.text({{x0, ty}, "0", f, style.text, TextAnchor::kLeft, false});
    list.text({{x1, ty}, top, f, style.text, TextAnchor::kRight, false});
  } else {
    list.text({{tl.x + box_w / 2, tl.y + f * 1.1f},
               "contacts",
               f,
               style.text,
               TextAnchor::kCenter,
               false});
    constexpr int kCounts = 7;
    for (int i = 0; i < kCounts; ++i) {
      const float a = x0 + (x1 - x0) * i / kCounts, b = x0 + (x1 - x0) * (i + 1) / kCounts;
      list.fill_rect({a, bar_top}, {b, bar_bottom}, contacts_color(i));
      list.text({{(a + b) / 2, bar_bottom + f * 1.0f},
                 i == 6 ? "6+" : std::to_string(i),
                 f * 0.9f,
                 style.text,
                 TextAnchor::kCenter,
                 false});
    }
  }
  list.stroke_closed({tl, {tl.x + box_w, tl.y}, {tl.x + box_w, tl.y + box_h}, {tl.x, tl.y + box_h}},
                     1, {0.6f, 0.6f, 0.6f, 1});
}

// Splits `text` at spaces into lines no wider than `max_w` pixels (a word wider than that is a
// line of its own: nothing is cut).
std::vector<std::string> wrap_words(const std::string& text, float size_px, float max_w) {
  std::vector<std::string> lines;
  std::string line, word;
  std::istringstream words(text);
  while (words >> word) {
    const std::string longer = line.empty() ? word : line + " " + word;
    if (!line.empty() && text_width(longer, size_px) > max_w) {
      lines.push_back(line);
      line = word;
    } else {
      line = longer;
    }
  }
  if (!line.empty()) lines.push_back(line);
  return lines;
}

// A note on a white box at the top-left, below the notes already drawn there (`top` moves down
// past it). With `swatch`, a small square of that colour first (a legend entry). A note wider than
// the view is wrapped at spaces onto more lines in the same box, so that nothing runs past the
// view's right edge however far the view is zoomed or however small the window.
void draw_note(const Camera& cam, const Style& style, DrawList& list, float& top,
               const std::string& text, const Color* swatch = nullptr) {
  const Viewport& vp = cam.viewport;
  const float f = style.font_px;
  const float sw = swatch ? f * 1.2f : 0;
  const float room = std::max(f, vp.width - 2 * kPadPx - sw - f * 0.8f);
  const std::vector<std::string> lines = wrap_words(text, f, room);
  float w = 0;
  for (const std::string& line : lines) w = std::max(w, text_width(line, f));
  const Point tl{vp.x + kPadPx, top};
  const float line_h = f * 1.3f;
  const float box_h = f * 0.2f + line_h * float(lines.size());
  list.fill_rect(tl, {tl.x + sw + w + f * 0.8f, tl.y + box_h}, {1, 1, 1, 0.9f});
  if (swatch) {
    const Point s0{tl.x + f * 0.4f, tl.y + f * 0.3f};
    list.fill_rect(s0, {s0.x + f * 0.9f, s0.y + f * 0.9f}, *swatch);
  }
  for (size_t i = 0; i < lines.size(); ++i)
    list.text({{tl.x + f * 0.4f + sw, tl.y + f * 1.1f + line_h * float(i)},
               lines[i],
               f,
               style.text,
               TextAnchor::kLeft,
               false});
  top += box_h + f * 0.3f;
}

std::string tap_text(const Frame& frame, const Style& style) {
  // During a tap, the tap under way is one more than those done; between taps the pile settles.
  const bool tapping = frame.phase == Phase::kTapping;
  const int k = tapping ? frame.taps_done + 1 : frame.taps_done;
  std::string text = (tapping ? "tap " : "settling after tap ") + std::to_string(k);
  if (style.taps_planned > 0) text += " of " + std::to_string(style.taps_planned);
  return text;
}

// While discharging: the arch standing at the last check, and how many formed and broke.
std::string transient_text(const Frame& frame) {
  const int k = frame.transient_arches;
  std::string text = frame.live_arch.empty() ? "" : "arch standing (may still break); ";
  return text + std::to_string(k) + (k == 1 ? " arch" : " arches") + " formed and broke";
}

// The label, then what the protocol is doing: "tap k of K", the line-of-sight legend.
void draw_notes(const Frame& frame, const Camera& cam, const Style& style, DrawList& list) {
  float top = cam.viewport.y + kPadPx;
  // One box per line of the label (a movie's caption has several).
  for (size_t start = 0; start < style.label.size();) {
    const size_t end = std::min(style.label.find('\n', start), style.label.size());
    if (end > start) draw_note(cam, style, list, top, style.label.substr(start, end - start));
    start = end + 1;
  }
  if (frame.phase == Phase::kTapping || (frame.phase == Phase::kSettling && frame.taps_done > 0))
    draw_note(cam, style, list, top, tap_text(frame, style));
  if (frame.phase == Phase::kDischarging && style.highlight_arch &&
      (!frame.live_arch.empty() || frame.transient_arches > 0))
    draw_note(cam, style, list, top, transient_text(frame), &style.transient_arch);
  if (!style.highlight_line_of_sight) return;
  const long sight = std::count_if(frame.grains.begin(), frame.grains.end(),
                                   [](const GrainState& g) { return g.line_of_sight; });
  if (sight > 0)
    draw_note(cam, style, list, top,
              "line of sight: " + std::to_string(sight) + (sight == 1 ? " grain" : " grains") +
                  ", removed by the next perturbation",
              &style.line_of_sight);
}

// During a tap the box moves: a thin line where the base rests shows the displacement.
void draw_rest_base(const Frame& frame, const Camera& cam, const Style& style, DrawList& list) {
  const double t = style.wall_thickness;
  const Point a = cam.to_pixels(-t, 0), b = cam.to_pixels(frame.width + t, 0);
  list.line(a, b, std::max(1.0f, style.outline_px), {0.45f, 0.45f, 0.50f, 0.8f});
}

}  // namespace

Color speed_color(double fraction) {
  // Samples of matplotlib's viridis (CC0): dark blue (still) -> green -> yellow (fast).
  static const Color kStops[] = {
      {0.267f, 0.005f, 0.329f, 1}, {0.283f, 0.141f, 0.458f, 1}, {0.254f, 0.265f, 0.530f, 1},
      {0.207f, 0.372f, 0.553f, 1}, {0.164f, 0.471f, 0.558f, 1}, {0.128f, 0.567f, 0.551f, 1},
      {0.135f, 0.659f, 0.518f, 1}, {0.267f, 0.749f, 0.441f, 1}, {0.478f, 0.821f, 0.318f, 1},
      {0.741f, 0.873f, 0.150f, 1}, {0.993f, 0.906f, 0.144f, 1}};
  constexpr int kLast = static_cast<int>(sizeof kStops / sizeof kStops[0]) - 1;
  const double f = std::clamp(fraction, 0.0, 1.0) * kLast;
  const int i = std::min(static_cast<int>(f), kLast - 1);
  return lerp(kStops[i], kStops[i + 1], static_cast<float>(f - i));
}

Color contacts_color(int contacts) {
  // Sequential light -> dark blue-green: few contacts pale, a well-caged grain dark. None is red,
  // so the arch stays distinct.
  static const Color kColors[] = {{0.95f, 0.95f, 0.95f, 1}, {0.82f, 0.91f, 0.78f, 1},
                                  {0.63f, 0.85f, 0.71f, 1}, {0.40f, 0.76f, 0.65f, 1},
                                  {0.25f, 0.62f, 0.69f, 1}, {0.17f, 0.45f, 0.66f, 1},
                                  {0.14f, 0.27f, 0.52f, 1}};
  return kColors[std::clamp(contacts, 0, 6)];
}

double scene_speed_max(const Frame& frame, const Style& style) {
  if (style.speed_max > 0) return style.speed_max;
  double m = 0;
  for (const GrainState& g : frame.grains) m = std::max(m, g.speed);
  return m > 0 ? m : 1.0;
}

Color grain_color(const GrainState& g, bool in_arch, const Style& style, double speed_max) {
  if (in_arch && style.highlight_arch) return style.arch;
  if (g.line_of_sight && style.highlight_line_of_sight) return style.line_of_sight_fill;
  switch (style.color) {
    case ColorMode::kPlain:
      return style.grain;
    case ColorMode::kSpeed:
      return speed_color(g.speed / speed_max);
    case ColorMode::kContacts:
      return contacts_color(g.contacts);
  }
  return style.grain;
}

void build_scene(const Frame& frame, const Camera& cam, const Style& style, DrawList& list) {
  const Viewport& vp = cam.viewport;
  list.push_clip({vp.x, vp.y}, {vp.x + vp.width, vp.y + vp.height});
  list.set_tag("background");
  list.fill_rect({vp.x, vp.y}, {vp.x + vp.width, vp.y + vp.height}, style.background);
  // Frame.walls already carry the box's displacement (base_offset); the annotations are placed
  // in pixels, so they stay put while the box moves.
  list.set_tag("rest-base");
  if (frame.base_offset != 0) draw_rest_base(frame, cam, style, list);
  list.set_tag("wall");
  draw_walls(frame, cam, style, list);
  draw_grains(frame, cam, style, list);
  list.set_tag("scale-bar");
  if (style.scale_bar) draw_scale_bar(cam, style, list);
  list.set_tag("aperture-label");
  if (style.aperture_label) draw_aperture_label(frame, cam, style, list);
  list.set_tag("legend");
  if (style.legend && style.color != ColorMode::kPlain) draw_legend(frame, cam, style, list);
  list.set_tag("note");
  draw_notes(frame, cam, style, list);
  list.set_tag("");
  list.pop_clip();
}

}  // namespace clogbox::render
