# cg_add_lab(): declares one lab and builds it in every flavour (common/README.md, "How a lab is built").
#
#   cg_add_lab(03-durer
#       TITLE   "An ancient renderer: Dürer's perspective"
#       HEADER  durer.h              # given, in labs/<id>/
#       STUDENT durer.cpp            # the student's files; solutions/<id>/ has the same names
#       PICTURE cube.png)            # what the driver writes for the gallery
#
# Optional, for labs that need them:
#       MUST_NOT_COMPILE must-not-compile  # tests/<id>/<dir>/*.cpp: snippets the header must reject
#       BENCHMARK benchmark.cpp            # labs/<id>/<file>: a Google Benchmark of the lab's code
#                                          # (linked with TEST_LIBS too: its baseline)
#       GIVEN renderer.cpp                 # labs/<id>/<files>: given code besides the driver that
#                                          # calls the student's functions (compiled once)
#       DRIVER_LIBS cg_viewer              # more libraries for the driver (cg_viewer: --window)
#       LIBS cg_raytrace                   # more libraries for the lab's code (every flavour)
#       TEST_LIBS PkgConfig::FFTW3         # libraries only the tests link (a reference library:
#                                          # the student's code cannot call what it is held to)
#       WINDOW_TEST raycast.png --width 64 # the --window path under xvfb-run: the window's last
#                                          # frame must be this picture the driver writes (with
#                                          # these flags); run with the solution
#
# From it come, for lab NN:
#   labNN, labNN_solution             the lab's code as a library (starter / solution)
#   labNN_run, labNN_solution_run     the driver (bin/NN-slug, bin/NN-slug-solution)
#   labNN_tests, labNN_solution_tests the tests in tests/<id>/*_test.cpp against each flavour
#   labNN_mutant_<name>_tests         the solution with tests/<id>/mutants/<name>.patch applied
#   labNN_benchmark, labNN_solution_benchmark   with BENCHMARK: bin/NN-slug-benchmark (and
#                                     -solution-benchmark), the lab's code compiled again with
#                                     link-time optimization; built, never run by CTest
#   <id>.must-not-compile.<snippet>   with MUST_NOT_COMPILE: one CTest test per snippet
#                                     (common/cmake/CompileFail.cmake says what it checks)
# The tests are compiled once (an object library) and linked against each flavour, so a mutant
# costs one recompiled student file and a relink.
#
# CTest labels: the lab id, student | solution, extremes (suites Extremes and BadInput), meta,
# compile-fail. CTest runs each flavour's tests as two processes (graded cases, extremes);
# their output names every failing case.

set(CG_EXTREMES_FILTER "Extremes.*:BadInput.*")
set(CG_SHADER_FILE "\\.(vert|frag|geom|glsl)$") # GLSL, among a lab's STUDENT and GIVEN files

# A lab library from a lab's files: the C++ compiled, the shader files (GLSL, STUDENT or GIVEN)
# embedded through a generated cg::gl::labShader() (cg/gl.h), so that every build (starter,
# solution, graded, each mutant) runs the shaders it was built from, and a student's edit to a
# .frag rebuilds the lab like an edit to a .cpp. Messages call a shader file by the name a
# student knows: labs/<id>/phong.frag, solutions/<id>/phong.frag, or, in the grader's build, the
# submitted file's own name.
function(_cg_add_lab_library target nn files)
    get_property(given GLOBAL PROPERTY CG_LAB_${nn}_GIVEN_OBJECTS)
    get_property(given_shaders GLOBAL PROPERTY CG_LAB_${nn}_GIVEN_SHADERS)
    set(cxx "")
    set(glsl "")
    foreach(f IN LISTS files)
        if(f MATCHES "${CG_SHADER_FILE}")
            list(APPEND glsl ${f})
        else()
            list(APPEND cxx ${f})
        endif()
    endforeach()
    list(APPEND glsl ${given_shaders})
    add_library(${target} STATIC ${cxx} ${given})
    if(NOT glsl)
        return()
    endif()
    set(names "")
    foreach(f IN LISTS glsl)
        string(FIND "${f}" "${CMAKE_BINARY_DIR}/grade-src/" in_grade)
        string(FIND "${f}" "${CMAKE_BINARY_DIR}/" in_build)
        if(in_grade EQUAL 0)
            get_filename_component(name ${f} NAME)
        elseif(in_build EQUAL 0)
            file(RELATIVE_PATH name ${CMAKE_BINARY_DIR} ${f})
        else()
            file(RELATIVE_PATH name ${CMAKE_SOURCE_DIR} ${f})
        endif()
        list(APPEND names ${name})
    endforeach()
    set(gen ${CMAKE_BINARY_DIR}/generated/${target}_shaders.cpp)
    string(REPLACE ";" "|" files_arg "${glsl}")
    string(REPLACE ";" "|" names_arg "${names}")
    add_custom_command(OUTPUT ${gen}
        COMMAND ${CMAKE_COMMAND} -DOUT=${gen} -DFILES=${files_arg} -DNAMES=${names_arg}
                -P ${CMAKE_SOURCE_DIR}/common/cmake/EmbedShaders.cmake
        DEPENDS ${glsl} ${CMAKE_SOURCE_DIR}/common/cmake/EmbedShaders.cmake
        COMMENT "Embedding the shaders of ${target}" VERBATIM)
    # The generated table is compiled once, as an object library, and its object goes into
    # every program that links the lab rather than into the lab's static library: cg_gl's
    # labShader() reads it, and the linker, having read the lab's library before cg_gl, would
    # not go back to it for a symbol only cg_gl needs.
    add_library(${target}_shaders OBJECT ${gen})
    target_sources(${target} INTERFACE $<TARGET_OBJECTS:${target}_shaders>)
    target_link_libraries(${target} PUBLIC cg_gl)
