# The fuzz tests (included by the top CMakeLists.txt in the instructor's kit). The fuzz targets
# (tests/fuzz/CMakeLists.txt) need clang++ and libFuzzer while the kit builds with g++, so they
# are a project of their own: the CTest test fuzz.build configures and builds it into
# build/fuzz (a fixture), and fuzz.<target> runs each target over its seed corpus
# (tests/fuzz/corpus/<target>/) for a fixed number of inputs at a fixed seed, failing on any
# finding. `tools/labs fuzz TARGET --minutes N` runs one for longer.
find_program(CG_CLANGXX NAMES clang++ clang++-14 clang++-15 clang++-16)
set(CG_FUZZ_BUILD ${CMAKE_BINARY_DIR}/fuzz)
add_test(NAME fuzz.build
         COMMAND ${CMAKE_COMMAND} -DCLANGXX=${CG_CLANGXX} -DSOURCE=${CMAKE_SOURCE_DIR}/tests/fuzz
                 -DBINARY=${CG_FUZZ_BUILD} -DGENERATOR=${CMAKE_GENERATOR} -DCCACHE=${CG_CCACHE}
                 -P ${CMAKE_SOURCE_DIR}/tests/fuzz/Build.cmake)
# Started early (COST), beside the short tests: a cold build is most of the fuzz tests' time.
# One CTest slot, though it compiles two files at a time: a test that asks for two waits for a
# moment when both are free, which in a full run comes only at the end.
set_tests_properties(fuzz.build PROPERTIES LABELS "fuzz;meta" FIXTURES_SETUP cg_fuzz
                     TIMEOUT 600 COST 800)
# Inputs per target: a few seconds each on two cores (their rates differ twentyfold: the
# scene and OBJ targets write each input to a file); the time cap only guards a slow machine.
set(CG_FUZZ_RUNS durer=20000 points=30000 obj=6000 scene=6000 mesh=6000)
foreach(entry IN LISTS CG_FUZZ_RUNS)
    string(REPLACE "=" ";" entry "${entry}")
    list(GET entry 0 target)
    list(GET entry 1 runs)
    add_test(NAME fuzz.${target}
             COMMAND ${CMAKE_COMMAND} -DNAME=${target} -DFUZZER=${CG_FUZZ_BUILD}/fuzz_${target}
                     -DCORPUS=${CMAKE_SOURCE_DIR}/tests/fuzz/corpus/${target}
                     -DWORK=${CMAKE_BINARY_DIR}/test-output/fuzz/${target} -DRUNS=${runs}
                     -DMAX_SECONDS=60 -DMETA=${CMAKE_BINARY_DIR}/meta
                     -P ${CMAKE_SOURCE_DIR}/tests/fuzz/Run.cmake)
    if(target STREQUAL "durer")
        set(labels "fuzz;meta;03-durer")
    else()
        set(labels "fuzz;meta;common")
    endif()
    set_tests_properties(fuzz.${target} PROPERTIES LABELS "${labels}" FIXTURES_REQUIRED cg_fuzz
                         TIMEOUT 120)
endforeach()
