# The Debian package of tooluse. In a (Release) build folder,
#
#   cpack -G DEB                 ->  tooluse_<version>_<arch>.deb
#   apt install ./tooluse_*.deb  ->  /usr/bin/tooluse, the Python module for
#                                    /usr/bin/python3, the assets, the report's
#                                    code and tooluse(1)
#
# The package holds what `cmake --install` installs (the tests and
# benchmarks have no install rules, so they are not in it), under /usr, the
# prefix the installed command and module find their assets from (relative
# to themselves: share/tooluse/ beside bin/ and lib/). tests/packaging/
# deb_package_test.py installs it into a clean root and runs it.

# What makes a build unfit for the package is checked when cpack runs
# (packaging_checks.cmake), not here: a build for pip (setup.py) configures
# other install folders and another interpreter, and makes no package.
set(CPACK_TOOLUSE_PYTHON "${TOOLUSE_PYTHON}")
set(CPACK_TOOLUSE_PYTHON_INSTALL_DIR "${TOOLUSE_PYTHON_INSTALL_DIR}")
set(CPACK_TOOLUSE_CXX_FLAGS "${CMAKE_CXX_FLAGS}")
set(CPACK_PROJECT_CONFIG_FILE ${CMAKE_CURRENT_LIST_DIR}/packaging_checks.cmake)

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME tooluse)
# The project's version (project() in CMakeLists.txt), which `tooluse
# --version` and tooluse.__version__ print.
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
# tooluse_0.1.0_amd64.deb: Debian's own naming, architecture from dpkg.
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(TOOLUSE_DEB_MAINTAINER "tooluse maintainers <maintainers@tooluse.invalid>" CACHE STRING
    "The Maintainer field of the .deb (Debian requires one: name <address>)")
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "${TOOLUSE_DEB_MAINTAINER}")
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
    "robot arm using tools, with curiosity-driven learners (Forestier & Oudeyer 2016)")
# The long description (CPack puts the summary before it, and an empty line
# becomes Debian's " .").
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION
    "A 2-D robotic arm that can grasp two sticks to push a sphere into boxes,
simulated in closed form or with Box2D; the curiosity-driven learners that
explore it (motor babbling, goal babbling, SAGG-RIAC, a hierarchy of
sensorimotor modules choosing what to practise by its learning progress);
the experiments and statistics of Forestier & Oudeyer (2016), and an
off-screen renderer writing PNG pictures.

This package holds the tooluse command (tooluse(1)), the Python module
`tooluse` for /usr/bin/python3, the profiles and conditions, and the
report's code.")

# Runtime dependencies. The libraries the binaries link (libc, libstdc++,
# Box2D, libpng, FreeType, L-BFGS-B, ...) are found by dpkg-shlibdeps, with
# the versions their symbols need. What it cannot see is declared here:
set(tooluse_depends
  # render/: libOSMesa.so.8 is opened with dlopen when the first picture is
  # drawn (render/gl_api.h), so no binary links it.
  libosmesa6
  # assets/render/style.toml's font, read by path when a picture is drawn.
  fonts-dejavu-core
  # The Python module imports numpy and pandas; tooluse.compare and
  # `tooluse report` run the report's code, which imports scipy and
  # matplotlib as well (on /usr/bin/python3).
  python3-numpy python3-pandas python3-scipy python3-matplotlib)
if(TARGET _tooluse)
  # The extension (_tooluse.cpython-3XY-...so) loads in that Python version
  # only: the bounds dh_python3 writes for Debian's own extensions.
  string(REPLACE "." ";" python_version "${TOOLUSE_PYTHON_MODULE_VERSION}")
  list(GET python_version 0 python_major)
  list(GET python_version 1 python_minor)
  math(EXPR python_next "${python_minor} + 1")
  list(APPEND tooluse_depends "python3 (>= ${python_major}.${python_minor}~)"
                              "python3 (<< ${python_major}.${python_next})")
else()
  list(APPEND tooluse_depends python3)  # the report's interpreter
endif()
list(JOIN tooluse_depends ", " CPACK_DEBIAN_PACKAGE_DEPENDS)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# `tooluse sweep --slurm --submit` calls sbatch; nothing else needs Slurm.
set(CPACK_DEBIAN_PACKAGE_SUGGESTS slurm-client)

# Stripped binaries, as Debian ships them (a tenth of the size).
set(CPACK_STRIP_FILES ON)
# postinst and prerm byte-compile the Python code and remove it again, as
# dh_python3 does for Debian's Python packages, so `apt remove` leaves
# nothing behind (cmake/debian/ says more).
set(CPACK_DEBIAN_PACKAGE_CONTROL_EXTRA ${CMAKE_CURRENT_LIST_DIR}/debian/postinst
                                       ${CMAKE_CURRENT_LIST_DIR}/debian/prerm)
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION TRUE)

include(CPack)
