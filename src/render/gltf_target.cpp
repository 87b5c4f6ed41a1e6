#include "render/gltf_target.h"

#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string_view>
#include <utility>
#include <vector>

#include "core/base64.h"
#include "render/display_list.h"
#include "render/lighting.h"
#include "render/normals.h"
#include "render/state_tracking_api.h"

namespace deco {
namespace {

constexpr int kArrayBuffer = 34962, kElementArrayBuffer = 34963;

// Whether glTF can hold `f` as a node matrix: orthogonal, non-zero columns (translation ×
// rotation × scale, a reflection included).
bool isTrs(const Frame& f) {
  Vector3 c[3] = {f.right, f.heading, f.up};
  double l[3] = {c[0].length(), c[1].length(), c[2].length()};
  for (double v : l)
    if (!(v > 0) || !std::isfinite(v)) return false;
  for (int i = 0; i < 3; ++i)
    for (int j = i + 1; j < 3; ++j)
      if (std::abs(c[i].dot(c[j])) > 1e-9 * l[i] * l[j]) return false;
  return std::isfinite(f.position.x + f.position.y + f.position.z);
}

std::vector<double> matrixOf(const Frame& f) {
  if (f == Frame::identity()) return {};
  return {f.right.x, f.right.y, f.right.z, 0, f.heading.x, f.heading.y, f.heading.z, 0,
          f.up.x,    f.up.y,    f.up.z,    0, f.position.x, f.position.y, f.position.z, 1};
}

tinygltf::Value colorValue(const Color& c, bool alpha) {
  tinygltf::Value::Array a{tinygltf::Value(c.r), tinygltf::Value(c.g), tinygltf::Value(c.b)};
  if (alpha) a.emplace_back(c.a);
  return tinygltf::Value(std::move(a));
}

// Vertices and triangles gathered for one glTF mesh.
struct MeshData {
  std::vector<float> positions, normals;  // xyz each
  std::vector<uint32_t> triangles;
  bool empty() const { return triangles.empty(); }
  void add(Vector3 p, Vector3 n) {
    positions.insert(positions.end(), {static_cast<float>(p.x), static_cast<float>(p.y), static_cast<float>(p.z)});
    // Renormalized in float, so that the validator finds unit length.
    float x = static_cast<float>(n.x), y = static_cast<float>(n.y), z = static_cast<float>(n.z);
    float l = std::sqrt(x * x + y * y + z * z);
    if (!(l > 0)) x = 0, y = 0, z = 1, l = 1;
    normals.insert(normals.end(), {x / l, y / l, z / l});
  }
  uint32_t vertexCount() const { return static_cast<uint32_t>(positions.size() / 3); }
};

// `text` before and after the only occurrence of `marker` (what tinygltf writes for buffer 0
// without bytes).
std::pair<std::string_view, std::string_view> around(std::string_view text, std::string_view marker) {
  size_t at = text.find(marker);
  if (at == std::string_view::npos || text.find(marker, at + 1) != std::string_view::npos)
    throw std::logic_error("internal error: tinygltf wrote the glTF buffer in an unknown way");
  return {text.substr(0, at), text.substr(at + marker.size())};
}

// The .gltf tinygltf wrote for an empty buffer, with `bytes` embedded as the buffer's data URI.
std::string withEmbeddedBuffer(std::string_view gltf, std::string_view bytes) {
  const std::string uri = ",\n      \"uri\": \"data:application/octet-stream;base64,";
  auto [head, tail] = around(gltf, "\"byteLength\": 0" + uri + "\"");
  std::string out;
  out.reserve(gltf.size() + 32 + (bytes.size() + 2) / 3 * 4);
  out.append(head).append("\"byteLength\": ").append(std::to_string(bytes.size())).append(uri);
  appendBase64(out, bytes);
  out.append("\"").append(tail);
  return out;
}

void putUint32(std::string& out, uint32_t v) {
  for (int shift = 0; shift < 32; shift += 8) out += static_cast<char>((v >> shift) & 0xff);
}

// The .glb tinygltf wrote for an empty buffer (a JSON chunk alone), with `bytes` as its BIN chunk,
// laid out as tinygltf lays it out: chunks padded to 4 bytes, the JSON with spaces, BIN with zeros.
std::string withBinaryChunk(std::string_view glb, std::string_view bytes) {
  constexpr size_t kHeader = 12, kChunkHeader = 8;
  if (glb.size() < kHeader + kChunkHeader) throw std::logic_error("internal error: tinygltf wrote a .glb without JSON");
  std::string_view written = glb.substr(kHeader + kChunkHeader);
  while (!written.empty() && written.back() == ' ') written.remove_suffix(1);  // its padding
  auto [head, tail] = around(written, "\"buffers\":[{\"byteLength\":0}]");
  std::string json;
  json.append(head).append("\"buffers\":[{\"byteLength\":").append(std::to_string(bytes.size())).append("}]").append(tail);
  size_t jsonPadding = (4 - json.size() % 4) % 4, binPadding = (4 - bytes.size() % 4) % 4;
  size_t length = kHeader + kChunkHeader + json.size() + jsonPadding + kChunkHeader + bytes.size() + binPadding;
  if (length > UINT32_MAX) throw std::invalid_argument("a .glb holds at most 4 GiB; write .gltf");
  std::string out = "glTF";
  out.reserve(length);
  putUint32(out, 2);
  putUint32(out, static_cast<uint32_t>(length));
  putUint32(out, static_cast<uint32_t>(json.size() + jsonPadding));
  putUint32(out, 0x4E4F534A);  // JSON
  out.append(json).append(jsonPadding, ' ');
  putUint32(out, static_cast<uint32_t>(bytes.size() + binPadding));
  putUint32(out, 0x004E4942);  // BIN
  out.append(bytes).append(binPadding, '\0');
  return out;
}

class GltfCollector final : public StateTrackingAPI {
 public:
  explicit GltfCollector(const Scene& scene) : instances_(scene.instances) {
    model_.asset.version = "2.0";
    model_.asset.generator = "OpenDeco";
    model_.buffers.emplace_back();
  }

