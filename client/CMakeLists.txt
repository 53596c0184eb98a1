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

# --- visual channel (issue 5) ---
# Renderer library (no sockets): OSMesa GL 4.5 core context, sea, boats, cameras,
# encoders. The OSMesa library exports the GL entry points itself.
find_library(COXSWAIN_OSMESA_LIBRARY NAMES OSMesa REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio)
file(GLOB cox_channel_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/channel/*.cpp)
list(REMOVE_ITEM cox_channel_srcs ${CMAKE_CURRENT_SOURCE_DIR}/channel/main.cpp)
add_library(coxswain_channel STATIC ${cox_channel_srcs})
target_include_directories(coxswain_channel PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(coxswain_channel PRIVATE ${COXSWAIN_WARNINGS})
target_link_libraries(coxswain_channel PUBLIC coxswain_sea coxswain_hull coxswain_boat
  coxswain_protocol coxswain_course ${OpenCV_LIBS} ${COXSWAIN_OSMESA_LIBRARY} nlohmann_json::nlohmann_json
  spdlog::spdlog
  Threads::Threads)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/channel/main.cpp)
  coxswain_program(coxswain-channel SOURCES channel/main.cpp
    LIBS coxswain_channel coxswain_client_common coxswain_protocol CLI11::CLI11)
endif()

# --- debrief (issue 11) ---
# coxswain-debrief: a recording -> video with HUD, plots, CSV, summary. Links
# the recording reader (no sockets, no physics) and the channel renderer.
file(GLOB cox_debrief_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/debrief/*.cpp)
list(REMOVE_ITEM cox_debrief_srcs ${CMAKE_CURRENT_SOURCE_DIR}/debrief/main.cpp)
add_library(coxswain_debrief STATIC ${cox_debrief_srcs})
target_include_directories(coxswain_debrief PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(coxswain_debrief PRIVATE ${COXSWAIN_WARNINGS})
target_link_libraries(coxswain_debrief PUBLIC coxswain_channel coxswain_recording coxswain_plot)
coxswain_program(coxswain-debrief SOURCES debrief/main.cpp
  LIBS coxswain_debrief CLI11::CLI11 spdlog::spdlog nlohmann_json::nlohmann_json)