endfunction()

# A precompiled header for the lab code of the solutions and the mutants (compiled with the
# same flags): the standard library, GLM and the framework headers a student file includes,
# about a third of each of the ~100 compiles. Only the instructor's kit has them, so the header
# is built only for them (EXCLUDE_FROM_ALL; REUSE_FROM makes it a dependency).
# The drivers and the tests have none. A .gch records the absolute paths of the headers it read,
# so each checkout makes its own, and every compile that uses it misses ccache in every other
# checkout: the release, the Gradescope tree and the Classroom template that the meta-checks
# build (tools/labs.py) recompiled all their drivers and tests, about 300 CPU-seconds for the
# release alone. Without it they are ccache hits of the main build's compiles (CMakeLists.txt
# sets CCACHE_BASEDIR), and the main build loses about 1.3 s per driver or test file while no
# longer making two headers of 25-35 s each. Drivers and tests are compiled at -O1: their own
# code is flags, set-up and checks (the code they run, the lab's, keeps -O2), and CLI11's code
# generation at -O2 is most of a driver's compile time.
add_library(cg_pch_lab OBJECT EXCLUDE_FROM_ALL ${CMAKE_SOURCE_DIR}/common/src/pch_anchor.cpp)
target_link_libraries(cg_pch_lab PRIVATE cg)
target_precompile_headers(cg_pch_lab PRIVATE <cg/paths.h> <cmath> <algorithm> <string> <vector>
                          <functional> <optional> <glm/glm.hpp> <cg/todo.h> <cg/scene.h>)
# The header itself is never taken from ccache: ccache, told to ignore the source folder's path
# (CMakeLists.txt), would hand a .gch made in another checkout to this one, whose headers GCC
# then reads a second time ("redefinition of struct cg::CommonFlags").
set_target_properties(cg_pch_lab PROPERTIES CXX_COMPILER_LAUNCHER "")

