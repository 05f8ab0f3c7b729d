# One test executable per area (CGAL + Eigen compile slowly).
find_package(GTest REQUIRED)
include(GoogleTest)

function(sd_test name)
  add_executable(${name} ${ARGN})
  sd_program(${name})
  target_link_libraries(${name} PRIVATE GTest::gtest GTest::gtest_main)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

sd_test(test_lie_algebra test_lie_algebra.cpp)
# with CGAL's preconditions and assertions on, as in a debug build: its tests
# see the package's preconditions as CGAL failures, the others as
# std::invalid_argument (release)
target_compile_definitions(test_lie_algebra PRIVATE CGAL_DEBUG)

add_test(NAME consumer_project_builds_against_installed_package
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
                 -P ${CMAKE_SOURCE_DIR}/cmake/test_consumer.cmake)
# (CTest starts the costliest first: this one-core compile of 3.5 minutes,
# started last, ran alone at the end of CI's suite)
set_tests_properties(consumer_project_builds_against_installed_package PROPERTIES COST 1000)

sd_test(test_detection test_detection.cpp)

sd_test(test_symmetries test_symmetries.cpp)

if(TARGET detect_symmetries)
  add_test(NAME command_line_rejects_bad_input
           COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:detect_symmetries> -DWORK=${CMAKE_BINARY_DIR}/cli_errors
                   -P ${CMAKE_SOURCE_DIR}/cmake/test_cli_errors.cmake)
  add_test(NAME command_line_default_model
           COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:detect_symmetries> -DWORK=${CMAKE_BINARY_DIR}
                   -P ${CMAKE_SOURCE_DIR}/cmake/test_cli_default.cmake)
  add_test(NAME command_line_point_set_without_normals
           COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:detect_symmetries> -DWORK=${CMAKE_BINARY_DIR}/cli_points
                   -DMESH=${CGAL_DATA_DIR}/meshes/turbine.off -P ${CMAKE_SOURCE_DIR}/cmake/test_cli_points.cmake)
endif()

sd_test(test_orbits test_orbits.cpp)

# The fuzz target of the program's input path and of the library
# (fuzz_detect_symmetries.cpp, with the program's read_input.h): its corpus
# and seeded mutations of it, driven by fuzz_replay.cpp; built with
# libFuzzer instead by scripts/fuzz.sh (-DSYMMETRY_DETECTION_FUZZ=ON, Clang).
add_executable(fuzz_replay fuzz_replay.cpp fuzz_detect_symmetries.cpp)
sd_program(fuzz_replay)
target_include_directories(fuzz_replay PRIVATE ${CMAKE_SOURCE_DIR}/examples/Symmetry_detection)
# (400 mutations take about 4 s; the sanitized build is about 10 times
# slower, and replays other mutations: another seed)
if(SYMMETRY_DETECTION_SANITIZE)
  set(fuzz_mutations 200)
  set(fuzz_seed 2)
else()
  set(fuzz_mutations 400)
  set(fuzz_seed 1)
endif()
add_test(NAME fuzz_corpus_and_mutations
         COMMAND fuzz_replay ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_corpus --mutations ${fuzz_mutations} --seed ${fuzz_seed}
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})

option(SYMMETRY_DETECTION_FUZZ "Build the libFuzzer target fuzz_detect_symmetries (Clang)" OFF)
if(SYMMETRY_DETECTION_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "SYMMETRY_DETECTION_FUZZ needs Clang (libFuzzer)")
  endif()
  add_executable(fuzz_detect_symmetries fuzz_detect_symmetries.cpp)
  sd_program(fuzz_detect_symmetries)
  target_include_directories(fuzz_detect_symmetries PRIVATE ${CMAKE_SOURCE_DIR}/examples/Symmetry_detection)
  target_compile_options(fuzz_detect_symmetries PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_detect_symmetries PRIVATE -fsanitize=fuzzer)
endif()
