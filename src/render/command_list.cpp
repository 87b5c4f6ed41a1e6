#include "render/command_list.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "render/state_tracking_api.h"

namespace deco {

namespace {

bool inTable(double index, size_t size) { return index >= 0 && index < static_cast<double>(size); }

}  // namespace

void CommandList::append(const CommandList& other) { appendCalls(other.data, other.strings, other.meshes); }

void CommandList::appendCalls(std::span<const double> calls, std::span<const std::string> table,
                              std::span<const MeshRef> from) {
  size_t start = data.size();
  data.append(calls);
  if (table.empty() && from.empty()) return;
  reindexOperands(std::span<double>(data).subspan(start), table, from, strings, meshes);
}

void reindexOperands(std::span<double> calls, std::span<const std::string> table, std::span<const MeshRef> from,
                     std::vector<std::string>& strings, std::vector<MeshRef>& meshes) {
  for (size_t i = 0; i < calls.size(); i += commandLength(calls, i)) {
    auto op = static_cast<Op>(static_cast<int>(calls[i]));
    if (op != Op::BeginInstance && op != Op::DrawInstance && op != Op::Mesh) continue;
    if (i + 1 >= calls.size()) throw CommandStreamError("render command stream is truncated");
    double index = calls[i + 1];
    if (op == Op::Mesh) {
      meshes.push_back(meshAt(from, index));
      calls[i + 1] = static_cast<double>(meshes.size() - 1);
      continue;
    }
    if (!inTable(index, table.size())) throw CommandStreamError("render command stream names a missing string");
    strings.push_back(table[static_cast<size_t>(index)]);
    calls[i + 1] = static_cast<double>(strings.size() - 1);
  }
}

const MeshRef& meshAt(std::span<const MeshRef> meshes, double index) {
  if (!inTable(index, meshes.size()) || index != std::floor(index))
    throw CommandStreamError("render command stream names a missing mesh");
  return meshes[static_cast<size_t>(index)];
}

bool Recorder::appendCalls(std::span<const double> calls, std::span<const std::string> table,
                           std::span<const MeshRef> meshes) {
  out_->appendCalls(calls, table, meshes);
  return true;
}

size_t boundedCommandLength(std::span<const double> data, size_t at) {
  size_t left = data.size() - at;
  if (static_cast<Op>(static_cast<int>(data[at])) == Op::Polygon) {
    if (left <= 1) return left;
    double n = data[at + 1];
    if (!(n >= 0 && n <= static_cast<double>(left))) return left;
  }
  return std::min(commandLength(data, at), left);
}

namespace {

class Reader {
 public:
  explicit Reader(std::span<const double> d) : d_(d) {}
  bool done() const { return i_ >= d_.size(); }
  double next() {
    if (i_ >= d_.size()) throw CommandStreamError("render command stream is truncated");
    return d_[i_++];
  }
  Vector3 vec() {
    double x = next(), y = next();
    return {x, y, next()};
  }
  Color rgb() {
    double r = next(), g = next();
    return {r, g, next(), 1};
  }
  Color rgba() {
    double r = next(), g = next(), b = next();
    return {r, g, b, next()};
  }
  size_t count(size_t limit) {
    double n = next();
    if (!(n >= 0) || n > static_cast<double>(limit) || n != std::floor(n))
      throw CommandStreamError("render command stream has a bad element count");
    return static_cast<size_t>(n);
  }
  size_t remaining() const { return d_.size() - i_; }

