cmake_minimum_required(VERSION 3.22)
project(SplinePost VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Quadratic B-spline fitting and time-optimal feedrate planning for CNC G01 programs")

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

option(SPLINEPOST_BUILD_TESTS "Build the GoogleTest suite" ON)
option(SPLINEPOST_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)

# Warnings on and clean, for our own targets only.
add_library(splinepost_warnings INTERFACE)
target_compile_options(splinepost_warnings INTERFACE -Wall -Wextra -Wpedantic)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(Qt5 5.15 REQUIRED COMPONENTS Core)

add_subdirectory(core)
add_subdirectory(app)
add_subdirectory(ui)
add_subdirectory(resources)
add_subdirectory(translations)
add_subdirectory(packaging)

if(SPLINEPOST_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
