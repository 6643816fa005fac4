# The framework: library `cg`, one header per module under include/cg/.
add_library(cg STATIC
    src/camera.cpp src/canvas.cpp src/cli.cpp src/paths.cpp src/compare.cpp src/image.cpp src/parallel.cpp src/plot.cpp
    src/error.cpp src/point_editor.cpp src/points_file.cpp src/progress.cpp src/rng.cpp src/scene.cpp src/stats.cpp src/estimate_check.cpp src/timing.cpp src/task_survey.cpp
    src/signal.cpp)
target_include_directories(cg PUBLIC include)
target_include_directories(cg SYSTEM PRIVATE ${PCG_INCLUDE_DIR})
target_link_libraries(cg PUBLIC glm::glm CLI11::CLI11
                      PRIVATE OpenImageIO::OpenImageIO PkgConfig::CAIRO TBB::tbb
                              nlohmann_json::nlohmann_json tinyobjloader::tinyobjloader_double)

# Test support for every lab's tests: reference comparison, artifacts, and main() with the
# grader's result channel (src/test_main.cpp).
add_library(cg_test STATIC src/testing.cpp src/lab_driver.cpp src/test_main.cpp)
target_link_libraries(cg_test PUBLIC cg GTest::gtest PRIVATE nlohmann_json::nlohmann_json)

add_executable(cg-compare tools/compare.cpp)
target_link_libraries(cg-compare PRIVATE cg)

# The windows, a library of their own, so only the labs with --window link GLFW, Dear ImGui and
# libepoxy (and need a display to test): the viewer (cg/viewer.h), the 2D test bed
# (cg/testbed.h) and the explorer (cg/explorer.h), which share the window set-up of
# src/gl_window.h.
add_library(cg_viewer STATIC src/gl_window.cpp src/viewer.cpp src/testbed.cpp src/gl_live.cpp
                      src/explorer.cpp)
# Dear ImGui is public: a test bed's controls are the lab's own ImGui widgets (cg/testbed.h).
target_link_libraries(cg_viewer PUBLIC cg cg_gl PkgConfig::IMGUI
                      PRIVATE glfw PkgConfig::EPOXY Threads::Threads ${CMAKE_DL_LIBS})

add_executable(cg-viewer-demo tools/viewer_demo.cpp)
target_link_libraries(cg-viewer-demo PRIVATE cg_viewer)

# Ray queries through Embree (cg/raytrace.h), a library of its own so only the labs that trace
# scenes link Embree.
add_library(cg_raytrace STATIC src/raytrace.cpp)
target_link_libraries(cg_raytrace PUBLIC cg PRIVATE embree)

# Eye rays by GLM's unProject (cg/eye_ray.h), a library of its own: lab 15's students write
# their own (Task 15.1), and lab 15 does not link it.
add_library(cg_eyeray STATIC src/eye_ray.cpp)
target_link_libraries(cg_eyeray PUBLIC cg)

# The mesh layer (cg/mesh.h, cg/mesh_io.h): an indexed triangle mesh, its picture (through
# cg_raytrace), OBJ and PLY files, for the modelling labs.
add_library(cg_mesh STATIC src/mesh.cpp src/mesh_io.cpp)
target_link_libraries(cg_mesh PUBLIC cg PRIVATE cg_raytrace cg_eyeray tinyobjloader::tinyobjloader_double)

# Border-mode indexing (cg/border.h), a library of its own: the labs after 18 link it; lab 18,
# whose students write it (Task 18.1), links it into its tests only (TEST_LIBS), as a reference.
# It indexes by OpenImageIO's wrap modes.
add_library(cg_border STATIC src/border.cpp)
target_link_libraries(cg_border PUBLIC cg PRIVATE OpenImageIO::OpenImageIO)

# Spectra and the CIE's tables (cg/spectrum.h): the colour-matching functions of 1931, the
# illuminants D65 and A, a sampled spectrum and its integral, for labs 28, 01, 05 and 26.
add_library(cg_spectrum STATIC src/spectrum.cpp src/cie_tables.cpp)
target_include_directories(cg_spectrum PUBLIC include)

# Pearson's chi-square goodness of fit (cg/chi_square.h, header-only), for the tests of a sampler
# against the density it claims: its p-value from Boost.Math's incomplete gamma function. Labs 27
# and 30 link it into their tests (TEST_LIBS) and list libboost-dev in their packages.txt.
find_package(Boost 1.65 QUIET)
if(Boost_FOUND)
    add_library(cg_chisquare INTERFACE)
    target_include_directories(cg_chisquare INTERFACE include)
    target_link_libraries(cg_chisquare INTERFACE Boost::headers)
endif()

# OpenGL for the shader labs (cg/gl.h): a headless context through EGL (Mesa's surfaceless
# platform: no display, no GPU), render targets, shader programs, meshes; GL and EGL functions
# from libepoxy.
add_library(cg_gl STATIC src/gl.cpp src/gl_lab.cpp)
target_link_libraries(cg_gl PUBLIC cg PkgConfig::EPOXY)
