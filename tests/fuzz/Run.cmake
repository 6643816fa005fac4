cmake_minimum_required(VERSION 3.22)
# cmake -P: one fuzz target, RUNS inputs (at most MAX_SECONDS) from its seed corpus CORPUS at a
# fixed seed, in a fresh WORK folder. Passes only when libFuzzer ends without a finding: a crash,
# a sanitizer report, an uncaught exception, an error that is not one line about the file, a
# hang (-timeout) or runaway memory (-rss_limit_mb). A finding is saved in WORK/findings/; the
# message says how to replay it. The figures go to META/fuzz.NAME.json for tools/labs test.
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK}/corpus ${WORK}/findings ${META})
# The target's dictionary (tests/fuzz/NAME.dict: its format's keywords), where it has one.
set(dict "")
if(EXISTS ${CMAKE_CURRENT_LIST_DIR}/${NAME}.dict)
    set(dict -dict=${CMAKE_CURRENT_LIST_DIR}/${NAME}.dict)
endif()
execute_process(COMMAND ${FUZZER} ${dict} -runs=${RUNS} -max_total_time=${MAX_SECONDS} -seed=1
                        -timeout=10 -rss_limit_mb=2048 -print_final_stats=1
                        -artifact_prefix=${WORK}/findings/ ${WORK}/corpus ${CORPUS}
                RESULT_VARIABLE rc ERROR_VARIABLE log OUTPUT_VARIABLE out)
file(WRITE ${WORK}/log.txt "${out}${log}")
set(figures "")
if(log MATCHES "#([0-9]+)[ \t]+DONE +cov: ([0-9]+) ft: ([0-9]+) corp: ([0-9]+)/")
    set(figures "${CMAKE_MATCH_1} inputs, cov ${CMAKE_MATCH_2}, ft ${CMAKE_MATCH_3}, "
                "corpus ${CMAKE_MATCH_4}")
    string(CONCAT figures ${figures})
endif()
file(GLOB found ${WORK}/findings/*)
if(rc EQUAL 0 AND NOT found)
    file(WRITE ${META}/fuzz.${NAME}.json "{\"check\": \"fuzz\", \"name\": \"${NAME}\", "
                                         "\"ok\": true, \"detail\": \"${figures}\", \"checks\": 1}")
    message("PASS fuzz ${NAME}: ${figures}, no finding")
else()
    string(REGEX REPLACE "[\\\\\"]" "'" brief "exit ${rc}, findings: ${found}")
    file(WRITE ${META}/fuzz.${NAME}.json "{\"check\": \"fuzz\", \"name\": \"${NAME}\", "
                                         "\"ok\": false, \"detail\": \"${brief}\", \"checks\": 1}")
    string(LENGTH "${log}" n)
    if(n GREATER 6000)
        math(EXPR from "${n} - 6000")
        string(SUBSTRING "${log}" ${from} -1 log)
    endif()
    message("${log}")
    message(FATAL_ERROR "fuzz target ${NAME} found a problem (exit ${rc}), saved as: ${found}\n"
                        "replay it: ${FUZZER} FILE   (the whole log: ${WORK}/log.txt)")
endif()
