# One static library per layer (DESIGN.md): each may use only the layers above it.
add_library(deco_core STATIC core/frame.cpp core/prng.cpp core/atomic_file.cpp)
target_include_directories(deco_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

add_library(deco_render STATIC
  render/render_state.cpp
  render/command_list.cpp
  render/scene.cpp
  render/view.cpp
  render/bounds.cpp
  render/path_canvas.cpp
  render/svg_target.cpp
  render/cairo_target.cpp)
target_link_libraries(deco_render PUBLIC deco_core PkgConfig::CAIRO)

add_library(deco_env STATIC env/collision_shape.cpp env/flatten.cpp env/collision_index.cpp)
target_link_libraries(deco_env PUBLIC deco_render)

add_library(deco_engine STATIC engine/constants.cpp engine/module.cpp engine/engine.cpp
  engine/topology.cpp engine/symmetry.cpp)
target_link_libraries(deco_engine PUBLIC deco_render)

add_library(deco_script STATIC
  script/js_handles.cpp
  script/natives.cpp
  script/runtime.cpp
  script/script_module.cpp)
target_link_libraries(deco_script PUBLIC deco_engine PkgConfig::JSC nlohmann_json::nlohmann_json)
# The prelude, in boot order (see ScriptRuntime::boot), and Debian's acorn.
deco_embed_files(deco_script
  ${DECO_ACORN_JS}
  ${CMAKE_CURRENT_SOURCE_DIR}/script/js/rewrite.js
  ${CMAKE_CURRENT_SOURCE_DIR}/script/js/operators.js
  ${CMAKE_CURRENT_SOURCE_DIR}/script/js/vector.js
  ${CMAKE_CURRENT_SOURCE_DIR}/script/js/frame.js
  ${CMAKE_CURRENT_SOURCE_DIR}/script/js/random.js
  ${CMAKE_CURRENT_SOURCE_DIR}/script/js/errors.js
  ${CMAKE_CURRENT_SOURCE_DIR}/script/js/render_api.js
  ${CMAKE_CURRENT_SOURCE_DIR}/script/js/engine.js
  ${CMAKE_CURRENT_SOURCE_DIR}/script/js/topology.js
  ${CMAKE_CURRENT_SOURCE_DIR}/script/js/symmetry.js)
