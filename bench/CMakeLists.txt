# bench/studio: the studio server's latency and bytes per frame (bench/studio/README.md).
add_executable(studio_bench studio/studio_bench.cpp)
target_link_libraries(studio_bench PRIVATE deco_studio)
target_include_directories(studio_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/studio)
deco_exports_sdk(studio_bench)
