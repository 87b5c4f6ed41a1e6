# bench/studio: the studio server's latency and bytes per frame (bench/studio/README.md).
add_executable(studio_bench studio/studio_bench.cpp)
target_link_libraries(studio_bench PRIVATE deco_studio)
target_include_directories(studio_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/studio)
# Sessions run as `deco studio-session` processes (src/studio/session_process.h).
target_compile_definitions(studio_bench PRIVATE DECO_BINARY="$<TARGET_FILE:deco>")
add_dependencies(studio_bench deco)
deco_exports_sdk(studio_bench)

# bench/gencylinder: RenderAPI.genCylinder against a plain C++ sweep (bench/gencylinder/README.md).
add_executable(gencylinder_bench gencylinder/gencylinder_bench.cpp)
target_link_libraries(gencylinder_bench PRIVATE deco_script)

# bench/gltf: the glTF export of 1M triangles against the OBJ export (bench/gltf/README.md).
add_executable(gltf_bench gltf/gltf_bench.cpp)
target_link_libraries(gltf_bench PRIVATE deco_targets)
