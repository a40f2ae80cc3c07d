// The disk (disk.cpp), for the registry.
#pragma once

#include "shapes/grain_shape.h"

namespace clogbox {

std::unique_ptr<GrainShape> make_disk(SizeCriterion criterion, float skin);

}  // namespace clogbox