 private:
  std::span<const double> d_;
  size_t i_ = 0;
};

}  // namespace

void replay(std::span<const double> data, std::span<const std::string> strings, std::span<const MeshRef> meshes,
            RenderAPI& api) {
  Reader r(data);
  std::vector<Vector3> points;
  auto string = [&](double index) -> const std::string& {
    if (!(index >= 0) || index >= static_cast<double>(strings.size()))
      throw CommandStreamError("render command stream names a missing string");
    return strings[static_cast<size_t>(index)];
  };
  while (!r.done()) {
    double code = r.next();
    // Also rejects NaN; Sink markers are split off before replay.
    if (!(code >= 1 && code <= static_cast<double>(kLastOp)) || code == static_cast<double>(Op::Sink))
      throw CommandStreamError("render command stream has unknown opcode " + std::to_string(code));
    switch (static_cast<Op>(static_cast<int>(code))) {
      case Op::Line: {
        Vector3 a = r.vec();
        api.line(a, r.vec());
        break;
      }
      case Op::Line2D: {
        double ax = r.next(), ay = r.next(), bx = r.next();
        api.line({ax, ay, 0.0}, {bx, r.next(), 0.0});
        break;
      }
      case Op::Circle: {
        Vector3 c = r.vec();
        api.circle(c, r.next());
        break;
      }
      case Op::Point: api.point(r.vec()); break;
      case Op::Image: {
        double id = r.next();
        if (!(id >= 0 && id <= static_cast<double>(UINT32_MAX)) || id != std::floor(id))
          throw CommandStreamError("render command stream has a bad image id");
        api.image(static_cast<uint32_t>(id));
        break;
      }
      case Op::Polygon: {
        size_t n = r.count(r.remaining() / 3);
        points.resize(n);
        for (auto& p : points) p = r.vec();
        api.polygon(points);
        break;
      }
      case Op::Mesh: api.mesh(viewOf(meshAt(meshes, r.next()))); break;
      case Op::Light: {
        double index = r.next();
        if (!(index >= 0 && index < kMaxLights) || index != std::floor(index))
          throw CommandStreamError("render command stream has a bad light index");
        Light light;
        Vector3 p = r.vec();
        light.position = {p.x, p.y, p.z, r.next()};
        light.ambient = r.rgb();
        light.diffuse = r.rgb();
        light.specular = r.rgb();
        light.attenuation = r.vec();
        api.light(static_cast<int>(index), light);
        break;
      }
      case Op::Material: {
        double face = r.next(), set = r.next();
        if (face != 0 && face != 1 && face != 2) throw CommandStreamError("render command stream has a bad material face");
        Material m;
        m.ambient = r.rgba();
        m.diffuse = r.rgba();
        m.specular = r.rgba();
        m.emission = r.rgba();
        m.shininess = r.next();
        api.material(static_cast<MaterialFace>(static_cast<int>(face)), set != 0 ? std::optional(m) : std::nullopt);
        break;
      }
      case Op::Arc: {
        double radius = r.next();
        api.arc(radius, r.next());
        break;
      }
      case Op::Bezier: {
        Vector3 p0 = r.vec(), p1 = r.vec(), p2 = r.vec(), p3 = r.vec();
        double mint = r.next();
        api.bezier(p0, p1, p2, p3, mint, r.next());
        break;
      }
      case Op::MultMatrix: {
        Frame f;
        f.right = r.vec();
        f.heading = r.vec();
        f.up = r.vec();
        f.position = r.vec();
        api.multMatrix(f);
        break;
      }
      case Op::MultMatrix2D: {
        double rx = r.next(), ry = r.next(), hx = r.next(), hy = r.next(), px = r.next();
        Frame f;
        f.right = {rx, ry, 0.0};
        f.heading = {hx, hy, 0.0};
        f.up = {0.0, 0.0, 1.0};
        f.position = {px, r.next(), 0.0};
        api.multMatrix(f);
        break;
      }
      case Op::Translate: api.translate(r.vec()); break;
      case Op::LoadIdentity: api.loadIdentity(); break;
      case Op::PushMatrix: api.pushMatrix(); break;
      case Op::PopMatrix: api.popMatrix(); break;
      case Op::Color: {
        int kind = static_cast<int>(r.next());
        Color c;
        c.r = r.next();
        c.g = r.next();
        c.b = r.next();
        c.a = r.next();
        api.color(kind == 0 ? ColorKind::Stroke : ColorKind::Fill, c);
        break;
      }
      case Op::LineWidth: api.lineWidth(r.next()); break;
      case Op::SetParameter: {
        int key = static_cast<int>(r.next());
        api.setParameter(key, r.next());
        break;
      }
      case Op::BeginInstance: api.beginInstance(string(r.next())); break;
      case Op::EndInstance: api.endInstance(); break;
      case Op::DrawInstance: api.drawInstance(string(r.next())); break;
      case Op::BeginModule: api.beginModule(static_cast<ModuleId>(r.next())); break;
      case Op::EndModule: api.endModule(); break;
      default: throw CommandStreamError("render command stream has unknown opcode " + std::to_string(code));
    }
  }
}

void Recorder::catchUp() const {
  const auto& d = out_->data;
  if (synced_ < d.size()) {
    StateTrackingAPI tracker(state_);  // the transform and style calls of the stream
    replay(std::span<const double>(d).subspan(synced_), out_->strings, out_->meshes, tracker);
  }
  synced_ = d.size();  // also when the list was cleared behind the recorder's back
}

void Recorder::line(Vector3 a, Vector3 b) {
  double* d = grow(7);
  d[0] = static_cast<double>(Op::Line);
  d[1] = a.x, d[2] = a.y, d[3] = a.z, d[4] = b.x, d[5] = b.y, d[6] = b.z;
}

void Recorder::circle(Vector3 center, double radius) {
  put(Op::Circle);
  put(center);
  out_->data.push_back(radius);
}

void Recorder::point(Vector3 p) {
  put(Op::Point);
  put(p);
}

void Recorder::image(uint32_t id) {
  put(Op::Image);
  out_->data.push_back(static_cast<double>(id));
}

void Recorder::polygon(std::span<const Vector3> points) {
  put(Op::Polygon);
  out_->data.push_back(static_cast<double>(points.size()));
  for (auto p : points) put(p);
}

MeshRef storedMesh(const MeshView& mesh) {
  if (mesh.stored) return mesh.stored;
  std::shared_ptr<StoredMesh> copy = newStoredMesh();
  copy->positions.assign(mesh.positions.begin(), mesh.positions.end());
  copy->normals.assign(mesh.normals.begin(), mesh.normals.end());
  copy->triangles.assign(mesh.triangles.begin(), mesh.triangles.begin() + static_cast<std::ptrdiff_t>(3 * mesh.triangleCount()));
  return copy;
}

void Recorder::mesh(const MeshView& mesh) {
  out_->meshes.push_back(storedMesh(mesh));
  double* d = grow(2);
  d[0] = static_cast<double>(Op::Mesh);
  d[1] = static_cast<double>(out_->meshes.size() - 1);
}

void Recorder::light(int index, const Light& light) {
  put(Op::Light);
  const Vector4& p = light.position;
  out_->data.append({static_cast<double>(index), p.x, p.y, p.z, p.w});
  for (const Color& c : {light.ambient, light.diffuse, light.specular}) out_->data.append({c.r, c.g, c.b});
  put(light.attenuation);
}

void Recorder::material(MaterialFace face, const std::optional<Material>& material) {
  put(Op::Material);
  Material m = material.value_or(Material{});
  out_->data.append({static_cast<double>(face), material ? 1.0 : 0.0});
  for (const Color& c : {m.ambient, m.diffuse, m.specular, m.emission}) out_->data.append({c.r, c.g, c.b, c.a});
  out_->data.push_back(m.shininess);
}

void Recorder::arc(double radius, double degrees) {
  put(Op::Arc);
  out_->data.append({radius, degrees});
}

void Recorder::bezier(Vector3 p0, Vector3 p1, Vector3 p2, Vector3 p3, double mint, double maxt) {
  put(Op::Bezier);
  put(p0);
  put(p1);
  put(p2);
  put(p3);
  out_->data.append({mint, maxt});
}

void Recorder::multMatrix(const Frame& f) {
  double* d = grow(13);
  d[0] = static_cast<double>(Op::MultMatrix);
  int i = 1;
  for (Vector3 v : {f.right, f.heading, f.up, f.position}) d[i++] = v.x, d[i++] = v.y, d[i++] = v.z;
}

void Recorder::translate(Vector3 v) {
  put(Op::Translate);
  put(v);
}

void Recorder::loadIdentity() {
  put(Op::LoadIdentity);
}

void Recorder::pushMatrix() {
  put(Op::PushMatrix);
}

void Recorder::popMatrix() {
  put(Op::PopMatrix);
}

void Recorder::color(ColorKind kind, Color c) {
  put(Op::Color);
  out_->data.append({static_cast<double>(kind), c.r, c.g, c.b, c.a});
}

void Recorder::lineWidth(double width) {
  put(Op::LineWidth);
  out_->data.push_back(width);
}

void Recorder::setParameter(int key, double value) {
  put(Op::SetParameter);
  out_->data.append({static_cast<double>(key), value});
}

void Recorder::putString(const std::string& s) {
  out_->data.push_back(static_cast<double>(out_->strings.size()));
  out_->strings.push_back(s);
}

void Recorder::beginInstance(const std::string& id) {
  put(Op::BeginInstance);
  putString(id);
}

void Recorder::endInstance() { put(Op::EndInstance); }

void Recorder::drawInstance(const std::string& id) {
  put(Op::DrawInstance);
  putString(id);
}

void Recorder::beginModule(ModuleId id) {
  put(Op::BeginModule);
  out_->data.push_back(static_cast<double>(id));
}

void Recorder::endModule() { put(Op::EndModule); }

}  // namespace deco
