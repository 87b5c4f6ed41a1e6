// Helpers for the tests that drive environments from C++: a Geometry argument recorded from
// RenderAPI calls, and the message of the EnvironmentError a call throws.
#pragma once

#include <functional>
#include <memory>
#include <string>

#include "deco/environment.h"
#include "render/command_list.h"

namespace deco::test {

// What `draw` draws, as the GeometryRef a scriptal's Geometry arrives as.
inline GeometryRef geometry(const std::function<void(RenderAPI&)>& draw) {
  auto list = std::make_shared<CommandList>();
  Recorder recorder(*list);
  draw(recorder);
  return {list};
}

// The message of the EnvironmentError `f` throws, "no error" if none.
inline std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const EnvironmentError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace deco::test
