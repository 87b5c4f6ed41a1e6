cmake_minimum_required(VERSION 3.25)
project(OpenDeco VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(DECO_BUILD_TESTS "Build the test suite" ON)
option(DECO_BUILD_BENCH "Build the benchmarks" ON)
option(DECO_BUILD_FUZZ "Build only the libraries and the libFuzzer targets of fuzz/ (the fuzz preset)" OFF)

find_package(PkgConfig REQUIRED)
pkg_check_modules(JSC REQUIRED IMPORTED_TARGET javascriptcoregtk-4.1)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(TinyGLTF REQUIRED)  # Debian's libtinygltf-dev: glTF output

# Debian's acorn is evaluated inside JavaScriptCore for the operator rewrite; it is embedded
# into the binary at build time, never copied into the repository.
set(DECO_ACORN_JS "/usr/share/nodejs/acorn/dist/acorn.js" CACHE FILEPATH "acorn.js (Debian node-acorn)")
if(NOT EXISTS "${DECO_ACORN_JS}")
  message(FATAL_ERROR "acorn not found at ${DECO_ACORN_JS}: install Debian's node-acorn (scripts/setup)")
endif()

add_compile_options(-Wall -Wextra -Wpedantic)

include(cmake/EmbedFiles.cmake)

add_subdirectory(src)
if(DECO_BUILD_FUZZ)
  add_subdirectory(fuzz)
  return()
endif()
add_subdirectory(apps/deco)
add_subdirectory(examples/environments)

# Installed: the deco binary, and the environment SDK — include/deco/environment.h with the
# headers it includes, under <prefix>/include/deco/ (an environment adds -I<prefix>/include
# and -I<prefix>/include/deco; examples/environments/CMakeLists.txt shows how).
install(TARGETS deco RUNTIME DESTINATION bin)
install(FILES include/deco/environment.h DESTINATION include/deco)
install(FILES src/core/frame.h src/core/vector.h src/core/log_level.h src/core/module_id.h src/core/variant.h
        src/core/menu_item.h src/core/gui_event.h DESTINATION include/deco/core)
install(FILES src/render/render_api.h src/render/render_state.h src/render/state_tracking_api.h src/render/color.h src/render/lighting.h
        DESTINATION include/deco/render)

if(DECO_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(DECO_BUILD_BENCH)
  add_subdirectory(bench)
endif()
