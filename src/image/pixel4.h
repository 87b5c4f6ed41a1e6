// Pixel4: one premultiplied pixel's r, g, b, a in one SIMD register (the GCC/Clang vector
// extension; SSE2 on every x86-64, NEON on ARM, plain code elsewhere), for the image code's inner
// loops. The arithmetic is IEEE single precision lane by lane, the same results as four scalar
// floats.
#pragma once

#include <cstring>

#include "image/image.h"

namespace deco {

using Pixel4 = float __attribute__((vector_size(16)));

inline Pixel4 loadPixel(const Rgba& p) {
  Pixel4 v;
  std::memcpy(&v, &p, sizeof v);
  return v;
}
inline void storePixel(Rgba& p, Pixel4 v) { std::memcpy(static_cast<void*>(&p), &v, sizeof v); }

}  // namespace deco
