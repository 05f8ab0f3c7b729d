# a benchmark that builds the scenes of the test code
function(sd_benchmark name)
  add_executable(${name} ${name}.cpp)
  sd_program(${name})
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR}/test/Symmetry_detection)
endfunction()

# the core's micro-benchmarks (Google Benchmark)
find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(benchmark_core benchmark_core.cpp)
  sd_program(benchmark_core)
  target_link_libraries(benchmark_core PRIVATE benchmark::benchmark)
else()
  message(STATUS "Google Benchmark not found: benchmark_core is not built")
endif()

sd_benchmark(benchmark_stages)

# the manual's figure of the voting cloud of a rotational orbit
add_executable(orbit_figure orbit_figure.cpp)
sd_program(orbit_figure)

sd_benchmark(benchmark_pipeline)

# recall and precision against vertex noise, on scenes with exact ground truth
sd_benchmark(benchmark_noise)

# point groups of CGAL's meshes against the brute force of the test code
sd_benchmark(benchmark_groups)

# similarities between copies of different sizes (ratios up to 16)
sd_benchmark(benchmark_scales)

# how soon a cancelled detection returns
sd_benchmark(benchmark_cancellation)

# the hardest inputs: continua of symmetries, near-symmetries, nothing to find
sd_benchmark(benchmark_worst_cases)

# the paper's experiments beside the R^7 baseline: Markdown tables and SVG
# plots (doc/Symmetry_detection/reproduction/ is its full run); CTest runs
# its small configuration
sd_benchmark(reproduce_paper)
if(SYMMETRY_DETECTION_BUILD_TESTS)
  add_test(NAME reproduce_paper_quick
           COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:reproduce_paper>
                   -DWORK=${CMAKE_BINARY_DIR}/reproduction_quick -P ${CMAKE_SOURCE_DIR}/cmake/test_reproduce_paper.cmake)
  set_tests_properties(reproduce_paper_quick PROPERTIES ENVIRONMENT "CGAL_DATA_DIR=${CGAL_DATA_DIR}" COST 100)
endif()
