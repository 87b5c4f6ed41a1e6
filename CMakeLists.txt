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
pkg_check_modules(GLIB REQUIRED IMPORTED_TARGET glib-2.0)  # a dependency of JavaScriptCore's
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
add_subdirectory(examples/models)

# Install (`cmake --install build [--prefix P]`, and the .deb below): GNU layout under the
# prefix, in fixed folders, since the installed deco finds its files relative to itself
# (src/core/install_prefix.h: <prefix>/bin/deco):
#   bin/deco
#   share/opendeco/scriptals/            the scriptal library (the studio's library, deco run's shared shapes)
#   lib/opendeco/environments/           environment and model libraries (libdeco-env-*.so, libdeco-model-*.so)
#   include/deco/                        the environment and model SDK
#   share/inkscape/extensions/opendeco/  the Inkscape extension (apps/inkscape)
#   share/doc/opendeco/                  README.md, docs/
# Folders are made rwxr-xr-x whatever the umask: the environment loader refuses libraries in a
# folder others could write (README, "What a scriptal may read and write").
set(CMAKE_INSTALL_DEFAULT_DIRECTORY_PERMISSIONS
    OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
set(DECO_INSTALL_ENVIRONMENTS lib/opendeco/environments)  # = kInstalledEnvironments (core/install_prefix.h)
install(TARGETS deco deco_program RUNTIME DESTINATION bin)  # deco starts deco-core beside it
install(DIRECTORY scriptals/ DESTINATION share/opendeco/scriptals)  # = kInstalledScriptals
install(FILES deco.d.ts DESTINATION share/opendeco)  # scriptals/jsconfig.json names ../deco.d.ts
install(TARGETS deco-env-Density deco-model-Sun LIBRARY DESTINATION ${DECO_INSTALL_ENVIRONMENTS})
# The SDK: include/deco/environment.h and model.h with the headers they include, under
# <prefix>/include/deco/ (a library adds -I<prefix>/include and -I<prefix>/include/deco;
# examples/environments/CMakeLists.txt shows how).
install(FILES include/deco/environment.h include/deco/model.h DESTINATION include/deco)
install(FILES src/core/frame.h src/core/vector.h src/core/log_level.h src/core/module_id.h src/core/variant.h
        src/core/menu_item.h src/core/gui_event.h src/core/shortest_number.h src/core/triangle_mesh.h
        DESTINATION include/deco/core)
install(FILES src/render/render_api.h src/render/color.h src/render/lighting.h src/render/render_state.h
        src/render/state_tracking_api.h src/render/stored_mesh.h
        DESTINATION include/deco/render)
install(FILES README.md DESTINATION share/doc/opendeco)
install(DIRECTORY docs/ DESTINATION share/doc/opendeco/docs)
add_subdirectory(apps/inkscape)
include(cmake/Package.cmake)

if(DECO_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(DECO_BUILD_BENCH)
  add_subdirectory(bench)
endif()
