# The `tooluse` command: thin mains over the libraries.
add_library(cli STATIC
  motor_csv.cc
  environment_options.cc
  execute_command.cc
)
target_include_directories(cli PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(cli PUBLIC sim core CLI11::CLI11)

add_executable(tooluse main.cc)
target_link_libraries(tooluse PRIVATE cli)
