find_package(Catch2 2 REQUIRED)
include(Catch)

add_executable(objsearch_tests
  test_problem.cpp
  test_problem_files.cpp
  test_validation.cpp
  test_search.cpp
  test_planners.cpp
  test_planner_registry.cpp
  test_heuristic.cpp
  test_omega2.cpp
  test_omega2_groups.cpp
  test_omega2_arrival.cpp
  test_omega2_pattern.cpp
  test_scene_io.cpp
  test_scene_generators.cpp
  test_perception.cpp
  test_robot.cpp
  test_robot_file.cpp
  test_convex_hull.cpp
  test_arm_motion.cpp
  test_real_robot_picks.cpp
  test_swept_volume.cpp
  test_base_motion.cpp
  test_builder.cpp
  test_session.cpp
  test_hidden.cpp
  test_corrections.cpp
  test_placement.cpp
  test_explored_placement.cpp)
target_link_libraries(objsearch_tests PRIVATE objsearch::objsearch Catch2::Catch2WithMain nlohmann_json::nlohmann_json)
# Test data is found through these definitions, never through the current directory.
# The tests walk internal planner structures (cpp/planners/omega2/domain.hpp).
target_include_directories(objsearch_tests PRIVATE ${PROJECT_SOURCE_DIR}/cpp)
# example-robot-data (pip, a test dependency: the UR5, Panda and TIAGo Pro)
# keeps its robots under <site-packages>/cmeel.prefix/share; ask the Python
# the tests run with. Not found: the real-robot tests fail saying so.
set(OBJSEARCH_ROBOT_DATA_DIR "" CACHE PATH "example-robot-data's share folder (found through Python when empty)")
if(NOT OBJSEARCH_ROBOT_DATA_DIR)
  find_package(Python 3.8 COMPONENTS Interpreter)
  if(Python_Interpreter_FOUND)
    execute_process(
      COMMAND ${Python_EXECUTABLE} -c "import importlib.metadata as m; print(m.distribution('example-robot-data').locate_file('cmeel.prefix/share'))"
      OUTPUT_VARIABLE _erd OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE _erd_rc ERROR_QUIET)
    if(_erd_rc EQUAL 0 AND EXISTS "${_erd}/example-robot-data/robots")
      set(OBJSEARCH_ROBOT_DATA_DIR "${_erd}")
    endif()
  endif()
endif()
if(NOT OBJSEARCH_ROBOT_DATA_DIR)
  message(WARNING "example-robot-data not found (pip install example-robot-data, or -DOBJSEARCH_ROBOT_DATA_DIR=...): "
                  "the real-robot tests will fail")
endif()
target_compile_definitions(objsearch_tests PRIVATE
  OBJSEARCH_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
  OBJSEARCH_ROBOT_DATA_DIR="${OBJSEARCH_ROBOT_DATA_DIR}")
catch_discover_tests(objsearch_tests)

# A sanitized build's static libraries need the sanitizer runtimes: the
# consumers are compiled and linked with the same flags.
list(JOIN OBJSEARCH_SANITIZE_FLAGS " " _consumer_flags)
add_test(NAME cmake_export
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DBUILD_DIR=${PROJECT_BINARY_DIR}
          "-DCONSUMER_FLAGS=${_consumer_flags}"
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/cmake_export -P ${PROJECT_SOURCE_DIR}/tests/cmake_export/run.cmake)
