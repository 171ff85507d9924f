# Checks that objsearch can be consumed with find_package(objsearch), both
# from an install tree and from the build tree.
#
#   cmake -DSOURCE_DIR=<repo root> -DBUILD_DIR=<main build tree>
#         -DWORK_DIR=<scratch dir> [-DCONSUMER_FLAGS=<flags>]
#         -P tests/cmake_export/run.cmake
#
# (i)  cmake --install BUILD_DIR into WORK_DIR/prefix, build the consumers
#      against it (CMAKE_PREFIX_PATH) and run them;
# (ii) build them against the build tree (objsearch_DIR=BUILD_DIR) and run
#      them.
# Two consumers: tests/cmake_export links objsearch::objsearch (both
# libraries); tests/cmake_export/core links objsearch::core alone, found
# with COMPONENTS core, and its link line must name none of the scene
# libraries (Embree, FCL, OMPL, assimp, urdfdom, yaml-cpp, libccd) nor
# objsearch_scene. They run on SOURCE_DIR/data/problems/default.json; their
# output must name the version in CMakeLists.txt's project() and contain
# "cost".
cmake_minimum_required(VERSION 3.20)

foreach(var SOURCE_DIR BUILD_DIR WORK_DIR)
  if(NOT DEFINED ${var} OR "${${var}}" STREQUAL "")
    message(FATAL_ERROR "run.cmake: pass -D${var}=...")
  endif()
  get_filename_component(${var} "${${var}}" ABSOLUTE)
endforeach()

set(consumer_src "${SOURCE_DIR}/tests/cmake_export")
set(problem "${SOURCE_DIR}/data/problems/default.json")
foreach(f "${BUILD_DIR}/CMakeCache.txt" "${BUILD_DIR}/objsearchConfig.cmake"
          "${consumer_src}/CMakeLists.txt" "${problem}")
  if(NOT EXISTS "${f}")
    message(FATAL_ERROR "run.cmake: missing ${f}")
  endif()
endforeach()

# The version the consumer must report.
file(READ "${SOURCE_DIR}/CMakeLists.txt" top_cmakelists)
if(NOT top_cmakelists MATCHES "project\\([ \t\r\n]*objsearch[ \t\r\n]+VERSION[ \t\r\n]+([0-9]+(\\.[0-9]+)*)")
  message(FATAL_ERROR "run.cmake: no project(objsearch VERSION x.y.z) in ${SOURCE_DIR}/CMakeLists.txt")
endif()
set(expected_version "${CMAKE_MATCH_1}")

# Build the consumer with the main tree's generator, compiler and build type.
load_cache("${BUILD_DIR}" READ_WITH_PREFIX main_
  CMAKE_GENERATOR CMAKE_MAKE_PROGRAM CMAKE_CXX_COMPILER CMAKE_BUILD_TYPE)
set(build_type "${main_CMAKE_BUILD_TYPE}")
if(build_type STREQUAL "")
  set(build_type Release)
endif()
set(common_args -G "${main_CMAKE_GENERATOR}"
  "-DCMAKE_BUILD_TYPE=${build_type}"
  "-DCMAKE_CXX_COMPILER=${main_CMAKE_CXX_COMPILER}"
  # Find objsearch only where we say, never through a package registry.
  -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF
  -DCMAKE_FIND_USE_SYSTEM_PACKAGE_REGISTRY=OFF)
if(main_CMAKE_MAKE_PROGRAM)
  list(APPEND common_args "-DCMAKE_MAKE_PROGRAM=${main_CMAKE_MAKE_PROGRAM}")
endif()
# Compile and link flags the consumers need as well (a sanitized build's
# libraries call into the sanitizer runtimes).
if(DEFINED CONSUMER_FLAGS AND NOT CONSUMER_FLAGS STREQUAL "")
  list(APPEND common_args "-DCMAKE_CXX_FLAGS=${CONSUMER_FLAGS}"
    "-DCMAKE_EXE_LINKER_FLAGS=${CONSUMER_FLAGS}")
endif()

function(run_step what)
  execute_process(COMMAND ${ARGN}
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "cmake_export: ${what} failed (${rc})\n"
      "command: ${ARGN}\n--- stdout:\n${out}\n--- stderr:\n${err}")
  endif()
endfunction()

