# Project-wide compile flags and a helper that makes one static library per
# source folder, so each module (sea, hull, physics, ...) builds on its own.

set(COXSWAIN_WARNINGS -Wall -Wextra -Wpedantic)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  list(APPEND COXSWAIN_WARNINGS -Wshadow=local)  # GCC's spelling (the fuzz build uses clang)
endif()
list(APPEND COXSWAIN_WARNINGS -Wno-unused-parameter)
if(COXSWAIN_WERROR)
  list(APPEND COXSWAIN_WARNINGS -Werror)
endif()

# coxswain_module(NAME DIR [DEPS ...]) builds every .cpp in DIR into the static
# library NAME. Headers are included as "sea/gerstner.h" relative to the
# folder above DIR (shared/ or server/).
function(coxswain_module name dir)
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
  if(srcs)
    add_library(${name} STATIC ${srcs})
    target_include_directories(${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
    target_compile_options(${name} PRIVATE ${COXSWAIN_WARNINGS})
    target_link_libraries(${name} PUBLIC ${ARGN})
  else()
    add_library(${name} INTERFACE)
    target_include_directories(${name} INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
    target_link_libraries(${name} INTERFACE ${ARGN})
  endif()
endfunction()

# coxswain_program(NAME SOURCE... LIBS ...) builds a command-line program.
function(coxswain_program name)
  cmake_parse_arguments(P "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${P_SOURCES})
  target_compile_options(${name} PRIVATE ${COXSWAIN_WARNINGS})
  target_link_libraries(${name} PRIVATE ${P_LIBS})
endfunction()
