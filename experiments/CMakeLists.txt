# The arcbench program (experiments/cli) and the benchmark executable.
find_package(CLI11 REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

# Provenance recorded with every result: the git revision and dirty flag, read at every build
# (not only at configure time), and the compiler and flags of this build tree.
string(TOUPPER "${CMAKE_BUILD_TYPE}" build_type)
set(ARCBENCH_FLAGS_TEXT "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${build_type}} -ffp-contract=off")
if(ARCBENCH_HAS_MARCH_NATIVE)
  string(APPEND ARCBENCH_FLAGS_TEXT " -march=native")
endif()
string(STRIP "${ARCBENCH_FLAGS_TEXT}" ARCBENCH_FLAGS_TEXT)
set(provenance_header ${CMAKE_CURRENT_BINARY_DIR}/generated/arcbench_provenance.hpp)
add_custom_target(arcbench_provenance ALL
  COMMAND ${CMAKE_COMMAND} -DSOURCE=${PROJECT_SOURCE_DIR} -DOUT=${provenance_header} -DVERSION=${PROJECT_VERSION}
          "-DCOMPILER=${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}" "-DFLAGS=${ARCBENCH_FLAGS_TEXT}"
          -P ${PROJECT_SOURCE_DIR}/cmake/provenance.cmake
  BYPRODUCTS ${provenance_header}
  COMMENT "Recording the source revision")

# The harness as libraries, linked by the program, the fuzzers and the tests (no source is
# compiled twice): the experiment file (experiment.cpp, the parser the fuzzers drive) and the
# runner on top of it.
add_library(arcbench_experiment STATIC experiment.cpp)
target_include_directories(arcbench_experiment PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(arcbench_experiment PUBLIC arcbench::cpu PRIVATE tomlplusplus::tomlplusplus arcbench_warnings)
if(ARCBENCH_FUZZ)
  target_compile_options(arcbench_experiment PRIVATE -fsanitize=fuzzer-no-link)
endif()
add_library(arcbench_runner STATIC runner.cpp scoring.cpp score.cpp)
target_link_libraries(arcbench_runner PUBLIC arcbench_experiment arcbench::gpu nlohmann_json::nlohmann_json PRIVATE arcbench_warnings)
target_include_directories(arcbench_runner PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
add_dependencies(arcbench_runner arcbench_provenance)

add_executable(arcbench
  cli/main.cpp
  cli/run_command.cpp
  cli/devices_command.cpp
  cli/eval_command.cpp
  cli/length_command.cpp
  cli/invert_command.cpp
  cli/animate_command.cpp
  cli/score_command.cpp
  ${ARCBENCH_SANITIZE_SOURCES}
)
target_link_libraries(arcbench PRIVATE arcbench_runner arcbench::reports CLI11::CLI11 nlohmann_json::nlohmann_json arcbench_warnings)
target_include_directories(arcbench PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
add_dependencies(arcbench arcbench_provenance)
install(TARGETS arcbench EXPORT arcbenchTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

if(ARCBENCH_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(arcbench_benchmarks benchmarks.cpp)
  target_link_libraries(arcbench_benchmarks PRIVATE arcbench::cpu arcbench::gpu benchmark::benchmark arcbench_warnings)
  if(ARCBENCH_BUILD_TESTS)
    # A short smoke run, so that the benchmarks cannot rot.
    add_test(NAME benchmark_test.smoke_run
      COMMAND arcbench_benchmarks --benchmark_min_time=0.001 --benchmark_filter=threads:1|baseline|invert_setup|invert_with_setup|gpu/
              --benchmark_out=${CMAKE_CURRENT_BINARY_DIR}/benchmark-smoke.json --benchmark_out_format=json)
    set_tests_properties(benchmark_test.smoke_run PROPERTIES TIMEOUT 600 FIXTURES_SETUP benchmark_smoke
      ENVIRONMENT ARCBENCH_REFERENCE_CACHE=${CMAKE_BINARY_DIR}/arcbench-reference-cache.txt)
    # The rows and counters the performance claims rest on, and the table made from them.
    find_package(Python3 REQUIRED COMPONENTS Interpreter)
    add_test(NAME benchmark_test.rows_and_counters
      COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/benchmark_rows_test.py ${CMAKE_CURRENT_BINARY_DIR}/benchmark-smoke.json)
    set_tests_properties(benchmark_test.rows_and_counters PROPERTIES FIXTURES_REQUIRED benchmark_smoke)
  endif()
endif()

# The split-ratio study (arclength_options::split_ratio).
add_executable(arcbench_split_ratio split_ratio.cpp)
target_link_libraries(arcbench_split_ratio PRIVATE arcbench::cpu arcbench_warnings)

# Where the bounded Gauss-Legendre estimate's slack lies, term by term (docs/performance.md).
add_executable(arcbench_bound_slack bound_slack.cpp)
target_link_libraries(arcbench_bound_slack PRIVATE arcbench::cpu arcbench_warnings)
