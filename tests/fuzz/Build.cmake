cmake_minimum_required(VERSION 3.22)
# cmake -P: configures (once) and builds the fuzz targets, tests/fuzz/, with clang++ into BINARY.
# CLANGXX is the clang++ found by the main build; empty when there is none, which is an error
# that says what to install (the fuzz tests are part of the kit's check, never skipped).
if(NOT CLANGXX)
    message(FATAL_ERROR "clang++ not found: the fuzz tests (tests/fuzz/) need clang with "
                        "libFuzzer (Debian/Ubuntu packages clang and libclang-rt-dev; "
                        "tools/labs setup installs them), then reconfigure build/")
endif()
if(NOT EXISTS ${BINARY}/CMakeCache.txt)
    set(args -S ${SOURCE} -B ${BINARY} -DCMAKE_CXX_COMPILER=${CLANGXX})
    if(GENERATOR)
        list(APPEND args -G ${GENERATOR})
    endif()
    if(CCACHE)
        list(APPEND args -DCMAKE_CXX_COMPILER_LAUNCHER=${CCACHE})
    endif()
    execute_process(COMMAND ${CMAKE_COMMAND} ${args} RESULT_VARIABLE rc)
    if(NOT rc EQUAL 0)
        file(REMOVE ${BINARY}/CMakeCache.txt) # configure afresh next time
        message(FATAL_ERROR "the fuzz targets could not be configured (the messages above)")
    endif()
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${BINARY} -j 2 RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
    message(FATAL_ERROR "the fuzz targets did not build (the first error above)")
endif()
