# The `tooluse` command: thin mains over the libraries.
add_library(cli STATIC
  motor_csv.cc
  environment_options.cc
  rule_options.cc
  evaluation_options.cc
  evaluate_command.cc
  execute_command.cc
  run_command.cc
  render_values.cc
  render_command.cc
  shell_words.cc
  interrupt_notice.cc
  unknown_option.cc
  time_left_estimate.cc
  sweep_plan.cc
  trial_sizing.cc
  slurm_scripts.cc
  slurm_sweep.cc
  sweep_command.cc
  report_command.cc
  conditions_command.cc
)
target_include_directories(cli PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(cli PUBLIC sim core render learning CLI11::CLI11 nlohmann_json::nlohmann_json)
# The version is public: tests compare scripts and manifests that carry it.
target_compile_definitions(cli PUBLIC TOOLUSE_VERSION="${PROJECT_VERSION}")
target_compile_definitions(cli PRIVATE TOOLUSE_REPORT_DIR="${CMAKE_CURRENT_SOURCE_DIR}/report"
                                   TOOLUSE_PYTHON="${TOOLUSE_PYTHON}")

add_executable(tooluse main.cc)
target_link_libraries(tooluse PRIVATE cli)

install(TARGETS tooluse RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY report/tooluse_report DESTINATION ${CMAKE_INSTALL_DATADIR}/tooluse/report
        PATTERN __pycache__ EXCLUDE)
install(DIRECTORY ${TOOLUSE_ASSETS_DIR}/ DESTINATION ${TOOLUSE_ASSETS_INSTALL_DIR})

# The man page, tooluse(1): written at build time from the command's own
# --help texts (apps/man/make_man_page.py), so it lists exactly the options
# this build has; gzip-compressed, as Debian installs man pages.
set(man_page ${CMAKE_CURRENT_BINARY_DIR}/man/tooluse.1.gz)
add_custom_command(OUTPUT ${man_page}
                   COMMAND ${TOOLUSE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/man/make_man_page.py
                           $<TARGET_FILE:tooluse> ${CMAKE_CURRENT_SOURCE_DIR}/man/tooluse.1.in
                           ${man_page}
                   DEPENDS tooluse ${CMAKE_CURRENT_SOURCE_DIR}/man/make_man_page.py
                           ${CMAKE_CURRENT_SOURCE_DIR}/man/tooluse.1.in
                   COMMENT "man page: tooluse.1 from tooluse --help")
add_custom_target(tooluse_man_page ALL DEPENDS ${man_page})
install(FILES ${man_page} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
