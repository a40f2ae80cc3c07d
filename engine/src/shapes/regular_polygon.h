// Regular polygons of 3 to 8 vertices (regular_polygon.cpp), for the registry. 8 is Box2D 2.4's
// b2_maxPolygonVertices: one convex fixture per grain.
#pragma once

#include "shapes/grain_shape.h"

namespace clogbox {

std::unique_ptr<GrainShape> make_regular_polygon(Shape id, int vertices, SizeCriterion criterion,
                                                 float skin);

}  // namespace clogbox
