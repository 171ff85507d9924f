# A tiny consumer of the exported objsearch package, built by run.cmake
# against an install tree (CMAKE_PREFIX_PATH) and against the build tree
# (objsearch_DIR).
cmake_minimum_required(VERSION 3.20)
project(objsearch_consumer LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

find_package(objsearch 0.1 REQUIRED)
message(STATUS "objsearch ${objsearch_VERSION} from ${objsearch_DIR}")

add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE objsearch::objsearch)
