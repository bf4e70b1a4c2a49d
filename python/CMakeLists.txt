# The `tooluse` Python package (docs/python.md): the pybind11 extension
# `_tooluse` over the same libraries as the CLI, and the pure-Python half
# (python/tooluse/: type hints, docstrings, the pandas tables). Built when
# Debian's pybind11-dev and python3-dev are found for ${TOOLUSE_PYTHON}
# (/usr/bin/python3: another python3 may come first on PATH, docs/architecture.md §3).
#
#   build tree:  PYTHONPATH=<build>/python /usr/bin/python3 -c "import tooluse"
#   installed:   cmake --install <build> --prefix P puts the package in
#                P/${TOOLUSE_PYTHON_INSTALL_DIR}/tooluse (Debian's layout for
#                /usr/bin/python3) and the assets in P/share/tooluse/assets.
option(TOOLUSE_BUILD_PYTHON "Build the tooluse Python module when pybind11 and Python are found" ON)
if(NOT TOOLUSE_BUILD_PYTHON)
  return()
endif()

set(Python3_EXECUTABLE ${TOOLUSE_PYTHON})
find_package(Python3 COMPONENTS Interpreter Development.Module)
if(Python3_FOUND)
  find_package(pybind11 2.10 CONFIG)
endif()
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(STATUS "tooluse Python module: not built (needs python3-dev and pybind11-dev for "
                 "${TOOLUSE_PYTHON}; scripts/install-deps installs them)")
  return()
endif()
message(STATUS "tooluse Python module: for ${Python3_EXECUTABLE} (${Python3_VERSION})")
# The extension is built for this Python's ABI only: the Debian package
# (cmake/packaging.cmake) depends on this minor version of python3.
set(TOOLUSE_PYTHON_MODULE_VERSION "${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}" PARENT_SCOPE)

set(TOOLUSE_PYTHON_INSTALL_DIR lib/python3/dist-packages CACHE STRING
    "Where `cmake --install` puts the tooluse package, relative to the prefix")

# The libraries go into a shared object: position-independent code. Without
# semantic interposition the compiler still inlines and calls directly
# inside them as it does for the executable, so the CLI keeps its speed
# (docs/benchmarks.md, "Python module").
set(tooluse_python_libraries core sim learning render cli)
set_target_properties(${tooluse_python_libraries} PROPERTIES POSITION_INDEPENDENT_CODE ON)
foreach(library IN LISTS tooluse_python_libraries)
  target_compile_options(${library} PRIVATE -fno-semantic-interposition)
endforeach()

set(package_dir ${CMAKE_CURRENT_BINARY_DIR}/tooluse)
# NO_EXTRAS: no link-time optimisation of the thin binding code (it only
# slowed the link and warned); the libraries are compiled as for the CLI.
pybind11_add_module(_tooluse NO_EXTRAS
  module.cc
  errors_binding.cc
  assets_binding.cc
  environment_binding.cc
  run_binding.cc
  agent_binding.cc
  learners_binding.cc
  python_plugins.cc
  python_terms.cc
  trajectory.cc
)
target_include_directories(_tooluse PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(_tooluse PRIVATE cli sim render learning core)
target_compile_definitions(_tooluse PRIVATE TOOLUSE_VERSION="${PROJECT_VERSION}")
# Only PyInit__tooluse is exported: the libraries' symbols stay inside the
# module, so no other extension in the process can interpose on them.
target_link_options(_tooluse PRIVATE -Wl,--exclude-libs,ALL)
set_target_properties(_tooluse PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${package_dir})

# The pure-Python half, copied beside the extension so <build>/python is an
# importable package folder.
set(python_files __init__.py environment.py trajectory.py goal_sets.py gym.py _spaces.py runs.py
                 agent.py conditions.py learners.py compare.py _checks.py _command.py
                 _tooluse.pyi py.typed)
set(copied)
foreach(file IN LISTS python_files)
  add_custom_command(OUTPUT ${package_dir}/${file}
                     COMMAND ${CMAKE_COMMAND} -E copy_if_different
                             ${CMAKE_CURRENT_SOURCE_DIR}/tooluse/${file} ${package_dir}/${file}
                     DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tooluse/${file}
                     COMMENT "tooluse package: ${file}")
  list(APPEND copied ${package_dir}/${file})
endforeach()
add_custom_target(tooluse_python_files ALL DEPENDS ${copied})
add_dependencies(_tooluse tooluse_python_files)

# Installed: the package, the assets it reads (profiles, style) and a note
# telling the package where they are relative to itself, so the prefix can
# move. The build tree has no such note and uses the source tree's assets.
set(assets_install_dir ${TOOLUSE_ASSETS_INSTALL_DIR})  # installed by apps/CMakeLists.txt
file(RELATIVE_PATH assets_from_package /prefix/${TOOLUSE_PYTHON_INSTALL_DIR}/tooluse
     /prefix/${assets_install_dir})
file(RELATIVE_PATH report_from_package /prefix/${TOOLUSE_PYTHON_INSTALL_DIR}/tooluse
     /prefix/${CMAKE_INSTALL_DATADIR}/tooluse/report)
file(RELATIVE_PATH command_from_package /prefix/${TOOLUSE_PYTHON_INSTALL_DIR}/tooluse
     /prefix/${CMAKE_INSTALL_BINDIR}/tooluse)
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/install/_installed.py
     "# Written by python/CMakeLists.txt for the installed package: the assets\n"
     "# folder, the report's (tooluse.compare) and the command (the console script\n"
     "# of a pip install, _command.py) relative to this package's folder.\n"
     "ASSETS_FROM_PACKAGE = \"${assets_from_package}\"\n"
     "REPORT_FROM_PACKAGE = \"${report_from_package}\"\n"
     "COMMAND_FROM_PACKAGE = \"${command_from_package}\"\n")
# The build tree's package reads the source tree's report.
file(WRITE ${package_dir}/_report_dir.py
     "# Written by python/CMakeLists.txt for the build tree's package: the report's\n"
     "# code (tooluse.compare).\n"
     "REPORT_DIR = \"${PROJECT_SOURCE_DIR}/apps/report\"\n")
install(TARGETS _tooluse LIBRARY DESTINATION ${TOOLUSE_PYTHON_INSTALL_DIR}/tooluse)
list(TRANSFORM python_files PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/tooluse/ OUTPUT_VARIABLE sources)
install(FILES ${sources} ${CMAKE_CURRENT_BINARY_DIR}/install/_installed.py
        DESTINATION ${TOOLUSE_PYTHON_INSTALL_DIR}/tooluse)

# pytest on the module and the notebook example (tests/python), with
# Debian's interpreter and the build tree's package first on the path.
if(TOOLUSE_BUILD_TESTS)
  add_test(NAME python_pytest
           COMMAND ${TOOLUSE_PYTHON} -m pytest -q -p no:cacheprovider
                   ${PROJECT_SOURCE_DIR}/tests/python)
  set_tests_properties(python_pytest PROPERTIES
    ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};MPLBACKEND=Agg;TOOLUSE_BIN=$<TARGET_FILE:tooluse>;TOOLUSE_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endif()
