// Blend modes: the 27 Photoshop blending modes the paper's Image object accepts for
// kpsColorBlendMode and kpsPatternBlendMode (Appendix F), and compositing a source over a
// backdrop with one of them. Conventions:
// - Pixels are premultiplied (image/image.h). A blend function B(Cb, Cs) works on
//   unpremultiplied colour in [0, 1]: Cb the backdrop's (destination), Cs the source's.
// - Every mode composites by the W3C Compositing and Blending Level 1 general formula, source-over:
//     Cs' = (1 - ab) * Cs + ab * B(Cb, Cs)
//     co  = as * Cs' + (1 - as) * cb,   ao = as + ab * (1 - as)     (co, cb premultiplied)
//   so a transparent backdrop takes the source unchanged and a transparent source changes nothing.
// - W3C / PDF 1.7 define normal ... luminosity; the rest follow the common Photoshop definitions,
//   documented at each function in blend.cpp. Dissolve is normal blending of an opaque source,
//   drawn where a uniform draw u in [0, 1) is below the source alpha (else nothing is drawn).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "image/image.h"

namespace deco {

// In the order Appendix F lists them; the comment is the paper's constant.
enum class BlendMode {
  kNormal,       // kpsBlendNormal
  kDarken,       // kpsBlendDarken
  kLighten,      // kpsBlendLighten
  kHue,          // kpsBlendHue
  kSaturation,   // kpsBlendSaturation
  kColor,        // kpsBlendColor
  kLuminosity,   // kpsBlendLuminosity
  kMultiply,     // kpsBlendMultiply
  kScreen,       // kpsBlendScreen
  kDissolve,     // kpsBlendDissolve
  kOverlay,      // kpsBlendOverlay
  kHardLight,    // kpsBlendHardLight
  kSoftLight,    // kpsBlendSoftLight
  kDifference,   // kpsBlendDifference
  kExclusion,    // kpsBlendExclusion
  kColorDodge,   // kpsBlendColorDodge
  kColorBurn,    // kpsBlendColorBurn
  kLinearDodge,  // kpsBlendLinearDodge
  kLinearBurn,   // kpsBlendLinearBurn
  kLinearLight,  // kpsBlendLinearLight
  kVividLight,   // kpsBlendVividLight
  kPinLight,     // kpsBlendPinLight
  kHardMix,      // kpsBlendHardMix
  kLighterColor, // kpsBlendLighterColor
  kDarkerColor,  // kpsBlendDarkerColor
  kSubtraction,  // kpsBlendSubtraction
  kDivide,       // kpsBlendDivide
};
inline constexpr int kBlendModeCount = 27;

// The mode's names: the paper's constant ("kpsBlendColorDodge") and a CSS-style name
// ("color-dodge", as W3C spells the modes it defines).
std::string_view blendModeConstantName(BlendMode mode);
std::string_view blendModeName(BlendMode mode);
// Either name; nullopt if neither matches.
std::optional<BlendMode> findBlendMode(std::string_view name);
// Either name; throws std::invalid_argument "unknown blend mode X (one of: ...)".
BlendMode parseBlendMode(std::string_view name);

struct Rgb {
  float r = 0, g = 0, b = 0;
  friend bool operator==(const Rgb&, const Rgb&) = default;
};

// B(Cb, Cs) on unpremultiplied colour; for kDissolve this is normal blending (B = Cs).
Rgb blendColor(BlendMode mode, Rgb backdrop, Rgb source);

// One premultiplied source pixel composited over a premultiplied backdrop pixel (formula above).
// `dissolveDraw` is the uniform draw in [0, 1) kDissolve uses; the other modes ignore it.
Rgba blendPixel(BlendMode mode, Rgba backdrop, Rgba source, double dissolveDraw = 0.0);

// Composites `source` into `destination` with its top-left pixel at (offsetX, offsetY) in
// destination pixels, clipped to the destination, every source pixel first scaled by `opacity`
// (in [0, 1], else std::invalid_argument). kDissolve draws one Prng(dissolveSeed).nextDouble()
// per composited pixel, in row-major order of the clipped area; other modes ignore the seed.
void blendImage(Image& destination, const Image& source, int offsetX, int offsetY, BlendMode mode,
                float opacity = 1.0f, uint32_t dissolveSeed = 1);

}  // namespace deco
