# The arcbench program (experiments/cli) and the benchmark executable.
find_package(CLI11 REQUIRED)

add_executable(arcbench
  cli/main.cpp
  cli/eval_command.cpp
  cli/length_command.cpp
  cli/invert_command.cpp
  cli/animate_command.cpp
)
target_link_libraries(arcbench PRIVATE arcbench::cpu CLI11::CLI11 arcbench_warnings)
install(TARGETS arcbench EXPORT arcbenchTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
