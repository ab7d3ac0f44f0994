# The arcbench program (experiments/cli) and the benchmark executable.
find_package(CLI11 REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

# The git revision recorded in every run's metadata.
execute_process(COMMAND git rev-parse --short HEAD WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
  OUTPUT_VARIABLE ARCBENCH_GIT_REVISION OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT ARCBENCH_GIT_REVISION)
  set(ARCBENCH_GIT_REVISION unknown)
endif()

add_executable(arcbench
  cli/main.cpp
  cli/run_command.cpp
  cli/devices_command.cpp
  experiment.cpp
  runner.cpp

  cli/eval_command.cpp
  cli/length_command.cpp
  cli/invert_command.cpp
  cli/animate_command.cpp
)
target_link_libraries(arcbench PRIVATE arcbench::cpu arcbench::gpu arcbench::reports CLI11::CLI11 tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json arcbench_warnings)
target_compile_definitions(arcbench PRIVATE ARCBENCH_GIT_REVISION="${ARCBENCH_GIT_REVISION}")
install(TARGETS arcbench EXPORT arcbenchTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

if(ARCBENCH_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(arcbench_benchmarks benchmarks.cpp)
  target_link_libraries(arcbench_benchmarks PRIVATE arcbench::cpu arcbench::gpu benchmark::benchmark arcbench_warnings)
  if(ARCBENCH_BUILD_TESTS)
    # A short smoke run, so that the benchmarks cannot rot.
    add_test(NAME benchmark_test.smoke_run
      COMMAND arcbench_benchmarks --benchmark_min_time=0.001 --benchmark_filter=threads:1|baseline|gpu/)
    set_tests_properties(benchmark_test.smoke_run PROPERTIES TIMEOUT 600
      ENVIRONMENT ARCBENCH_REFERENCE_CACHE=${CMAKE_BINARY_DIR}/arcbench-reference-cache.txt)
  endif()
endif()

# The split-ratio study (arclength_options::split_ratio).
add_executable(arcbench_split_ratio split_ratio.cpp)
target_link_libraries(arcbench_split_ratio PRIVATE arcbench::cpu arcbench_warnings)
