# The Python module arcbench: arcbench/__init__.py (pure Python) and arcbench._arcbench
# (pybind11), assembled in ${CMAKE_BINARY_DIR}/python/arcbench, so that
#   PYTHONPATH=build/release/python python3 -c 'import arcbench'
# works from the build tree; `cmake --install` puts the package in
# PREFIX/${ARCBENCH_PYTHON_INSTALL_DIR} (for PREFIX=/usr/local, a folder on the path of Debian's
# python3; otherwise PYTHONPATH=PREFIX/lib/python3/dist-packages).
set(ARCBENCH_PYTHON_INSTALL_DIR "lib/python3/dist-packages" CACHE STRING "Where cmake --install puts the Python package, under the prefix")
if(CMAKE_INSTALL_PREFIX STREQUAL "/usr/local" AND ARCBENCH_PYTHON_INSTALL_DIR STREQUAL "lib/python3/dist-packages")
  set(ARCBENCH_PYTHON_INSTALL_DIR "lib/python3.${Python_VERSION_MINOR}/dist-packages" CACHE STRING "" FORCE)
endif()

pybind11_add_module(_arcbench NO_EXTRAS arcbench_python.cpp)
target_link_libraries(_arcbench PRIVATE arcbench_runner arcbench::reports arcbench_warnings)
target_compile_definitions(_arcbench PRIVATE ARCBENCH_VERSION="${PROJECT_VERSION}")
set(package_dir ${CMAKE_BINARY_DIR}/python/arcbench)
set_target_properties(_arcbench PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${package_dir})
add_custom_command(TARGET _arcbench POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/arcbench/__init__.py ${package_dir}/__init__.py
  COMMENT "Assembling the Python package in ${package_dir}")
install(TARGETS _arcbench LIBRARY DESTINATION ${ARCBENCH_PYTHON_INSTALL_DIR}/arcbench)
install(FILES arcbench/__init__.py DESTINATION ${ARCBENCH_PYTHON_INSTALL_DIR}/arcbench)

if(ARCBENCH_BUILD_TESTS)
  add_test(NAME python_test
    COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(python_test PROPERTIES TIMEOUT 600
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;ARCBENCH_BUILD_DIR=${CMAKE_BINARY_DIR};ARCBENCH_CLI=$<TARGET_FILE:arcbench>;ARCBENCH_SOURCE=${PROJECT_SOURCE_DIR};MPLBACKEND=Agg;ARCBENCH_REFERENCE_CACHE=${CMAKE_BINARY_DIR}/arcbench-reference-cache-python.txt")
endif()
