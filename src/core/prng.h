// Prng: the engine's seeded pseudo-random generator (xoshiro128**, seeded by splitmix32).
// Its four state words live in memory that the JS prelude also sees as a Uint32Array, so
// Math.random() in a scriptal and the engine's own draws (kRandomEnvironment order) step one
// stream; src/script/js/random.js implements the same algorithm, and tests check they agree.
#pragma once

#include <array>
#include <cstdint>

namespace deco {

class Prng {
 public:
  explicit Prng(uint32_t seed = 1) { reseed(seed); }

  void reseed(uint32_t seed);
  uint32_t nextUint32();
  // Uniform in [0, 1) with 53 random bits, from two 32-bit draws.
  double nextDouble();
  // Uniform integer in [0, n) for n > 0.
  uint32_t below(uint32_t n);

  std::array<uint32_t, 4>& state() { return state_; }

 private:
  std::array<uint32_t, 4> state_{};
};

}  // namespace deco