  void polygon(std::span<const Vector3> points) override {
    std::vector<Vector3>& corners = corners_;
    corners.clear();
    for (Vector3 p : points) {
      Vector3 q = state_.ctm().applyToPoint(p);
      if (!std::isfinite(q.x + q.y + q.z)) return;
      if (corners.empty() || !(corners.back() == q)) corners.push_back(q);
    }
    while (corners.size() > 1 && corners.back() == corners.front()) corners.pop_back();
    if (corners.size() < 3) return;
    std::optional<Vector3> normal = polygonNormal(corners);
    if (!normal) return;
    int material = materialIndex();
    if (material != polygonMaterial_) flushPolygons();
    polygonMaterial_ = material;
    uint32_t first = polygons_.vertexCount();
    for (Vector3 c : corners) polygons_.add(c, *normal);
    for (uint32_t i = 1; i + 1 < corners.size(); ++i) polygons_.triangles.insert(polygons_.triangles.end(), {first, first + i, first + i + 1});
  }

  void mesh(const MeshView& mesh) override {
    flushPolygons();
    if (mesh.triangles.empty()) return;
    const Frame& ctm = state_.ctm();
    for (Vector3 p : mesh.positions)
      if (!std::isfinite(p.x + p.y + p.z)) return;
    bool node = isTrs(ctm);
    int reused = node ? reusedMesh() : -1;
    if (reused < 0) {
      MeshData data;
      Frame inverse = ctm.inverse();
      for (size_t i = 0; i < mesh.positions.size(); ++i) {
        if (node)
          data.add(mesh.positions[i], mesh.normals[i]);
        else
          data.add(ctm.applyToPoint(mesh.positions[i]), transformNormal(inverse, mesh.normals[i]));
      }
      data.triangles.assign(mesh.triangles.begin(), mesh.triangles.end());
      reused = addMesh(data, materialIndex());
      if (node) remember(reused);
    }
    addNode(reused, node ? ctm : Frame::identity(), "");
  }

  void drawInstance(const std::string& id) override {
    auto definition = instances_.find(id);
    if (definition == instances_.end() || drawing_.count(id)) return;
    flushPolygons();
    RenderState saved = state_;
    RenderState inner;
    bool node = isTrs(state_.ctm());
    if (node) {  // a node of its own, its definition's meshes shared
      model_.nodes.emplace_back();
      model_.nodes.back().name = id;
      model_.nodes.back().matrix = matrixOf(state_.ctm());
      int index = static_cast<int>(model_.nodes.size() - 1);
      attach(index);
      parents_.push_back(index);
      contexts_.push_back({id, 0});
    } else {  // in place, from the caller's transform
      inner.multMatrix(state_.ctm());
    }
    state_ = inner;
    drawing_.insert(id);
    auto restore = [&] {
      flushPolygons();
      drawing_.erase(id);
      state_ = saved;
      if (node) parents_.pop_back(), contexts_.pop_back();
    };
    try {
      replay(definition->second, *this);
    } catch (...) {
      restore();
      throw;
    }
    restore();
  }

