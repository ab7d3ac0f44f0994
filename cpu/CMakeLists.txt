# arcbench::cpu: curves, bases, splines, quadrature, arclength, inversion, kinetic control,
# the batch engine and the 50-digit references.
find_package(Boost 1.74 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(OpenMP REQUIRED)

add_library(arcbench_cpu
  src/curve_file.cpp
  src/reference.cpp
  src/kinetic_file.cpp
)
add_library(arcbench::cpu ALIAS arcbench_cpu)
set_target_properties(arcbench_cpu PROPERTIES EXPORT_NAME cpu OUTPUT_NAME arcbench_cpu)
target_include_directories(arcbench_cpu PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(arcbench_cpu PUBLIC cxx_std_20)
# The contraction policy (cubic.hpp): no multiply-add is ever fused by the compiler, so that CPU
# scalar, CPU batch and GPU results can be compared bit for bit (the explicit std::fma calls are
# double_word.hpp's, whose algorithms specify them).  PUBLIC: the templates compile in the user's
# translation units too.
# -fno-math-errno: sqrt need not set errno (nothing here reads it), which lets loops of square
# roots vectorize.  -fno-trapping-math: nothing here reads the floating-point exception flags, so
# a loop may compute both arms of a select (a comparison, a division) and vectorize
# (speed_factorization.hpp's lanes).  It changes which operations are evaluated, not how any of them
# rounds (contraction stays off).
target_compile_options(arcbench_cpu PUBLIC -ffp-contract=off -fno-math-errno -fno-trapping-math)
target_link_libraries(arcbench_cpu PUBLIC Boost::headers OpenMP::OpenMP_CXX PRIVATE nlohmann_json::nlohmann_json $<BUILD_INTERFACE:arcbench_warnings>)

install(TARGETS arcbench_cpu EXPORT arcbenchTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
