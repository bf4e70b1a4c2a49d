# Run by cpack (CPACK_PROJECT_CONFIG_FILE of cmake/packaging.cmake) before
# it makes the package: the layout of the install rules is Debian's, and
# the binaries fit a package, only with these settings of the build.
if(NOT CPACK_TOOLUSE_PYTHON STREQUAL "/usr/bin/python3")
  message(FATAL_ERROR "tooluse package: the build's TOOLUSE_PYTHON is ${CPACK_TOOLUSE_PYTHON}: "
                      "the package's `tooluse report` and its extension need Debian's "
                      "/usr/bin/python3 (configure the build with it, the default)")
endif()
if(CPACK_TOOLUSE_PYTHON_INSTALL_DIR AND
   NOT CPACK_TOOLUSE_PYTHON_INSTALL_DIR STREQUAL "lib/python3/dist-packages")
  message(FATAL_ERROR "tooluse package: the build's TOOLUSE_PYTHON_INSTALL_DIR is "
                      "${CPACK_TOOLUSE_PYTHON_INSTALL_DIR}: in the package the module would "
                      "not be on /usr/bin/python3's path (lib/python3/dist-packages)")
endif()
# A sanitized build's binaries need the sanitizers' runtimes and run several
# times slower: not something to install.
if(CPACK_TOOLUSE_CXX_FLAGS MATCHES "-fsanitize")
  message(FATAL_ERROR "tooluse package: the build is sanitized (${CPACK_TOOLUSE_CXX_FLAGS}): "
                      "make the package from a Release build")
endif()
