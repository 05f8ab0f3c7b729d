add_executable(lie_algebra_orbit lie_algebra_orbit.cpp)
sd_program(lie_algebra_orbit)

# The command-line program (build/bin/detect_symmetries); its JSON is
# written with nlohmann::json (Debian: nlohmann-json3-dev).
find_package(nlohmann_json 3 REQUIRED)
add_executable(detect_symmetries detect_symmetries.cpp)
sd_program(detect_symmetries)
target_link_libraries(detect_symmetries PRIVATE nlohmann_json::nlohmann_json)
