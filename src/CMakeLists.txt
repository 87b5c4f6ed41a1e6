# One static library per layer (docs/architecture.md): each links only the layers below it, so
# the linker refuses a wrong include (each tests/<layer> executable links only its layer).
add_library(deco_core STATIC core/frame.cpp core/prng.cpp core/atomic_file.cpp core/base64.cpp core/resident_memory.cpp
  core/regular_file.cpp core/file_policy.cpp core/bezier.cpp core/arc.cpp core/segment.cpp core/polygon.cpp
  core/watchdog.cpp core/constants.cpp core/install_prefix.cpp core/sha256.cpp core/huge_pages.cpp)
target_include_directories(deco_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
find_package(Threads REQUIRED)
target_link_libraries(deco_core PUBLIC Threads::Threads PRIVATE PkgConfig::GLIB)  # GLib: core/sha256.cpp

# Premultiplied RGBA images (PNG/TGA over Debian's stb, libstb-dev) and the blend modes.
add_library(deco_image STATIC image/image.cpp image/blend.cpp image/tint.cpp image/mip_pyramid.cpp
  image/affine2.cpp image/layer_compositor.cpp image/png_encoder.cpp image/band_pipeline.cpp)
find_package(ZLIB REQUIRED)
target_link_libraries(deco_image PUBLIC deco_core PRIVATE ZLIB::ZLIB)
# Debian's stb_image.h (compiled into image.cpp) calls memcpy(NULL, p, 0) on some truncated PNGs,
# which UBSan's nonnull-attribute check reports (fuzz.image_decode found it): harmless for a
# zero-length copy and not our code, so the sanitizer builds skip that one check there.
if(CMAKE_CXX_FLAGS MATCHES "sanitize=[^ ]*undefined")
  set_source_files_properties(image/image.cpp PROPERTIES COMPILE_OPTIONS -fno-sanitize=nonnull-attribute)
endif()

# SVG import: svg++ (header-only, Debian libsvgpp-dev) over libxml2; OBJ meshes as
# vertex-vertex structures (MeshLoader) with tinyobjloader, in double precision everywhere (its
# float and double builds share symbol names, so only one may be linked).
find_package(LibXml2 REQUIRED)
find_package(tinyobjloader CONFIG REQUIRED)
add_library(deco_geometry STATIC geometry/svg_import.cpp geometry/obj_mesh.cpp geometry/vv_mesh.cpp
  geometry/curve.cpp geometry/generalized_cylinder.cpp)
target_link_libraries(deco_geometry PUBLIC deco_core PRIVATE LibXml2::LibXml2 tinyobjloader::tinyobjloader_double)
# The tessellator's loops along a ring vectorize only when std::sqrt need not set errno (the
# results are the same: errno is never read there).
set_source_files_properties(geometry/generalized_cylinder.cpp PROPERTIES COMPILE_OPTIONS -fno-math-errno)

# The render interface: RenderAPI, RenderState, CommandList, Scene, bounds, View, the image
# library and the 2D path conversion every target shares (PathCanvas) — what the engine draws
# into and the targets read, with no output library.
add_library(deco_render STATIC
  render/render_state.cpp
  render/lighting.cpp
  render/command_data.cpp
  render/page_populator.cpp
  render/command_list.cpp
  render/stored_mesh.cpp
  render/image_library.cpp
  render/image_blending.cpp
  render/tinted_images.cpp
  render/scene.cpp
  render/display_list.cpp
  render/view.cpp
  render/bounds.cpp
  render/path_canvas.cpp
  render/in_place_instances.cpp
  render/camera.cpp
  render/scene3d.cpp
  render/shading.cpp)
target_link_libraries(deco_render PUBLIC deco_core deco_image)

# The render targets: SVG, Cairo (PNG, PDF), OBJ, glTF and the pattern canvas; only the hosts
# above the engine (src/studio, apps/deco) link them.
add_library(deco_targets STATIC
  render/svg_target.cpp
  render/cairo_paths.cpp
  render/cairo_target.cpp
  render/obj_target.cpp
  render/gltf_target.cpp
  render/export.cpp
  render/pattern_canvas.cpp
  render/pattern_bands.cpp
  render/projected_target.cpp
  render/gl_target.cpp
  render/gl_functions.cpp
  render/cairo_functions.cpp
  render/shared_library.cpp)
# The shaded PNG of 3D scenes: OpenGL ES 3 through EGL (render/gl_target.h), whose libraries are
# opened when first needed, not linked (render/gl_functions.h), and Cairo likewise
# (render/cairo_functions.h): their headers only.
pkg_check_modules(EGL REQUIRED egl)
pkg_check_modules(GLES REQUIRED glesv2)
target_include_directories(deco_targets PRIVATE ${EGL_INCLUDE_DIRS} ${GLES_INCLUDE_DIRS} ${CAIRO_INCLUDE_DIRS})
target_link_libraries(deco_targets PUBLIC deco_render PRIVATE TinyGLTF::TinyGLTF ${CMAKE_DL_LIBS})

# The environment SDK: include/deco/environment.h, the public header (installed with the
# headers it includes), and its out-of-line helpers; below the engine, which owns environments
# through it, and below the environments that implement it.
add_library(deco_sdk STATIC env/environment.cpp)
target_include_directories(deco_sdk PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(deco_sdk PUBLIC deco_render)
# Where an environmental library built in this tree finds the SDK headers.
set(DECO_SDK_INCLUDE_DIRS ${PROJECT_SOURCE_DIR}/include ${CMAKE_CURRENT_SOURCE_DIR} PARENT_SCOPE)

# An executable that loads environments exports the SDK's symbols to them: Frame, RenderState,
# the SDK helpers — every object of these libraries, used by the executable or not.
function(deco_exports_sdk target)
  set_target_properties(${target} PROPERTIES ENABLE_EXPORTS ON)
  target_link_libraries(${target} PRIVATE -Wl,--whole-archive deco_core deco_render deco_sdk
                        -Wl,--no-whole-archive)
endfunction()

add_library(deco_engine STATIC engine/module.cpp engine/engine.cpp engine/saved_calls.cpp engine/frame_calls.cpp
  engine/symmetry_render.cpp engine/detached_modules.cpp engine/symmetry.cpp engine/menu.cpp)
# The engine owns the environments through the SDK interface (include/deco/environment.h).
target_link_libraries(deco_engine PUBLIC deco_render deco_sdk)

# The environments: the loader of libdeco-env-<Name>.so, the built-ins table and the built-in
# environments with their geometry; beside the engine (both use the SDK), below the script layer.
add_library(deco_env STATIC env/collision_shape.cpp env/flatten.cpp env/collision_index.cpp
  env/geometry_outline.cpp env/geometry_file.cpp env/collision_environment.cpp env/environment_loader.cpp
  env/builtin_environments.cpp env/biggest_circle.cpp env/biggest_circle_environment.cpp env/brush_environment.cpp
  env/bezier_fit.cpp env/stroke_environment.cpp env/point_grid_environment.cpp)
target_link_libraries(deco_env PUBLIC deco_sdk deco_geometry ${CMAKE_DL_LIBS})

# The native models (include/deco/model.h, Photoshop CC's ModelAPI): the built-ins table, the
# loader of libdeco-model-<Name>.so (under the environment loader's folder and trust rules) and
# the built-in models; below the script layer, which binds them as ModelAPI.
add_library(deco_models STATIC models/builtin_models.cpp models/model_loader.cpp models/leaf_shapes.cpp
  models/tree_model.cpp models/flame_model.cpp)
target_link_libraries(deco_models PUBLIC deco_sdk deco_env)

add_library(deco_script STATIC
  script/js_handles.cpp
  script/natives.cpp
  script/geometry_natives.cpp
  script/mesh_natives.cpp
  script/exposed_geometry.cpp
  script/mesh_loader.cpp
  script/runtime.cpp
  script/javascript_core_options.cpp
  script/prelude_functions.cpp
  script/command_buffer.cpp
  script/script_batcher.cpp
  script/script_hooks.cpp
  script/error_description.cpp
  script/runtime_index.cpp
  script/script_module.cpp
  script/environment_host.cpp
  script/environment_natives.cpp
  script/script_menus.cpp
  script/image_natives.cpp
  script/pattern_fill.cpp
  script/model_natives.cpp
  script/rewrite_cache.cpp)
target_link_libraries(deco_script PUBLIC deco_engine deco_env deco_models deco_geometry PkgConfig::JSC nlohmann_json::nlohmann_json)
# The prelude in boot order (see ScriptRuntime::boot; acorn.js, rewrite.js, topology.js and
# symmetry.js are evaluated on first use, ScriptRuntime::loadPiece), and Debian's acorn.
deco_embed_files(deco_script
  ${DECO_ACORN_JS}
  ${CMAKE_CURRENT_SOURCE_DIR}/script/js/rewrite.js
  ${CMAKE_CURRENT_SOURCE_DIR}/script/js/lazy.js
  ${CMAKE_CURRENT_SOURCE_DIR}/script/js/operators.js
  ${CMAKE_CURRENT_SOURCE_DIR}/script/js/vector.js
  ${CMAKE_CURRENT_SOURCE_DIR}/script/js/frame.js
  ${CMAKE_CURRENT_SOURCE_DIR}/script/js/random.js
  ${CMAKE_CURRENT_SOURCE_DIR}/script/js/errors.js
  ${CMAKE_CURRENT_SOURCE_DIR}/script/js/render_api.js
  ${CMAKE_CURRENT_SOURCE_DIR}/script/js/generalized_cylinder.js
  ${CMAKE_CURRENT_SOURCE_DIR}/script/js/engine.js
  ${CMAKE_CURRENT_SOURCE_DIR}/script/js/topology.js
  ${CMAKE_CURRENT_SOURCE_DIR}/script/js/geometry.js
  ${CMAKE_CURRENT_SOURCE_DIR}/script/js/environment.js
  ${CMAKE_CURRENT_SOURCE_DIR}/script/js/user_objects.js
  ${CMAKE_CURRENT_SOURCE_DIR}/script/js/mesh_loader.js
  ${CMAKE_CURRENT_SOURCE_DIR}/script/js/symmetry.js
  ${CMAKE_CURRENT_SOURCE_DIR}/script/js/menu.js
  ${CMAKE_CURRENT_SOURCE_DIR}/script/js/image.js
  ${CMAKE_CURRENT_SOURCE_DIR}/script/js/pattern_fill.js
  ${CMAKE_CURRENT_SOURCE_DIR}/script/js/model_api.js
  ${CMAKE_CURRENT_SOURCE_DIR}/script/js/host.js)

# The plug-in layer (paper Sections 4.3, 8, 10): a Session — one model being edited, with its
# input, undo journal and events file — shared by `deco run --events` and the studio.
add_library(deco_host STATIC host/session.cpp host/undo_journal.cpp host/handle_picker.cpp host/shape_picker.cpp
  host/event_file.cpp host/json_input.cpp host/presets.cpp host/model_runner.cpp host/pattern_fill_run.cpp
  host/animation.cpp)
target_link_libraries(deco_host PUBLIC deco_script nlohmann_json::nlohmann_json)

# The studio server (deco studio), above the host layer.
add_subdirectory(studio)
