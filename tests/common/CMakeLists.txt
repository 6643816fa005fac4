# Unit tests of the framework, one file per module of common/; one CTest test runs them all.
add_executable(cg_common_tests
    camera_test.cpp canvas_test.cpp cli_test.cpp compare_test.cpp error_test.cpp eye_ray_test.cpp
    image_test.cpp
    mesh_test.cpp mesh_io_test.cpp parallel_test.cpp plot_test.cpp point_editor_test.cpp progress_test.cpp
    raytrace_test.cpp rng_test.cpp scene_test.cpp signal_test.cpp spectrum_test.cpp stats_test.cpp
    timing_test.cpp todo_test.cpp)
target_link_libraries(cg_common_tests PRIVATE cg cg_raytrace cg_mesh cg_border cg_eyeray cg_spectrum
                      cg_test GTest::gtest)
# cg/chi_square.h needs Boost.Math, which only the labs that test samplers list (27, 30).
if(TARGET cg_chisquare)
    target_sources(cg_common_tests PRIVATE chi_square_test.cpp)
    target_link_libraries(cg_common_tests PRIVATE cg_chisquare)
endif()
add_test(NAME common COMMAND cg_common_tests)
set_tests_properties(common PROPERTIES LABELS "common" TIMEOUT 120
                     ENVIRONMENT "CG_TEST_OUT=${CMAKE_BINARY_DIR}/test-output/common")

# Headless OpenGL (cg_gl): run with no display at all, as in CI.
add_executable(cg_gl_tests gl_test.cpp)
target_link_libraries(cg_gl_tests PRIVATE cg_gl cg_test GTest::gtest PkgConfig::EPOXY)
set(_gl_preload "")
if(CG_WINDOW_TEST_PRELOAD) # the sanitize build: keep Mesa's driver loaded (top-level CMakeLists)
    set(_gl_preload LD_PRELOAD=${CG_WINDOW_TEST_PRELOAD})
endif()
add_test(NAME common.gl
         COMMAND ${CMAKE_COMMAND} -E env --unset=DISPLAY --unset=WAYLAND_DISPLAY ${_gl_preload}
                 $<TARGET_FILE:cg_gl_tests>)
set_tests_properties(common.gl PROPERTIES LABELS "common" TIMEOUT 120
                     ENVIRONMENT "CG_TEST_OUT=${CMAKE_BINARY_DIR}/test-output/common")

# The viewer window and the 2D test bed (cg_viewer) have their own program, so the tests above need no display. One
# test runs without a display; the other opens windows under xvfb-run, and fails (never skips)
# where xvfb-run is missing.
add_executable(cg_viewer_tests viewer_test.cpp testbed_test.cpp)
target_link_libraries(cg_viewer_tests PRIVATE cg_viewer cg_test GTest::gtest)
add_test(NAME common.viewer.no_display
         COMMAND ${CMAKE_COMMAND} -E env --unset=DISPLAY --unset=WAYLAND_DISPLAY
                 $<TARGET_FILE:cg_viewer_tests> --gtest_filter=ViewerNoDisplay.*:TestBedNoDisplay.*)
find_program(CG_XVFB_RUN xvfb-run)
if(CG_XVFB_RUN)
    set(_preload "")
    if(CG_WINDOW_TEST_PRELOAD) # the sanitize build (top-level CMakeLists.txt says why)
        set(_preload ${CMAKE_COMMAND} -E env LD_PRELOAD=${CG_WINDOW_TEST_PRELOAD})
    endif()
    add_test(NAME common.viewer.window
             COMMAND ${CG_XVFB_RUN} -a -s "-screen 0 1280x1024x24" ${_preload}
                     $<TARGET_FILE:cg_viewer_tests> --gtest_filter=ViewerWindow.*:TestBedWindow.*)
else()
    add_test(NAME common.viewer.window
             COMMAND sh -c "echo 'xvfb-run is missing: install xvfb and xauth (tools/labs setup)' >&2; exit 1")
endif()
set_tests_properties(common.viewer.no_display common.viewer.window PROPERTIES
                     LABELS "common" TIMEOUT 120
                     ENVIRONMENT "CG_TEST_OUT=${CMAKE_BINARY_DIR}/test-output/common")
# One xvfb-run at a time (the labs' window tests too, CgLab.cmake): two started together with
# -a can pick the same display number, and one then loses its X server mid-test.
set_tests_properties(common.viewer.window PROPERTIES RESOURCE_LOCK xvfb)

# The compile-must-fail checker (common/cmake/CompileFail.cmake) on snippets with a known verdict:
# it passes the good one and fails each bad one with the reason named here.
set(_cf_dir ${CMAKE_CURRENT_SOURCE_DIR}/compile-fail)
foreach(_case IN ITEMS "rejected_for_its_reason|rejected as expected"
                       "compiles_anyway|compiled, but must not"
                       "wrong_reason|not for the stated reason"
                       "broken_legal_branch|its legal alternative")
    string(REPLACE "|" ";" _case "${_case}")
    list(GET _case 0 _name)
    list(GET _case 1 _verdict)
    add_test(NAME common.compile_fail.${_name}
             COMMAND ${CMAKE_COMMAND} -DCOMPILER=${CMAKE_CXX_COMPILER}
                     -DSOURCE=${_cf_dir}/${_name}.cpp -DFLAGS=${CMAKE_CXX20_STANDARD_COMPILE_OPTION}
                     -P ${CMAKE_SOURCE_DIR}/common/cmake/CompileFail.cmake)
    set_tests_properties(common.compile_fail.${_name} PROPERTIES LABELS "common"
                         PASS_REGULAR_EXPRESSION "${_verdict}" TIMEOUT 60)
endforeach()
