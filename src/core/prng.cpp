#include "core/prng.h"

namespace deco {
namespace {

uint32_t rotl(uint32_t x, int k) { return (x << k) | (x >> (32 - k)); }

}  // namespace

void Prng::reseed(uint32_t seed) {
  uint32_t z = seed;
  for (auto& word : state_) {
    z += 0x9e3779b9u;
    uint32_t t = z;
    t = (t ^ (t >> 16)) * 0x85ebca6bu;
    t = (t ^ (t >> 13)) * 0xc2b2ae35u;
    word = t ^ (t >> 16);
  }
  if ((state_[0] | state_[1] | state_[2] | state_[3]) == 0) state_[0] = 1;
}

uint32_t Prng::nextUint32() {
  auto& s = state_;
  uint32_t result = rotl(s[1] * 5, 7) * 9;
  uint32_t t = s[1] << 9;
  s[2] ^= s[0];
  s[3] ^= s[1];
  s[1] ^= s[2];
  s[0] ^= s[3];
  s[2] ^= t;
  s[3] = rotl(s[3], 11);
  return result;
}

double Prng::nextDouble() {
  uint32_t a = nextUint32() >> 5, b = nextUint32() >> 6;
  return (a * 67108864.0 + b) / 9007199254740992.0;
}

uint32_t Prng::below(uint32_t n) { return static_cast<uint32_t>(nextDouble() * n); }

}  // namespace deco