function(cg_add_lab id)
    cmake_parse_arguments(LAB "" "TITLE;HEADER;PICTURE;MUST_NOT_COMPILE;BENCHMARK"
                          "STUDENT;DATA_EXTRA;GIVEN;DRIVER_LIBS;WINDOW_TEST;LIBS;TEST_LIBS"
                          ${ARGN})
    string(REGEX MATCH "^[0-9][0-9]" nn "${id}")
    set(labdir ${CMAKE_SOURCE_DIR}/labs/${id})
    set(soldir ${CMAKE_SOURCE_DIR}/solutions/${id})
    set(testdir ${CMAKE_SOURCE_DIR}/tests/${id})
    # A tree with one lab (the Gradescope autograder, tools/labs gradescope) declares them all:
    # the others are left out.
    if(NOT EXISTS ${labdir})
        return()
    endif()
    # Paths are found at run time (cg/paths.h), not compiled in: see cg_lab_paths().
    set(lab_defs CG_LAB_ID="${id}" "CG_LAB_DATA_DIR=::cg::kitPath(\"labs/${id}/data\")"
                 "CG_LAB_REF_DIR=::cg::kitPath(\"tests/${id}/ref\")")

    # Given code that calls the student's functions: compiled once, part of each flavour.
    set(given_files "")
    set(given_shaders "")
    foreach(f IN LISTS LAB_GIVEN)
        if(f MATCHES "${CG_SHADER_FILE}")
            list(APPEND given_shaders ${labdir}/${f}) # embedded in each flavour, with its own
        else()
            list(APPEND given_files ${labdir}/${f})
        endif()
    endforeach()
    set_property(GLOBAL PROPERTY CG_LAB_${nn}_GIVEN_SHADERS "${given_shaders}")
    if(given_files)
        add_library(lab${nn}_given OBJECT ${given_files})
        target_include_directories(lab${nn}_given PUBLIC ${labdir})
        target_compile_definitions(lab${nn}_given PRIVATE ${lab_defs})
        target_compile_options(lab${nn}_given PRIVATE -include cg/paths.h)
        target_link_libraries(lab${nn}_given PUBLIC cg ${LAB_LIBS})
        set_property(GLOBAL PROPERTY CG_LAB_${nn}_GIVEN_OBJECTS $<TARGET_OBJECTS:lab${nn}_given>)
    else()
        set_property(GLOBAL PROPERTY CG_LAB_${nn}_GIVEN_OBJECTS "")
    endif()

    # The driver: compiled once, linked against each flavour.
    add_library(lab${nn}_driver OBJECT ${labdir}/main.cpp)
    target_include_directories(lab${nn}_driver PRIVATE ${labdir})
    target_compile_definitions(lab${nn}_driver PRIVATE ${lab_defs})
    target_compile_options(lab${nn}_driver PRIVATE -O1 -include cg/paths.h)
    target_link_libraries(lab${nn}_driver PRIVATE cg ${LAB_LIBS} ${LAB_DRIVER_LIBS})
    set_property(GLOBAL PROPERTY CG_LAB_${nn}_DRIVER_LIBS "${LAB_DRIVER_LIBS}")
    set_property(GLOBAL PROPERTY CG_LAB_${nn}_LIBS "${LAB_LIBS}")
    set_property(GLOBAL PROPERTY CG_LAB_${nn}_TEST_LIBS "${LAB_TEST_LIBS}")

    # Hidden variants (tests/<id>/hidden/) are compiled in when present: the instructor's kit
    # has them, the student release does not.
    file(GLOB test_sources CONFIGURE_DEPENDS ${testdir}/*_test.cpp ${testdir}/hidden/*_test.cpp)
    add_library(lab${nn}_testobj OBJECT ${test_sources})
    target_include_directories(lab${nn}_testobj PRIVATE ${labdir})
    target_compile_definitions(lab${nn}_testobj PRIVATE ${lab_defs}
                               "CG_LAB_HIDDEN_REF_DIR=::cg::kitPath(\"tests/${id}/hidden/ref\")")
    # -O1: the tests' own code is checks and set-up; the code under test keeps its -O2.
    target_compile_options(lab${nn}_testobj PRIVATE -O1)
    target_compile_options(lab${nn}_testobj PRIVATE -include cg/paths.h)

    # The lab's image thresholds live in its rubric, read by the tests and by `tools/labs compare`.
    set(rubric ${testdir}/rubric.json)
    if(NOT EXISTS ${rubric})
        message(FATAL_ERROR "lab ${id}: ${rubric} is missing (tasks, points, tests)")
    endif()
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${rubric})
    file(READ ${rubric} rubric_json)
    foreach(key IN ITEMS fail_per_channel max_fail_fraction hard_cap)
        string(JSON value ERROR_VARIABLE err GET "${rubric_json}" image_thresholds ${key})
        if(NOT err)
            string(TOUPPER ${key} KEY)
            target_compile_definitions(lab${nn}_testobj PRIVATE CG_LAB_${KEY}=${value})
        endif()
    endforeach()
    target_link_libraries(lab${nn}_testobj PRIVATE cg cg_test GTest::gtest ${LAB_LIBS}
                          ${LAB_TEST_LIBS})

    set(student_files "")
    foreach(f IN LISTS LAB_STUDENT)
        list(APPEND student_files ${labdir}/${f})
    endforeach()
    _cg_lab_flavour(${id} ${nn} "" student "${student_files}")

    # The grader's flavour: student files copied by `tools/labs grade` into build/grade-src/<id>/
    # (the starter's until then). Built only on demand, never by `all`, never run by CTest.
    set(graded_files "")
    foreach(f IN LISTS LAB_STUDENT)
        set(g ${CMAKE_BINARY_DIR}/grade-src/${id}/${f})
        if(NOT EXISTS ${g})
            file(COPY ${labdir}/${f} DESTINATION ${CMAKE_BINARY_DIR}/grade-src/${id})
        endif()
        list(APPEND graded_files ${g})
    endforeach()
    _cg_lab_flavour(${id} ${nn} _graded graded "${graded_files}")

    if(LAB_BENCHMARK)
        _cg_lab_benchmark(${id} ${nn} "" student "${student_files}" ${labdir}/${LAB_BENCHMARK})
    endif()

    if(CG_HAVE_SOLUTIONS AND EXISTS ${soldir})
        set(solution_files "")
        foreach(f IN LISTS LAB_STUDENT)
            list(APPEND solution_files ${soldir}/${f})
        endforeach()
        _cg_lab_flavour(${id} ${nn} _solution solution "${solution_files}")
        _cg_lab_meta_checks(${id} ${nn} "${LAB_STUDENT}")
        # The untouched starter's driver names what its picture needs (never a silent stop).
        add_test(NAME meta.${id}.starter_names_what_is_left
                 COMMAND ${CMAKE_COMMAND} -DDRIVER=$<TARGET_FILE:lab${nn}_run>
                         -DPICTURE=${LAB_PICTURE} -DWORK=${CMAKE_BINARY_DIR}/test-output/${id}/left-out
                         -P ${CMAKE_SOURCE_DIR}/common/cmake/DriverLeftOut.cmake)
        set_tests_properties(meta.${id}.starter_names_what_is_left
                             PROPERTIES LABELS "${id};meta" TIMEOUT 120)
        if(LAB_WINDOW_TEST)
            list(POP_FRONT LAB_WINDOW_TEST picture)
            find_program(CG_XVFB_RUN xvfb-run)
            add_test(NAME ${id}.window
                     COMMAND ${CMAKE_COMMAND} -DXVFB_RUN=${CG_XVFB_RUN}
                             -DDRIVER=$<TARGET_FILE:lab${nn}_solution_run>
                             -DCOMPARE=$<TARGET_FILE:cg-compare> -DPICTURE=${picture}
                             "-DARGS=${LAB_WINDOW_TEST}"
                             -DWORK=${CMAKE_BINARY_DIR}/test-output/${id}/window
                             "-DPRELOAD=$<$<BOOL:${CG_WINDOW_TEST_PRELOAD}>:LD_PRELOAD=${CG_WINDOW_TEST_PRELOAD}>"
                             -P ${CMAKE_SOURCE_DIR}/common/cmake/WindowSmoke.cmake)
            # One xvfb-run at a time: two started together with -a can pick the same display
            # number, and one of them then loses its X server mid-test.
            set_tests_properties(${id}.window PROPERTIES LABELS "${id};window" TIMEOUT 120
                                 RESOURCE_LOCK xvfb)
        endif()
        if(LAB_BENCHMARK)
            _cg_lab_benchmark(${id} ${nn} _solution solution "${solution_files}"
                              ${labdir}/${LAB_BENCHMARK})
        endif()
    endif()

    if(LAB_MUST_NOT_COMPILE)
        _cg_lab_must_not_compile(${id} ${testdir}/${LAB_MUST_NOT_COMPILE})
    endif()

    # Bad input to the given driver (a broken scene, a wrong flag): tests/<id>/bad/*, each file
    # saying what the one-line error must say (common/cmake/BadInput.cmake). The driver's input
    # handling is given code, so these are checks of the kit, in no rubric.
    # Every file there whose first lines say "expect:" is a case; the others (a mesh a case
    # refers to) are left alone.
    file(GLOB bad_inputs CONFIGURE_DEPENDS ${testdir}/bad/*)
    foreach(bad IN LISTS bad_inputs)
        file(STRINGS ${bad} is_case LIMIT_INPUT 600 REGEX "^(//|#|comment) expect: ")
        if(NOT is_case)
            continue()
        endif()
        get_filename_component(name ${bad} NAME_WE)
        add_test(NAME ${id}.bad_input.${name}
                 COMMAND ${CMAKE_COMMAND} -DDRIVER=$<TARGET_FILE:lab${nn}_run> -DFILE=${bad}
                         -DWORK=${CMAKE_BINARY_DIR}/test-output/${id}/bad-input/${name}
                         -P ${CMAKE_SOURCE_DIR}/common/cmake/BadInput.cmake)
        set_tests_properties(${id}.bad_input.${name} PROPERTIES LABELS "${id};bad-input"
                             TIMEOUT 60)
    endforeach()

    set_property(GLOBAL APPEND PROPERTY CG_LABS "${id}")
    set_property(GLOBAL PROPERTY CG_LAB_${id}_TITLE "${LAB_TITLE}")
    set_property(GLOBAL PROPERTY CG_LAB_${id}_PICTURE "${LAB_PICTURE}")
    set_property(GLOBAL PROPERTY CG_LAB_${id}_STUDENT "${LAB_STUDENT}")
endfunction()

# One flavour: the lab library from `files`, the driver and the tests linked against it.
function(_cg_lab_flavour id nn suffix flavour files)
    set(labdir ${CMAKE_SOURCE_DIR}/labs/${id})
    get_property(lab_libs GLOBAL PROPERTY CG_LAB_${nn}_LIBS)
    _cg_add_lab_library(lab${nn}${suffix} ${nn} "${files}")
    target_include_directories(lab${nn}${suffix} PUBLIC ${labdir})
    target_link_libraries(lab${nn}${suffix} PUBLIC cg ${lab_libs})
    # A student file may name the lab's data folder too (compiled as a call, cg/paths.h).
    target_compile_definitions(lab${nn}${suffix} PRIVATE
                               "CG_LAB_DATA_DIR=::cg::kitPath(\"labs/${id}/data\")")
    if(flavour STREQUAL "solution")
        target_precompile_headers(lab${nn}${suffix} REUSE_FROM cg_pch_lab)
    else()
        target_compile_options(lab${nn}${suffix} PRIVATE -include cg/paths.h)
    endif()
    if(NOT flavour STREQUAL "solution")
        # Starter bodies are a single CG_TODO, so their parameters are unused until written.
        # Full debug information: this is the code a student steps through.
        target_compile_options(lab${nn}${suffix} PRIVATE -Wno-unused-parameter -g)
    endif()

    string(REPLACE "_" "-" exe_suffix "${suffix}")
    add_executable(lab${nn}${suffix}_run $<TARGET_OBJECTS:lab${nn}_driver>)
    set_target_properties(lab${nn}${suffix}_run PROPERTIES OUTPUT_NAME ${id}${exe_suffix})
    get_property(driver_libs GLOBAL PROPERTY CG_LAB_${nn}_DRIVER_LIBS)
    target_link_libraries(lab${nn}${suffix}_run PRIVATE lab${nn}${suffix} cg ${driver_libs})

    _cg_lab_test_binary(${id} ${nn} lab${nn}${suffix}_tests lab${nn}${suffix}
                        ${CMAKE_BINARY_DIR}/bin/${id}${exe_suffix})
    if(flavour STREQUAL "graded")
        set_target_properties(lab${nn}${suffix} lab${nn}${suffix}_run lab${nn}${suffix}_tests
                              PROPERTIES EXCLUDE_FROM_ALL ON)
        return()
    endif()
    set(out ${CMAKE_BINARY_DIR}/test-output/${id}/${flavour})
    # Two CTest tests per flavour, each one process running a group of GoogleTest cases: the
    # graded cases and the extremes. (One process per case would load OpenImageIO hundreds of
    # times; `tools/labs grade` and the failure output still name every case.)
    foreach(group IN ITEMS graded extremes)
        if(group STREQUAL "extremes")
            set(filter "${CG_EXTREMES_FILTER}")
            set(labels "${id};${flavour};extremes")
            set(name ${id}.${flavour}.extremes)
        else()
            set(filter "-${CG_EXTREMES_FILTER}")
            set(labels "${id};${flavour}")
            set(name ${id}.${flavour})
        endif()
        add_test(NAME ${name} COMMAND lab${nn}${suffix}_tests --gtest_filter=${filter}
                 WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
        set_tests_properties(${name} PROPERTIES LABELS "${labels}" TIMEOUT 300
                             ENVIRONMENT "CG_TEST_OUT=${out}")
    endforeach()
endfunction()

# A Google Benchmark of the lab's code. The lab's files are compiled again into their own
# library with link-time optimization (when the compiler has it), so that calls into the
# student's small functions can be inlined as a header-only library's would be: the benchmark
# then measures the cost of the types, not of the calls across files.
option(CG_BENCHMARK_LTO "Link-time optimization for the labs' benchmarks" ON)
function(_cg_lab_benchmark id nn suffix flavour files source)
    set(labdir ${CMAKE_SOURCE_DIR}/labs/${id})
    get_property(lab_libs GLOBAL PROPERTY CG_LAB_${nn}_LIBS)
    _cg_add_lab_library(lab${nn}${suffix}_benchlib ${nn} "${files}")
    target_include_directories(lab${nn}${suffix}_benchlib PUBLIC ${labdir})
    target_link_libraries(lab${nn}${suffix}_benchlib PUBLIC cg ${lab_libs})
    if(NOT flavour STREQUAL "solution")
        target_compile_options(lab${nn}${suffix}_benchlib PRIVATE -Wno-unused-parameter)
    endif()
    string(REPLACE "_" "-" exe_suffix "${suffix}")
    add_executable(lab${nn}${suffix}_benchmark ${source})
    set_target_properties(lab${nn}${suffix}_benchmark PROPERTIES
                          OUTPUT_NAME ${id}${exe_suffix}-benchmark)
    target_compile_definitions(lab${nn}${suffix}_benchmark PRIVATE
                               "CG_LAB_DATA_DIR=::cg::kitPath(\"labs/${id}/data\")")
    target_compile_options(lab${nn}${suffix}_benchmark PRIVATE -include cg/paths.h)
    # A benchmark races the lab's code against its reference library: it links TEST_LIBS too.
    get_property(test_libs GLOBAL PROPERTY CG_LAB_${nn}_TEST_LIBS)
    target_link_libraries(lab${nn}${suffix}_benchmark PRIVATE lab${nn}${suffix}_benchlib cg
                          benchmark::benchmark ${test_libs})
    if(NOT flavour STREQUAL "solution")
        # The starter's benchmark is built when asked for (tools/labs build ...): until the
        # tasks are written it has nothing to measure, and link-time optimization is slow.
        set_target_properties(lab${nn}${suffix}_benchlib lab${nn}${suffix}_benchmark
                              PROPERTIES EXCLUDE_FROM_ALL ON)
    endif()
    # -O3, for both the compile and the link-time step: at -O2, GCC inlines a function that is
    # not declared inline only when it is tiny, and a student's file cannot declare it inline.
    target_compile_options(lab${nn}${suffix}_benchlib PRIVATE -O3)
    target_compile_options(lab${nn}${suffix}_benchmark PRIVATE -O3)
    target_link_options(lab${nn}${suffix}_benchmark PRIVATE -O3)
    if(CG_BENCHMARK_LTO)
        include(CheckIPOSupported)
        check_ipo_supported(RESULT ipo OUTPUT why LANGUAGES CXX)
        if(ipo)
            set_target_properties(lab${nn}${suffix}_benchlib lab${nn}${suffix}_benchmark
                                  PROPERTIES INTERPROCEDURAL_OPTIMIZATION ON)
        else()
            message(STATUS "lab ${id}: benchmark without link-time optimization (${why})")
        endif()
    endif()
endfunction()

# One CTest test per snippet in `dir`: the snippet must not compile against the lab's header,
# for the reason it states, and its legal alternative must (common/cmake/CompileFail.cmake).
# The snippets test the given header, not the student's file, so they are in no rubric.
function(_cg_lab_must_not_compile id dir)
    file(GLOB snippets CONFIGURE_DEPENDS ${dir}/*.cpp)
    if(NOT snippets)
        message(FATAL_ERROR "lab ${id}: MUST_NOT_COMPILE names ${dir}, which has no *.cpp")
    endif()
    # The include path of the lab's code, without the compiler's own directories (a -I for
    # /usr/include would break the standard library's #include_next).
    get_target_property(glm_dirs glm::glm INTERFACE_INCLUDE_DIRECTORIES)
    set(flags ${CMAKE_CXX20_STANDARD_COMPILE_OPTION} -Wall -Wextra -Wpedantic
              -I${CMAKE_SOURCE_DIR}/labs/${id} -I${CMAKE_SOURCE_DIR}/common/include)
    foreach(d IN LISTS glm_dirs)
        if(d AND NOT d IN_LIST CMAKE_CXX_IMPLICIT_INCLUDE_DIRECTORIES)
            list(APPEND flags -isystem ${d})
        endif()
    endforeach()
    string(REPLACE ";" "|" flags "${flags}")
    foreach(snippet IN LISTS snippets)
        get_filename_component(name ${snippet} NAME_WE)
        add_test(NAME ${id}.must-not-compile.${name}
                 COMMAND ${CMAKE_COMMAND} -DCOMPILER=${CMAKE_CXX_COMPILER} -DSOURCE=${snippet}
                         -DFLAGS=${flags} -P ${CMAKE_SOURCE_DIR}/common/cmake/CompileFail.cmake)
        set_tests_properties(${id}.must-not-compile.${name} PROPERTIES
                             LABELS "${id};compile-fail" TIMEOUT 60)
    endforeach()
endfunction()

function(_cg_lab_test_binary id nn target lablib driver)
    set(gen ${CMAKE_BINARY_DIR}/generated/${target}_driver.cpp)
    # Written only when it changes, so a reconfigure does not recompile every test program; no
    # #include, so it compiles in milliseconds (there are ~140 of them; cg/src/lab_driver.cpp).
    file(CONFIGURE OUTPUT ${gen} CONTENT "namespace cg::testing::detail {\nconst char* labDriverPathText() { return \"${driver}\"; }\n}\n")
    add_executable(${target} $<TARGET_OBJECTS:lab${nn}_testobj> ${gen})
    get_property(test_libs GLOBAL PROPERTY CG_LAB_${nn}_TEST_LIBS)
    target_link_libraries(${target} PRIVATE ${lablib} cg cg_test GTest::gtest ${test_libs})
    get_filename_component(driver_name ${driver} NAME)
    string(REGEX MATCH "^[0-9][0-9]" driver_nn "${driver_name}")
    if(driver_name MATCHES "-solution$")
        add_dependencies(${target} lab${driver_nn}_solution_run)
    elseif(driver_name MATCHES "-graded$")
        add_dependencies(${target} lab${driver_nn}_graded_run)
    else()
        add_dependencies(${target} lab${driver_nn}_run)
    endif()
endfunction()

# The instructor's meta-checks (common/README.md, "Mutants prove the tests bite"):
#   the untouched starter fails every graded test with "not implemented";
#   every mutant fails the test named in its patch, with the message named there;
#   every committed reference is reproduced by the solution, and no reference is orphaned.
function(_cg_lab_meta_checks id nn student_names)
    set(labdir ${CMAKE_SOURCE_DIR}/labs/${id})
    set(soldir ${CMAKE_SOURCE_DIR}/solutions/${id})
    set(testdir ${CMAKE_SOURCE_DIR}/tests/${id})
    set(meta ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tools/labs.py meta)

    add_test(NAME meta.${id}.starter_scores_zero
             COMMAND ${meta} starter --lab ${id} --binary $<TARGET_FILE:lab${nn}_tests>)
    add_test(NAME meta.${id}.references_reproduced
             COMMAND ${meta} refs --lab ${id} --binary $<TARGET_FILE:lab${nn}_solution_tests>
                     --compare $<TARGET_FILE:cg-compare> --refs ${testdir}/ref
                     --stage ${CMAKE_BINARY_DIR}/refs-check/${id})
    add_test(NAME meta.${id}.rubric_covers_tests
             COMMAND ${meta} rubric --lab ${id} --binary $<TARGET_FILE:lab${nn}_solution_tests>)
    set_tests_properties(meta.${id}.starter_scores_zero meta.${id}.references_reproduced
                         meta.${id}.rubric_covers_tests
                         PROPERTIES LABELS "${id};meta" TIMEOUT 120)

    # The grader against hostile submissions (the solution with one hostile change each).
    # They run one at a time, whatever the lab: each watches the whole source tree for writes.
    file(GLOB hostile CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/grader/hostile/${id}/*.patch)
    foreach(patchfile IN LISTS hostile)
        get_filename_component(name ${patchfile} NAME_WE)
        add_test(NAME meta.${id}.grader.${name}
                 COMMAND ${meta} hostile --lab ${id} --patch ${patchfile})
        # COST: early, as one chain of ~85 s that runs beside the rest (CMakeLists.txt).
        set_tests_properties(meta.${id}.grader.${name} PROPERTIES LABELS "${id};meta;grader"
                             TIMEOUT 300 RESOURCE_LOCK grader COST 500)
    endforeach()

    file(GLOB patches CONFIGURE_DEPENDS ${testdir}/mutants/*.patch)
    if(NOT patches)
        message(FATAL_ERROR "lab ${id}: no mutants in ${testdir}/mutants (common/README.md asks for some)")
    endif()
    foreach(patchfile IN LISTS patches)
        get_filename_component(name ${patchfile} NAME_WE)
        # Only the file a patch changes is read here (a patch edited to change another file
        # reconfigures). Its header (Caught-by, Expect) is read by the meta-check when it runs,
        # so an edited header gives its verdict at the next ctest, built or not.
        set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${patchfile})
        file(STRINGS ${patchfile} target_file REGEX "^\\+\\+\\+ ")
        string(REGEX REPLACE "^\\+\\+\\+ (b/)?([^\t ]+).*" "\\2" target_file "${target_file}")
        get_filename_component(target_file "${target_file}" NAME)
        if(NOT target_file IN_LIST student_names)
            message(FATAL_ERROR "${patchfile}: its '+++ b/FILE' line must name one of the lab's "
                                "student files (${student_names}) in solutions/${id}/")
        endif()

        set(mdir ${CMAKE_BINARY_DIR}/mutants/${id}/${name})
        set(files "")
        foreach(f IN LISTS student_names)
            if(f STREQUAL target_file)
                # A patch that no longer applies fails its meta-check, not the build
                # (common/cmake/ApplyMutant.cmake).
                add_custom_command(OUTPUT ${mdir}/${f}
                    BYPRODUCTS ${mdir}/built-from.patch
                    COMMAND ${CMAKE_COMMAND} -DPATCH=${PATCH_EXECUTABLE} -DSOLUTION=${soldir}/${f}
                            -DPATCHFILE=${patchfile} -DOUT=${mdir}/${f}
                            -DROOT=${CMAKE_SOURCE_DIR} -DLAB=${id} -DNAME=${name}
                            -P ${CMAKE_SOURCE_DIR}/common/cmake/ApplyMutant.cmake
                    DEPENDS ${soldir}/${f} ${patchfile}
                            ${CMAKE_SOURCE_DIR}/common/cmake/ApplyMutant.cmake
                    COMMENT "Mutant ${id}/${name}: patching ${f}" VERBATIM)
                list(APPEND files ${mdir}/${f})
            else()
                list(APPEND files ${soldir}/${f})
            endif()
        endforeach()
        string(MAKE_C_IDENTIFIER "${name}" cname)
        get_property(lab_libs GLOBAL PROPERTY CG_LAB_${nn}_LIBS)
        _cg_add_lab_library(lab${nn}_mutant_${cname} ${nn} "${files}")
        target_include_directories(lab${nn}_mutant_${cname} PUBLIC ${labdir})
        target_link_libraries(lab${nn}_mutant_${cname} PUBLIC cg ${lab_libs})
        target_compile_definitions(lab${nn}_mutant_${cname} PRIVATE
                                   "CG_LAB_DATA_DIR=::cg::kitPath(\"labs/${id}/data\")")
        target_precompile_headers(lab${nn}_mutant_${cname} REUSE_FROM cg_pch_lab)
        _cg_lab_test_binary(${id} ${nn} lab${nn}_mutant_${cname}_tests lab${nn}_mutant_${cname}
                            ${CMAKE_BINARY_DIR}/bin/${id}-solution)
        # The manifest (cg_write_lab_manifest) names each mutant's target: tools/labs reads it.
        file(RELATIVE_PATH relpatch ${CMAKE_SOURCE_DIR} ${patchfile})
        set_property(GLOBAL APPEND PROPERTY CG_LAB_${id}_MUTANTS
                     "${name}|lab${nn}_mutant_${cname}_tests|${relpatch}")
        add_test(NAME meta.${id}.mutant.${name}
                 COMMAND ${meta} mutant --lab ${id} --patch ${patchfile} --built ${mdir}
                         --binary $<TARGET_FILE:lab${nn}_mutant_${cname}_tests>)
        set_tests_properties(meta.${id}.mutant.${name} PROPERTIES
            LABELS "${id};meta" TIMEOUT 120
            ENVIRONMENT "CG_TEST_OUT=${CMAKE_BINARY_DIR}/test-output/${id}/mutant-${name}")
    endforeach()
endfunction()

# build/labs.json: what tools/labs needs to know about each lab (gallery, run, grade, test).
# Each lab also gets a target labNN_check: every labNN* target that `all` builds (each flavour,
# its tests and mutants) and the compare tool, which is what the lab's CTest tests need
# (tools/labs test LAB builds it; the manifest names it as "check_target").
function(cg_write_lab_manifest)
    get_property(labs GLOBAL PROPERTY CG_LABS)
    get_property(all_targets DIRECTORY ${CMAKE_SOURCE_DIR} PROPERTY BUILDSYSTEM_TARGETS)
    set(json "{}")
    if(CG_HAVE_SOLUTIONS)
        string(JSON json SET "${json}" solutions true)
    else()
        string(JSON json SET "${json}" solutions false)
    endif()
    string(JSON json SET "${json}" labs "[]")
    set(i 0)
    foreach(id IN LISTS labs)
        string(REGEX MATCH "^[0-9][0-9]" nn "${id}")
        add_custom_target(lab${nn}_check)
        add_dependencies(lab${nn}_check cg-compare)
        # Every program of the lab, by flavour: "run" (the driver), "solution_run", "tests",
        # "solution_tests", "graded_tests", ... (the target's name after labNN_), each with its
        # target and its file under the build folder. tools/labs and the grader read names
        # from here, never rebuild them.
        set(programs "{}")
        foreach(t IN LISTS all_targets)
            get_target_property(excluded ${t} EXCLUDE_FROM_ALL)
            if(t MATCHES "^lab${nn}(_|$)" AND NOT excluded)
                add_dependencies(lab${nn}_check ${t})
            endif()
            get_target_property(type ${t} TYPE)
            if(type STREQUAL "EXECUTABLE" AND NOT t MATCHES "^lab${nn}_mutant_"
               AND t MATCHES "^lab${nn}_(.+)$")
                set(flavour "${CMAKE_MATCH_1}")
                get_target_property(file ${t} OUTPUT_NAME)
                if(NOT file)
                    set(file ${t})
                endif()
                string(JSON programs SET "${programs}" "${flavour}"
                       "{\"target\": \"${t}\", \"binary\": \"bin/${file}\"}")
            endif()
        endforeach()
        get_property(title GLOBAL PROPERTY CG_LAB_${id}_TITLE)
        get_property(picture GLOBAL PROPERTY CG_LAB_${id}_PICTURE)
        get_property(student GLOBAL PROPERTY CG_LAB_${id}_STUDENT)
        get_property(mutant_list GLOBAL PROPERTY CG_LAB_${id}_MUTANTS)
        set(mutants "{}")
        foreach(m IN LISTS mutant_list)
            string(REPLACE "|" ";" parts "${m}")
            list(GET parts 0 name)
            list(GET parts 1 target)
            list(GET parts 2 patch)
            string(JSON mutants SET "${mutants}" "${name}"
                   "{\"target\": \"${target}\", \"binary\": \"bin/${target}\", \"patch\": \"${patch}\"}")
        endforeach()
        set(files "[]")
        set(k 0)
        foreach(f IN LISTS student)
            string(JSON files SET "${files}" ${k} "\"${f}\"")
            math(EXPR k "${k} + 1")
        endforeach()
        string(REPLACE "\\" "\\\\" title "${title}")
        string(REPLACE "\"" "\\\"" title "${title}")
        set(entry "{}")
        string(JSON entry SET "${entry}" id "\"${id}\"")
        string(JSON entry SET "${entry}" number "\"${nn}\"")
        string(JSON entry SET "${entry}" title "\"${title}\"")
        string(JSON entry SET "${entry}" picture "\"${picture}\"")
        string(JSON entry SET "${entry}" student "${files}")
        string(JSON entry SET "${entry}" check_target "\"lab${nn}_check\"")
        string(JSON entry SET "${entry}" programs "${programs}")
        string(JSON entry SET "${entry}" mutants "${mutants}")
        string(JSON json SET "${json}" labs ${i} "${entry}")
        math(EXPR i "${i} + 1")
    endforeach()
    file(WRITE ${CMAKE_BINARY_DIR}/labs.json "${json}\n")
endfunction()
