add_executable(lie_algebra_orbit lie_algebra_orbit.cpp)
sd_program(lie_algebra_orbit)

# The command-line program (build/bin/detect_symmetries).
add_executable(detect_symmetries detect_symmetries.cpp)
sd_program(detect_symmetries)