# The command that links the consumer in `bin`.
function(link_line bin out)
  if(EXISTS "${bin}/CMakeFiles/consumer.dir/link.txt")  # Makefile generators
    file(READ "${bin}/CMakeFiles/consumer.dir/link.txt" line)
  else()  # Ninja: the last command of the target is its link
    execute_process(COMMAND "${main_CMAKE_MAKE_PROGRAM}" -C "${bin}" -t commands consumer
      RESULT_VARIABLE rc OUTPUT_VARIABLE commands)
    if(NOT rc EQUAL 0)
      message(FATAL_ERROR "cmake_export: cannot list the commands of ${bin}")
    endif()
    string(STRIP "${commands}" commands)
    string(REGEX REPLACE ".*\n" "" line "${commands}")
  endif()
  set(${out} "${line}" PARENT_SCOPE)
endfunction()

# Configure, build and run the consumer of `src` in WORK_DIR/<name>;
# objsearch must be found in expected_dir.
function(check_consumer name src expected_dir)
  set(bin "${WORK_DIR}/${name}")
  file(REMOVE_RECURSE "${bin}")  # fresh cache: no stale objsearch_DIR
  run_step("${name}: configure consumer"
    "${CMAKE_COMMAND}" -S "${src}" -B "${bin}" ${common_args} ${ARGN})
  load_cache("${bin}" READ_WITH_PREFIX consumer_ objsearch_DIR)
  get_filename_component(found "${consumer_objsearch_DIR}" REALPATH)
  get_filename_component(expected "${expected_dir}" REALPATH)
  if(NOT found STREQUAL expected)
    message(FATAL_ERROR "cmake_export: ${name}: objsearch found in "
      "'${consumer_objsearch_DIR}', expected '${expected_dir}'")
  endif()
  run_step("${name}: build consumer"
    "${CMAKE_COMMAND}" --build "${bin}" --config "${build_type}")
  set(exe "${bin}/consumer")
  if(NOT EXISTS "${exe}" AND EXISTS "${bin}/${build_type}/consumer")
    set(exe "${bin}/${build_type}/consumer")  # multi-config generators
  endif()
  execute_process(COMMAND "${exe}" "${problem}"
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "cmake_export: ${name}: consumer exited with ${rc}\n"
      "--- stdout:\n${out}\n--- stderr:\n${err}")
  endif()
  if(NOT out MATCHES "cost")
    message(FATAL_ERROR "cmake_export: ${name}: no \"cost\" in the consumer's output:\n${out}${err}")
  endif()
  if(NOT out MATCHES "objsearch ${expected_version}\n")
    message(FATAL_ERROR "cmake_export: ${name}: the consumer does not report "
      "version ${expected_version}:\n${out}")
  endif()
  if(src STREQUAL "${consumer_src}/core")
    link_line("${bin}" line)
    if(line STREQUAL "")
      message(FATAL_ERROR "cmake_export: ${name}: no link line found")
    endif()
    string(TOLOWER "${line}" lower)
    foreach(lib embree fcl ompl assimp urdfdom yaml-cpp ccd objsearch_scene)
      if(lower MATCHES "${lib}")
        message(FATAL_ERROR "cmake_export: ${name}: the core consumer's link line names ${lib}:\n${line}")
      endif()
    endforeach()
    if(NOT lower MATCHES "objsearch_core")
      message(FATAL_ERROR "cmake_export: ${name}: the core consumer does not link objsearch_core:\n${line}")
    endif()
    message(STATUS "cmake_export: ${name}: link line: ${line}")
  endif()
  string(STRIP "${out}" out)
  message(STATUS "cmake_export: ${name}: ok: ${out}")
endfunction()

# (i) against an install tree
set(prefix "${WORK_DIR}/prefix")
file(REMOVE_RECURSE "${prefix}")
run_step("cmake --install ${BUILD_DIR}"
  "${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${prefix}" --config "${build_type}")
file(GLOB_RECURSE installed_config "${prefix}/*/objsearchConfig.cmake")
list(LENGTH installed_config n)
if(NOT n EQUAL 1)
  message(FATAL_ERROR "cmake_export: expected one objsearchConfig.cmake under ${prefix}, found: ${installed_config}")
endif()
get_filename_component(installed_config_dir "${installed_config}" DIRECTORY)
check_consumer(install "${consumer_src}" "${installed_config_dir}" "-DCMAKE_PREFIX_PATH=${prefix}")
check_consumer(install-core "${consumer_src}/core" "${installed_config_dir}" "-DCMAKE_PREFIX_PATH=${prefix}")

# (ii) against the build tree
check_consumer(build-tree "${consumer_src}" "${BUILD_DIR}" "-Dobjsearch_DIR=${BUILD_DIR}")
check_consumer(build-tree-core "${consumer_src}/core" "${BUILD_DIR}" "-Dobjsearch_DIR=${BUILD_DIR}")
