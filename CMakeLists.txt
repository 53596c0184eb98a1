cmake_minimum_required(VERSION 3.25)
project(coxswain VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(COXSWAIN_WERROR "Treat compiler warnings as errors" OFF)
option(COXSWAIN_BUILD_TESTS "Build tests and benchmarks" ON)

include(cmake/coxswain.cmake)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Simbody REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(spdlog REQUIRED)
find_package(CLI11 REQUIRED)
find_package(assimp REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)

add_subdirectory(shared)
add_subdirectory(protocol)
add_subdirectory(server)
add_subdirectory(client)

if(COXSWAIN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
