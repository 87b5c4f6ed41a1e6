# An example model library, libdeco-model-Sun.so (sun.cpp), for ModelAPI.chooseModel("Sun"). It
# needs only the SDK headers: from the deco source tree (the main build adds this folder), or from
# an installed deco, configured on its own:
#   cmake -S examples/models -B /tmp/sun -DDECO_INCLUDE_DIR=<prefix>/include
#   cmake --build /tmp/sun
# Like an environmental library (examples/environments), it is loaded only from a folder the user
# chose or the install folder, and its undefined symbols are the deco executable's.
cmake_minimum_required(VERSION 3.25)
project(DecoExampleModels LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

if(NOT TARGET deco_models)
  set(DECO_INCLUDE_DIR "" CACHE PATH "The include folder of an installed deco (holds deco/model.h)")
  if(NOT EXISTS "${DECO_INCLUDE_DIR}/deco/model.h")
    message(FATAL_ERROR "set DECO_INCLUDE_DIR to the include folder of an installed deco")
  endif()
endif()

add_library(deco-model-Sun MODULE sun.cpp)
set_target_properties(deco-model-Sun PROPERTIES PREFIX "lib" SUFFIX ".so" CXX_VISIBILITY_PRESET hidden)
if(TARGET deco_models)
  target_include_directories(deco-model-Sun PRIVATE ${DECO_SDK_INCLUDE_DIRS})
  set_target_properties(deco-model-Sun PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/models)
else()
  target_include_directories(deco-model-Sun PRIVATE ${DECO_INCLUDE_DIR} ${DECO_INCLUDE_DIR}/deco)
  install(TARGETS deco-model-Sun LIBRARY DESTINATION lib/opendeco/environments)
endif()
