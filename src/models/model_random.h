// ModelRandom: a stream of a built-in model's own random numbers (core/prng.h), seeded from the
// run's draw of context.random() (include/deco/model.h) and the panel's randShape, so that a
// part of the model keeps its draws when another part draws more or fewer.
#pragma once

#include <cstdint>

#include "core/prng.h"

namespace deco {

class ModelRandom {
 public:
  explicit ModelRandom(uint32_t seed) : prng_(seed) {}
  double uniform() { return prng_.nextDouble(); }  // [0, 1)
  double between(double a, double b) { return a + (b - a) * uniform(); }
  double around(double amount) { return between(-amount, amount); }

 private:
  Prng prng_;
};

}  // namespace deco
