// The leaf shapes of the Tree model (models/tree_model.h): the 26 entries of Photoshop CC's
// "Leaves Type" list (leavesType 0…25), each an outline of unit length — the stalk end at
// (0, 0), the tip at (1, 0), the blade symmetric about the x axis — that the model scales,
// turns and places at each leaf.
#pragma once

#include <vector>

#include "core/vector.h"

namespace deco {

inline constexpr int kLeafShapeCount = 26;

// The shape's name, for documentation and messages ("oak", "maple", …).
const char* leafShapeName(int shape);

// The outline of `shape` (0 … kLeafShapeCount - 1) with about `detail` points on each side of
// the midrib (at least 4), as a closed ring (the last point is not repeated).
std::vector<Vector2> leafOutline(int shape, int detail);

}  // namespace deco
