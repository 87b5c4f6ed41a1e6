// Tests of deco::Prng (src/core/prng.h): the pinned outputs of tests/fixtures/frame_cases.json
// (which the JS twin src/script/js/random.js must also reproduce) and statistical properties.
#include "core/prng.h"

#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <vector>

namespace deco {
namespace {

TEST(Prng, MatchesThePinnedOutputsBitForBit) {
  std::ifstream in(DECO_SOURCE_DIR "/tests/fixtures/frame_cases.json");
  ASSERT_TRUE(in) << "cannot read tests/fixtures/frame_cases.json";
  nlohmann::json fixture = nlohmann::json::parse(in);
  ASSERT_EQ(fixture.at("prng").size(), 2u);
  for (const auto& c : fixture.at("prng")) {
    Prng prng(c.at("seed").get<uint32_t>());
    for (int i = 0; i < 4; ++i) EXPECT_EQ(prng.state()[i], c.at("state").at(i).get<uint32_t>());
    const auto& values = c.at("nextDouble");
    ASSERT_EQ(values.size(), 8u);
    for (const auto& v : values) EXPECT_EQ(prng.nextDouble(), v.get<double>());
  }
}

TEST(Prng, ReseedReproducesTheStream) {
  Prng a(7), b(123);
  std::vector<double> first;
  for (int i = 0; i < 100; ++i) first.push_back(a.nextDouble());
  b.reseed(7);
  for (double v : first) EXPECT_EQ(b.nextDouble(), v);
  a.reseed(7);
  EXPECT_EQ(a.nextDouble(), first[0]);
  Prng c(8);
  EXPECT_NE(c.nextDouble(), first[0]);
}

TEST(Prng, DefaultSeedIsOne) {
  Prng a, b(1);
  EXPECT_EQ(a.state(), b.state());
}

TEST(Prng, EverySeedGivesALiveState) {
  for (uint32_t seed : {0u, 1u, 0xffffffffu, 0x61c88647u}) {
    Prng p(seed);
    auto s = p.state();
    EXPECT_NE(s[0] | s[1] | s[2] | s[3], 0u) << seed;
  }
}

TEST(Prng, NextDoubleIsInTheUnitIntervalWithMeanOneHalf) {
  Prng p(42);
  const int n = 100000;
  double sum = 0, lo = 1, hi = 0;
  for (int i = 0; i < n; ++i) {
    double v = p.nextDouble();
    ASSERT_GE(v, 0.0);
    ASSERT_LT(v, 1.0);
    sum += v;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  // The mean of n uniform draws has standard deviation 1/sqrt(12 n) ≈ 0.0009.
  EXPECT_NEAR(sum / n, 0.5, 0.005);
  EXPECT_LT(lo, 0.001);
  EXPECT_GT(hi, 0.999);
}

TEST(Prng, BelowStaysInRangeAndHitsEveryValue) {
  Prng p(3);
  std::vector<int> counts(7, 0);
  for (int i = 0; i < 7000; ++i) {
    uint32_t v = p.below(7);
    ASSERT_LT(v, 7u);
    ++counts[v];
  }
  for (int c : counts) EXPECT_GT(c, 800);  // expected 1000 each
  for (int i = 0; i < 100; ++i) EXPECT_EQ(p.below(1), 0u);
}

TEST(Prng, StateIsSharedStorage) {
  Prng a(5), b(9);
  b.state() = a.state();
  EXPECT_EQ(b.nextUint32(), a.nextUint32());
}

}  // namespace
}  // namespace deco
