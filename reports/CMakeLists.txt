# arcbench::reports: tables and plots rendered from an experiment's results alone.
find_package(nlohmann_json 3 REQUIRED)
add_library(arcbench_reports STATIC report.cpp report_data.cpp tables.cpp figures.cpp)
add_library(arcbench::reports ALIAS arcbench_reports)
target_include_directories(arcbench_reports PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(arcbench_reports PUBLIC arcbench::cpu PRIVATE nlohmann_json::nlohmann_json arcbench_warnings)
