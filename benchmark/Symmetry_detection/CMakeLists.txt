add_executable(benchmark_core benchmark_core.cpp)
sd_program(benchmark_core)
target_link_libraries(benchmark_core PRIVATE benchmark::benchmark)

add_executable(benchmark_stages benchmark_stages.cpp)
sd_program(benchmark_stages)
target_include_directories(benchmark_stages PRIVATE ${CMAKE_SOURCE_DIR}/test/Symmetry_detection)

# the manual's figure of the voting cloud of a rotational orbit
add_executable(orbit_figure orbit_figure.cpp)
sd_program(orbit_figure)

add_executable(benchmark_pipeline benchmark_pipeline.cpp)
sd_program(benchmark_pipeline)
target_include_directories(benchmark_pipeline PRIVATE ${CMAKE_SOURCE_DIR}/test/Symmetry_detection)

# recall and precision against vertex noise, on scenes with exact ground truth
add_executable(benchmark_noise benchmark_noise.cpp)
sd_program(benchmark_noise)
target_include_directories(benchmark_noise PRIVATE ${CMAKE_SOURCE_DIR}/test/Symmetry_detection)

# point groups of CGAL's meshes against the brute force of the test code
add_executable(benchmark_groups benchmark_groups.cpp)
sd_program(benchmark_groups)
target_include_directories(benchmark_groups PRIVATE ${CMAKE_SOURCE_DIR}/test/Symmetry_detection)

# similarities between copies of different sizes (ratios up to 16)
add_executable(benchmark_scales benchmark_scales.cpp)
sd_program(benchmark_scales)
target_include_directories(benchmark_scales PRIVATE ${CMAKE_SOURCE_DIR}/test/Symmetry_detection)
