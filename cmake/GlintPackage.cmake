# The Debian package: `cpack -G DEB` in a build tree (configured with
# -DCMAKE_INSTALL_PREFIX=/usr) makes glint_<version>_<arch>.deb from the
# install rules of cmake/GlintInstall.cmake.
set(CPACK_PACKAGE_NAME glint)
set(CPACK_PACKAGE_VENDOR glint)
set(CPACK_PACKAGE_CONTACT "glint developers <glint@invalid>" CACHE STRING "The Debian package's maintainer")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
    "Headless OpenGL 1.x, GLU and GLUT, a fixed-function renderer, colour and fractals")
set(CPACK_PACKAGE_DESCRIPTION
    "The glint command line (scenes, models, OpenGL programs run headless, fractals) and the static C++ libraries, \
headers, CMake package and pkg-config files (glint-gl.pc links unmodified OpenGL/GLUT programs).")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION graphics)
# The command line's shared libraries come from dpkg-shlibdeps; the static
# libraries need their dependencies' development packages to link against;
# GLUT reads the X11 bitmap and Hershey stroke fonts at run time.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(glint_debian_depends ${GLINT_DEBIAN_DEV_PACKAGES} pkg-config xfonts-base xfonts-75dpi hershey-fonts-data)
string(JOIN ", " CPACK_DEBIAN_PACKAGE_DEPENDS ${glint_debian_depends})
# Building against the package needs a compiler; the Python module (in
# /usr/lib/python3/dist-packages, for the interpreter it was built for) NumPy.
set(glint_debian_recommends gcc g++ cmake)
if(GLINT_BUILD_PYTHON)
  math(EXPR python_next_minor "${Python3_VERSION_MINOR} + 1")
  list(APPEND glint_debian_recommends
       "python3 (>= ${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}), python3 (<< ${Python3_VERSION_MAJOR}.${python_next_minor})"
       python3-numpy)
endif()
string(JOIN ", " CPACK_DEBIAN_PACKAGE_RECOMMENDS ${glint_debian_recommends})
include(CPack)
