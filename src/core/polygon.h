// Point in polygon by the even-odd rule, for the pickers, the collision shapes and the largest
// empty circle. A ring is its vertices in order, closed implicitly (the last joins the first);
// several rings are one region whose inside is where a ray from the point crosses their edges
// an odd number of times in total (holes and overlaps cancel). Each edge counts when it
// crosses the horizontal line through p (half-open in y: one end above, the other not) right
// of p, decided by the sign of an orientation so that no division is made. Points exactly on
// an edge may fall either way; an empty ring contains nothing.
#pragma once

#include <span>
#include <vector>

#include "core/vector.h"

namespace deco {

bool evenOddInside(Vector2 p, std::span<const Vector2> ring);
bool evenOddInside(Vector2 p, std::span<const std::vector<Vector2>> rings);

}  // namespace deco
