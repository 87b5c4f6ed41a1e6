// The Collision environment (paper Sections 4.4, 6, 6.2; built in as "Collision"): modules
// render their shapes into it and ask whether what they just drew collides with what is stored.
//
// Geometry: Line, Circle, Polygon, Point, Arc and Bézier arrive through the RenderAPI in the
// current frame's coordinates and are kept, in scene xy, as the pending shapes of the module
// drawing (currentModule(); each beginModule/endModule starts afresh). Curves are flattened to
// within kFlattenTolerance × the curve's size; a circle under a frame that is not a similarity
// becomes a flattened ellipse. Non-finite coordinates and negative radii are rejected with a
// message naming the primitive.
//
// Methods of EnvironmentCollision (errors name the method and argument):
// - collides([module][, ignoreModule | [ids…]][, kDontAddGeometry]) → boolean. Tests the
//   pending shapes against the stored shapes of other modules (a shape meeting another module's
//   segment only at a joint — branch and parent — does not collide; touching elsewhere does),
//   the obstacles, the boundary region and, while kGrowGrid is 0 and the scriptal declared a
//   scene box, the scene box as a wall (a shape reaching outside it collides; touching it from
//   inside does not). The pending shapes are then stored under the module (default: the one
//   drawing) unless kDontAddGeometry is given, whatever the answer. ignoreModule's shapes are
//   left out too; with a list of ids only the obstacles of those ids count ("boundary": the
//   boundary region).
// - addObstacle(geometry[, kDontRenderGeometry][, id]) stores the geometry's outlines as an
//   obstacle with that id ("obstacle" by default): walls — a polygon's ring and a circle's
//   circumference (flattened as the boundary's) as segments, lines as they are; a closed shape
//   is no solid region, so what is drawn inside it, clear of its edge, does not collide (a
//   fill grows in the shape the user clicked into with its edge as the wall). The id "boundary" makes the geometry's
//   closed outlines the boundary region instead: shapes must stay inside it, even-odd over all
//   outlines (a hole is a second outline; a self-intersecting outline is allowed). Lines
//   joined end to end (within kJoinTolerance × the geometry's size) form one outline; lines
//   that do not close are rejected. Obstacles are drawn into the scene by render()
//   unless kDontRenderGeometry is given.
// - setBoundary(geometry | "shape.svg"[, kBoundaryOutside]): the boundary region from the
//   geometry's closed outlines, as above, or from a shape file (env/geometry_file.h; the name
//   resolved against the scriptal's folder); with kBoundaryOutside the region is forbidden instead.
// - reset() forgets all stored shapes, obstacles, the boundary and pending delayed queries.
// - setParameter(kGrowGrid, 0 | 1) (a RenderAPI parameter): 1 lets geometry grow beyond the
//   scene box, 0 (the default) makes the scene box a wall.
// - query(), right after a module rendered itself into the environment, is collides() answered
//   as a number: 1 when the drawing collides, else 0 (the drawing is stored either way; Vine
//   Fill removes the module when it is 1). query("stored") → {shapes, modules, obstacles}: what
//   is stored.
// - delayedQuery(envParams, object, method, params…): envParams are collides()'s arguments.
//   At the end of the environment pass all delayed queries of the pass are judged on the same
//   state — the stored shapes plus the shapes of every other delayed query of the pass — so
//   the answer does not depend on the order the modules were called in (Section 6.2); then the
//   shapes are stored (unless kDontAddGeometry) and the callbacks of those that collide are
//   called, in the order of the queries.
// A removed module's shapes and delayed queries are dropped (removeModule). Undo sets a
// module's shapes aside (suspendModule; its delayed queries are dropped) and redo stores them
// again (resumeModule).
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <unordered_map>
#include <vector>

#include "deco/environment.h"
#include "env/collision_index.h"

namespace deco {

class CollisionEnvironment : public Environment {
 public:
  static constexpr double kFlattenTolerance = 1e-3;
  static constexpr double kJoinTolerance = 1e-9;  // relative: where lines of an outline meet
  static constexpr const char* kObstacleId = "obstacle";

  CollisionEnvironment(std::string objectName, EnvironmentHost& host);

  Args query(const Args& input) override;
  void delayedQuery(const Args& input, const Callback& callback) override;
  void endEnvironmentPass() override;
  void removeModule(ModuleId id) override;
  void suspendModule(ModuleId id) override;
  void resumeModule(ModuleId id) override;
  bool render(RenderAPI& api) override;

  void line(Vector3 a, Vector3 b) override;
  void circle(Vector3 center, double radius) override;
  void point(Vector3 p) override;
  void polygon(std::span<const Vector3> points) override;
  void arc(double radius, double degrees) override;
  void bezier(Vector3 p0, Vector3 p1, Vector3 p2, Vector3 p3, double mint, double maxt) override;
  void setParameter(int key, double value) override;
  void beginModule(ModuleId id) override;
  void endModule() override;

  // The methods registered for the scriptal, callable from C++ too.
  bool collides(const Args& args);
  void addObstacle(const Args& args);
  void setBoundary(const Args& args);
  void reset();

  const CollisionIndex& index() const { return index_; }

 private:
  // collides()'s arguments, parsed.
  struct Request {
    ModuleId owner = 0;
    ModuleId ignore = 0;
    std::vector<std::string> ids;
    bool onlyIds = false;
    bool add = true;
  };
  struct Delayed {
    Request request;
    std::vector<Shape> shapes;
    Callback callback;
  };
  struct Obstacle {
    GeometryRef geometry;
    bool rendered;
  };

  Request parseRequest(const Args& args, const char* method) const;
  // standIn: one more owner to leave out (a kDontAddGeometry delayed query's own shapes).
  bool test(const std::vector<Shape>& shapes, const Request& r, uint64_t standIn) const;
  bool outsideScene(const Shape& shape) const;
  void store(const std::vector<Shape>& shapes, const Request& r);
  // "EnvironmentCollision.method": RenderAPI calls are not named by the binding, as methods are.
  std::string where(const char* method) const;
  void add(Shape shape, const char* primitive);
  bool collides(const Args& args, const char* method);
  std::vector<Shape> drawn(const GeometryRef& geometry, const char* method);
  std::vector<Polygon> outline(const GeometryRef& geometry, const char* method);

  CollisionIndex index_;
  // Shapes of suspended modules (undo), with their ids, until resumed or removed.
  std::unordered_map<ModuleId, std::vector<std::pair<Shape, std::string>>> suspended_;
  std::vector<Shape> pending_;
  std::vector<Delayed> delayed_;
  std::vector<Obstacle> obstacles_;
  bool growGrid_ = false;
};

}  // namespace deco
