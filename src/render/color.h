// Color: an RGBA colour of the render calls, components 0 … 1 (RenderAPI::color, materials and
// lights), and the two colour kinds a style holds.
#pragma once

namespace deco {

struct Color {
  double r = 0, g = 0, b = 0, a = 1;
  bool operator==(const Color&) const = default;
};

enum class ColorKind : int { Stroke = 0, Fill = 1 };

}  // namespace deco
