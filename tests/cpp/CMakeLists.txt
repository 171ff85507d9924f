find_package(Catch2 2 REQUIRED)
include(Catch)

add_executable(objsearch_tests
  test_problem.cpp
  test_validation.cpp
  test_search.cpp
  test_planners.cpp
  test_planner_registry.cpp
  test_heuristic.cpp
  test_omega2.cpp
  test_scene_io.cpp
  test_scene_generators.cpp
  test_perception.cpp
  test_robot.cpp
  test_robot_file.cpp
  test_arm_motion.cpp
  test_swept_volume.cpp
  test_base_motion.cpp
  test_builder.cpp)
target_link_libraries(objsearch_tests PRIVATE objsearch::objsearch Catch2::Catch2WithMain nlohmann_json::nlohmann_json)
# Test data is found through these definitions, never through the current directory.
# The tests walk internal planner structures (cpp/planners/omega2/domain.hpp).
target_include_directories(objsearch_tests PRIVATE ${PROJECT_SOURCE_DIR}/cpp)
target_compile_definitions(objsearch_tests PRIVATE
  OBJSEARCH_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
catch_discover_tests(objsearch_tests)

add_test(NAME cmake_export
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DBUILD_DIR=${PROJECT_BINARY_DIR}
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/cmake_export -P ${PROJECT_SOURCE_DIR}/tests/cmake_export/run.cmake)
