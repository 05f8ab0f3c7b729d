# Bad input to the command-line program: a one-line message on standard
# error, a non-zero exit, and no JSON file. Run by CTest with -DPROGRAM=...
# -DWORK=... (a scratch folder).
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
file(WRITE "${WORK}/empty.off" "")
file(WRITE "${WORK}/garbage.off" "this is not a mesh\n")
file(WRITE "${WORK}/no_faces.off" "OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n")
file(WRITE "${WORK}/nan.off" "OFF\n3 1 0\n0 0 0\nnan 0 0\n0 1 0\n3 0 1 2\n")
# coordinates whose squared areas underflow or overflow in double precision
file(WRITE "${WORK}/tiny.off" "OFF\n3 1 0\n0 0 0\n1e-150 0 0\n0 1e-150 0\n3 0 1 2\n")
file(WRITE "${WORK}/huge.off" "OFF\n3 1 0\n0 0 0\n1e200 0 0\n0 1e200 0\n3 0 1 2\n")
foreach(case missing.off empty.off garbage.off no_faces.off nan.off tiny.off huge.off)
  execute_process(COMMAND "${PROGRAM}" "${WORK}/${case}" --json "${WORK}/${case}.json" --quiet
                  RESULT_VARIABLE rc ERROR_VARIABLE err OUTPUT_QUIET)
  string(STRIP "${err}" err)
  string(FIND "${err}" "\n" newline)
  if(rc EQUAL 0 OR err STREQUAL "" OR NOT newline EQUAL -1 OR EXISTS "${WORK}/${case}.json")
    message(FATAL_ERROR "${case}: expected one error line, a non-zero exit and no JSON; got rc=${rc}, stderr='${err}'")
  endif()
  # an extreme extent is refused with its reason, not as a surface of zero area
  if(case MATCHES "^(tiny|huge)" AND NOT err MATCHES "double precision; rescale it")
    message(FATAL_ERROR "${case}: expected the extent's reason; got '${err}'")
  endif()
  message(STATUS "${case}: ${err}")
endforeach()
# options out of range: negative numbers (which a stream would wrap to huge
# unsigned values), too few or too many samples, too many threads
foreach(options "--no-such-option" "--samples;-5" "--samples;0" "--samples;100000000000" "--seed;-1"
                "--threads;-3" "--threads;100000" "--samples;1e3" "--seed")
  execute_process(COMMAND "${PROGRAM}" ${options} --json "${WORK}/options.json" --quiet
                  RESULT_VARIABLE rc ERROR_VARIABLE err OUTPUT_QUIET)
  string(STRIP "${err}" err)
  string(FIND "${err}" "\n" newline)
  if(rc EQUAL 0 OR err STREQUAL "" OR NOT newline EQUAL -1 OR EXISTS "${WORK}/options.json")
    message(FATAL_ERROR "${options}: expected one error line, a non-zero exit and no JSON; got rc=${rc}, stderr='${err}'")
  endif()
  message(STATUS "${options}: ${err}")
endforeach()