  std::string finish(const Scene& scene, bool binary) {
    flushPolygons();
    SceneLights lights = sceneLights(scene);
    for (const std::optional<SceneLight>& l : lights)
      if (l) addLight(*l);
    std::vector<unsigned char> bytes = std::move(model_.buffers[0].data);
    model_.buffers[0].data.clear();
    if (bytes.empty()) model_.buffers.clear();
    if (!roots_.empty()) {  // a scene of nothing is no scene
      tinygltf::Scene s;
      s.nodes = roots_;
      model_.scenes.push_back(s);
      model_.defaultScene = 0;
    }
    // tinygltf writes the JSON with the buffer left empty, and the buffer's bytes go in here:
    // its own writing of them (base64 a character at a time, the bytes copied five times) took
    // seconds for a million triangles.
    std::ostringstream out;
    tinygltf::TinyGLTF writer;
    writer.WriteGltfSceneToStream(&model_, out, !binary, binary);
    std::string written = std::move(out).str();
    if (bytes.empty()) return written;
    std::string_view data(reinterpret_cast<const char*>(bytes.data()), bytes.size());
    return binary ? withBinaryChunk(written, data) : withEmbeddedBuffer(written, data);
  }

 private:
  struct Context {
    std::string instance;
    size_t ordinal;  // the meshes made so far in this drawing of it
  };

  // The mesh this drawing of an instance made last time at the same point, if any.
  int reusedMesh() {
    if (contexts_.empty()) return -1;
    Context& c = contexts_.back();
    auto found = shared_.find({c.instance, c.ordinal});
    if (found == shared_.end()) return -1;
    ++c.ordinal;
    return found->second;
  }
  void remember(int mesh) {
    if (contexts_.empty()) return;
    Context& c = contexts_.back();
    shared_[{c.instance, c.ordinal++}] = mesh;
  }

  void flushPolygons() {
    if (polygons_.empty()) return;
    int mesh = reusedMesh();
    if (mesh < 0) {
      mesh = addMesh(polygons_, polygonMaterial_);
      remember(mesh);
    }
    addNode(mesh, Frame::identity(), "");
    polygons_ = MeshData();
  }

  void attach(int node) {
    if (parents_.empty())
      roots_.push_back(node);
    else
      model_.nodes[static_cast<size_t>(parents_.back())].children.push_back(node);
  }

  void addNode(int mesh, const Frame& matrix, const std::string& name) {
    tinygltf::Node node;
    node.mesh = mesh;
    node.name = name;
    node.matrix = matrixOf(matrix);
    model_.nodes.push_back(std::move(node));
    attach(static_cast<int>(model_.nodes.size() - 1));
  }

  template <class T>
  int addView(const std::vector<T>& values, int target) {
    tinygltf::Buffer& buffer = model_.buffers[0];
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteOffset = buffer.data.size();
    view.byteLength = values.size() * sizeof(T);
    view.target = target;
    buffer.data.resize(buffer.data.size() + view.byteLength);
    std::memcpy(buffer.data.data() + view.byteOffset, values.data(), view.byteLength);
    model_.bufferViews.push_back(view);
    return static_cast<int>(model_.bufferViews.size() - 1);
  }

  int addAccessor(int view, int componentType, int type, size_t count) {
    tinygltf::Accessor a;
    a.bufferView = view;
    a.componentType = componentType;
    a.type = type;
    a.count = count;
    model_.accessors.push_back(a);
    return static_cast<int>(model_.accessors.size() - 1);
  }

  int addMesh(const MeshData& data, int material) {
    int positions = addAccessor(addView(data.positions, kArrayBuffer), TINYGLTF_COMPONENT_TYPE_FLOAT,
                                TINYGLTF_TYPE_VEC3, data.vertexCount());
    tinygltf::Accessor& p = model_.accessors[static_cast<size_t>(positions)];
    p.minValues.assign(3, INFINITY);
    p.maxValues.assign(3, -INFINITY);
    for (size_t i = 0; i < data.positions.size(); ++i) {
      p.minValues[i % 3] = std::min<double>(p.minValues[i % 3], data.positions[i]);
      p.maxValues[i % 3] = std::max<double>(p.maxValues[i % 3], data.positions[i]);
    }
    int normals = addAccessor(addView(data.normals, kArrayBuffer), TINYGLTF_COMPONENT_TYPE_FLOAT,
                              TINYGLTF_TYPE_VEC3, data.vertexCount());
    int indices = addAccessor(addView(data.triangles, kElementArrayBuffer), TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT,
                              TINYGLTF_TYPE_SCALAR, data.triangles.size());
    tinygltf::Primitive primitive;
    primitive.attributes["POSITION"] = positions;
    primitive.attributes["NORMAL"] = normals;
    primitive.indices = indices;
    primitive.material = material;
    primitive.mode = TINYGLTF_MODE_TRIANGLES;
    tinygltf::Mesh mesh;
    mesh.primitives.push_back(primitive);
    model_.meshes.push_back(mesh);
    return static_cast<int>(model_.meshes.size() - 1);
  }

