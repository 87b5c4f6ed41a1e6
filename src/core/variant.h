// Variant: the values that cross between a scriptal, the engine, its environments and its hosts
// (paper Listing 7) — undefined/null, a number, a bool, a string, a vector, a frame, a module, a
// scriptal object, a geometry, or an array of these. The environment SDK
// (include/deco/environment.h) passes them to queries; menus (core/menu_item.h) hold them.
#pragma once

#include <concepts>
#include <cstdint>
#include <memory>
#include <string>
#include <variant>
#include <vector>

#include "core/frame.h"
#include "core/module_id.h"
#include "core/vector.h"

namespace deco {

struct CommandList;  // render/command_list.h

// A module of the engine, by id.
struct ModuleRef {
  ModuleId id = 0;
  bool operator==(const ModuleRef&) const = default;
};

// A scriptal object the environment may call back (delayedQuery's `object`); opaque here. The
// scriptal object stays alive while any copy of its ObjectRef does (`keep` is the host's token;
// environments just copy ObjectRefs around).
struct ObjectRef {
  uint64_t handle = 0;
  std::shared_ptr<const void> keep;
  bool operator==(const ObjectRef& o) const { return handle == o.handle; }
};

// A Geometry object's primitives, as recorded render calls; the render layer replays them into
// any RenderAPI (replay in render/command_list.h; an environment uses the SDK's renderGeometry).
struct GeometryRef {
  std::shared_ptr<const CommandList> calls;
  bool operator==(const GeometryRef& o) const { return calls == o.calls; }
};

// A vector of 2, 3 or 4 components (Vector2/3/4 in the scriptal).
struct VectorValue {
  Vector4 v;
  int size = 3;
  Vector3 xyz() const { return {v.x, v.y, v.z}; }
  bool operator==(const VectorValue&) const = default;
};

struct Variant;
using Args = std::vector<Variant>;

// Listing 7's Variant: undefined/null, a number (integers included), a string, a vector, a
// frame, a module, a scriptal object, a geometry, or an array of these.
struct Variant {
  using Value = std::variant<std::monostate, double, bool, std::string, VectorValue, Frame, ModuleRef, ObjectRef,
                             GeometryRef, Args>;
  Value value;

  Variant() = default;
  template <class T>
    requires std::constructible_from<Value, T&&>
  Variant(T&& v) : value(std::forward<T>(v)) {}
  Variant(int v) : value(static_cast<double>(v)) {}
  Variant(const char* v) : value(std::string(v)) {}

  bool isNull() const { return std::holds_alternative<std::monostate>(value); }
  template <class T>
  bool is() const { return std::holds_alternative<T>(value); }
  template <class T>
  const T* get() const { return std::get_if<T>(&value); }
  bool operator==(const Variant&) const = default;
};

}  // namespace deco
