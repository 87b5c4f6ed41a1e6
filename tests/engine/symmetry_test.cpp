// Symmetry groups (engine/symmetry.h): orders, closure, cell coverage, window clipping against
// brute force, placements, and errors.
#include "engine/symmetry.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/constants.h"

namespace deco {
namespace {

Bounds2 box(double x0, double y0, double x1, double y1) {
  Bounds2 b;
  b.add({x0, y0});
  b.add({x1, y1});
  return b;
}

bool near(const Frame& a, const Frame& b, double tolerance = 1e-9) {
  const Vector3* pa = &a.right;
  const Vector3* pb = &b.right;
  for (int i = 0; i < 4; ++i)
    if ((pa[i] - pb[i]).length() > tolerance) return false;
  return true;
}

bool contains(const std::vector<Frame>& list, const Frame& m) {
  for (const Frame& f : list)
    if (near(f, m)) return true;
  return false;
}

struct Wallpaper {
  int type;
  const char* name;
  size_t order;  // of the point group
  enum { Rectangular, Square, Hexagonal } lattice;
  bool centred;
};

const Wallpaper kWallpapers[] = {
    {k::SymmetryWallpaperP1, "p1", 1, Wallpaper::Rectangular, false},
    {k::SymmetryWallpaperP2, "p2", 2, Wallpaper::Rectangular, false},
    {k::SymmetryWallpaperPM, "pm", 2, Wallpaper::Rectangular, false},
    {k::SymmetryWallpaperPG, "pg", 2, Wallpaper::Rectangular, false},
    {k::SymmetryWallpaperCM, "cm", 2, Wallpaper::Rectangular, true},
    {k::SymmetryWallpaperPMM, "pmm", 4, Wallpaper::Rectangular, false},
    {k::SymmetryWallpaperPMG, "pmg", 4, Wallpaper::Rectangular, false},
    {k::SymmetryWallpaperPGG, "pgg", 4, Wallpaper::Rectangular, false},
    {k::SymmetryWallpaperCMM, "cmm", 4, Wallpaper::Rectangular, true},
    {k::SymmetryWallpaperP4, "p4", 4, Wallpaper::Square, false},
    {k::SymmetryWallpaperP4M, "p4m", 8, Wallpaper::Square, false},
    {k::SymmetryWallpaperP4G, "p4g", 8, Wallpaper::Square, false},
    {k::SymmetryWallpaperP3, "p3", 3, Wallpaper::Hexagonal, false},
    {k::SymmetryWallpaperP3M1, "p3m1", 6, Wallpaper::Hexagonal, false},
    {k::SymmetryWallpaperP31M, "p31m", 6, Wallpaper::Hexagonal, false},
    {k::SymmetryWallpaperP6, "p6", 6, Wallpaper::Hexagonal, false},
    {k::SymmetryWallpaperP6M, "p6m", 12, Wallpaper::Hexagonal, false},
};

Symmetry makeWallpaper(const Wallpaper& w, const Frame& frame = {}) {
  std::vector<double> steps = w.lattice == Wallpaper::Rectangular ? std::vector<double>{1, 1.5} : std::vector<double>{1};
  return Symmetry(w.type, steps, frame);
}

// The lattice basis each group uses (symmetry.h), for the cell tests.
std::pair<Vector2, Vector2> basis(const Wallpaper& w) {
  if (w.lattice == Wallpaper::Hexagonal) return {{1, 0}, {-0.5, std::sqrt(3.0) / 2}};
  if (w.lattice == Wallpaper::Square) return {{1, 0}, {0, 1}};
  return {{1, 0}, {0, 1.5}};
}

// A small motif at a generic place (no symmetry element fixes it).
const Bounds2 kMotif = box(0.113, 0.071, 0.131, 0.083);
const Vector3 kPoint{0.117, 0.079, 0};

size_t distinctLinearParts(const std::vector<Frame>& matrices) {
  std::vector<Frame> linear;
  for (Frame m : matrices) {
    m.position = {0, 0, 0};
    if (!contains(linear, m)) linear.push_back(m);
  }
  return linear.size();
}

TEST(Symmetry, WallpaperPointGroupOrders) {
  for (const auto& w : kWallpapers) {
    auto matrices = makeWallpaper(w).matrices(kMotif, box(-3, -3, 3, 3));
    EXPECT_EQ(distinctLinearParts(matrices), w.order) << w.name;
  }
}

// The copies form a group within the window: every product and inverse of two copies whose
// image touches the window is itself a copy, and no two copies coincide.
void expectClosed(const Symmetry& s, const Bounds2& motif, const Bounds2& window, const char* name) {
  auto list = s.matrices(motif, window);
  ASSERT_FALSE(list.empty()) << name;
  EXPECT_TRUE(near(list.front(), Frame::identity())) << name << ": the identity comes first";
  for (size_t i = 0; i < list.size(); ++i)
    for (size_t j = i + 1; j < list.size(); ++j)
      ASSERT_GT((list[i].applyToPoint(kPoint) - list[j].applyToPoint(kPoint)).length(), 1e-6)
          << name << ": copies " << i << " and " << j << " coincide";
  for (const Frame& a : list) {
    Frame inverse = a.inverse();
    if (imageTouches(inverse, motif, window)) {
      ASSERT_TRUE(contains(list, inverse)) << name << ": an inverse is missing";
    }
    for (const Frame& b : list) {
      Frame ab = a * b;
      if (imageTouches(ab, motif, window)) {
        ASSERT_TRUE(contains(list, ab)) << name << ": a product is missing";
      }
    }
  }
}

TEST(Symmetry, WallpaperCopiesAreClosedAndDistinct) {
  for (const auto& w : kWallpapers) expectClosed(makeWallpaper(w), kMotif, box(-2, -2, 2.5, 2), w.name);
}

// Each lattice cell holds exactly one image of a generic point per element of the point group
// and per centring translation: the copies tile the plane with the motif's cell.
TEST(Symmetry, WallpaperCellHoldsOneImagePerCosetRepresentative) {
  for (const auto& w : kWallpapers) {
    auto [a, b] = basis(w);
    auto list = makeWallpaper(w).matrices(kMotif, box(-4, -4, 4, 4));
    double det = a.x * b.y - a.y * b.x;
    size_t inCell = 0;
    for (const Frame& m : list) {
      Vector2 p = m.applyToPoint(kPoint).xy();
      double u = (p.x * b.y - p.y * b.x) / det, v = (a.x * p.y - a.y * p.x) / det;
      if (u >= 0 && u < 1 && v >= 0 && v < 1) ++inCell;
    }
    EXPECT_EQ(inCell, w.order * (w.centred ? 2 : 1)) << w.name;
  }
}

// Clipping keeps exactly the copies that touch the window: compared with every copy over a
// far larger window, filtered one by one — also under a rotated, skewed frame.
TEST(Symmetry, WindowClippingMatchesBruteForce) {
  Frame skewed = Frame::rotation(23, {0, 0, 1});
  skewed.heading = skewed.heading + skewed.right * 0.3;
  skewed.position = {0.4, -0.2, 0};
  Bounds2 motif = box(0.2, 0.1, 0.9, 0.5), window = box(-1.3, -0.7, 2.1, 1.9), everything = box(-40, -40, 40, 40);
  for (const Frame& frame : {Frame::identity(), skewed}) {
    for (const auto& w : kWallpapers) {
      Symmetry s = makeWallpaper(w, frame);
      auto clipped = s.matrices(motif, window);
      size_t touching = 0;
      for (const Frame& m : s.matrices(motif, everything)) {
        if (!imageTouches(m, motif, window)) continue;
        ++touching;
        EXPECT_TRUE(contains(clipped, m)) << w.name << ": a copy touching the window is missing";
      }
      EXPECT_EQ(clipped.size(), touching) << w.name;
      for (const Frame& m : clipped) EXPECT_TRUE(imageTouches(m, motif, window)) << w.name;
    }
  }
}

TEST(Symmetry, ImageTouchesIsExactForRotatedImages) {
  Bounds2 unit = box(0, 0, 1, 1);
  Frame turned = Frame::rotation(45, {0, 0, 1});  // a diamond with its bottom corner at 0
  turned.position = {2.0 + std::sqrt(0.5) + 0.01, 0, 0};
  EXPECT_FALSE(imageTouches(turned, unit, box(0, -1, 2.5, 0.2)));  // boxes overlap, shapes do not
  EXPECT_TRUE(imageTouches(turned, unit, box(0, -1, 2.6, 0.2)));
  EXPECT_TRUE(imageTouches(Frame::translation({1, 0, 0}), unit, box(2, 0, 3, 1)));  // touching counts
  EXPECT_FALSE(imageTouches(Frame::identity(), Bounds2{}, unit));
}

struct Frieze {
  int type;
  const char* name;
  size_t order;
};

const Frieze kFriezes[] = {
    {k::SymmetryFriezeTranslation, "p1", 1},
    {k::SymmetryFriezeTranslationLineReflection, "p11m", 2},
    {k::SymmetryFriezeTranslationMirrorReflection, "p1m1", 2},
    {k::SymmetryFriezeTranslationPointReflection, "p2", 2},
    {k::SymmetryFriezeTranslationDoubleReflection, "p2mm", 4},
    {k::SymmetryFriezeGlideReflection, "p11g", 2},
    {k::SymmetryFriezeGlideReflectionRotation, "p2mg", 4},
};

TEST(Symmetry, FriezeGroups) {
  Bounds2 window = box(-3, -1, 3, 1);
  for (const auto& f : kFriezes) {
    Symmetry s(f.type, {1});
    auto list = s.matrices(kMotif, window);
    EXPECT_EQ(distinctLinearParts(list), f.order) << f.name;
    expectClosed(s, kMotif, window, f.name);
    // One image per representative in each period [0, 1) of the strip, all on the strip.
    size_t inPeriod = 0;
    for (const Frame& m : list) {
      Vector3 p = m.applyToPoint(kPoint);
      EXPECT_NEAR(std::abs(p.y), kPoint.y, 1e-12) << f.name;
      if (p.x >= 0 && p.x < 1) ++inPeriod;
    }
    EXPECT_EQ(inPeriod, f.order) << f.name;
  }
}

TEST(Symmetry, FiniteGroups) {
  for (size_t n : {1, 2, 5, 7}) {
    auto rotations = Symmetry(k::SymmetryRotation, {double(n)}).matrices();
    ASSERT_EQ(rotations.size(), n);
    auto dihedral = Symmetry(k::SymmetryDihedral, {double(n)}).matrices();
    ASSERT_EQ(dihedral.size(), 2 * n);
    for (size_t i = 0; i < 2 * n; ++i) {
      EXPECT_NEAR(dihedral[i].determinant(), i < n ? 1 : -1, 1e-12);
      for (size_t j = 0; j < i; ++j) EXPECT_FALSE(near(dihedral[i], dihedral[j]));
      for (const Frame& b : dihedral) EXPECT_TRUE(contains(dihedral, dihedral[i] * b));
    }
  }
  EXPECT_TRUE(near(Symmetry(k::SymmetryRotation, {4}).matrices()[1], Frame::turn(90)));
  auto line = Symmetry(k::SymmetryLineReflection, {}).matrices();
  ASSERT_EQ(line.size(), 2u);
  EXPECT_EQ(line[1].applyToPoint({2, 3, 4}), (Vector3{-2, 3, 4}));
  auto point = Symmetry(k::SymmetryPointReflection, {}).matrices();
  EXPECT_TRUE(near(Frame::translation(point[1].applyToPoint({2, 3, 4})), Frame::translation({-2, -3, 4})));
  auto translation = Symmetry(k::SymmetryTranslation, {3, 2.5}).matrices();
  ASSERT_EQ(translation.size(), 3u);
  EXPECT_EQ(translation[2].applyToPoint({0, 1, 0}), (Vector3{5, 1, 0}));
  auto glide = Symmetry(k::SymmetryGlideReflection, {3, 2}).matrices();
  EXPECT_EQ(glide[1].applyToPoint({0, 1, 0}), (Vector3{2, -1, 0}));
  EXPECT_EQ(glide[2].applyToPoint({0, 1, 0}), (Vector3{4, 1, 0}));
  auto dilatation = Symmetry(k::SymmetryDilatation, {3, 2, 0.5}).matrices();
  EXPECT_EQ(dilatation[2].applyToPoint({1, 0, 0}), (Vector3{0.5, 0, 0}));
  auto spiral = Symmetry(k::SymmetryDilativeRotation, {3, 10, k::FibonacciAngleInDegrees, 1, 0.9}).matrices();
  EXPECT_TRUE(near(spiral[2], Frame::turn(10 + 2 * k::FibonacciAngleInDegrees) *
                                  Frame::scaling({0.81, 0.81, 0.81})));
  EXPECT_EQ(Symmetry().matrices().size(), 1u);
  EXPECT_DOUBLE_EQ(k::FibonacciAngleInDegrees, 180 * (3 - std::sqrt(5.0)));
}

TEST(Symmetry, FramePlacesTheGroup) {
  Frame f = Frame::rotation(30, {0, 0, 1});
  f.position = {5, 1, 0};
  auto placed = Symmetry(k::SymmetryRotation, {6}, f).matrices();
  for (const Frame& m : placed) EXPECT_LT((m.applyToPoint({5, 1, 0}) - Vector3{5, 1, 0}).length(), 1e-12);
  auto mirrored = Symmetry(k::SymmetryLineReflection, {}, f).matrices();
  Vector3 onMirror = f.applyToPoint({0, 3, 0}), off = f.applyToPoint({1, 3, 0});
  EXPECT_LT((mirrored[1].applyToPoint(onMirror) - onMirror).length(), 1e-12);
  EXPECT_LT((mirrored[1].applyToPoint(off) - f.applyToPoint({-1, 3, 0})).length(), 1e-12);

  auto local = Symmetry(k::SymmetryRotation, {6}, f, SymmetryPlacement::TransformToLocal).matrices();
  EXPECT_TRUE(near(local[0], f));
  EXPECT_TRUE(near(local[1], f * Frame::turn(60)));
  // The placement may also come as the last number.
  auto numbered = Symmetry(k::SymmetryTranslation, {2, 1, double(k::TransformToLocal)}, f).matrices();
  EXPECT_TRUE(near(numbered[0], f));

  auto grown = Symmetry(k::SymmetryDilatation, {3, 2, 3}, f).matrices();
  EXPECT_TRUE(near(grown[0], f * Frame::scaling({2, 2, 2}) * f.inverse()));
  auto first = Symmetry(k::SymmetryDilatation, {3, 2, 3}, f, SymmetryPlacement::FirstMatrixIsIdentity).matrices();
  EXPECT_TRUE(near(first[0], Frame::identity()));
  EXPECT_TRUE(near(first[1], f * Frame::scaling({3, 3, 3}) * f.inverse()));
}

TEST(Symmetry, InfiniteDilativeRotationStopsWhenCopiesVanish) {
  Symmetry shrinking(k::SymmetryInfiniteDilativeRotation, {0, k::FibonacciAngleInDegrees, 1, 0.9});
  EXPECT_TRUE(shrinking.isTiling());
  Bounds2 motif = box(1, 0, 2, 0.5), window = box(-3, -3, 3, 3);
  auto list = shrinking.matrices(motif, window);
  // 0.9^k · 2.06 < 6e-4 from k = 78 on.
  EXPECT_GT(list.size(), 70u);
  EXPECT_LT(list.size(), 80u);
  for (const Frame& m : list) EXPECT_TRUE(imageTouches(m, motif, window));
  Symmetry capped(k::SymmetryInfiniteDilativeRotation, {10, 0, 20, 1, 0.9});
  EXPECT_EQ(capped.matrices(motif, window).size(), 10u);
  // Growing: the copies leave the window for good once 1.2^k · 1 > 3√2.
  Symmetry growing(k::SymmetryInfiniteDilativeRotation, {0, 90, 1, 1.2});
  EXPECT_LE(growing.matrices(motif, window).size(), 9u);
  EXPECT_THROW(shrinking.matrices(), SymmetryError);
}

std::string errorOf(int type, std::vector<double> numbers) {
  try {
    Symmetry s(type, numbers);
  } catch (const SymmetryError& e) {
    return e.what();
  }
  return "";
}

TEST(Symmetry, BadParametersNameTheType) {
  EXPECT_EQ(errorOf(999, {}), "unknown symmetry type 999 (expected a kSymmetry… constant)");
  EXPECT_EQ(errorOf(k::SymmetryWallpaperP4, {1, 2}),
            "kSymmetryWallpaperP4: a square lattice has vStep = uStep, got uStep 1 and vStep 2");
  EXPECT_EQ(errorOf(k::SymmetryWallpaperP6M, {1, 1.5}),
            "kSymmetryWallpaperP6M: a hexagonal lattice has vStep = uStep, got uStep 1 and vStep 1.5");
  EXPECT_EQ(errorOf(k::SymmetryWallpaperPMM, {-1}), "kSymmetryWallpaperPMM: uStep must be positive, got -1");
  EXPECT_EQ(errorOf(k::SymmetryRotation, {0}), "kSymmetryRotation: n must be a whole number from 1 to 100000, got 0");
  EXPECT_EQ(errorOf(k::SymmetryRotation, {2.5}), "kSymmetryRotation: n must be a whole number from 1 to 100000, got 2.5");
  EXPECT_EQ(errorOf(k::SymmetryTranslation, {3}), "kSymmetryTranslation: expected 2 numeric parameters, got 1");
  EXPECT_EQ(errorOf(k::SymmetryFriezeTranslation, {1, 2}), "kSymmetryFriezeTranslation: expected 1 numeric parameter, got 2");
  EXPECT_EQ(errorOf(k::SymmetryDilatation, {2, 1, NAN}), "kSymmetryDilatation: parameter 3 is not a finite number");
  EXPECT_EQ(errorOf(k::SymmetryDilatation, {2, 0, 1}), "kSymmetryDilatation: scale0 must be positive, got 0");
  try {
    Symmetry(k::SymmetryWallpaperP1, {1e-6}).matrices(box(0, 0, 0.1, 0.1), box(-100, -100, 100, 100));
    ADD_FAILURE() << "a window with 10^16 copies must be refused";
  } catch (const SymmetryError& e) {
    EXPECT_NE(std::string(e.what()).find("kSymmetryWallpaperP1: the window holds too many copies"), std::string::npos);
  }
  EXPECT_THROW(Symmetry(k::SymmetryRotation, {3}, Frame::scaling({0, 1, 1})), SymmetryError);
}

}  // namespace
}  // namespace deco
