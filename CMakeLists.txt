cmake_minimum_required(VERSION 3.25)
project(coxswain VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(COXSWAIN_WERROR "Treat compiler warnings as errors" OFF)
option(COXSWAIN_BUILD_TESTS "Build tests and benchmarks" ON)
option(COXSWAIN_BUILD_WEB "Build the web console (needs Node.js and npm)" ON)
# libFuzzer targets (tests/fuzz; built in the `asan` tree, build preset `fuzz`: clang with -fsanitize=fuzzer).
option(COXSWAIN_FUZZ "Build the libFuzzer targets" OFF)
# The sanitizer presets build the test programs' own sources at -O0: their code
# drives sockets and checks answers, it is not what the sanitizers time, and
# clang then builds them in half the time (the libraries keep -O2).
set(COXSWAIN_TEST_CXX_FLAGS "" CACHE STRING "Extra compile flags for tests/<module>/*_test.cpp")
# Where the built web console goes; coxswain-server serves it from here by default.
set(COXSWAIN_WEB_DIST ${CMAKE_BINARY_DIR}/web/dist)

include(cmake/coxswain.cmake)
# Install layout (FHS; cmake/install.cmake, docs/deploy.md): programs in
# bin/, the console, boats, scenarios and motion files in share/coxswain/,
# configs in /etc/coxswain (PREFIX/etc/coxswain for a prefix outside /usr),
# systemd units in lib/systemd/system.
include(GNUInstallDirs)
set(COXSWAIN_INSTALL_DATADIR "${CMAKE_INSTALL_DATADIR}/coxswain" CACHE STRING
    "coxswain's data folder, relative to the install prefix")
if(CMAKE_INSTALL_PREFIX MATCHES "^/usr(/local)?/?$")
  set(coxswain_default_confdir "/etc/coxswain")
else()
  set(coxswain_default_confdir "${CMAKE_INSTALL_SYSCONFDIR}/coxswain")
endif()
set(COXSWAIN_INSTALL_CONFDIR "${coxswain_default_confdir}" CACHE STRING
    "where the configs are installed (absolute, or relative to the prefix)")
set(COXSWAIN_INSTALL_UNITDIR "lib/systemd/system" CACHE STRING
    "systemd unit folder (absolute, or relative to the prefix)")

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Simbody REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(spdlog REQUIRED)
find_package(CLI11 REQUIRED)
find_package(assimp REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(Boost 1.74 REQUIRED COMPONENTS system)
find_package(Threads REQUIRED)
find_package(OpenSSL REQUIRED)  # TLS on the web port (https/wss; server/web/tls.h)
find_package(Protobuf REQUIRED)
find_package(SQLite3 REQUIRED)  # trainee results (server/results)
find_package(PostgreSQL REQUIRED)  # trainee results in a training centre's database (libpq)

add_subdirectory(shared)
add_subdirectory(protocol)
add_subdirectory(server)
add_subdirectory(client)
if(COXSWAIN_BUILD_WEB)
  add_subdirectory(web)
endif()

if(COXSWAIN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(COXSWAIN_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
include(cmake/install.cmake)
