// Tee: a RenderAPI that forwards every call to two others — the engine uses it to draw a
// module into the frame while saving its calls (kModuleSaveRenderCalls).
#pragma once

#include "render/command_list.h"
#include "render/render_api.h"

namespace deco {

class Tee : public RenderAPI {
 public:
  Tee(RenderAPI& first, RenderAPI& second) : a_(first), b_(second) {}

  void line(Vector3 p, Vector3 q) override { a_.line(p, q), b_.line(p, q); }
  void circle(Vector3 c, double r) override { a_.circle(c, r), b_.circle(c, r); }
  void point(Vector3 p) override { a_.point(p), b_.point(p); }
  void polygon(std::span<const Vector3> pts) override { a_.polygon(pts), b_.polygon(pts); }
  // One mesh for both: a view of no stored mesh is stored first (render/stored_mesh.h).
  void mesh(const MeshView& m) override {
    MeshView shared = m.stored ? m : viewOf(storedMesh(m));
    a_.mesh(shared), b_.mesh(shared);
  }
  void light(int index, const Light& l) override { a_.light(index, l), b_.light(index, l); }
  void material(MaterialFace face, const std::optional<Material>& m) override { a_.material(face, m), b_.material(face, m); }
  void arc(double r, double deg) override { a_.arc(r, deg), b_.arc(r, deg); }
  void bezier(Vector3 p0, Vector3 p1, Vector3 p2, Vector3 p3, double t0, double t1) override {
    a_.bezier(p0, p1, p2, p3, t0, t1), b_.bezier(p0, p1, p2, p3, t0, t1);
  }
  void multMatrix(const Frame& f) override { a_.multMatrix(f), b_.multMatrix(f); }
  void translate(Vector3 v) override { a_.translate(v), b_.translate(v); }
  void loadIdentity() override { a_.loadIdentity(), b_.loadIdentity(); }
  void pushMatrix() override { a_.pushMatrix(), b_.pushMatrix(); }
  void popMatrix() override { a_.popMatrix(), b_.popMatrix(); }
  Frame currentFrame() const override { return a_.currentFrame(); }
  void color(ColorKind k, Color c) override { a_.color(k, c), b_.color(k, c); }
  void lineWidth(double w) override { a_.lineWidth(w), b_.lineWidth(w); }
  void setParameter(int key, double v) override { a_.setParameter(key, v), b_.setParameter(key, v); }
  void beginInstance(const std::string& id) override { a_.beginInstance(id), b_.beginInstance(id); }
  void endInstance() override { a_.endInstance(), b_.endInstance(); }
  void drawInstance(const std::string& id) override { a_.drawInstance(id), b_.drawInstance(id); }
  void image(uint32_t id) override { a_.image(id), b_.image(id); }
  void beginModule(ModuleId id) override { a_.beginModule(id), b_.beginModule(id); }
  void endModule() override { a_.endModule(), b_.endModule(); }

 private:
  RenderAPI& a_;
  RenderAPI& b_;
};

}  // namespace deco
