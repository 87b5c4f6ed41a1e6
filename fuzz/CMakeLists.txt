# libFuzzer targets (the `fuzz` preset: clang, the libraries built with
# -fsanitize=fuzzer-no-link,address,undefined): one executable fuzz-NAME per NAME.cpp, each an
# LLVMFuzzerTestOneInput over one input format. scripts/fuzz NAME SECONDS runs one with a seed
# corpus from the repository's own files and corpus/NAME/ (hand-written seeds and the minimized
# inputs of past findings); ctest's fuzz.NAME entries of the normal build run each briefly.
include(targets.cmake)
set(deco_fuzz_libs_scriptal_load deco_script)
set(deco_fuzz_libs_svg_import deco_geometry)
set(deco_fuzz_libs_obj_import deco_geometry)
set(deco_fuzz_libs_image_decode deco_image)
set(deco_fuzz_libs_events_file deco_host)
set(deco_fuzz_libs_client_message deco_host)
foreach(name IN LISTS DECO_FUZZ_TARGETS)
  add_executable(fuzz-${name} ${name}.cpp)
  target_link_libraries(fuzz-${name} PRIVATE ${deco_fuzz_libs_${name}})
  target_link_options(fuzz-${name} PRIVATE -fsanitize=fuzzer)
endforeach()
# JavaScriptCore (Debian's, not built with -fsanitize) releases a std::shared_ptr while its VM is
# torn down (JSGlobalContextRelease → JSC::VM::~VM), through the copy of libstdc++'s inline
# _Sp_counted_base::_M_release_last_use_cold linked into the target; UBSan's vptr check, unable
# to see JavaScriptCore's type info, reports that object as having an invalid vptr (a report about
# JavaScriptCore, not our code; UBSan suppressions cannot name it). The target's own file, built
# without the vptr check, holds the copy that the linker keeps (the first one on its command line).
target_compile_options(fuzz-scriptal_load PRIVATE -fno-sanitize=vptr)
# The client messages alone, not the studio's server (Boost.Beast, the slowest files to build).
target_sources(fuzz-client_message PRIVATE ${PROJECT_SOURCE_DIR}/src/studio/client_message.cpp)
set_target_properties(deco_studio PROPERTIES EXCLUDE_FROM_ALL ON)
