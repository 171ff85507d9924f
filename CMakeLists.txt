cmake_minimum_required(VERSION 3.20)
# CXX must be enabled before any find_package: the multiarch library folder
# is only searched once a language is on.
project(objsearch VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(OBJSEARCH_BUILD_PYTHON "Build the pybind11 extension objsearch._core" OFF)
option(OBJSEARCH_BUILD_TESTS "Build the Catch2 tests" OFF)
# Sanitizers for everything this project compiles and links (the libraries,
# the tests, the extension, the benchmarks): a -fsanitize list such as
# "address,undefined", or ON for exactly that. Any undefined behaviour then
# aborts (-fno-sanitize-recover) so that a test fails on it. Used by
# `scripts/test.sh --sanitize` in build/sanitize; see README, "Tests".
set(OBJSEARCH_SANITIZE "" CACHE STRING "Sanitizers to build with (-fsanitize list, ON = address,undefined; empty: none)")
set(OBJSEARCH_SANITIZE_FLAGS "")
if(OBJSEARCH_SANITIZE)
  set(_san "${OBJSEARCH_SANITIZE}")
  if(_san STREQUAL "ON" OR _san STREQUAL "1" OR _san STREQUAL "TRUE")
    set(_san "address,undefined")
  endif()
  set(OBJSEARCH_SANITIZE_FLAGS -fsanitize=${_san} -fno-omit-frame-pointer)
  if(_san MATCHES "undefined")
    list(APPEND OBJSEARCH_SANITIZE_FLAGS -fno-sanitize-recover=undefined)
  endif()
  add_compile_options(${OBJSEARCH_SANITIZE_FLAGS})
  add_link_options(${OBJSEARCH_SANITIZE_FLAGS})
  message(STATUS "objsearch: building with ${OBJSEARCH_SANITIZE_FLAGS}")
endif()

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

find_package(nlohmann_json 3.10 REQUIRED)
find_package(Threads REQUIRED)
# Problem and plan files named *.gz are compressed with zlib.
find_package(ZLIB REQUIRED)
# Geometry, perception, robots and motions (objsearch::scene).
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(embree 3 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(assimp REQUIRED)
find_package(urdfdom REQUIRED)
find_package(fcl REQUIRED)
# OMPL has no imported target: variables only.
find_package(ompl REQUIRED)
# SRDF files are read with tinyxml2; robot meshes collide as Qhull hulls.
find_package(tinyxml2 REQUIRED)
find_package(Qhull REQUIRED)

configure_file(cmake/version.hpp.in
  ${CMAKE_CURRENT_BINARY_DIR}/generated/objsearch/version.hpp @ONLY)
# The default robot's URDF, and the mobile base and gripper that robot files
# can mount other arms on, are built into the library, so that they need no
# data files at run time; the files in data/robots stay the one source.
foreach(part IN ITEMS DEFAULT_ROBOT:objsearch_mm MOBILE_BASE:objsearch_base GRIPPER:objsearch_gripper)
  string(REPLACE ":" ";" part "${part}")
  list(GET part 0 var)
  list(GET part 1 file)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/data/robots/${file}.urdf)
  file(READ ${CMAKE_CURRENT_SOURCE_DIR}/data/robots/${file}.urdf OBJSEARCH_${var}_URDF)
endforeach()
configure_file(cmake/builtin_urdfs.cpp.in
  ${CMAKE_CURRENT_BINARY_DIR}/generated/builtin_urdfs.cpp @ONLY)

# A compiler cache when one is installed (Debian's ccache; scripts/setup.sh
# installs it): the wheel's tree and the tests' tree compile the same sources
# with the same flags, so the second build is mostly cache hits. Paths under
# the source tree are hashed relative to the build tree (CCACHE_BASEDIR), and
# build/<wheel_tag> and build/tests sit at the same depth.
option(OBJSEARCH_CCACHE "Compile through ccache when it is installed" ON)
if(OBJSEARCH_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  find_program(OBJSEARCH_CCACHE_PROGRAM ccache)
  if(OBJSEARCH_CCACHE_PROGRAM)
    # Only with a cache it can write: else ccache fails every compile.
    execute_process(COMMAND ${OBJSEARCH_CCACHE_PROGRAM} --get-config cache_dir RESULT_VARIABLE ccache_rc
                    OUTPUT_VARIABLE ccache_dir OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
    set(ccache_ok FALSE)
    if(ccache_rc EQUAL 0 AND ccache_dir)
      execute_process(COMMAND ${CMAKE_COMMAND} -E make_directory ${ccache_dir} RESULT_VARIABLE mkdir_rc ERROR_QUIET)
      execute_process(COMMAND ${CMAKE_COMMAND} -E touch ${ccache_dir}/.objsearch-probe RESULT_VARIABLE touch_rc
                      ERROR_QUIET)
      if(mkdir_rc EQUAL 0 AND touch_rc EQUAL 0)
        set(ccache_ok TRUE)
      endif()
    endif()
    if(ccache_ok)
      set(CMAKE_CXX_COMPILER_LAUNCHER ${CMAKE_COMMAND} -E env CCACHE_BASEDIR=${CMAKE_CURRENT_SOURCE_DIR}
          ${OBJSEARCH_CCACHE_PROGRAM})
    else()
      message(STATUS "objsearch: ccache cannot write its cache ('${ccache_dir}'): compiling without it")
    endif()
  endif()
endif()

# Two libraries. objsearch::core: the problem, the search engine, the
# planners and the problem generators; it needs only nlohmann-json (private,
# header-only), zlib and threads, so a planner of a user's own links it alone.
# objsearch::scene: geometry, perception, key-places, robots, motions and the
# builder, on Embree, FCL, OMPL, assimp, urdfdom, yaml-cpp and Eigen.
# objsearch::objsearch is both. Sources are listed, never globbed.
add_library(objsearch_core STATIC
  cpp/search/termination.cpp
  cpp/search/run_context.cpp
  cpp/problem/problem.cpp
  cpp/problem/json.cpp
  cpp/problem/validate.cpp
  cpp/problem/compiled.cpp
  cpp/problem/evaluate.cpp
  cpp/problem/plan.cpp
  cpp/problem/atomic_file.cpp
  cpp/problem/compressed_file.cpp
  cpp/planners/parameters.cpp
  cpp/planners/registry.cpp
  cpp/planners/dogar/single_keyplace.cpp
  cpp/planners/dogar/random.cpp
  cpp/planners/dogar/greedy.cpp
  cpp/planners/dogar/astar.cpp
  cpp/planners/dogar/connected_components.cpp
  cpp/planners/exact/exact.cpp
  cpp/planners/flat/flat.cpp
  cpp/planners/omega2/hierarchy.cpp
  cpp/planners/omega2/local_states.cpp
  cpp/planners/omega2/sidney.cpp
  cpp/planners/omega2/arrival_bound.cpp
  cpp/planners/omega2/pattern_bound.cpp
  cpp/planners/omega2/bounds.cpp
  cpp/planners/omega2/domain.cpp
  cpp/planners/omega2/hierarchical.cpp
  cpp/planners/omega2/baselines.cpp
  cpp/generators/random_structured.cpp
  cpp/generators/tabletop.cpp
  cpp/generators/multi_container.cpp
  cpp/session/search_session.cpp
  cpp/session/simulate.cpp
)
add_library(objsearch_scene STATIC
  cpp/generators/scenes.cpp
  cpp/geometry/mesh.cpp
  cpp/geometry/shape.cpp
  cpp/geometry/scene.cpp
  cpp/geometry/scene_yaml.cpp
  cpp/geometry/mesh_io.cpp
  cpp/geometry/urdf_static.cpp
  cpp/geometry/collision.cpp
  cpp/geometry/convex_hull.cpp
  cpp/perception/embree_device.cpp
  cpp/perception/camera.cpp
  cpp/perception/cells.cpp
  cpp/perception/occlusion.cpp
  cpp/perception/scan.cpp
  cpp/perception/ray_scene.cpp
  cpp/keyplaces/keyplaces.cpp
  cpp/robot/robot_model.cpp
  cpp/robot/urdf_robot.cpp
  cpp/robot/inverse_kinematics.cpp
  cpp/robot/srdf.cpp
  cpp/robot/robot_file.cpp
  cpp/robot/urdf_mount.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/generated/builtin_urdfs.cpp
  cpp/motion/static_world.cpp
  cpp/motion/arm_motion.cpp
  cpp/motion/swept_volume.cpp
  cpp/motion/base_motion.cpp
  cpp/builder/problem_builder.cpp
  cpp/builder/build_report.cpp
  cpp/builder/simple_manipulator.cpp
  cpp/builder/robot_picks.cpp
  cpp/builder/voxel_boxes.cpp
  cpp/builder/camera_rig.cpp
  cpp/builder/placement.cpp
  cpp/builder/placement_stage.cpp
  cpp/builder/scene_objects.cpp
  cpp/session/build_motions.cpp
  cpp/session/explored_placer.cpp
  cpp/session/hidden_world.cpp
  cpp/session/corrections.cpp
  cpp/session/hidden_simulate.cpp
)
foreach(lib objsearch_core objsearch_scene)
  set_target_properties(${lib} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_include_directories(${lib} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/generated>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_compile_options(${lib} PRIVATE -Wall -Wextra)
endforeach()
set_target_properties(objsearch_core PROPERTIES EXPORT_NAME core)
set_target_properties(objsearch_scene PROPERTIES EXPORT_NAME scene)
target_link_libraries(objsearch_core
  PUBLIC Threads::Threads
  PRIVATE nlohmann_json::nlohmann_json ZLIB::ZLIB)
target_link_libraries(objsearch_scene
  PUBLIC objsearch_core Eigen3::Eigen
  PRIVATE nlohmann_json::nlohmann_json embree yaml-cpp assimp::assimp urdfdom::urdfdom_model fcl tinyxml2::tinyxml2 Qhull::qhull_r)
target_include_directories(objsearch_scene SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
target_link_libraries(objsearch_scene PRIVATE ${OMPL_LIBRARIES})
add_library(objsearch INTERFACE)
set_target_properties(objsearch PROPERTIES EXPORT_NAME objsearch)
target_link_libraries(objsearch INTERFACE objsearch_core objsearch_scene)
add_library(objsearch::core ALIAS objsearch_core)
add_library(objsearch::scene ALIAS objsearch_scene)
add_library(objsearch::objsearch ALIAS objsearch)

# ---- install and export: find_package(objsearch) from an install ----------
set(OBJSEARCH_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/objsearch)
# One export set per library, so that find_package(objsearch COMPONENTS core)
# loads the core's targets and dependencies only.
install(TARGETS objsearch_core EXPORT objsearchCoreTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS objsearch_scene objsearch EXPORT objsearchSceneTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY include/objsearch DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/generated/objsearch/version.hpp
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/objsearch)
foreach(set Core Scene)
  install(EXPORT objsearch${set}Targets NAMESPACE objsearch:: DESTINATION ${OBJSEARCH_CMAKE_DIR})
endforeach()
configure_package_config_file(cmake/objsearchConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/objsearchConfig.cmake
  INSTALL_DESTINATION ${OBJSEARCH_CMAKE_DIR})
write_basic_package_version_file(
  ${CMAKE_CURRENT_BINARY_DIR}/objsearchConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES
  ${CMAKE_CURRENT_BINARY_DIR}/objsearchConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/objsearchConfigVersion.cmake
  DESTINATION ${OBJSEARCH_CMAKE_DIR})
# ... and from the build tree (objsearch_DIR=<build dir>).
foreach(set Core Scene)
  export(EXPORT objsearch${set}Targets NAMESPACE objsearch::
    FILE ${CMAKE_CURRENT_BINARY_DIR}/objsearch${set}Targets.cmake)
endforeach()

# ---- Python extension ------------------------------------------------------
if(OBJSEARCH_BUILD_PYTHON)
  find_package(Python 3.8 REQUIRED COMPONENTS Interpreter Development.Module)
  find_package(pybind11 CONFIG REQUIRED)
  pybind11_add_module(_core
    bindings/module.cpp
    bindings/problem.cpp
    bindings/planners.cpp
    bindings/generators.cpp
    bindings/perception.cpp
    bindings/scene.cpp
    bindings/builder.cpp
    bindings/robot.cpp
    bindings/session.cpp)
  target_link_libraries(_core PRIVATE objsearch::objsearch)
  target_compile_definitions(_core PRIVATE OBJSEARCH_VERSION_STRING="${PROJECT_VERSION}")
  install(TARGETS _core DESTINATION objsearch)
  # The bundled data travels in the wheel, inside the objsearch.data package
  # (objsearch.data.scene("home-pomaria2"), `objsearch plan --example ...`).
  install(DIRECTORY data/ DESTINATION objsearch/data PATTERN "make_meshes.py" EXCLUDE)
endif()

# ---- tests -----------------------------------------------------------------
if(OBJSEARCH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests/cpp)
endif()

# ---- benchmarks (C++ side; bench/*.py drive the rest) ------------------------
option(OBJSEARCH_BUILD_BENCH "Build the C++ benchmark programs in bench/cpp" OFF)
if(OBJSEARCH_BUILD_BENCH)
  add_executable(raycast_bench bench/cpp/raycast_bench.cpp)
  target_link_libraries(raycast_bench PRIVATE objsearch::objsearch)
  # Walks Omega^2's internal search domain (cpp/planners/omega2/domain.hpp).
  add_executable(omega2_frontier bench/cpp/omega2_frontier.cpp)
  target_link_libraries(omega2_frontier PRIVATE objsearch::objsearch)
  target_include_directories(omega2_frontier PRIVATE ${PROJECT_SOURCE_DIR}/cpp)
  # A rest pose clear of the robot's own links (docs/robot-format.md).
  add_executable(rest_pose_search bench/cpp/rest_pose_search.cpp)
  target_link_libraries(rest_pose_search PRIVATE objsearch::objsearch)
endif()
