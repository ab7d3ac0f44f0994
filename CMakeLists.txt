cmake_minimum_required(VERSION 3.25)
project(arcbench VERSION 0.1.0 DESCRIPTION "Arclength of parametric cubics on CPU and Vulkan, against 50-digit references" LANGUAGES CXX)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

option(ARCBENCH_BUILD_TESTS "Build the GoogleTest suites" ON)
option(ARCBENCH_BUILD_BENCHMARKS "Build the Google Benchmark executable" ON)
option(ARCBENCH_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(ARCBENCH_FUZZ "Build the libFuzzer targets (clang; the fuzz preset)" OFF)
# The harness is built where it runs, so its own binaries use the host's vector units (AVX2,
# AVX-512: 4 or 8 square roots per instruction in the quadrature rules).  Results are the same
# bits either way: contraction is off (-ffp-contract=off), and vector +, *, sqrt are IEEE-exact
# like their scalar forms.  Not exported: consumers of the installed package choose their own.
option(ARCBENCH_NATIVE "Compile arcbench's own binaries with -march=native" ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Warnings per target, through this interface library (not global flags).
add_library(arcbench_warnings INTERFACE)
target_compile_options(arcbench_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
include(CheckCXXCompilerFlag)
if(ARCBENCH_NATIVE)
  check_cxx_compiler_flag(-march=native ARCBENCH_HAS_MARCH_NATIVE)
  if(ARCBENCH_HAS_MARCH_NATIVE)
    target_compile_options(arcbench_warnings INTERFACE -march=native)
  endif()
endif()
if(ARCBENCH_SANITIZE)
  target_compile_options(arcbench_warnings INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(arcbench_warnings INTERFACE -fsanitize=address,undefined)
  # Added to every executable that may open a Vulkan device (the test suites, the CLI): keeps
  # the driver loaded, so that LeakSanitizer does not report its statics' allocations as leaks
  # (cmake/keep_libraries_loaded.cpp).
  set(ARCBENCH_SANITIZE_SOURCES ${PROJECT_SOURCE_DIR}/cmake/keep_libraries_loaded.cpp)
endif()

if(ARCBENCH_BUILD_TESTS)
  enable_testing()
endif()

# The Python module (python/): pybind11 and Debian's interpreter, whose dist-packages hold
# Debian's numpy.  Not with sanitizers or fuzzers (an instrumented module cannot be loaded by
# an uninstrumented interpreter).  Its libraries are linked into a shared object: position
# independent code throughout (the executables are PIE anyway).
option(ARCBENCH_BUILD_PYTHON "Build the Python module arcbench (pybind11, numpy)" ON)
if(ARCBENCH_BUILD_PYTHON AND (ARCBENCH_SANITIZE OR ARCBENCH_FUZZ))
  set(ARCBENCH_BUILD_PYTHON OFF)
endif()
if(ARCBENCH_BUILD_PYTHON)
  if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python 3 COMPONENTS Interpreter Development.Module)
  find_package(pybind11 2.10 CONFIG QUIET)
  if(Python_FOUND AND pybind11_FOUND)
    set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  else()
    message(WARNING "arcbench: the Python module is not built: it needs Debian's python3-dev and pybind11-dev")
    set(ARCBENCH_BUILD_PYTHON OFF)
  endif()
endif()

add_subdirectory(cpu)
add_subdirectory(gpu)
add_subdirectory(reports)
add_subdirectory(experiments)
if(ARCBENCH_BUILD_PYTHON)
  add_subdirectory(python)
endif()

if(ARCBENCH_BUILD_TESTS)
  add_subdirectory(tests)
endif()

# Installable package: find_package(arcbench) gives arcbench::cpu.
install(EXPORT arcbenchTargets NAMESPACE arcbench:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/arcbench)
configure_package_config_file(cmake/arcbenchConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/arcbenchConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/arcbench)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/arcbenchConfigVersion.cmake COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/arcbenchConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/arcbenchConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/arcbench)
