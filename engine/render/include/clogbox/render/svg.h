// A draw list as an SVG document: the vector twin of the GL backend. It reads the shapes the list
// keeps beside its triangles (DrawList::shapes()), so it needs no GL and lays nothing out itself:
// grains stay polygons and circles, walls polygons, curves polylines, text stays text (DejaVu
// Sans, the font the raster path uses), each element with the class of its DrawList tag.
#pragma once

#include <string>

#include "clogbox/render/draw_list.h"

namespace clogbox::render {

// `list` covers [0, width) x [0, height) pixels; the picture is cleared to `background` first, as
// render_to_image() does. Throws std::invalid_argument on a bad size.
std::string svg_document(const DrawList& list, int width, int height,
                         Color background = {1, 1, 1, 1});

// svg_document() written to `path` atomically (a temporary name, then a rename). Throws
// std::runtime_error naming the path when it cannot be written.
void write_svg(const DrawList& list, int width, int height, const std::string& path,
               Color background = {1, 1, 1, 1});

}  // namespace clogbox::render
