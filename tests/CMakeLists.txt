# The test suite: one GoogleTest binary per layer, tests/<layer>/*_test.cpp linking only that
# layer's library and the ones below it (docs/architecture.md), so a test — or a header it
# includes — that reaches above its layer fails to build; plus node's test runner for the pure-JS
# parts (the operator rewrite and the prelude), and scriptal golden tests.
find_package(GTest REQUIRED)
include(GoogleTest)

# Environmental libraries the loader and binding tests load (tests/fixtures/environments).
set(DECO_FIXTURE_ENVIRONMENTS Echo WrongAbi NoEntry Throws WrongName Planted)
foreach(fixture IN LISTS DECO_FIXTURE_ENVIRONMENTS)
  add_library(deco-env-${fixture} MODULE fixtures/environments/fixture_environment.cpp)
  target_compile_definitions(deco-env-${fixture} PRIVATE DECO_FIXTURE_${fixture})
  target_include_directories(deco-env-${fixture} PRIVATE ${DECO_SDK_INCLUDE_DIRS})
  set_target_properties(deco-env-${fixture} PROPERTIES PREFIX "lib" SUFFIX ".so" CXX_VISIBILITY_PRESET hidden
                        LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/environments)
endforeach()

# deco_layer_tests(FOLDER [EXPORTS_SDK] LIBRARY…): build/tests/deco_FOLDER_tests from every
# tests/FOLDER/*_test.cpp (CONFIGURE_DEPENDS: a new file re-runs the glob), linking only LIBRARY…
# (and what they link); EXPORTS_SDK: it loads environments, so it exports the SDK to them
# (deco_exports_sdk). Every binary gets the same definitions; the golden and command-line tests
# run the deco binary, the loader and binding tests load the fixture libraries.
function(deco_layer_tests folder)
  cmake_parse_arguments(PARSE_ARGV 1 arg "EXPORTS_SDK" "" "")
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*_test.cpp)
  set(target deco_${folder}_tests)
  add_executable(${target} ${sources})
  if(arg_EXPORTS_SDK)
    deco_exports_sdk(${target})  # first: see deco_exports_sdk
  endif()
  target_link_libraries(${target} PRIVATE ${arg_UNPARSED_ARGUMENTS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${target} PRIVATE
    DECO_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    DECO_BINARY="$<TARGET_FILE:deco>"
    DECO_EXAMPLE_ENV_DIR="$<TARGET_FILE_DIR:deco-env-Density>"
    DECO_EXAMPLE_MODEL_DIR="$<TARGET_FILE_DIR:deco-model-Sun>"
    DECO_FIXTURE_ENV_DIR="${CMAKE_CURRENT_BINARY_DIR}/environments")
  add_dependencies(${target} deco deco-env-Density deco-model-Sun)
  foreach(fixture IN LISTS DECO_FIXTURE_ENVIRONMENTS)
    add_dependencies(${target} deco-env-${fixture})
  endforeach()
  gtest_discover_tests(${target} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60)
endfunction()

# The C++ Topology (Section 5.1): the reference model the JS one (topology.js) is tested against
# (script/topology_diff_test) and measured against (bench/topology); its own tests in reference/.
add_library(deco_reference_topology STATIC reference/topology.cpp)
target_include_directories(deco_reference_topology PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(deco_reference_topology PUBLIC deco_engine)

# The layers, bottom up (src/CMakeLists.txt); the render layer is its interface and its targets.
deco_layer_tests(core deco_core)
deco_layer_tests(image deco_image)
deco_layer_tests(geometry deco_geometry)
deco_layer_tests(render deco_targets PkgConfig::CAIRO)  # the Cairo target tests read its output back
deco_layer_tests(engine deco_engine)
deco_layer_tests(env EXPORTS_SDK deco_env)
deco_layer_tests(models EXPORTS_SDK deco_models)
deco_layer_tests(reference deco_reference_topology)
deco_layer_tests(script EXPORTS_SDK deco_script deco_targets deco_reference_topology)
deco_layer_tests(host EXPORTS_SDK deco_host deco_targets)
deco_layer_tests(studio EXPORTS_SDK deco_studio)
# The whole program from outside: the command line, hostile input, the scriptals' goldens.
set(DECO_WHOLE_PROGRAM_TESTS cli hostile scriptals)
foreach(folder IN LISTS DECO_WHOLE_PROGRAM_TESTS)
  deco_layer_tests(${folder} EXPORTS_SDK deco_studio deco_host deco_script deco_env deco_targets)
endforeach()
# A test file anywhere else would silently never run.
file(GLOB_RECURSE DECO_TEST_SOURCES CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} *_test.cpp)
foreach(file IN LISTS DECO_TEST_SOURCES)
  get_filename_component(folder ${file} DIRECTORY)
  if(NOT TARGET deco_${folder}_tests)
    message(FATAL_ERROR "tests/${file}: not in a folder that has a test binary (tests/CMakeLists.txt)")
  endif()
endforeach()

# The SDK from outside the tree: install, build examples/environments against the installed
# headers, load it from the install folder (scripts/check-sdk-install; about 8 s).
add_test(NAME sdk.install COMMAND ${PROJECT_SOURCE_DIR}/scripts/check-sdk-install ${CMAKE_BINARY_DIR}
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

# The install from outside: `cmake --install` into a temporary prefix, the installed deco run on
# the installed library, environments and studio (scripts/check-install; about 5 s), and the
# Debian package's contents (scripts/check-deb: cpack -G DEB, about 30 s alone, 100 s in a loaded suite).
add_test(NAME install.prefix COMMAND ${PROJECT_SOURCE_DIR}/scripts/check-install ${CMAKE_BINARY_DIR}
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
add_test(NAME install.deb COMMAND ${PROJECT_SOURCE_DIR}/scripts/check-deb ${CMAKE_BINARY_DIR}
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(install.deb PROPERTIES TIMEOUT 300 RESOURCE_LOCK cpack)
# The Inkscape extension (apps/inkscape) run by Inkscape 1.2's inkex, installed; Debian's python3
# (/usr/bin), whose lxml inkex needs, whatever python3 comes first on PATH. Skipped (77) without
# Inkscape.
add_test(NAME inkscape.extension
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/inkscape/extension_test.py ${CMAKE_BINARY_DIR}
                 ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/test-artifacts/inkscape
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(inkscape.extension PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 180)

find_program(NODE node REQUIRED)
foreach(dir rewrite script)
  add_test(NAME node.${dir} COMMAND ${NODE} --test ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endforeach()
# deco.d.ts, the scriptal API's TypeScript declarations, type-checked with code that uses them
# (typescript from npm: package.json).
add_test(NAME dts.compile
         COMMAND ${NODE} ${PROJECT_SOURCE_DIR}/node_modules/typescript/bin/tsc --noEmit --strict --lib es2020
                 ${PROJECT_SOURCE_DIR}/deco.d.ts ${CMAKE_CURRENT_SOURCE_DIR}/dts/api-usage.ts
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
# The glTF target's outputs checked by the Khronos glTF Validator (gltf-validator from npm:
# package.json): zero errors for every 3D scriptal, as .gltf and .glb.
add_test(NAME gltf.validate
         COMMAND ${NODE} ${CMAKE_CURRENT_SOURCE_DIR}/render/gltf-validate.mjs $<TARGET_FILE:deco> ${CMAKE_BINARY_DIR}/test-artifacts
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
# The README's gallery (scripts/gallery): every picture renders (into test-artifacts/gallery; the
# shaded ones' bytes depend on the Mesa version, so they are not compared).
add_test(NAME gallery.renders
         COMMAND ${PROJECT_SOURCE_DIR}/scripts/gallery $<TARGET_FILE:deco> ${CMAKE_BINARY_DIR}/test-artifacts/gallery
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(gallery.renders PROPERTIES TIMEOUT 600)
# Deco Studio's page: its pure modules (apps/studio/web) under node.
add_test(NAME node.studio COMMAND ${NODE} --test ${CMAKE_CURRENT_SOURCE_DIR}/studio/unit/
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
# Deco Studio in a real browser: tests/studio/e2e/*.e2e.mjs drive Debian's chromium (headless,
# through playwright-core from npm: package.json) against `deco studio --port 0`; screenshots go
# to build/test-artifacts/studio/. Skipped (exit 77) only when chromium is absent.
foreach(name brush error export fill firstrun handles history image menu page pan patternfill reconnect timeline tree view3d)
  add_test(NAME studio.e2e.${name}
           COMMAND ${NODE} ${CMAKE_CURRENT_SOURCE_DIR}/studio/e2e/${name}.e2e.mjs $<TARGET_FILE:deco> ${CMAKE_BINARY_DIR}/test-artifacts
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(studio.e2e.${name} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 180 RESOURCE_LOCK chromium)
endforeach()
# Two sessions drawn by WebGL on the CPU (SwiftShader): slower than the others on a loaded machine.
set_tests_properties(studio.e2e.view3d PROPERTIES TIMEOUT 420)

# The libFuzzer targets (fuzz/), each for 12 s with its seed corpus (scripts/fuzz), from
# build-fuzz/ (the fuzz preset, which scripts/setup builds); skipped (77) when it is not built.
include(${PROJECT_SOURCE_DIR}/fuzz/targets.cmake)
foreach(name IN LISTS DECO_FUZZ_TARGETS)
  add_test(NAME fuzz.${name} COMMAND ${PROJECT_SOURCE_DIR}/scripts/fuzz --if-built ${name} 12
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(fuzz.${name} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120)
endforeach()
