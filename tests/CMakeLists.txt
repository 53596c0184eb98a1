find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
include(GoogleTest)

# One test program per module folder: tests/<module>/*_test.cpp -> test_<module>.
function(coxswain_tests module)
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/*_test.cpp)
  if(NOT srcs)
    return()
  endif()
  add_executable(test_${module} ${srcs})
  target_compile_options(test_${module} PRIVATE ${COXSWAIN_WARNINGS} ${COXSWAIN_TEST_CXX_FLAGS})
  target_compile_definitions(test_${module} PRIVATE
    COXSWAIN_SOURCE_DIR="${PROJECT_SOURCE_DIR}" COXSWAIN_BINARY_DIR="${PROJECT_BINARY_DIR}")
  target_link_libraries(test_${module} PRIVATE ${ARGN} GTest::gtest GTest::gmock GTest::gtest_main)
  gtest_discover_tests(test_${module} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${module})
endfunction()

coxswain_tests(sea coxswain_sea)
coxswain_tests(hull coxswain_hull)
coxswain_tests(boat coxswain_boat)
coxswain_tests(course coxswain_course)
coxswain_tests(physics coxswain_physics coxswain_motion)
coxswain_tests(motion coxswain_motion coxswain_motion_udp)
coxswain_tests(tools coxswain_physics nlohmann_json::nlohmann_json opencv_core opencv_imgcodecs)
if(TARGET test_tools)
  add_dependencies(test_tools coxswain-sim)  # the tests run the program
endif()

# --- networked server tests (issue 3) below this line ---

# The web console in a real browser (Debian's chromium, playwright-core from
# web/node_modules) against the real coxswain-server: tests/web/*.test.mjs,
# one ctest per file, screenshots in <build>/test-output/web/.
if(COXSWAIN_BUILD_WEB)
  file(GLOB web_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/web/*.test.mjs)
  foreach(t ${web_tests})
    get_filename_component(stem ${t} NAME)
    string(REPLACE ".test.mjs" "" stem ${stem})
    add_test(NAME web_${stem} COMMAND ${COXSWAIN_NODE} --test --test-reporter=spec ${t})
    set_tests_properties(web_${stem} PROPERTIES LABELS web TIMEOUT 400
      RESOURCE_LOCK chromium  # one browser at a time: the machine has two cores
      ENVIRONMENT "COXSWAIN_BIN_DIR=${PROJECT_BINARY_DIR};COXSWAIN_SOURCE_DIR=${PROJECT_SOURCE_DIR};COXSWAIN_TEST_OUTPUT=${PROJECT_BINARY_DIR}/test-output/web")
  endforeach()
endif()

# deploy/demo.sh with its ports taken (tests/deploy, Node's test runner, no
# browser): it must stop with a clear message and start no helm.
if(COXSWAIN_BUILD_WEB)
  add_test(NAME deploy_demo_ports COMMAND ${COXSWAIN_NODE} --test --test-reporter=spec
           ${CMAKE_CURRENT_SOURCE_DIR}/deploy/demo_ports.test.mjs)
  set_tests_properties(deploy_demo_ports PROPERTIES LABELS deploy TIMEOUT 200
    ENVIRONMENT "COXSWAIN_BIN_DIR=${PROJECT_BINARY_DIR};COXSWAIN_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endif()

# The console built by Debian 12's own nodejs 18.20, unpacked from its .deb
# into a temp prefix (tests/deploy/debian_node.sh; skipped, saying why, when
# apt cannot download or no mount namespace can be made).
if(COXSWAIN_BUILD_WEB)
  add_test(NAME deploy_debian_node COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/deploy/debian_node.sh)
  set_tests_properties(deploy_debian_node PROPERTIES LABELS deploy TIMEOUT 600 SKIP_RETURN_CODE 77
    ENVIRONMENT "COXSWAIN_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endif()

# `cmake --install` into a temp DESTDIR: the layout, systemd-analyze verify of
# the units, the installed server serving its console and /healthz
# (tests/deploy/install.sh); needs the whole build (it installs every program).
if(COXSWAIN_BUILD_WEB)  # it checks the installed console
  add_test(NAME deploy_install COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/deploy/install.sh)
  set_tests_properties(deploy_install PROPERTIES LABELS deploy TIMEOUT 300 SKIP_RETURN_CODE 77
    ENVIRONMENT "COXSWAIN_BIN_DIR=${PROJECT_BINARY_DIR};COXSWAIN_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endif()
# A centre by configuration alone: server, channel and helm in three network
# namespaces (root; skipped, saying why, where namespaces cannot be made).
if(TARGET coxswain-channel)
  add_test(NAME deploy_centre_netns COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/deploy/centre_netns.sh)
  set_tests_properties(deploy_centre_netns PROPERTIES LABELS deploy TIMEOUT 400 SKIP_RETURN_CODE 77
    ENVIRONMENT "COXSWAIN_BIN_DIR=${PROJECT_BINARY_DIR};COXSWAIN_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endif()

# Benchmarks: tests/bench/<name>_bench.cpp -> bench_<name> (Google Benchmark).
file(GLOB bench_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/*_bench.cpp)
foreach(src ${bench_srcs})
  get_filename_component(stem ${src} NAME_WE)
  string(REPLACE "_bench" "" stem ${stem})
  add_executable(bench_${stem} ${src})
  target_compile_options(bench_${stem} PRIVATE ${COXSWAIN_WARNINGS})
  target_link_libraries(bench_${stem} PRIVATE coxswain_physics coxswain_motion benchmark::benchmark)
endforeach()
# The DIS benchmark: PDUs encoded/decoded, the send check (tests/bench/dis_bench.cpp).
if(TARGET bench_dis)
  target_link_libraries(bench_dis PRIVATE coxswain_dis)
endif()
# The physics benchmark includes Simbody directly (its baseline) and steps on the server's pool.
if(TARGET bench_physics)
  target_link_libraries(bench_physics PRIVATE SimTKsimbody coxswain_server)
endif()
coxswain_tests(protocol coxswain_protocol)
# Drills and scoring: pure runs on synthetic tracks, scenario files, and the
# helm's autopilot driving the World's boats through the seed 000 drills.
coxswain_tests(exercise coxswain_exercise coxswain_server coxswain_helm)
# Trainee results in SQLite and in a real PostgreSQL the tests start
# (versioned schema, queries, reopening, a database down under the server).
coxswain_tests(results coxswain_results coxswain_server SQLite::SQLite3 PostgreSQL::PostgreSQL)
coxswain_tests(net coxswain_net coxswain_client_common)
target_link_libraries(test_net PRIVATE coxswain_server coxswain_helm coxswain_instructor)
# The CLI tests run the real programs.
add_dependencies(test_net coxswain-instructor coxswain-helm coxswain-server)
# The fault and restart tests (tests/net/fault_test.cpp, restart_test.cpp)
# run the real channel too.
if(TARGET coxswain-channel)
  add_dependencies(test_net coxswain-channel)
endif()
# HTTP + WebSocket on the web port, against the real in-process server and
# the real program (tests/web_server); shares tests/net/test_server.h.
coxswain_tests(web_server coxswain_server coxswain_web coxswain_client_common)
if(TARGET test_web_server)
  target_include_directories(test_web_server PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/net)
  add_dependencies(test_web_server coxswain-server)
endif()
# bench_net (tests/bench/net_bench.cpp) is a harness with its own main: it
# runs the real coxswain-server as a child and drives it over loopback.
if(TARGET bench_net)
  target_link_libraries(bench_net PRIVATE coxswain_client_common coxswain_plot)
  target_compile_definitions(bench_net PRIVATE
    COXSWAIN_BENCH_SERVER="$<TARGET_FILE:coxswain-server>")
  add_dependencies(bench_net coxswain-server)
endif()

# --- visual channel (issue 5) ---
coxswain_tests(channel coxswain_channel)
if(TARGET test_channel)
  # The program tests run coxswain-channel; the live test also coxswain-server
  # (built by the full build; the test skips, saying so, where it is missing).
  add_dependencies(test_channel coxswain-channel)
  # The video relay test subscribes to the channel's frames through the server.
  target_link_libraries(test_channel PRIVATE coxswain_client_common)
  # The replay test writes a recording file and runs coxswain-server --replay.
  target_link_libraries(test_channel PRIVATE coxswain_recording)
  add_dependencies(test_channel coxswain-server)
endif()
if(TARGET bench_channel)
  target_link_libraries(bench_channel PRIVATE coxswain_channel coxswain_boat)
endif()
# Seek in a one-hour recording (the server's replay: index and player).
if(TARGET bench_replay)
  target_link_libraries(bench_replay PRIVATE coxswain_server)
endif()

# --- recording (issue 6) ---
coxswain_tests(recording coxswain_recording coxswain_server coxswain_client_common)
# The crash and CLI tests run the real programs.
add_dependencies(test_recording coxswain-server coxswain-instructor coxswain-recording)

# --- debrief (issue 11) ---
# coxswain-debrief on recordings of the real (in-process) server; debrief
# jobs in the server with the web port's Range answers.
coxswain_tests(debrief coxswain_debrief coxswain_server coxswain_client_common)
if(TARGET test_debrief)
  add_dependencies(test_debrief coxswain-debrief)
endif()
if(TARGET bench_debrief)
  # It records its exercise with the tests' helper (tests/debrief), which uses gtest checks.
  target_link_libraries(bench_debrief PRIVATE coxswain_debrief coxswain_server coxswain_client_common GTest::gtest)
  target_compile_definitions(bench_debrief PRIVATE COXSWAIN_BINARY_DIR="${PROJECT_BINARY_DIR}")
  add_dependencies(bench_debrief coxswain-debrief)
endif()

# Scoring's cost per loop wake-up (tests/bench/exercise_bench.cpp).
if(TARGET bench_exercise)
  target_link_libraries(bench_exercise PRIVATE coxswain_exercise)
endif()

# --- soak (issue 14): the real server for a long run under random clients ---
# tests/soak/soak.cpp; the 3-minute form runs in ctest (label soak), the long
# form is a command in docs/testing.md.
add_executable(soak soak/soak.cpp)
target_compile_options(soak PRIVATE ${COXSWAIN_WARNINGS})
target_compile_definitions(soak PRIVATE
  COXSWAIN_SOURCE_DIR="${PROJECT_SOURCE_DIR}" COXSWAIN_BINARY_DIR="${PROJECT_BINARY_DIR}")
target_link_libraries(soak PRIVATE coxswain_client_common coxswain_instructor coxswain_recording
  CLI11::CLI11 nlohmann_json::nlohmann_json)
add_dependencies(soak coxswain-server coxswain-helm)
add_test(NAME soak_short COMMAND soak --wall-seconds 180 --seed 1
         --out ${PROJECT_BINARY_DIR}/test-output/soak)
set_tests_properties(soak_short PROPERTIES LABELS soak TIMEOUT 420)

# DIS (tests/dis): codec, geodesy, dead reckoning, and the real server's PDUs
# on loopback (tshark when it can capture) and PDUs from other simulators.
coxswain_tests(dis coxswain_dis coxswain_server coxswain_client_common)
if(TARGET test_dis)
  target_include_directories(test_dis PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/net)
endif()
# PDUs from an independent encoder (npm open-dis, in web/node_modules) to the
# real server; the State read back with the real instructor CLI.
if(COXSWAIN_BUILD_WEB)
  add_test(NAME dis_open_dis COMMAND ${COXSWAIN_NODE} --test --test-reporter=spec
           ${CMAKE_CURRENT_SOURCE_DIR}/dis/open_dis.test.mjs)
  set_tests_properties(dis_open_dis PROPERTIES LABELS dis TIMEOUT 200
    ENVIRONMENT "COXSWAIN_BIN_DIR=${PROJECT_BINARY_DIR};COXSWAIN_SOURCE_DIR=${PROJECT_SOURCE_DIR};COXSWAIN_TEST_OUTPUT=${PROJECT_BINARY_DIR}/test-output/web")
endif()
