# deco-core is the program; build/deco (launcher.cpp) starts it with glibc's malloc on 2 MiB
# pages, as the README shows it, and JavaScriptCore's heap is on them too (javascript_heap_pages.cpp:
# the program's mmap). Both lie in the build folder, and are installed side by side.
add_executable(deco_program main.cpp command_line.cpp fill_command.cpp scriptal_access.cpp run_manifest.cpp
  javascript_heap_pages.cpp)
target_compile_definitions(deco_program PRIVATE DECO_VERSION="${PROJECT_VERSION}")
target_link_libraries(deco_program PRIVATE deco_host deco_studio deco_targets CLI11::CLI11)
deco_exports_sdk(deco_program)
set_target_properties(deco_program PROPERTIES OUTPUT_NAME deco-core RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

add_executable(deco launcher.cpp)
add_dependencies(deco deco_program)
# Linked statically (and not as a PIE, which would relocate itself): every run execs twice, and a
# dynamic launcher's own loader and libc (28 more page faults) cost ~0.5-1 ms more than this one
# (bench/README.md "Start-up, fourth round").
set_target_properties(deco PROPERTIES POSITION_INDEPENDENT_CODE OFF)
target_link_options(deco PRIVATE -static -no-pie)
set_target_properties(deco PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
