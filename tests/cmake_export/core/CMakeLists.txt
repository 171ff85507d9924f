# A consumer of objsearch::core alone: a planner of a user's own needs no
# geometry library. run.cmake checks that its link line names none.
cmake_minimum_required(VERSION 3.20)
project(objsearch_core_consumer LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

find_package(objsearch 0.1 REQUIRED COMPONENTS core)
if(TARGET objsearch::scene)
  message(FATAL_ERROR "find_package(objsearch COMPONENTS core) loaded objsearch::scene too")
endif()

add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE objsearch::core)
