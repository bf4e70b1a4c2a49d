# The `tooluse` command: thin mains over the libraries.
add_library(cli STATIC
  motor_csv.cc
  environment_options.cc
  execute_command.cc
  run_command.cc
  render_command.cc
  sweep_plan.cc
  sweep_command.cc
  report_command.cc
)
target_include_directories(cli PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(cli PUBLIC sim core render learning CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_definitions(cli PRIVATE TOOLUSE_VERSION="${PROJECT_VERSION}"
                                       TOOLUSE_REPORT_DIR="${CMAKE_CURRENT_SOURCE_DIR}/report"
                                       TOOLUSE_PYTHON="${TOOLUSE_PYTHON}")

add_executable(tooluse main.cc)
target_link_libraries(tooluse PRIVATE cli)
