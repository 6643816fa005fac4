cmake_minimum_required(VERSION 3.22)
# A driver never stops in silence (common/README.md, "Adding a lab": a picture as early as the
# lab allows). Runs the untouched starter's DRIVER (cmake -P) into an empty folder and passes
# only if it exits 2, lists the tasks not written, names PICTURE among what it left out
# ("left out: PICTURE needs Task ..."), and writes no PICTURE.
set(out "${WORK}/out")
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${out}")
execute_process(COMMAND "${DRIVER}" --quiet --out "${out}"
                RESULT_VARIABLE rc OUTPUT_VARIABLE stdout ERROR_VARIABLE stderr TIMEOUT 120)
set(problems "")
if(NOT rc EQUAL 2)
    string(APPEND problems "\n  exit code ${rc}, not 2 (tasks not written yet)")
endif()
if(NOT stderr MATCHES "\n  Task [0-9][0-9]\\.[0-9]+ [^\n]*: not implemented \\(")
    string(APPEND problems "\n  no 'Task NN.k ...: not implemented (...)' line")
endif()
string(FIND "${stderr}" "left out: ${PICTURE} needs Task " at)
if(at EQUAL -1)
    string(APPEND problems "\n  no 'left out: ${PICTURE} needs Task ...' line")
endif()
if(EXISTS "${out}/${PICTURE}")
    string(APPEND problems "\n  wrote ${PICTURE} though its tasks are not written")
endif()
if(problems)
    message(FATAL_ERROR "${DRIVER} on the starter:${problems}\n--- stderr:\n${stderr}")
endif()
message(STATUS "the starter's driver exits 2 and names what ${PICTURE} needs")
