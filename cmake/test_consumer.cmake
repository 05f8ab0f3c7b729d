# Installs the package into a scratch prefix, then configures and builds the
# consumer project of test/consumer against it: what an application does.
# Run by CTest with -DBUILD_DIR=... -DSOURCE_DIR=...
set(prefix "${BUILD_DIR}/consumer/install")
set(consumer_build "${BUILD_DIR}/consumer/build")
file(REMOVE_RECURSE "${BUILD_DIR}/consumer")
foreach(step
    "${CMAKE_COMMAND};--install;${BUILD_DIR};--prefix;${prefix}"
    "${CMAKE_COMMAND};-S;${SOURCE_DIR}/test/consumer;-B;${consumer_build};-DCMAKE_PREFIX_PATH=${prefix};-DCMAKE_BUILD_TYPE=Release"
    "${CMAKE_COMMAND};--build;${consumer_build}"
    "${consumer_build}/consumer")
  execute_process(COMMAND ${step} RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "consumer project step failed (${rc}): ${step}")
  endif()
endforeach()
