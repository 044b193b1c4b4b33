cmake_minimum_required(VERSION 3.22)
project(IndoorKit VERSION 0.1.0 LANGUAGES CXX)

# Never force a build type; a multi-config-free default is set only when none is given.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  message(STATUS "IndoorKit: no CMAKE_BUILD_TYPE given; pass -DCMAKE_BUILD_TYPE=Release for speed")
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(INDOORKIT_BUILD_TESTS "Build the tests" ON)
option(INDOORKIT_BUILD_BENCHMARKS "Build the benchmarks" ON)
option(INDOORKIT_HEADER_CHECK "Check that every public header compiles on its own" ON)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake /usr/share/cmake/geographiclib)
include(IndoorKitHelpers)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(GeographicLib REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(LibXml2 REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(CLI11 REQUIRED)
find_package(Boost 1.74 REQUIRED)
find_package(PkgConfig REQUIRED)

add_subdirectory(navmodel)
add_subdirectory(export)
add_subdirectory(plans)
add_subdirectory(refine)
add_subdirectory(samples)
add_subdirectory(cli)

if(INDOORKIT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
