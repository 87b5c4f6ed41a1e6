// Symmetry: the groups of paper Section 5.2 as lists of affine matrices (core/frame.h Frame).
// Pure math: the engine (engine.h) renders a symmetry's member modules once per matrix.
//
// Conventions:
// - Every group acts in the xy plane of its own local coordinates; z is left alone. Angles are
//   degrees, counter-clockwise. Line reflection mirrors x → -x (the mirror is the local heading
//   axis, y); point reflection is the half turn (x, y) → (-x, -y); dilatations scale x, y and z.
// - `frame` places the group: its origin is the centre of rotation, its heading the mirror, its
//   right axis the direction of translation, its axes the lattice's axes (a skewed frame gives
//   an oblique lattice). G_k below is the k-th element in local coordinates, F the frame.
// - `local` (SymmetryPlacement) says how the matrices apply to the members' drawing, which is in
//   scene coordinates:
//     ""                      M_k = F G_k F⁻¹ — the group placed at the frame acts on the drawing
//                             where it is (the default);
//     kTransformToLocal       M_k = F G_k — the drawing is taken as the motif in the frame's
//                             local coordinates, so every copy, the first included, moves with F;
//     kFirstMatrixIsIdentity  M_k = F G_k G_0⁻¹ F⁻¹ — as "", but the first copy is the drawing
//                             itself (matters where G_0 is not the identity: a dilatation with
//                             scale0 ≠ 1, a dilative rotation with angle0 ≠ 0).
// - Finite groups list their elements in order: rotation k·360°/n (k = 0…n-1), dihedral the n
//   rotations then the n reflections R_k·mirror, translation k·distance along x, glide
//   reflection k·distance along x mirrored y → -y for odd k, dilatation scale0·ratioᵏ, dilative
//   rotation angle0 + k·angleStep with scale0·ratioᵏ.
// - Tiling groups (frieze, wallpaper, infinite dilative rotation) have infinitely many elements:
//   matrices(motif, window) gives exactly those whose image of the motif box (a parallelogram)
//   meets the window box (touching counts), in a fixed order (lattice row by row, then the coset
//   representatives); the identity comes first when it is among them.
// - Frieze groups (step): translations by step along x, and (Conway's names)
//     FriezeTranslation p1 (hop); …TranslationLineReflection p11m (jump: mirror in the frieze's
//     axis, y → -y); …TranslationMirrorReflection p1m1 (sidle: mirrors across it, x → -x);
//     …TranslationPointReflection p2 (spinning hop: half turns); …TranslationDoubleReflection
//     p2mm (spinning jump); FriezeGlideReflection p11g (step: glide by step/2);
//     FriezeGlideReflectionRotation p2mg (spinning sidle).
// - Wallpaper groups (uStep[, vStep]; vStep defaults to uStep) use the conventional cells of the
//   International Tables: p1, p2 a = (u, 0), b = (0, v) (skew the frame for an oblique lattice);
//   pm pg pmm pmg pgg rectangular u × v; cm cmm the rhombic lattice as a centred u × v
//   rectangle; p4 p4m p4g square (vStep must equal uStep); p3 p3m1 p31m p6 p6m hexagonal
//   a = (u, 0), b = (-u/2, u√3/2) (vStep, if given, must equal uStep).
// - Infinite dilative rotation ([n,] angle0, angleStep, scale0, ratio): copies k = 0, 1, 2, …
//   while they can still be seen: it stops once ratio < 1 has shrunk a copy below 1e-4 of the
//   window's size or ratio > 1 has moved it for good beyond the window, after n copies if n is
//   given, and at kMaxInfiniteCopies in any case.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/frame.h"
#include "render/bounds.h"

namespace deco {

// A bad type or parameter; the message names the type (e.g. "kSymmetryWallpaperP4: ...").
class SymmetryError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

enum class SymmetryPlacement { Placed, TransformToLocal, FirstMatrixIsIdentity };

class Symmetry {
 public:
  static constexpr size_t kMaxInfiniteCopies = 10000;

  Symmetry();  // kSymmetryNone: the identity alone
  // `numbers` are the numeric parameters in the order of docs/scriptal-api.md "Symmetry"; a last
  // number beyond the type's least count that equals kTransformToLocal or kFirstMatrixIsIdentity is
  // the placement (for a script that gives `local` without a frame). Throws SymmetryError.
  Symmetry(int type, std::vector<double> numbers, const Frame& frame = {},
           std::optional<SymmetryPlacement> placement = std::nullopt);

  int type() const { return type_; }
  // "kSymmetryRotation" etc.
  const std::string& typeName() const { return name_; }
  // Infinitely many elements: matrices() needs the motif and the window.
  bool isTiling() const { return tiling_; }

  // The matrices of a finite group. Throws SymmetryError for a tiling.
  std::vector<Frame> matrices() const;
  // All groups: a tiling's matrices whose copy of `motif` (scene coordinates) can touch
  // `window`; a finite group's matrices whatever the boxes. An empty motif has no copies.
  std::vector<Frame> matrices(const Bounds2& motif, const Bounds2& window) const;

 private:
  Frame world(const Frame& local) const;  // M = F G B as `local` says
  void tileLattice(const Bounds2& motif, const Bounds2& window, std::vector<Frame>& out) const;
  void tileDilativeRotation(const Bounds2& motif, const Bounds2& window, std::vector<Frame>& out) const;

  int type_;
  std::string name_;
  bool tiling_ = false;
  Frame frame_, frameInverse_, after_;  // after_ = B: F⁻¹, identity, or G_0⁻¹ F⁻¹
  std::vector<Frame> elements_;  // finite: every G_k; lattice tilings: coset representatives
  // Lattice tilings: translations i·a + j·b (j = 0 only for friezes).
  Vector2 a_, b_;
  bool twoDimensional_ = false;
  // Infinite dilative rotation.
  double angle0_ = 0, angleStep_ = 0, scale0_ = 1, ratio_ = 1;
  size_t maxCopies_ = kMaxInfiniteCopies;
};

// True when the parallelogram image of `box` under `m` (its xy part) meets `window`; touching
// counts. The test the tilings clip by.
bool imageTouches(const Frame& m, const Bounds2& box, const Bounds2& window);

}  // namespace deco
