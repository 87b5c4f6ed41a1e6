add_executable(deco main.cpp command_line.cpp fill_command.cpp scriptal_access.cpp run_manifest.cpp)
target_compile_definitions(deco PRIVATE DECO_VERSION="${PROJECT_VERSION}")
target_link_libraries(deco PRIVATE deco_host deco_studio deco_targets CLI11::CLI11)
deco_exports_sdk(deco)
# build/deco, as the README shows it.
set_target_properties(deco PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
