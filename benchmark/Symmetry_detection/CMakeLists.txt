add_executable(benchmark_core benchmark_core.cpp)
sd_program(benchmark_core)
target_link_libraries(benchmark_core PRIVATE benchmark::benchmark)

add_executable(benchmark_sampling benchmark_sampling.cpp)
sd_program(benchmark_sampling)
target_include_directories(benchmark_sampling PRIVATE ${CMAKE_SOURCE_DIR}/test/Symmetry_detection)
