# The Debian package: `cpack -G DEB` in the build folder (after building) writes
# opendeco_<version>_<arch>.deb of what `cmake --install` installs, under /usr.
# Its dependencies are the shared libraries deco and the environment libraries link, computed by
# dpkg-shlibdeps (libjavascriptcoregtk-4.1-0, libcairo2, libegl1, …), plus what is loaded at run
# time without being linked: Mesa's EGL and OpenGL drivers (shaded PNG of 3D scenes, llvmpipe
# without a GPU). The Inkscape extension's needs are suggestions.
set(CPACK_PACKAGE_NAME opendeco)
set(CPACK_PACKAGE_VENDOR "OpenDeco")
set(CPACK_PACKAGE_CONTACT "OpenDeco developers <opendeco@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "interactive procedural modeling with scriptals (the Deco framework)")
set(CPACK_PACKAGE_DESCRIPTION
    "OpenDeco runs Deco scriptals, the JavaScript procedural models of Adobe Flash's and\n"
    "Photoshop's Deco tools, and writes SVG, PNG, PDF, OBJ or glTF; with the deco command line,\n"
    "the Deco Studio web page, a library of scriptals and an Inkscape extension.")
string(JOIN " " CPACK_PACKAGE_DESCRIPTION ${CPACK_PACKAGE_DESCRIPTION})
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION graphics)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libegl-mesa0, libgl1-mesa-dri")
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "inkscape (>= 1.2), python3-lxml")
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)
set(CPACK_GENERATOR DEB)
include(CPack)
