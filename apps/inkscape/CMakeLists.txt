# The Inkscape extension (README, "Inkscape"): opendeco.py and one .inx menu entry per scriptal
# of the library, written at build time by make_inx.py from `deco menu --json` into
# build/inkscape/, and installed into <prefix>/share/inkscape/extensions/opendeco/ — where the
# Debian package's Inkscape (prefix /usr) finds it.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
file(GLOB_RECURSE DECO_LIBRARY_SCRIPTALS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scriptals/*.js)
set(DECO_INX_FOLDER ${PROJECT_BINARY_DIR}/inkscape)
add_custom_command(
  OUTPUT ${DECO_INX_FOLDER}/stamp
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/make_inx.py $<TARGET_FILE:deco> ${PROJECT_SOURCE_DIR}/scriptals
          ${DECO_INX_FOLDER}
  COMMAND ${CMAKE_COMMAND} -E touch ${DECO_INX_FOLDER}/stamp
  DEPENDS deco ${CMAKE_CURRENT_SOURCE_DIR}/make_inx.py ${DECO_LIBRARY_SCRIPTALS}
  COMMENT "Inkscape extension: a menu entry per scriptal (apps/inkscape/make_inx.py)")
add_custom_target(inkscape-extension ALL DEPENDS ${DECO_INX_FOLDER}/stamp)
install(DIRECTORY ${DECO_INX_FOLDER}/ DESTINATION share/inkscape/extensions/opendeco FILES_MATCHING PATTERN "*.inx")
install(PROGRAMS opendeco.py DESTINATION share/inkscape/extensions/opendeco)
