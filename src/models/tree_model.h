// The Tree model (Photoshop CC's Filter ▸ Render ▸ Tree, as ModelAPI.chooseModel("Tree")): grows
// trees of 34 species from the parameters of Photoshop's Tree panel and draws them as filled
// shapes — tapered stems and leaves — into a y-down scene.
//
// Parameters (missing ones take the default in brackets; README "Pattern fills" has the table):
//   mTreeType 0…33 [0]      the species: oaks, maples, poplar, pepper, ash, willows, robinia,
//                           sakuras, ficus, shrubs, palms, cedar, bamboos, cypresses, elm, foliage
//                           plant, zelkovas and four stylised trees (treeTypeName)
//   lightDirection 0…180 [45]  where the light comes from: 0 the left, 90 above, 180 the right;
//                           the far side of stems and of the crown is darker
//   tilt 0…24 [0]           degrees the tree leans (its top towards +x)
//   leavesAmount 0…100 [50] leaf density (0: bare)
//   leavesSize 0…200 [100]  leaf size, percent
//   leavesHeight 70…300 [100]  length of the branches (the crown's size), percent
//   trunkWidth 0…200 [100]  thickness of trunk and branches, percent
//   defaultLeaves [true]    the species' own leaves; false: the leaf shape leavesType 0…25 [0]
//                           (models/leaf_shapes.h)
//   leavesColor | leafColor, stemsColor | stemColor   colours instead of the species' own
//   flatLeaves, flatStems [false]  no shading of leaves / of stems
//   noiseLeaves [false]     each leaf's colour varies a little
//   leavesLock [false]      the leaves' own randomness does not follow randShape
//   randShape 0…1000000 [0] the seed of the shape (with the engine's seed: context.random())
//   arrange 1…100 [50]      the spacing of trees along a path: 0.25 + arrange/40 tree heights,
//                           wider when the paths would hold more than kMaxTrees in all
// Placement: one tree at each path's start point and more along it, `arrange` apart; with no
// path, one tree at the bottom centre of the area. A tree is about 300 × scale units tall at
// leavesHeight 100, at most 0.8 of the area's height (taller with leavesHeight, up to 0.95 of
// it); it grows up (towards -y).
#pragma once

#include "deco/model.h"

namespace deco {

inline constexpr int kTreeTypeCount = 34;
inline constexpr int kMaxTrees = 24;  // in all paths together (but one a path at least)

// Photoshop's name of species `type` (0…33): "Oak Tree 1", …, "Stylized Tree 4".
const char* treeTypeName(int type);

class TreeModel : public Model {
 public:
  void run(const ModelParameters& parameters, const ModelContext& context, RenderAPI& api) override;
};

}  // namespace deco
