# Tests mirror the source folders: one GoogleTest executable per library folder.
include(GoogleTest)

add_library(etasim_test_support STATIC test_support.cpp)
target_link_libraries(etasim_test_support PUBLIC etasim::sim GTest::gtest GTest::gmock etasim::warnings)
target_include_directories(etasim_test_support PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_compile_definitions(etasim_test_support PUBLIC
  ETASIM_BINARY="$<TARGET_FILE:etasim>"
  ETASIM_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  ETASIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# etasim_test(NAME SOURCES...): a test executable whose gtest cases become ctest tests.
function(etasim_test name)
  if(NOT ARGN)
    return()
  endif()
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE etasim_test_support GTest::gtest_main)
  add_dependencies(${name} etasim)
  # Each test carries its executable's name as a label: .ci/run reruns the sensor, trial and
  # CLI tests on the baseline ISA path by label (scripts/test-baseline.sh).
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300 LABELS ${name})
endfunction()

file(GLOB SCENES_TESTS CONFIGURE_DEPENDS scenes/*_test.cpp)
file(GLOB SENSORS_TESTS CONFIGURE_DEPENDS sensors/*_test.cpp)
file(GLOB DETECTORS_TESTS CONFIGURE_DEPENDS detectors/*_test.cpp)
file(GLOB TRIALS_TESTS CONFIGURE_DEPENDS trials/*_test.cpp)
file(GLOB SIM_TESTS CONFIGURE_DEPENDS sim/*_test.cpp)
etasim_test(scenes_tests ${SCENES_TESTS})
etasim_test(sensors_tests ${SENSORS_TESTS})
etasim_test(detectors_tests ${DETECTORS_TESTS})
etasim_test(trials_tests ${TRIALS_TESTS})
etasim_test(sim_tests ${SIM_TESTS})

if(ETASIM_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(etasim_microbench bench/sensor_benchmarks.cpp)
  target_link_libraries(etasim_microbench PRIVATE etasim::sim benchmark::benchmark TBB::tbb etasim::warnings)
endif()

# The Slurm scale-out test (issue 14): a real one-node cluster, a 4-task job array of a small
# suite, merged and compared with the unsharded run; skipped (77) where no cluster can start.
add_test(NAME slurm_suite_array
  COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/slurm/slurm_suite_test.sh" "$<TARGET_FILE:etasim>" "${PROJECT_SOURCE_DIR}"
          "${CMAKE_CURRENT_SOURCE_DIR}/data/suites/tiny.yaml")
set_tests_properties(slurm_suite_array PROPERTIES LABELS slurm SKIP_RETURN_CODE 77 TIMEOUT 600)

# The soak test (issue 14): 2 000 trials in one process, RSS flat after warm-up. Label `soak`:
# minutes of CPU, so scripts/test.sh leaves it out unless asked (ETASIM_TEST_ARGS="-L soak").
# Its checker's own test (synthetic RSS series, milliseconds) runs by default.
add_test(NAME soak_2000_trials
  COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/soak/soak_test.sh" "$<TARGET_FILE:etasim>"
          "${CMAKE_CURRENT_SOURCE_DIR}/soak/soak.yaml")
set_tests_properties(soak_2000_trials PROPERTIES LABELS soak TIMEOUT 3600 RUN_SERIAL TRUE)
add_test(NAME soak_rss_check COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/soak/rss_check_test.sh")
set_tests_properties(soak_rss_check PROPERTIES LABELS soak_check)

# The stress suites (scenes/suites/stress-*.yaml), whole: about 25 CPU-seconds together, so
# every case and its expect bounds run (a --shard run checks none). Label `stress`: left out
# of scripts/test.sh's default run, run by .ci/run.
foreach(suite stress-lighting stress-occlusion)
  add_test(NAME suite_${suite}
    COMMAND sh -c "rm -rf \"$1\" && exec \"$0\" suite \"$2\" --quiet --jobs 2 --out \"$1\""
            "$<TARGET_FILE:etasim>" "${CMAKE_CURRENT_BINARY_DIR}/${suite}"
            "${PROJECT_SOURCE_DIR}/scenes/suites/${suite}.yaml")
  set_tests_properties(suite_${suite} PROPERTIES LABELS stress TIMEOUT 180)
endforeach()

# The `ci` suite itself (scenes/suites/ci.yaml: every device preset on its own scene, paired
# with walking without it), whole, in the default run: the gate a change must pass (issue 14).
# About 40 s wall at --jobs 2 on 2 idle cores.
add_test(NAME suite_ci
  COMMAND sh -c "rm -rf \"$1\" && exec \"$0\" suite \"$2\" --quiet --jobs 2 --out \"$1\""
          "$<TARGET_FILE:etasim>" "${CMAKE_CURRENT_BINARY_DIR}/ci-suite"
          "${PROJECT_SOURCE_DIR}/scenes/suites/ci.yaml")
set_tests_properties(suite_ci PROPERTIES LABELS ci_suite TIMEOUT 600)
