# An example environmental library, libdeco-env-Density.so (density.cpp). It needs only the SDK
# headers: from the deco source tree (the main build adds this folder), or from an installed
# deco, configured on its own:
#   cmake -S examples/environments -B /tmp/density -DDECO_INCLUDE_DIR=<prefix>/include
#   cmake --build /tmp/density
# The library's undefined symbols (Frame, RenderState, the SDK's helpers) are those of the deco
# executable that loads it, which exports them.
cmake_minimum_required(VERSION 3.25)
project(DecoExampleEnvironments LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

if(NOT TARGET deco_env)
  set(DECO_INCLUDE_DIR "" CACHE PATH "The include folder of an installed deco (holds deco/environment.h)")
  if(NOT EXISTS "${DECO_INCLUDE_DIR}/deco/environment.h")
    message(FATAL_ERROR "set DECO_INCLUDE_DIR to the include folder of an installed deco")
  endif()
endif()

add_library(deco-env-Density MODULE density.cpp)
set_target_properties(deco-env-Density PROPERTIES PREFIX "lib" SUFFIX ".so" CXX_VISIBILITY_PRESET hidden)
if(TARGET deco_env)
  # In the deco tree: the headers from the source folders, nothing linked.
  target_include_directories(deco-env-Density PRIVATE ${DECO_SDK_INCLUDE_DIRS})
  set_target_properties(deco-env-Density PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/environments)
else()
  target_include_directories(deco-env-Density PRIVATE ${DECO_INCLUDE_DIR} ${DECO_INCLUDE_DIR}/deco)
  install(TARGETS deco-env-Density LIBRARY DESTINATION lib/opendeco/environments)
endif()
