# CGAL Symmetry_detection: header-only package, with its tests, examples,
# benchmarks and documentation.
cmake_minimum_required(VERSION 3.18)
project(CGAL_Symmetry_detection VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# CGAL (header-only since 5.0) and Eigen, through CGAL's support targets.
find_package(CGAL 5.5 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
include(CGAL_Eigen3_support)
find_package(TBB QUIET)
if(TBB_FOUND)
  include(CGAL_TBB_support)
endif()

# ---- the package: an INTERFACE target and its install / export -----------
add_library(Symmetry_detection INTERFACE)
add_library(CGAL::Symmetry_detection ALIAS Symmetry_detection)
target_include_directories(Symmetry_detection INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(Symmetry_detection INTERFACE CGAL::CGAL CGAL::Eigen3_support)
target_compile_features(Symmetry_detection INTERFACE cxx_std_17)
set_target_properties(Symmetry_detection PROPERTIES EXPORT_NAME Symmetry_detection)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
set(SD_CONFIG_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/CGAL_Symmetry_detection)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS Symmetry_detection EXPORT CGAL_Symmetry_detectionTargets)
install(EXPORT CGAL_Symmetry_detectionTargets NAMESPACE CGAL:: DESTINATION ${SD_CONFIG_DIR})
configure_package_config_file(cmake/CGAL_Symmetry_detectionConfig.cmake.in
  ${CMAKE_BINARY_DIR}/CGAL_Symmetry_detectionConfig.cmake INSTALL_DESTINATION ${SD_CONFIG_DIR})
write_basic_package_version_file(${CMAKE_BINARY_DIR}/CGAL_Symmetry_detectionConfigVersion.cmake
  COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
install(FILES ${CMAKE_BINARY_DIR}/CGAL_Symmetry_detectionConfig.cmake
              ${CMAKE_BINARY_DIR}/CGAL_Symmetry_detectionConfigVersion.cmake
        DESTINATION ${SD_CONFIG_DIR})
install(FILES LICENSE DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/CGAL_Symmetry_detection)

# ---- CGAL's data set (Debian package libcgal-demo), extracted in the build tree
set(CGAL_DATA_ARCHIVE "/usr/share/doc/libcgal-dev/data.tar.gz" CACHE FILEPATH
    "CGAL's data set archive (from the Debian package libcgal-demo)")
set(CGAL_DATA_DIR "${CMAKE_BINARY_DIR}/data")
if(EXISTS "${CGAL_DATA_ARCHIVE}" AND NOT EXISTS "${CGAL_DATA_DIR}/meshes")
  message(STATUS "Extracting ${CGAL_DATA_ARCHIVE} into ${CMAKE_BINARY_DIR}")
  file(ARCHIVE_EXTRACT INPUT "${CGAL_DATA_ARCHIVE}" DESTINATION "${CMAKE_BINARY_DIR}")
elseif(NOT EXISTS "${CGAL_DATA_ARCHIVE}")
  message(WARNING "CGAL data set not found at ${CGAL_DATA_ARCHIVE} (install libcgal-demo): "
                  "tests on real meshes will fail.")
endif()

# Sanitizers for the package's own programs (tests, examples, benchmarks),
# e.g. -DSYMMETRY_DETECTION_SANITIZE=address,undefined: any report aborts
# the program (no recovery), so a test that triggers one fails.
set(SYMMETRY_DETECTION_SANITIZE "" CACHE STRING
    "Comma-separated -fsanitize= list for the package's programs (e.g. address,undefined); empty: none")
if(SYMMETRY_DETECTION_SANITIZE AND NOT CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  message(FATAL_ERROR "SYMMETRY_DETECTION_SANITIZE needs GCC or Clang")
endif()

# Common settings of the package's own programs.
function(sd_program target)
  target_link_libraries(${target} PRIVATE CGAL::Symmetry_detection)
  target_compile_definitions(${target} PRIVATE SYMMETRY_DETECTION_DATA_DIR="${CGAL_DATA_DIR}")
  if(TARGET CGAL::TBB_support)
    target_link_libraries(${target} PRIVATE CGAL::TBB_support)
  endif()
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(${target} PRIVATE -Wall -Wextra)
  endif()
  if(SYMMETRY_DETECTION_SANITIZE)
    set(flags -fsanitize=${SYMMETRY_DETECTION_SANITIZE} -fno-sanitize-recover=all -fno-omit-frame-pointer)
    target_compile_options(${target} PRIVATE ${flags})
    if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
      # GCC's flow analysis under the sanitizers' instrumentation warns on
      # CGAL's named-parameter defaults (false positives)
      target_compile_options(${target} PRIVATE -Wno-maybe-uninitialized)
    endif()
    target_link_options(${target} PRIVATE ${flags})
  endif()
endfunction()

option(SYMMETRY_DETECTION_BUILD_EXAMPLES "Build the examples and the command-line program" ON)
option(SYMMETRY_DETECTION_BUILD_TESTS "Build the tests" ON)
option(SYMMETRY_DETECTION_BUILD_BENCHMARKS "Build the benchmarks" ON)

if(SYMMETRY_DETECTION_BUILD_TESTS)
  enable_testing() # (before the examples: CTest runs them too)
endif()
if(SYMMETRY_DETECTION_BUILD_EXAMPLES)
  add_subdirectory(examples/Symmetry_detection)
endif()
if(SYMMETRY_DETECTION_BUILD_TESTS)
  add_subdirectory(test/Symmetry_detection)
endif()
if(SYMMETRY_DETECTION_BUILD_BENCHMARKS)
  add_subdirectory(benchmark/Symmetry_detection)
endif()

# ---- documentation: `cmake --build build --target doc` --------------------
find_package(Doxygen QUIET)
if(DOXYGEN_FOUND)
  set(SD_DOC_OUTPUT ${CMAKE_BINARY_DIR}/doc)
  configure_file(doc/Symmetry_detection/Doxyfile.in ${SD_DOC_OUTPUT}/Doxyfile @ONLY)
  add_custom_target(doc COMMAND ${DOXYGEN_EXECUTABLE} ${SD_DOC_OUTPUT}/Doxyfile
                    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
                    COMMENT "Building the HTML documentation in ${SD_DOC_OUTPUT}/html")
  if(SYMMETRY_DETECTION_BUILD_TESTS)
    # WARN_AS_ERROR: any Doxygen warning fails this test.
    add_test(NAME documentation_has_no_warnings
             COMMAND ${DOXYGEN_EXECUTABLE} ${SD_DOC_OUTPUT}/Doxyfile
             WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  endif()
endif()

# ---- what scripts/test_sanitized.sh builds: the core's tests and the fuzz replay
if(SYMMETRY_DETECTION_SANITIZE AND SYMMETRY_DETECTION_BUILD_TESTS AND SYMMETRY_DETECTION_BUILD_EXAMPLES)
  add_custom_target(sanitized_checks)
  add_dependencies(sanitized_checks test_lie_algebra fuzz_replay)
endif()

# ---- what scripts/test.sh (CI) builds: the programs the tests run, and the
# examples, and reproduce_paper (its quick run is a test); not the other
# benchmarks, which no test runs (scripts/build.sh builds them too)
if(SYMMETRY_DETECTION_BUILD_TESTS AND SYMMETRY_DETECTION_BUILD_EXAMPLES)
  add_custom_target(test_programs)
  add_dependencies(test_programs test_lie_algebra test_detection test_symmetries test_orbits fuzz_replay
                   detect_symmetries ${SD_EXAMPLES})
  if(TARGET reproduce_paper)
    add_dependencies(test_programs reproduce_paper)
  endif()
endif()
