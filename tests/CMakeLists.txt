# GoogleTest suites (one per concept), the bad-input corpus and the installed-package consumer.
find_package(GTest REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
include(GoogleTest)

function(arcbench_test name)
  add_executable(${name} ${name}.cpp ${ARGN} ${ARCBENCH_SANITIZE_SOURCES})
  target_link_libraries(${name} PRIVATE arcbench::cpu GTest::gtest_main arcbench_warnings)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endfunction()

arcbench_test(bases_test)
arcbench_test(spline_test)
arcbench_test(curve_file_test)
arcbench_test(arclength_test)
arcbench_test(speed_error_bound_test)
arcbench_test(speed_factorization_test)
arcbench_test(gauss_legendre_test)
arcbench_test(gauss_legendre_pieces_test)
arcbench_test(arclength_interpolant_test)
arcbench_test(strategies_test)
arcbench_test(input_limits_test)
arcbench_test(inversion_test)
arcbench_test(kinetic_test)
arcbench_test(batch_test)
arcbench_test(extremes_test)
arcbench_test(reference_test)
arcbench_test(gpu_test)
target_link_libraries(gpu_test PRIVATE arcbench::gpu)
arcbench_test(engine_test)
target_link_libraries(engine_test PRIVATE arcbench::gpu)
arcbench_test(report_data_test)
target_link_libraries(report_data_test PRIVATE arcbench::reports nlohmann_json::nlohmann_json)
target_include_directories(report_data_test PRIVATE ${PROJECT_SOURCE_DIR}/reports)

# Bad-input corpus: each file under bad_input/ with its expected message in NAME.expect; the
# program must exit with code 2 and print that message.
file(GLOB bad_inputs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bad_input/*/*.json ${CMAKE_CURRENT_SOURCE_DIR}/bad_input/*/*.toml)
foreach(input IN LISTS bad_inputs)
  get_filename_component(kind ${input} DIRECTORY)
  get_filename_component(kind ${kind} NAME)
  get_filename_component(stem ${input} NAME_WE)
  add_test(NAME bad_input.${kind}.${stem}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_bad_input.sh $<TARGET_FILE:arcbench> ${kind} ${input})
endforeach()

# The installed package works for a consumer project: install, configure, build, run.
add_test(NAME install_test.consumer_builds_against_installed_package
  COMMAND ${CMAKE_COMMAND} -DSOURCE=${PROJECT_SOURCE_DIR} -DBUILD=${PROJECT_BINARY_DIR}
          -DWORK=${CMAKE_CURRENT_BINARY_DIR}/consumer -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer.cmake)
set_tests_properties(install_test.consumer_builds_against_installed_package PROPERTIES TIMEOUT 600)

# Experiments end to end: every table and figure, the LaTeX document compiled, kill and resume,
# shards merged.
foreach(case report latex resume shards)
  add_test(NAME experiment_test.${case}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/experiment_test.sh $<TARGET_FILE:arcbench> ${CMAKE_CURRENT_SOURCE_DIR}/experiments/small.toml ${case})
  set_tests_properties(experiment_test.${case} PROPERTIES TIMEOUT 600 SKIP_RETURN_CODE 77
    ENVIRONMENT ARCBENCH_REFERENCE_CACHE=${CMAKE_BINARY_DIR}/arcbench-reference-cache-experiments.txt)
endforeach()
add_test(NAME experiment_test.inversion
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/experiment_test.sh $<TARGET_FILE:arcbench> ${CMAKE_CURRENT_SOURCE_DIR}/experiments/inversion.toml inversion)
set_tests_properties(experiment_test.inversion PROPERTIES TIMEOUT 600 SKIP_RETURN_CODE 77
  ENVIRONMENT ARCBENCH_REFERENCE_CACHE=${CMAKE_BINARY_DIR}/arcbench-reference-cache-experiments.txt)
add_subdirectory(fuzz)

# Usage errors of every subcommand: exit 2 naming the option; --version; the help.
add_test(NAME cli_test.usage_errors_name_the_option
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_usage_test.sh $<TARGET_FILE:arcbench> ${PROJECT_SOURCE_DIR}/experiments/curves/examples.json
          ${PROJECT_SOURCE_DIR}/experiments/curves/ease_path.kinetic.json)

# The GPU backend through the program: eval, length and invert --backend gpu equal the CPU.
add_test(NAME gpu_test.cli_equals_cpu
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/gpu_cli_test.sh $<TARGET_FILE:arcbench> ${PROJECT_SOURCE_DIR}/experiments/curves/examples.json)
set_tests_properties(gpu_test.cli_equals_cpu PROPERTIES SKIP_RETURN_CODE 77)

# The experiment parser's size limits (experiments/experiment.cpp).
arcbench_test(experiment_limits_test)
target_link_libraries(experiment_limits_test PRIVATE arcbench_experiment)

# arcbench score: the docs' example program scored end to end, merged with a run, and bad input.
add_test(NAME score_test.external_results
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/score_test.sh $<TARGET_FILE:arcbench> ${PROJECT_SOURCE_DIR}/docs/examples/external_program.py)
