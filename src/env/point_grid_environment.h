// PointGrid: the built-in "PointGrid" environment (docs/scriptal-api.md "PointGrid"), a density
// grid over the scene. A tool that paints symbols (the spray brush) asks it, for each symbol's
// centre, whether that place is already taken, so that painting over one place again does not
// raise the density beyond one symbol per cell.
//
// Methods of Environment<Name>:
// - initialize(flag, width, height): lays a grid of width × height cells (numbers ≥ 1, rounded
//   down) over the scene window (Engine.setSceneBBox, read now): the cells are (window width /
//   width) × (window height / height) scene units, aligned with the window's min corner, and
//   continue with the same size beyond the window. flag 0 empties the grid; any other flag keeps
//   the points already stored, binned into the new cells (the shipped spray calls
//   initialize(1, 512, 512) at the start of every stroke, and a new stroke over an old one adds
//   nothing where the old one painted).
// - collides(point[, kPointGridAddWhenNoCollision]): true when a stored point lies in the cell
//   of `point` (a vector in scene units; only x and y count, the module's frame is not applied);
//   otherwise false, and with kPointGridAddWhenNoCollision the point is stored, under the module
//   being called (currentModule(); 0 for top-level code).
// - query(): {points, width, height}: the number of stored points and the grid's size (0, 0
//   before initialize).
// A module's points go when the module does (removeModule), are set aside by undo
// (suspendModule) and come back with redo (resumeModule). collides before initialize, a
// non-finite point, and other flags are EnvironmentErrors naming the method.
#pragma once

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "deco/environment.h"

namespace deco {

class PointGridEnvironment : public Environment {
 public:
  PointGridEnvironment(std::string objectName, EnvironmentHost& host);

  Args query(const Args& input) override;
  void removeModule(ModuleId id) override;
  void suspendModule(ModuleId id) override;
  void resumeModule(ModuleId id) override;

  void initialize(bool keep, int width, int height);
  // Whether the cell of p is taken; if not and `add`, p is stored under currentModule().
  bool collides(Vector2 p, bool add);

 private:
  using Cell = std::pair<double, double>;  // column and row, floor()ed; doubles never overflow
  using PointsByModule = std::map<ModuleId, std::vector<Vector2>>;
  Cell cellOf(Vector2 p) const;
  void rebin();
  void movePoints(PointsByModule& from, PointsByModule& to, ModuleId id);
  std::string where(const char* method) const { return objectName() + "." + method; }

  int width_ = 0, height_ = 0;  // 0: not initialized
  Vector2 origin_, cellSize_;
  PointsByModule points_, suspended_;
  std::map<Cell, int> occupied_;  // points per cell
};

}  // namespace deco
