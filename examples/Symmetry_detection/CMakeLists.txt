# The examples, one idea each, and the command-line program. In the
# package's tree they are built with it (and run by CTest); on their own,
# against an installed package:
#   cmake -S examples/Symmetry_detection -B build-examples -DCMAKE_PREFIX_PATH=<prefix>
# The examples read CGAL's data set through CGAL::data_file_path() (the
# environment variable CGAL_DATA_DIR), or the file given as argument.
if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  cmake_minimum_required(VERSION 3.18)
  project(Symmetry_detection_examples LANGUAGES CXX)
  set(CMAKE_CXX_STANDARD 17)
  find_package(CGAL_Symmetry_detection 0.1 REQUIRED)
  find_package(TBB QUIET)
  if(TBB_FOUND)
    include(CGAL_TBB_support)
  endif()
  enable_testing()
  function(sd_program target)
    target_link_libraries(${target} PRIVATE CGAL::Symmetry_detection)
    if(TARGET CGAL::TBB_support)
      target_link_libraries(${target} PRIVATE CGAL::TBB_support)
    endif()
  endfunction()
endif()

set(examples
  minimal_surface_mesh               # the symmetries of a Surface_mesh, in its own types
  point_set_with_estimated_normals   # a Point_set_3 without normals: estimated, oriented, detected
  gear_orbits                        # the orbits of a gear: one generator, its order
  detection_parameters               # CGAL's and the package's named parameters
  progress_and_cancellation          # CGAL's callback: progress, and a time budget
  write_regions                      # the regions in a coloured PLY file
  stages_one_by_one                  # sampling, pairing and clustering, one call each
  baseline_beside_lie_algebra        # the paper's R^7 baseline through the same entry point
  lie_algebra_orbit)                 # the Lie-algebra core on a rotational orbit
foreach(example ${examples})
  add_executable(${example} ${example}.cpp)
  sd_program(${example})
  if(NOT DEFINED SYMMETRY_DETECTION_BUILD_TESTS OR SYMMETRY_DETECTION_BUILD_TESTS)
    set(arguments "")
    if(example STREQUAL "baseline_beside_lie_algebra" AND DEFINED CGAL_DATA_DIR)
      # its six detections on a smaller part than its default, pinion.off (CI's time is bounded)
      set(arguments "${CGAL_DATA_DIR}/meshes/cross.off")
    endif()
    add_test(NAME example_${example} COMMAND ${example} ${arguments})
    if(DEFINED CGAL_DATA_DIR)
      set_tests_properties(example_${example} PROPERTIES ENVIRONMENT "CGAL_DATA_DIR=${CGAL_DATA_DIR}")
    endif()
  endif()
endforeach()
if(NOT CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  set(SD_EXAMPLES ${examples} PARENT_SCOPE) # (the programs CI builds)
endif()

# The command-line program (build/bin/detect_symmetries); its JSON is
# written with nlohmann::json (Debian: nlohmann-json3-dev).
find_package(nlohmann_json 3 REQUIRED)
add_executable(detect_symmetries detect_symmetries.cpp)
sd_program(detect_symmetries)
target_link_libraries(detect_symmetries PRIVATE nlohmann_json::nlohmann_json)
