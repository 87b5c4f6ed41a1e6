#include "script/mesh_natives.h"

#include <memory>
#include <stdexcept>
#include <string>

#include "geometry/generalized_cylinder.h"
#include "render/stored_mesh.h"
#include "script/geometry_natives.h"
#include "script/native_function.h"

namespace deco {
namespace {

// Reads the description, refusing one that is cut short (an internal error: the prelude wrote it).
class Description {
 public:
  explicit Description(std::span<const double> d) : d_(d) {}
  double next() {
    if (at_ >= d_.size()) throw std::logic_error("internal error: the genCylinder description is cut short");
    return d_[at_++];
  }
  Vector3 vec() {
    double x = next(), y = next();
    return {x, y, next()};
  }
  Vector2 point() {
    double x = next();
    return {x, next()};
  }
  int count() {
    double n = next();
    if (!(n >= 0 && n <= 1e6) || n != static_cast<int>(n))
      throw std::logic_error("internal error: the genCylinder description has a bad count");
    return static_cast<int>(n);
  }

  Curve curve() {
    Curve c;
    int total = count(), primitives = count();
    if (total > 0) c.setNumSegments(total);
    for (int i = 0; i < primitives; ++i) {
      int kind = count(), segments = count();
      switch (kind) {
        case 0: {
          Vector2 a = point();
          c.addLine(a, point());
          break;
        }
        case 1: c.addLineTo(point()); break;
        case 2: {
          Vector2 p0 = point(), p1 = point(), p2 = point();
          c.addBezier(p0, p1, p2, point());
          break;
        }
        case 3: {
          double radius = next();
          c.addArc(radius, next());
          break;
        }
        case 4: c.addCircle(next()); break;
        default: throw std::logic_error("internal error: the genCylinder description has a bad primitive");
      }
      if (segments > 0) c.setNumSegments(static_cast<size_t>(i), segments);
    }
    return c;
  }

  GenCylPoint point3() {
    GenCylPoint p;
    p.frame.right = vec();
    p.frame.heading = vec();
    p.frame.up = vec();
    p.frame.position = vec();
    if (next() != 0) p.contour = curve();
    return p;
  }

 private:
  std::span<const double> d_;
  size_t at_ = 0;
};

DECO_NATIVE(genCylinder) {
  return guarded(ctx, self, exception, [&]() -> JSValueRef {
    ScriptRuntime& rt = runtimeOf(self);
    if (argc < 1) throw std::logic_error("internal error: genCylinder without its description");
    Description d(geometryCallsArgument(ctx, argv[0], "genCylinder"));
    GenCylPoint p1 = d.point3(), p2 = d.point3();
    int profiles = d.count();
    for (int i = 0; i < profiles; ++i) {
      double distance = d.next();
      p1.profiles.push_back({d.curve(), distance});
    }
    // Tessellated straight into the mesh store (in a released mesh's storage, when there is one):
    // the frame and the module's saved calls share this one mesh.
    std::shared_ptr<StoredMesh> mesh = newStoredMesh();
    try {
      generalizedCylinder(p1, p2, *mesh);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(std::string("RenderAPI.genCylinder: ") + e.what());
    }
    rt.drawingSink().mesh(viewOf(mesh));
    return JSValueMakeUndefined(ctx);
  });
}

}  // namespace

void installMeshNatives(JSContextRef ctx, JSObjectRef natives) {
  static constexpr NativeEntry kNatives[] = {{"genCylinder", genCylinder}};
  addNatives(ctx, natives, kNatives);
}

}  // namespace deco
