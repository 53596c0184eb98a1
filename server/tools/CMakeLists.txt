file(GLOB sim_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/sim/*.cpp)
coxswain_program(coxswain-sim SOURCES ${sim_srcs}
  LIBS coxswain_physics coxswain_motion coxswain_plot CLI11::CLI11 spdlog::spdlog opencv_core opencv_imgproc opencv_imgcodecs)
target_include_directories(coxswain-sim PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
coxswain_program(coxswain-recording SOURCES recording/main.cpp
  LIBS coxswain_recording CLI11::CLI11 nlohmann_json::nlohmann_json)
