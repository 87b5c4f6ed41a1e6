// ImageBlending: how RenderAPI::image(id) combines a placed image with the fill colour and with
// what is below (paper Appendix F, docs/scriptal-api.md "Photoshop pattern-fill mode"). Two
// RenderAPI parameters, set with setParameter(key, kpsBlend<Mode>):
// - kpsColorBlendMode: how the current fill colour T tints the image's pixels. The image pixel is
//   the backdrop and T the source: C' = (1 - aT) * Ci + aT * B(Ci, T), the pixel's alpha kept
//   (B of image/blend.h on unpremultiplied colour; aT is the fill colour's alpha, so the default
//   fill colour, alpha 0, leaves the image as it is). Default Multiply: a white fill colour
//   changes nothing and a brick fill's jittered colour multiplies the pattern's pixels.
//   Dissolve replaces Ci by T where a per-pixel draw u in [0, 1) is below aT.
// - kpsPatternBlendMode: the mode the tinted, transformed image is composited onto the layer
//   with (blendPixel). Default Normal (source-over).
// The kpsBlend<Mode> value of a mode is kBlendConstantBase + its position in BlendMode, in the
// order Appendix F lists them. The numbers live here, in the render layer that reads them; the
// static_asserts below keep the scriptal constants (core/constants.h) in step with them.
#pragma once

#include <optional>

#include "core/constants.h"
#include "image/blend.h"

namespace deco {

inline constexpr int kColorBlendModeParameter = 1010;    // kpsColorBlendMode
inline constexpr int kPatternBlendModeParameter = 1011;  // kpsPatternBlendMode
inline constexpr int kBlendConstantBase = 1050;          // kpsBlendNormal; … + 26: kpsBlendDivide

constexpr int blendModeConstant(BlendMode mode) { return kBlendConstantBase + static_cast<int>(mode); }
// The scriptal constants (core/constants.h) name the same numbers.
static_assert(k::psColorBlendMode == kColorBlendModeParameter && k::psPatternBlendMode == kPatternBlendModeParameter);
static_assert(k::psBlendNormal == blendModeConstant(BlendMode::kNormal));
static_assert(k::psBlendDarken == blendModeConstant(BlendMode::kDarken));
static_assert(k::psBlendLighten == blendModeConstant(BlendMode::kLighten));
static_assert(k::psBlendHue == blendModeConstant(BlendMode::kHue));
static_assert(k::psBlendSaturation == blendModeConstant(BlendMode::kSaturation));
static_assert(k::psBlendColor == blendModeConstant(BlendMode::kColor));
static_assert(k::psBlendLuminosity == blendModeConstant(BlendMode::kLuminosity));
static_assert(k::psBlendMultiply == blendModeConstant(BlendMode::kMultiply));
static_assert(k::psBlendScreen == blendModeConstant(BlendMode::kScreen));
static_assert(k::psBlendDissolve == blendModeConstant(BlendMode::kDissolve));
static_assert(k::psBlendOverlay == blendModeConstant(BlendMode::kOverlay));
static_assert(k::psBlendHardLight == blendModeConstant(BlendMode::kHardLight));
static_assert(k::psBlendSoftLight == blendModeConstant(BlendMode::kSoftLight));
static_assert(k::psBlendDifference == blendModeConstant(BlendMode::kDifference));
static_assert(k::psBlendExclusion == blendModeConstant(BlendMode::kExclusion));
static_assert(k::psBlendColorDodge == blendModeConstant(BlendMode::kColorDodge));
static_assert(k::psBlendColorBurn == blendModeConstant(BlendMode::kColorBurn));
static_assert(k::psBlendLinearDodge == blendModeConstant(BlendMode::kLinearDodge));
static_assert(k::psBlendLinearBurn == blendModeConstant(BlendMode::kLinearBurn));
static_assert(k::psBlendLinearLight == blendModeConstant(BlendMode::kLinearLight));
static_assert(k::psBlendVividLight == blendModeConstant(BlendMode::kVividLight));
static_assert(k::psBlendPinLight == blendModeConstant(BlendMode::kPinLight));
static_assert(k::psBlendHardMix == blendModeConstant(BlendMode::kHardMix));
static_assert(k::psBlendLighterColor == blendModeConstant(BlendMode::kLighterColor));
static_assert(k::psBlendDarkerColor == blendModeConstant(BlendMode::kDarkerColor));
static_assert(k::psBlendSubtraction == blendModeConstant(BlendMode::kSubtraction));
static_assert(k::psBlendDivide == blendModeConstant(BlendMode::kDivide));

// The mode a kpsBlend<Mode> value names; nullopt for any other value.
std::optional<BlendMode> blendModeFromConstant(double value);

struct ImageBlending {
  BlendMode color = BlendMode::kMultiply;
  BlendMode pattern = BlendMode::kNormal;

  // Takes kpsColorBlendMode / kpsPatternBlendMode and returns true; false for any other key.
  // Throws std::invalid_argument naming the parameter when the value is not a kpsBlend constant.
  bool setParameter(int key, double value);
};

}  // namespace deco
