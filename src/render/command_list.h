// CommandList: RenderAPI calls recorded as a flat stream of doubles (an opcode of
// render/command_ops.h, then its operands), plus a string table for instance ids and a mesh
// table (render/stored_mesh.h: each mesh kept once, shared, named by its index). It is the one
// encoding of render calls: the JS prelude writes it into a Float64Array
// (src/script/js/render_api.js), the Recorder writes it from C++, replay() reads it back into any RenderAPI. Modules' saved render calls
// (kModuleSaveRenderCalls) and whole recorded frames are CommandLists; a frame's doubles grow
// without being copied (render/command_data.h).
#pragma once

#include <cstddef>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "render/command_data.h"
#include "render/command_ops.h"
#include "render/render_api.h"
#include "render/render_state.h"

namespace deco {

struct CommandList {
  CommandData data;
  std::vector<std::string> strings;
  std::vector<MeshRef> meshes;

  bool empty() const { return data.empty(); }
  void clear() {
    data.clear();
    strings.clear();
    meshes.clear();
  }
  void append(const CommandList& other);
  // Appends recorded calls whose string operands index `table` and mesh operands `meshes` (the
  // meshes referenced, not copied). Throws CommandStreamError for an operand not in its table.
  void appendCalls(std::span<const double> calls, std::span<const std::string> table, std::span<const MeshRef> meshes);
};

// Makes the string and mesh operands of `calls`, which index `table` and `from`, index
// `strings` and `meshes` instead, appending what they name there (the meshes referenced, not
// copied). Throws CommandStreamError for an operand not in its table.
void reindexOperands(std::span<double> calls, std::span<const std::string> table, std::span<const MeshRef> from,
                     std::vector<std::string>& strings, std::vector<MeshRef>& meshes);

// Number of doubles the command starting at data[at] occupies (opcode included), for a
// well-formed stream. Inline: the render pass's scans of each batch's stream (the sink and
// module markers, the instance markers) call it for every command.
inline size_t commandLength(std::span<const double> data, size_t at) {
  switch (static_cast<Op>(static_cast<int>(data[at]))) {
    case Op::Line: return 7;
    case Op::Line2D: return 5;
    case Op::Circle: return 5;
    case Op::Point:
    case Op::Translate: return 4;
    case Op::Polygon: return 2 + 3 * static_cast<size_t>(data[at + 1]);
    case Op::Light: return 18;
    case Op::Material: return 20;
    case Op::Arc: return 3;
    case Op::Bezier: return 15;
    case Op::MultMatrix: return 13;
    case Op::MultMatrix2D: return 7;
    case Op::Color: return 6;
    case Op::LineWidth: return 2;
    case Op::SetParameter: return 3;
    case Op::BeginInstance:
    case Op::DrawInstance:
    case Op::BeginModule:
    case Op::Mesh:
    case Op::Image:
    case Op::Sink: return 2;
    default: return 1;
  }
}
// commandLength for any stream: what is left of it when the command is cut short or its polygon
// count is not a count (replay reports those).
size_t boundedCommandLength(std::span<const double> data, size_t at);

// Error raised when a stream is malformed (an unknown opcode or a truncated operand list).
struct CommandStreamError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// `mesh` in the mesh store: mesh.stored, or else a stored copy of it.
MeshRef storedMesh(const MeshView& mesh);

// The mesh that an Op::Mesh's operand `index` names in `meshes`. Throws CommandStreamError.
const MeshRef& meshAt(std::span<const MeshRef> meshes, double index);

// Sends every call in `data` (strings from `strings`, meshes from `meshes`) to `api`. Throws
// CommandStreamError.
void replay(std::span<const double> data, std::span<const std::string> strings, std::span<const MeshRef> meshes,
            RenderAPI& api);
// The same for calls that name no mesh (a scriptal's stream: only C++ draws meshes).
inline void replay(std::span<const double> data, std::span<const std::string> strings, RenderAPI& api) {
  replay(data, strings, {}, api);
}
inline void replay(const CommandList& list, RenderAPI& api) { replay(list.data, list.strings, list.meshes, api); }

// A RenderAPI that appends every call to a CommandList. Its transform and style (state(),
// currentFrame()) are worked out from the recorded calls only when asked for, so recording
// costs no matrix arithmetic.
class Recorder : public RenderAPI {
 public:
  explicit Recorder(CommandList& out) : out_(&out), synced_(out.data.size()) {}
  // Records into `out` from now on; the state carries over.
  void retarget(CommandList& out) {
    catchUp();
    out_ = &out;
    synced_ = out.data.size();
  }
  // The state after the calls recorded so far; changing it changes the state from here on.
  RenderState& state() {
    catchUp();
    return state_;
  }

  void line(Vector3 a, Vector3 b) override;
  void circle(Vector3 center, double radius) override;
  void point(Vector3 p) override;
  void image(uint32_t id) override;
  void polygon(std::span<const Vector3> points) override;
  void mesh(const MeshView& mesh) override;
  void light(int index, const Light& light) override;
  void material(MaterialFace face, const std::optional<Material>& material) override;
  void arc(double radius, double degrees) override;
  void bezier(Vector3 p0, Vector3 p1, Vector3 p2, Vector3 p3, double mint, double maxt) override;
  void multMatrix(const Frame& f) override;
  void translate(Vector3 v) override;
  void loadIdentity() override;
  void pushMatrix() override;
  void popMatrix() override;
  Frame currentFrame() const override {
    catchUp();
    return state_.ctm();
  }
  void color(ColorKind kind, Color c) override;
  void lineWidth(double width) override;
  void setParameter(int key, double value) override;
  void beginInstance(const std::string& id) override;
  void endInstance() override;
  void drawInstance(const std::string& id) override;
  void beginModule(ModuleId id) override;
  void endModule() override;

  bool appendCalls(std::span<const double> calls, std::span<const std::string> table,
                   std::span<const MeshRef> meshes) override;

 private:
  double* grow(size_t n) { return out_->data.extend(n); }
  void put(Op op) { out_->data.push_back(static_cast<double>(op)); }
  void put(Vector3 v) { out_->data.append({v.x, v.y, v.z}); }
  void putString(const std::string& s);

  void catchUp() const;  // applies the calls recorded since synced_ to state_

  CommandList* out_;
  mutable RenderState state_;
  mutable size_t synced_;  // state_ reflects out_->data up to here
};

}  // namespace deco