  // The glTF material of the current style's front face, made once per distinct one.
  int materialIndex() {
    const Style& style = state_.style();
    Material m = faceMaterial(style.materials, MaterialFace::Front, style.fill);
    bool doubleSided = style.materials.back.has_value();
    for (size_t i = 0; i < materials_.size(); ++i)
      if (materials_[i].first == m && materials_[i].second == doubleSided) return static_cast<int>(i);
    materials_.push_back({m, doubleSided});
    tinygltf::Material g;
    g.name = "material" + std::to_string(materials_.size() - 1);
    g.pbrMetallicRoughness.baseColorFactor = {m.diffuse.r, m.diffuse.g, m.diffuse.b, m.diffuse.a};
    g.pbrMetallicRoughness.metallicFactor = 0;
    g.pbrMetallicRoughness.roughnessFactor = std::sqrt(2 / (std::clamp(m.shininess, 0.0, 128.0) + 2));
    g.emissiveFactor = {m.emission.r, m.emission.g, m.emission.b};
    if (m.diffuse.a < 1) g.alphaMode = "BLEND";
    g.doubleSided = doubleSided;
    g.extras = tinygltf::Value(tinygltf::Value::Object{{"ambient", colorValue(m.ambient, true)},
                                                       {"specular", colorValue(m.specular, true)},
                                                       {"shininess", tinygltf::Value(m.shininess)}});
    model_.materials.push_back(g);
    return static_cast<int>(model_.materials.size() - 1);
  }

  void addLight(const SceneLight& l) {
    tinygltf::Light g;
    g.type = l.light.directional() ? "directional" : "point";
    g.color = {l.light.diffuse.r, l.light.diffuse.g, l.light.diffuse.b};
    g.intensity = 1;
    const Vector3& a = l.light.attenuation;
    g.extras = tinygltf::Value(tinygltf::Value::Object{
        {"ambient", colorValue(l.light.ambient, false)},
        {"specular", colorValue(l.light.specular, false)},
        {"attenuation", tinygltf::Value(tinygltf::Value::Array{tinygltf::Value(a.x), tinygltf::Value(a.y), tinygltf::Value(a.z)})}});
    model_.lights.push_back(g);
    Frame at;
    if (l.light.directional()) {  // -z along the way it shines: z towards where it comes from
      at.up = l.where;
      at.heading = std::abs(l.where.y) < 0.9 ? Vector3{0, 1, 0} : Vector3{1, 0, 0};
      at.right = at.heading.cross(at.up);
      at.right = at.right / at.right.length();
      at.heading = at.up.cross(at.right);
    } else {
      at.position = l.where;
    }
    tinygltf::Node node;
    node.name = "light" + std::to_string(model_.lights.size() - 1);
    node.matrix = matrixOf(at);
    node.extensions["KHR_lights_punctual"] =
        tinygltf::Value(tinygltf::Value::Object{{"light", tinygltf::Value(static_cast<int>(model_.lights.size() - 1))}});
    model_.nodes.push_back(std::move(node));
    roots_.push_back(static_cast<int>(model_.nodes.size() - 1));
  }

  const std::map<std::string, CommandList>& instances_;
  tinygltf::Model model_;
  std::vector<int> roots_, parents_;
  std::vector<Context> contexts_;
  std::map<std::pair<std::string, size_t>, int> shared_;
  std::set<std::string> drawing_;
  std::vector<std::pair<Material, bool>> materials_;
  MeshData polygons_;
  int polygonMaterial_ = -1;
  std::vector<Vector3> corners_;  // of the polygon being added
};

}  // namespace

std::string renderGltf(const Scene& scene, const GltfOptions& options) {
  GltfCollector collector(scene);
  DisplayList(scene).draw(collector, {.handles = options.handles});
  return collector.finish(scene, options.binary);
}

}  // namespace deco
