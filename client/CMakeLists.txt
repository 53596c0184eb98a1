# Clients: shared connection code, helm (trainee), instructor CLI.
# Visual channel and debrief clients arrive with later issues.

# Connection to coxswain-server ("common/connection.h").
coxswain_module(coxswain_client_common common coxswain_protocol Boost::system Threads::Threads)

# coxswain-helm (trainee): inputs and autopilot as a library for the tests.
file(GLOB cox_helm_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/helm/*.cpp)
list(REMOVE_ITEM cox_helm_srcs ${CMAKE_CURRENT_SOURCE_DIR}/helm/main.cpp)
add_library(coxswain_helm STATIC ${cox_helm_srcs})
target_include_directories(coxswain_helm PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(coxswain_helm PRIVATE ${COXSWAIN_WARNINGS})
target_link_libraries(coxswain_helm PUBLIC coxswain_protocol)
coxswain_program(coxswain-helm SOURCES helm/main.cpp LIBS coxswain_helm coxswain_client_common CLI11::CLI11)

# coxswain-instructor: the command language as a library for the tests.
file(GLOB cox_instr_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/instructor/*.cpp)
list(REMOVE_ITEM cox_instr_srcs ${CMAKE_CURRENT_SOURCE_DIR}/instructor/main.cpp)
add_library(coxswain_instructor STATIC ${cox_instr_srcs})
target_include_directories(coxswain_instructor PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(coxswain_instructor PRIVATE ${COXSWAIN_WARNINGS})
target_link_libraries(coxswain_instructor PUBLIC coxswain_protocol CLI11::CLI11)
coxswain_program(coxswain-instructor SOURCES instructor/main.cpp
  LIBS coxswain_instructor coxswain_client_common)
