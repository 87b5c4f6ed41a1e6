// The engine PRNG's JS side: xoshiro128** seeded by splitmix32, exactly as C++ deco::Prng
// (src/core/prng.cpp). `state` is a Uint32Array(4) over the engine's own state words, so the
// runtime's Math.random and the engine's draws step one stream.
(function () {
  "use strict";

  function rotl(x, k) {
    return (x << k) | (x >>> (32 - k));
  }

  // Prng::nextUint32.
  function nextUint32(s) {
    const result = Math.imul(rotl(Math.imul(s[1], 5), 7), 9) >>> 0;
    const t = s[1] << 9;
    s[2] ^= s[0];
    s[3] ^= s[1];
    s[1] ^= s[2];
    s[0] ^= s[3];
    s[2] ^= t;
    s[3] = rotl(s[3], 11);
    return result;
  }

  // Prng::nextDouble: uniform in [0, 1) with 53 random bits from two draws.
  globalThis.__decoRandomNext = function __decoRandomNext(state) {
    const a = nextUint32(state) >>> 5;
    const b = nextUint32(state) >>> 6;
    return (a * 67108864 + b) / 9007199254740992;
  };

  // Prng::reseed; the seed is taken modulo 2^32 (ToUint32).
  globalThis.__decoRandomReseed = function __decoRandomReseed(state, seed) {
    let z = seed >>> 0;
    for (let i = 0; i < 4; i++) {
      z = (z + 0x9e3779b9) >>> 0;
      let t = z;
      t = Math.imul(t ^ (t >>> 16), 0x85ebca6b);
      t = Math.imul(t ^ (t >>> 13), 0xc2b2ae35);
      state[i] = t ^ (t >>> 16);
    }
    if ((state[0] | state[1] | state[2] | state[3]) === 0) state[0] = 1;
  };
})();
