#include "render/image_blending.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace deco {

std::optional<BlendMode> blendModeFromConstant(double value) {
  double index = value - kBlendConstantBase;
  if (!(index >= 0 && index < kBlendModeCount) || index != std::floor(index)) return std::nullopt;
  return static_cast<BlendMode>(static_cast<int>(index));
}

bool ImageBlending::setParameter(int key, double value) {
  if (key != kColorBlendModeParameter && key != kPatternBlendModeParameter) return false;
  auto mode = blendModeFromConstant(value);
  const char* name = key == kColorBlendModeParameter ? "kpsColorBlendMode" : "kpsPatternBlendMode";
  if (!mode)
    throw std::invalid_argument(std::string(name) + ": " + std::to_string(value) +
                                " is not a blend mode (one of the kpsBlend constants, " +
                                std::to_string(kBlendConstantBase) + "–" +
                                std::to_string(kBlendConstantBase + kBlendModeCount - 1) + ")");
  (key == kColorBlendModeParameter ? color : pattern) = *mode;
  return true;
}

}  // namespace deco
