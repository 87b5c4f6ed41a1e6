// The Flame model (Photoshop CC's Filter ▸ Render ▸ Flame, as ModelAPI.chooseModel("Flame")):
// flames rising from the selected paths, drawn as glowing fire — layered translucent filled
// outlines, from a dark-red glow through orange and yellow to a near-white core — into a y-down
// scene.
//
// A flame is `lines` tongues: smooth teardrop outlines (dense polygons) from a base on the path
// to a tip, bent by turbulence and jag. Each tongue is drawn in layers, each layer narrower and
// shorter than the one below it: two glow layers, then outer red, orange, yellow and the core. The
// layers are drawn in that order over all flames (one colour call each), so cores sit on top of
// every flame's red.
//
// Parameters (missing ones take the default in brackets; README "Pattern fills" has the table):
//   mFlameType 1…6 [1]   1 one flame along the path: its tongues spread over the whole path;
//                        2 multiple flames along the path, rising up, their bases following it;
//                        3 multiple flames in one direction, `angle`;
//                        4 multiple flames path-directed: along the path's normal (outwards on a
//                          closed path, the upper side of an open one);
//                        5 multiple flames at various angles: `angle` turned by up to ±50° each;
//                        6 candle light: one teardrop flame with a halo, at the middle of each
//                          path (`lines`, `interval`, `shape` do not apply)
//   length | height 10…1000 [200]  a flame's length (× scale)
//   randHeight [false]   randomise each flame's length (0.45…1 of `length`)
//   width 5…1000 [60]    a flame's width (× scale); type 1: the least width of a tongue
//   angle 0…360 [0]      types 3 and 5: the flames' direction, degrees clockwise on screen from up
//   interval 10…200 [80] types 2–5: the distance between flames, percent of `width`
//   adjustInterval [true]  stretch the interval so the flames fill the path evenly: end to end on
//                        an open path, without a seam on a closed one
//   customFlameColor [false], flameColor | color [orange]  tint every layer from this colour
//   quality 1…5 [3]      Draft, Low, Medium, High, Fine: points per outline and glow layers;
//                        a preview draws at Draft, with the same layout
//   turbulent 0…100 [30] how far the tongues wave from side to side
//   jag 0…100 [20]       how jagged the tongues' edges and midlines are
//   opacity 0…100 [100]  the opacity of every layer, percent
//   lines 2…30 [12]      tongues per flame
//   alignment 0…100 [50] how aligned the tongues' bottoms are: 100 all on the path, 0 scattered
//                        up to a fifth of the length above it
//   style 1…3 [1]        Normal; Violent (wilder, longer licks, detached flickers above the tips);
//                        Flat (no glow, two opaque bands, calmer)
//   shape 1…5 [2]        the tongues' layout: Parallel, To the centre (tips lean to the middle),
//                        Spread (a fan from the middle), Oval (an elliptic outline), Pointing (all
//                        tips meet in one point, as far as a tongue leans: about 22° at most)
//   randShape 0…1000000 [0]  the seed of the shape (with the engine's seed: context.random())
//   arrange 0…100 [50]   0 tidy (even spacing, lengths by the shape), 100 jumbled (each tongue
//                        up to a place off and of a random length)
// Placement: on each selected path (pieces that start where the one before ends are one path),
// at most kMaxFlamesPerPath flames a path; when all the paths' flames would have more than
// kMaxTongues tongues, the interval widens evenly over every path (a run stays a few seconds).
// With no path, along a line a tenth of the area's height above its bottom edge. Flames rise
// towards -y.
#pragma once

#include "deco/model.h"

namespace deco {

inline constexpr int kFlameTypeCount = 6;
inline constexpr int kMaxFlamesPerPath = 200;
inline constexpr int kMaxTongues = 3000;  // in all the paths' flames

class FlameModel : public Model {
 public:
  void run(const ModelParameters& parameters, const ModelContext& context, RenderAPI& api) override;
};

}  // namespace deco
