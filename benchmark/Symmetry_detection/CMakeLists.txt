add_executable(benchmark_core benchmark_core.cpp)
sd_program(benchmark_core)
target_link_libraries(benchmark_core PRIVATE benchmark::benchmark)

add_executable(benchmark_stages benchmark_stages.cpp)
sd_program(benchmark_stages)
target_include_directories(benchmark_stages PRIVATE ${CMAKE_SOURCE_DIR}/test/Symmetry_detection)
