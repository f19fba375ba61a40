#pragma once
#include "matrvo/types.hpp"

namespace matrvo {

// An ORCA-style velocity constraint: permitted velocities v satisfy
// cross(direction, v - point) >= 0 (the left side of the directed line). |direction| = 1.
struct HalfPlane {
    Vec2 point = Vec2::Zero();
    Vec2 direction = Vec2::UnitX();
};

}  // namespace matrvo
