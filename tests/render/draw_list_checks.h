// Checks on a draw list shared by the render tests that look at what is drawn without any GL:
// exact colour equality (a style's colours are compared as set, not as rasterised) and how many
// triangle vertices carry one colour.
#pragma once

#include <algorithm>

#include "clogbox/render/draw_list.h"

namespace clogbox::test {

inline bool same(render::Color a, render::Color b) {
  return a.r == b.r && a.g == b.g && a.b == b.b && a.a == b.a;
}

inline long vertices_of(const render::DrawList& list, render::Color c) {
  long n = 0;
  for (const auto& b : list.batches())
    n += std::count_if(b.triangles.begin(), b.triangles.end(),
                       [&](const render::DrawList::Vertex& v) { return same(v.c, c); });
  return n;
}

}  // namespace clogbox::test
