# Bad input to the command-line program: a one-line message on standard
# error, a non-zero exit, and no JSON file. Run by CTest with -DPROGRAM=...
# -DWORK=... (a scratch folder). Then Ctrl-C during a run.
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
file(WRITE "${WORK}/empty.off" "")
file(WRITE "${WORK}/garbage.off" "this is not a mesh\n")
file(WRITE "${WORK}/no_faces.off" "OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n")
file(WRITE "${WORK}/nan.off" "OFF\n3 1 0\n0 0 0\nnan 0 0\n0 1 0\n3 0 1 2\n")
# coordinates whose squared areas underflow or overflow in double precision
file(WRITE "${WORK}/tiny.off" "OFF\n3 1 0\n0 0 0\n1e-150 0 0\n0 1e-150 0\n3 0 1 2\n")
file(WRITE "${WORK}/huge.off" "OFF\n3 1 0\n0 0 0\n1e200 0 0\n0 1e200 0\n3 0 1 2\n")
# points without normals from -1e308 to 1e308: the span overflows to infinity
# and passed as NaN, and the normals' jet fits crashed (fuzz_corpus/found_xyz_span_overflow.xyz)
set(points "1e308 0 0\n-1e308 0 0\n")
foreach(i RANGE 1 30)
  math(EXPR y "${i} % 7")
  string(APPEND points "${i} ${y} 0.5\n")
endforeach()
file(WRITE "${WORK}/huge_span.xyz" "${points}")
# counts that announce more than the file holds: CGAL's readers sized their
# arrays from them (16 GB and minutes, or the machine's memory, before failing)
file(WRITE "${WORK}/lying_face.off" "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2000000000 0 1 2\n")
# a face of -1 or 1e30 vertices, an index of 3.4e38 (CGAL's OFF reader converts them unchecked: undefined; 1e30 read as a smaller mesh)
file(WRITE "${WORK}/negative_face.off" "OFF\n4 2 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 1 2\n-1 0 1 3\n")
file(WRITE "${WORK}/overflowing_index.off" "OFF\n4 2 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 1 2\n3 0 1 3.4e38\n")
file(WRITE "${WORK}/overflowing_face.off" "OFF\n4 2 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 1 2\n1e30 0 1 3\n")
file(WRITE "${WORK}/lying_header.off" "OFF\n2000000000 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n")
file(WRITE "${WORK}/lying_face.ply" "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
     "property float z\nelement face 1\nproperty list uint int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n"
     "4000000000 0 1 2\n")
# a face index beyond the vertices (CGAL's PLY reader of a Surface_mesh follows it: a crash)
file(WRITE "${WORK}/bad_index.ply" "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
     "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n"
     "3 0 1 2147483647\n")
# a PLY property before any element (CGAL's header parser followed it: a crash)
file(WRITE "${WORK}/no_element.ply" "ply\nformat ascii 1.0\nproperty float x\nend_header\n0\n")
foreach(case missing.off empty.off garbage.off no_faces.off nan.off tiny.off huge.off huge_span.xyz lying_face.off
             lying_header.off negative_face.off overflowing_face.off overflowing_index.off lying_face.ply bad_index.ply no_element.ply)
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
# Ctrl-C (SIGINT) during a long run (pairing 20,000 samples takes a minute):
# the detection is cancelled, the program says so in one line and writes
# nothing, not even a partial file (killed by the signal, it would not say so)
execute_process(COMMAND timeout --preserve-status -s INT 2 "${PROGRAM}" --samples 20000
                        --json "${WORK}/interrupted.json" --quiet
                RESULT_VARIABLE rc ERROR_VARIABLE err OUTPUT_QUIET)
string(STRIP "${err}" err)
if(NOT rc EQUAL 130 OR NOT err STREQUAL "detect_symmetries: interrupted, nothing written"
   OR EXISTS "${WORK}/interrupted.json" OR EXISTS "${WORK}/interrupted.json.partial")
  message(FATAL_ERROR "SIGINT: expected exit 130, one line and no file; got rc=${rc}, stderr='${err}'")
endif()
message(STATUS "SIGINT: ${err}")
