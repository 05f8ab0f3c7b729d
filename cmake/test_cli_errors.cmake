# Bad input to the command-line program: a one-line message on standard
# error, a non-zero exit, and no JSON file. Run by CTest with -DPROGRAM=...
# -DWORK=... (a scratch folder).
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
file(WRITE "${WORK}/empty.off" "")
file(WRITE "${WORK}/garbage.off" "this is not a mesh\n")
file(WRITE "${WORK}/no_faces.off" "OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n")
file(WRITE "${WORK}/nan.off" "OFF\n3 1 0\n0 0 0\nnan 0 0\n0 1 0\n3 0 1 2\n")
foreach(case missing.off empty.off garbage.off no_faces.off nan.off)
  execute_process(COMMAND "${PROGRAM}" "${WORK}/${case}" --json "${WORK}/${case}.json" --quiet
                  RESULT_VARIABLE rc ERROR_VARIABLE err OUTPUT_QUIET)
  string(STRIP "${err}" err)
  string(FIND "${err}" "\n" newline)
  if(rc EQUAL 0 OR err STREQUAL "" OR NOT newline EQUAL -1 OR EXISTS "${WORK}/${case}.json")
    message(FATAL_ERROR "${case}: expected one error line, a non-zero exit and no JSON; got rc=${rc}, stderr='${err}'")
  endif()
  message(STATUS "${case}: ${err}")
endforeach()
execute_process(COMMAND "${PROGRAM}" --no-such-option RESULT_VARIABLE rc ERROR_QUIET OUTPUT_QUIET)
if(rc EQUAL 0)
  message(FATAL_ERROR "an unknown option must fail")
endif()
