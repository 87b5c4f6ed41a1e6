# The test suite: one GoogleTest binary for every tests/**/*_test.cpp, plus node's test runner
# for the pure-JS parts (the operator rewrite and the prelude), and scriptal golden tests.
find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB_RECURSE DECO_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(deco_tests ${DECO_TEST_SOURCES}
  reference/topology.cpp)  # the C++ Topology: the JS one's reference model (topology_diff_test)
target_include_directories(deco_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
deco_exports_sdk(deco_tests)  # the tests load examples/environments' library (first: see deco_exports_sdk)
target_link_libraries(deco_tests PRIVATE deco_host deco_script deco_env deco_image deco_studio GTest::gtest GTest::gtest_main)
add_dependencies(deco_tests deco deco-env-Density)  # the golden and command-line tests run the binary
target_compile_definitions(deco_tests PRIVATE
  DECO_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  DECO_BINARY="$<TARGET_FILE:deco>"
  DECO_EXAMPLE_ENV_DIR="$<TARGET_FILE_DIR:deco-env-Density>")
# Environmental libraries the loader and binding tests load (tests/fixtures/environments).
foreach(fixture Echo WrongAbi NoEntry Throws WrongName Planted)
  add_library(deco-env-${fixture} MODULE fixtures/environments/fixture_environment.cpp)
  target_compile_definitions(deco-env-${fixture} PRIVATE DECO_FIXTURE_${fixture})
  target_include_directories(deco-env-${fixture} PRIVATE ${DECO_SDK_INCLUDE_DIRS})
  set_target_properties(deco-env-${fixture} PROPERTIES PREFIX "lib" SUFFIX ".so" CXX_VISIBILITY_PRESET hidden
                        LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/environments)
  add_dependencies(deco_tests deco-env-${fixture})
endforeach()
target_compile_definitions(deco_tests PRIVATE DECO_FIXTURE_ENV_DIR="${CMAKE_CURRENT_BINARY_DIR}/environments")

gtest_discover_tests(deco_tests WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60)

# The SDK from outside the tree: install, build examples/environments against the installed
# headers, load it from the install folder (scripts/check-sdk-install; about 8 s).
add_test(NAME sdk.install COMMAND ${PROJECT_SOURCE_DIR}/scripts/check-sdk-install ${CMAKE_BINARY_DIR}
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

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
# Deco Studio's page: its pure modules (apps/studio/web) under node.
add_test(NAME node.studio COMMAND ${NODE} --test ${CMAKE_CURRENT_SOURCE_DIR}/studio/unit/
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
# Deco Studio in a real browser: tests/studio/e2e/*.e2e.mjs drive Debian's chromium (headless,
# through playwright-core from npm: package.json) against `deco studio --port 0`; screenshots go
# to build/test-artifacts/studio/. Skipped (exit 77) only when chromium is absent.
foreach(name brush error export fill handles image menu page patternfill reconnect)
  add_test(NAME studio.e2e.${name}
           COMMAND ${NODE} ${CMAKE_CURRENT_SOURCE_DIR}/studio/e2e/${name}.e2e.mjs $<TARGET_FILE:deco> ${CMAKE_BINARY_DIR}/test-artifacts
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(studio.e2e.${name} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 180 RESOURCE_LOCK chromium)
endforeach()

# The libFuzzer targets (fuzz/), each for 12 s with its seed corpus (scripts/fuzz), from
# build-fuzz/ (the fuzz preset, which scripts/setup builds); skipped (77) when it is not built.
include(${PROJECT_SOURCE_DIR}/fuzz/targets.cmake)
foreach(name IN LISTS DECO_FUZZ_TARGETS)
  add_test(NAME fuzz.${name} COMMAND ${PROJECT_SOURCE_DIR}/scripts/fuzz --if-built ${name} 12
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(fuzz.${name} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120)
endforeach()
