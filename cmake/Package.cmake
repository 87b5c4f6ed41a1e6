# The Debian package: `cpack -G DEB` in the build folder (after building) writes
# opendeco_<version>_<arch>.deb of what `cmake --install` installs, under /usr.
# Its dependencies are the shared libraries deco and the environment libraries link, computed by
# dpkg-shlibdeps (libjavascriptcoregtk-4.1-0, libxml2, …), plus what is loaded at run
# time without being linked: Mesa's EGL and OpenGL drivers (shaded PNG of 3D scenes, llvmpipe
# without a GPU), and python3 for the Inkscape extension's script; Inkscape and what its inkex
# needs are suggestions.
set(CPACK_PACKAGE_NAME opendeco)
set(CPACK_PACKAGE_VENDOR "OpenDeco")
# The maintainer: Lintian wants a real address (bogus-mail-host until one is given).
set(DECO_PACKAGE_MAINTAINER "OpenDeco developers <opendeco@localhost>" CACHE STRING "The .deb's Maintainer field")
set(CPACK_PACKAGE_CONTACT "${DECO_PACKAGE_MAINTAINER}")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "interactive procedural modeling with scriptals (the Deco framework)")
# Lines of at most 80 characters (Lintian: extended-description-line-too-long).
string(JOIN "\n" CPACK_PACKAGE_DESCRIPTION
       "OpenDeco runs Deco scriptals, the JavaScript procedural models of the Deco"
       "tools of Adobe Flash and Photoshop, and writes SVG, PNG, PDF, OBJ or glTF."
       "With the deco command line, the Deco Studio web page, a library of scriptals"
       "and an Inkscape extension.")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION graphics)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# libegl1 and libgles2: deco opens them for a shaded PNG (src/render/gl_functions.h), and
# libcairo2 for a PNG, PDF or pattern fill (src/render/cairo_functions.h), so dpkg-shlibdeps
# does not see them.
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libcairo2, libegl1, libgles2, libegl-mesa0, libgl1-mesa-dri, python3")
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "ffmpeg")  # animation output (.webm, .mp4, .gif): src/host/animation.h
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "inkscape (>= 1.2), python3-lxml, python3-cssselect, python3-numpy")
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)
set(CPACK_GENERATOR DEB)
include(CPack)
