// The BiggestCircle environment (paper Section 9.1.3, Figure 10, Listing 3): modules render
// their shapes into it, and it repeatedly finds the largest circle empty of them and of the
// boundary (env/biggest_circle.h) and asks the scriptal to fill it.
//
// Geometry: lines, points, Béziers and arcs (flattened within `tolerance` scene units) become
// obstacle segments; circles and polygons are filled regions — their outlines are obstacles
// and no circle is centred inside them. A circle becomes a circumscribed polygon whose corners
// stay within `tolerance`, so nothing found ever reaches into the disc. Each primitive belongs to currentModule() (0 for
// geometry rendered outside a module); removeModule drops a module's geometry.
//
// The boundary: the rectangle given by query(kBigCircleSetBoundary, min, max), else the scene
// window (Engine.setSceneBBox).
//
// Queries (the first argument names the query):
// - delayedQuery(kBigCircleSetCreateMethod, object, "create"): registers the create callback
//   (the latest registration wins).
// - send(kBigCircleFindCircle): asks for a search; it runs at the end of the environment pass,
//   once the modules of the pass have rendered into the environment (Section 6.2), and at most
//   once per pass. The search finds the largest empty circle (centre c, radius r). When r is
//   below minRadius the environment is `done` and calls nothing. Otherwise it calls
//   create(module, c, r) for each module near the circle — those whose geometry comes within
//   r + nearDistance of c — nearest first (ties by module id), until one returns something
//   other than null/undefined/false: that module filled the circle (Listing 3's ModuleStart
//   forwards to module.create(goalC, goalRadius), which adds its new module and returns it).
//   Our reading of the listing: `module` is a module near the circle, never the registering
//   ModuleStart (which would forward to itself). When no module is near (the first circle,
//   or one touching only the boundary) or every near module declines, create(null, c, r) is
//   called once; if that declines too, the circle is kept as a filled obstacle so that the
//   next search finds another.
// - query(kBigCircleGetCircle): {center, radius, found, done, count} — the last circle found
//   (found false before any), whether the search has stopped, and how many circles were filled.
// - query(kBigCircleSetMinRadius, r): the stopping threshold (also the menu's minRadius).
// - query(kBigCircleSetBoundary, min, max): the boundary rectangle (xy of two vectors).
// Parameters (menu, setParamValue): minRadius (default 0: never stop), nearDistance (default
// 0.5), tolerance (default 0.1).
//
// The search is incremental (EmptyCircleSearch) and cached: it reruns only when the geometry or
// the boundary changed.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "deco/environment.h"
#include "env/biggest_circle.h"

namespace deco {

class BiggestCircleEnvironment : public Environment {
 public:
  BiggestCircleEnvironment(std::string objectName, EnvironmentHost& host);

  Args query(const Args& input) override;
  void delayedQuery(const Args& input, const Callback& callback) override;
  void endEnvironmentPass() override;
  void removeModule(ModuleId id) override;
  std::vector<MenuItem> menu() const override;
  bool setParamValue(const std::string& name, const Variant& value) override;

  void line(Vector3 a, Vector3 b) override;
  void point(Vector3 p) override;
  void circle(Vector3 center, double radius) override;
  void polygon(std::span<const Vector3> points) override;
  void arc(double radius, double degrees) override;
  void bezier(Vector3 p0, Vector3 p1, Vector3 p2, Vector3 p3, double mint, double maxt) override;

  // The largest empty circle of the current geometry (cached), without calling anything.
  std::optional<EmptyCircle> findCircle();
  // The search of kBigCircleFindCircle, run now.
  void fillCircle();

 private:
  struct Obstacles {
    std::vector<Segment> outline;
    std::vector<Polygon> regions;
  };
  void addSegment(Vector2 a, Vector2 b);
  void addRegion(Polygon region);
  Polygon boundary() const;
  // Modules whose geometry comes within `reach` of p, nearest first.
  std::vector<ModuleId> modulesNear(Vector2 p, double reach) const;
  Args circleAnswer() const;

  std::map<ModuleId, Obstacles> obstacles_;  // by owner; 0 holds declined circles and loose geometry
  std::optional<Polygon> boundary_;
  std::optional<Callback> create_;
  double minRadius_ = 0, nearDistance_ = 0.5, tolerance_ = 0.1;
  bool searchRequested_ = false, done_ = false;
  int filled_ = 0;
  std::optional<EmptyCircle> last_;
  // The incremental search (rebuilt when a module is removed or the boundary changes) and the
  // cache of findCircle.
  std::optional<EmptyCircleSearch> search_;
  bool dirty_ = true;
  std::optional<EmptyCircle> cached_;
};

}  // namespace deco
