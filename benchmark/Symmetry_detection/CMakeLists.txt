# a benchmark that builds the scenes of the test code
function(sd_benchmark name)
  add_executable(${name} ${name}.cpp)
  sd_program(${name})
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR}/test/Symmetry_detection)
endfunction()

add_executable(benchmark_core benchmark_core.cpp)
sd_program(benchmark_core)
target_link_libraries(benchmark_core PRIVATE benchmark::benchmark)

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
