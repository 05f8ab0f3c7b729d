# The command-line program on a point set without normals: the vertices of
# CGAL's turbine.off (a surface of revolution about x, with blades) written as
# .xyz. It must estimate and orient the normals, report the points, and find
# a rotation about the x axis on most of the surface first. Its JSON goes to
# standard output (--json -), which must then hold the JSON alone (the table
# and the messages go to standard error, shown below).
# Run by CTest with -DPROGRAM=... -DMESH=... -DWORK=... (a scratch folder).
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
file(STRINGS "${MESH}" lines)
list(GET lines 1 counts)
string(REGEX MATCH "^[0-9]+" n "${counts}")
list(SUBLIST lines 2 ${n} points)
list(JOIN points "\n" text)
file(WRITE "${WORK}/turbine.xyz" "${text}\n")
# The same points with 20,000 copies of the first one appended (a scan's
# repeated points, which CGAL's k-d trees of the normals' jet fits would
# grow a level each for): dropped, with the same symmetries.
list(GET points 0 first_point)
string(REPEAT "${first_point}\n" 20000 copies)
file(WRITE "${WORK}/turbine_repeated.xyz" "${text}\n${copies}")
foreach(input turbine turbine_repeated)
  execute_process(COMMAND "${PROGRAM}" "${WORK}/${input}.xyz" --json -
                  RESULT_VARIABLE rc OUTPUT_VARIABLE json ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "point-set run failed (${rc}): ${err}")
  endif()
  string(JSON keys ERROR_VARIABLE not_json LENGTH "${json}")
  if(not_json)
    message(FATAL_ERROR "standard output is not the JSON alone (${not_json}): ${json}")
  endif()
  string(JSON count GET "${json}" input points)
  string(JSON faces GET "${json}" input faces)
  if(NOT count EQUAL n OR NOT faces EQUAL 0)
    message(FATAL_ERROR "expected ${n} points and no face, got ${count} points and ${faces} faces")
  endif()
  string(JSON type GET "${json}" symmetries 0 type)
  string(JSON area GET "${json}" symmetries 0 region area_rel)
  string(JSON dx GET "${json}" symmetries 0 axis direction 0)
  if(NOT type STREQUAL "rotation" OR area LESS 0.8 OR (dx LESS 0.999 AND dx GREATER -0.999))
    message(FATAL_ERROR "expected a rotation about x on 80% of the points first, got ${type}, area ${area}, d_x ${dx}")
  endif()
  string(JSON symmetries GET "${json}" symmetries)
  if(input STREQUAL "turbine")
    set(without_copies "${symmetries}")
  elseif(NOT symmetries STREQUAL without_copies)
    message(FATAL_ERROR "the repeated points changed the symmetries")
  endif()
  message(STATUS "${err}")
endforeach()
