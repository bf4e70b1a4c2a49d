include(GoogleTest)
# One test binary per layer; the files mirror the sources.
function(tooluse_test name)
  add_executable(${name} ${ARGN} ${PROJECT_SOURCE_DIR}/tests/temp_folder.cc)
  target_link_libraries(${name} PRIVATE GTest::gtest_main GTest::gmock)
  target_compile_definitions(${name} PRIVATE TOOLUSE_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
                                             TOOLUSE_BIN="$<TARGET_FILE:tooluse>"
                                             TOOLUSE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

tooluse_test(core_tests
  core/atomic_file_test.cc
  core/toml_reader_test.cc
  core/nearest_name_test.cc
  core/toml_canonical_test.cc
  core/subprocess_test.cc
  core/folder_lock_test.cc
  core/output_folder_test.cc
  core/realloc_buffer_test.cc
  core/huge_block_test.cc
)
target_link_libraries(core_tests PRIVATE core)

tooluse_test(sim_tests
  sim/profile_test.cc
  sim/dmp_test.cc
  sim/kinematics_test.cc
  sim/sensory_test.cc
  sim/scene_engine_test.cc
  sim/scene_test.cc
  sim/catch_bound_test.cc
  sim/analytic_engine_test.cc
  sim/environment_test.cc
  sim/box2d_engine_test.cc
  sim/box2d_scene_engine_test.cc
  sim/rest_outcome_test.cc
)
target_link_libraries(sim_tests PRIVATE sim)

tooluse_test(apps_tests
  apps/motor_csv_test.cc
  apps/execute_command_test.cc
  apps/run_command_test.cc
  apps/sweep_command_test.cc
  apps/fault_injection_test.cc
  apps/conditions_command_test.cc
  apps/main_test.cc
  apps/time_left_estimate_test.cc
  apps/run_command_test.cc
  apps/shell_words_test.cc
  apps/trial_sizing_test.cc
  apps/slurm_scripts_test.cc
  apps/slurm_sweep_test.cc
  apps/evaluate_command_test.cc
)
target_link_libraries(apps_tests PRIVATE cli)
add_dependencies(apps_tests tooluse)

# The learning and render layers register their test binaries in their own folders.
add_subdirectory(learning)
add_subdirectory(render)

# The report (Python): pytest on a tiny generated sweep, with Debian's interpreter;
# the property tests of its readers damage a real sweep of this build's binary.
add_test(NAME report_pytest
         COMMAND ${TOOLUSE_PYTHON} -m pytest -q -p no:cacheprovider
                 ${CMAKE_CURRENT_SOURCE_DIR}/apps/report)
set_tests_properties(report_pytest PROPERTIES
                     ENVIRONMENT "PYTHONPATH=${PROJECT_SOURCE_DIR}/apps/report;MPLBACKEND=Agg;TOOLUSE_BIN=$<TARGET_FILE:tooluse>")

# The repository stands alone: no reference to a path it does not hold, to a
# design document outside it or to an issue number (scripts/check-references),
# and the checker's own test, which injects each kind into small trees.
add_test(NAME check_references
         COMMAND ${TOOLUSE_PYTHON} ${PROJECT_SOURCE_DIR}/scripts/check-references
                 ${PROJECT_SOURCE_DIR})
add_test(NAME check_references_pytest
         COMMAND ${TOOLUSE_PYTHON} -m pytest -q -p no:cacheprovider
                 ${CMAKE_CURRENT_SOURCE_DIR}/scripts)

# A real single-node Slurm (root only: it installs slurm-wlm and munge and runs
# their daemons; exit 77 = skipped, with the reason in the output).
add_test(NAME slurm_sweep
         COMMAND ${TOOLUSE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/apps/slurm_sweep_test.py
                 $<TARGET_FILE:tooluse> ${PROJECT_SOURCE_DIR})
set_tests_properties(slurm_sweep PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 1200 RUN_SERIAL TRUE)

# The Debian package (cmake/packaging.cmake): cpack makes it in this build
# tree, then it is unpacked and run here, and installed by dpkg into a clean
# root and run there (the script says what that proves and what not; exit
# 77 = skipped, only when cpack or dpkg's tools are missing).
add_test(NAME deb_package
         COMMAND ${TOOLUSE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/packaging/deb_package_test.py
                 --cpack ${CMAKE_CPACK_COMMAND} --build ${PROJECT_BINARY_DIR}
                 --version ${PROJECT_VERSION}
                 --python-module $<IF:$<TARGET_EXISTS:_tooluse>,yes,no>)
set_tests_properties(deb_package PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900)

# pip install --no-build-isolation . into a new venv, and the package used
# from there: only with TOOLUSE_TEST_PIP=1 (pip compiles the whole library
# again, minutes); otherwise skipped (77).
add_test(NAME pip_install
         COMMAND ${TOOLUSE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/packaging/pip_install_test.py
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(pip_install PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 3600)
