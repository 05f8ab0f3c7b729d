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

add_test(NAME consumer_project_builds_against_installed_package
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
                 -P ${CMAKE_SOURCE_DIR}/cmake/test_consumer.cmake)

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
