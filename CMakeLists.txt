# One build for the whole kit: the framework (common/), every lab twice (starter from labs/,
# solution from solutions/ when that folder exists), the tests, and the instructor's meta-checks.
cmake_minimum_required(VERSION 3.22)
project(cgpp_labs VERSION 0.1 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
    set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
# Line tables only (-g1) for everything but the student's own file, which gets full debug
# information (cg_add_lab): backtraces and stepping work everywhere, variables in the code a
# student writes, and the kit compiles about a quarter faster (the suite's budget).
if(CMAKE_BUILD_TYPE STREQUAL "RelWithDebInfo")
    set(CMAKE_CXX_FLAGS_RELWITHDEBINFO "-O2 -g1 -DNDEBUG")
    set(CMAKE_C_FLAGS_RELWITHDEBINFO "-O2 -g1 -DNDEBUG")
endif()
# The programs find the kit's files (a lab's data, its references) through this record, so no
# absolute path is compiled into them (cg/paths.h).
file(WRITE ${CMAKE_BINARY_DIR}/bin/cg-source-root.txt "${CMAKE_SOURCE_DIR}\n")

# Warnings on, results reproducible: IEEE arithmetic as written (no unsafe-math shortcuts),
# no fused multiply-adds that would move
# results between compilers and CPUs (common/README.md, "Determinism"). __FILE__ is made relative to
# the source tree so "not implemented" messages read labs/03-durer/durer.cpp:41.
add_compile_options(-Wall -Wextra -Wpedantic -Winvalid-pch -ffp-contract=off
                    -fmacro-prefix-map=${CMAKE_SOURCE_DIR}/=)
# ccache, when installed, lets the instructor's meta-checks reuse the main build: the student
# release and the Gradescope tree compile the same sources at other paths. Paths are hashed
# relative to each tree's root (so the compiler sees relative paths, and __FILE__ is mapped
# back to a path from the root below), and the build directory is left out of the hash.
find_program(CG_CCACHE ccache)
if(CG_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
    # The sloppiness lets ccache cache compiles that use the precompiled header (CgLab.cmake).
    set(CMAKE_CXX_COMPILER_LAUNCHER ${CMAKE_COMMAND} -E env CCACHE_BASEDIR=${CMAKE_SOURCE_DIR}
        CCACHE_NOHASHDIR=1 CCACHE_SLOPPINESS=pch_defines,time_macros,include_file_mtime,include_file_ctime
        ${CG_CCACHE})
    set(CMAKE_C_COMPILER_LAUNCHER ${CMAKE_CXX_COMPILER_LAUNCHER})
    # GCC uses the last matching map, so the deepest comes last.
    add_compile_options(-fmacro-prefix-map=../= -fmacro-prefix-map=../../=
                        -fmacro-prefix-map=../../../= -fmacro-prefix-map=../../../../=)
endif()
# gold links the kit's ~100 test programs four times faster than the default linker.
include(CheckLinkerFlag)
check_linker_flag(CXX -fuse-ld=gold CG_HAVE_GOLD)
if(CG_HAVE_GOLD)
    add_link_options(-fuse-ld=gold)
endif()
option(CG_WERROR "Treat warnings as errors" OFF)
if(CG_WERROR)
    add_compile_options(-Werror)
endif()
option(CG_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(CG_SANITIZE)
    add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
                        -fno-sanitize-recover=undefined)
    add_link_options(-fsanitize=address,undefined)
    # Mesa unloads its GL driver at exit; LeakSanitizer then takes the driver's live
    # allocations for leaks "from an unknown module". The window tests keep the software
    # driver loaded (LD_PRELOAD, after the ASan runtime, which must come first), so they are not.
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so
                    OUTPUT_VARIABLE _asan OUTPUT_STRIP_TRAILING_WHITESPACE)
    find_file(CG_SWRAST_DRI swrast_dri.so PATHS /usr/lib/x86_64-linux-gnu/dri /usr/lib/dri
              /usr/lib64/dri NO_DEFAULT_PATH)
    if(CG_SWRAST_DRI)
        set(CG_WINDOW_TEST_PRELOAD "${_asan}:${CG_SWRAST_DRI}")
    endif()
endif()

include(CTest)
include(GoogleTest)
include(common/cmake/Dependencies.cmake)
include(common/cmake/CgLab.cmake)

# A meta-check's planted fixture (tools/fixtures/KIND/) proves the check bites: the self-test
# wants exactly the fixture's expected.txt (meta.KIND.planted), and the plain check run on the
# fixture must fail (meta.KIND.planted_fails).
# With PLAIN, also the kit-wide check itself, meta.KIND (tools/labs.py meta KIND).
function(cg_planted_meta_check kind)
    if("PLAIN" IN_LIST ARGN)
        add_test(NAME meta.${kind}
                 COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tools/labs.py meta ${kind})
    endif()
    add_test(NAME meta.${kind}.planted
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tools/labs.py meta ${kind}
                     --self-test)
    add_test(NAME meta.${kind}.planted_fails
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tools/labs.py meta ${kind}
                     --root ${CMAKE_SOURCE_DIR}/tools/fixtures/${kind})
    set_tests_properties(meta.${kind}.planted_fails PROPERTIES WILL_FAIL TRUE)
endfunction()

# The student release has no solutions/ folder: it must still configure, build and test.
if(EXISTS ${CMAKE_SOURCE_DIR}/solutions)
    set(CG_HAVE_SOLUTIONS ON)
    set(CG_HAVE_SOLUTIONS_JSON true)
else()
    set(CG_HAVE_SOLUTIONS OFF)
    set(CG_HAVE_SOLUTIONS_JSON false)
    message(STATUS "No solutions/ folder: building the student release")
endif()

add_subdirectory(common)
add_subdirectory(tests/common)

# The labs, one declaration each (common/cmake/CgLab.cmake says what each produces).
if(EXISTS ${CMAKE_SOURCE_DIR}/labs/01-first-light)
    pkg_check_modules(LCMS2 REQUIRED IMPORTED_TARGET lcms2)
    cg_add_lab(01-first-light
        TITLE   "First light: the lamp over the table in watts, radiance, photons and display codes"
        HEADER  first_light.h
        STUDENT first_light.cpp
        GIVEN   table.cpp
        LIBS    cg_spectrum cg_eyeray
        TEST_LIBS PkgConfig::LCMS2
        DRIVER_LIBS cg_viewer
        WINDOW_TEST physical.png --width 64 --height 48
        PICTURE physical.png)
endif()

cg_add_lab(04-corner-cutting
    TITLE   "A 2D test bed: corner cutting of open and closed polygons, and its limit curve"
    HEADER  corner_cutting.h
    STUDENT corner_cutting.cpp
    DRIVER_LIBS cg_viewer
    WINDOW_TEST corner_cutting.png --steps 3
    PICTURE corner_cutting.png)

# Lab 05's tests hold L* against LittleCMS 2's cmsXYZ2Lab (TEST_LIBS; lcms2.h in its rubric's
# reference_headers), as lab 28's do.
if(EXISTS ${CMAKE_SOURCE_DIR}/labs/05-perception)
    pkg_check_modules(LCMS2 REQUIRED IMPORTED_TARGET lcms2)
    cg_add_lab(05-perception
        TITLE   "Perception: CIE lightness, grey ramps even in luminance and in L*, Mach bands, simultaneous contrast, visible banding"
        HEADER  perception.h
        STUDENT perception.cpp
        GIVEN   picture.cpp
        TEST_LIBS PkgConfig::LCMS2
        DRIVER_LIBS cg_viewer
        WINDOW_TEST machbands.png --width 64 --ramp-width 16
        PICTURE machbands.png)
endif()

# Lab 06 draws its scenes through the framework's ray queries (cg_mesh: Embree finds the
# triangle each pixel sees); the student's code decides the colour.
cg_add_lab(06-scene-graph-3d
    TITLE   "Fixed-function 3D: a scene graph of reused components, WPF's reflectance model, flat and Gouraud shading"
    HEADER  scene_graph.h
    STUDENT scene_graph.cpp
    GIVEN   scene_file.cpp renderer.cpp
    LIBS    cg_mesh
    DRIVER_LIBS cg_viewer
    WINDOW_TEST phong.png --width 64 --height 48
    PICTURE phong.png)

cg_add_lab(07-geometry
    TITLE   "Essential geometry: lines, rays, spheres, barycentric coordinates, polygons"
    HEADER  geometry.h
    STUDENT geometry.cpp
    PICTURE overview.png)

if(EXISTS ${CMAKE_SOURCE_DIR}/labs/09-mesh-functions)
    # meshoptimizer: the tests hold splitSeams (Task 09.5) against its vertex remap; OpenImageIO's
    # interppixel_NDC holds the texture lookup (Task 09.6); cg_mesh's Embree barycentrics hold
    # the weights (Task 09.1).
    find_package(meshoptimizer REQUIRED)
    cg_add_lab(09-mesh-functions
        TITLE   "Functions on meshes: barycentric and scanline interpolation, triangulations, seams, texture mapping"
        HEADER  mesh_functions.h
        STUDENT mesh_functions.cpp
        GIVEN   surfaces.cpp pictures.cpp
        LIBS    cg_mesh
        TEST_LIBS meshoptimizer::meshoptimizer OpenImageIO::OpenImageIO
        DRIVER_LIBS cg_viewer
        WINDOW_TEST grid.png --width 64
        PICTURE textured.png)
endif()

cg_add_lab(02-clock-scene
    TITLE   "2D graphics: a retained-mode scene graph, templates instanced under transforms, a clock"
    HEADER  clock.h
    STUDENT clock.cpp
    GIVEN   scene.cpp
    PICTURE clock.png)

cg_add_lab(03-durer
    TITLE   "An ancient renderer made modern: Dürer's perspective wireframe"
    HEADER  durer.h
    STUDENT durer.cpp
    PICTURE cube.png)
# Lab 08's tests hold the student's boundaries, manifold checks, Euler characteristics, edge
# collapses and swaps against OpenMesh's half-edge view of the same meshes (TEST_LIBS: the
# student's file cannot link it); its files are read through cg_mesh (cg/mesh_io.h).
if(EXISTS ${CMAKE_SOURCE_DIR}/labs/08-mesh-basics)
    find_package(OpenMesh REQUIRED)
    cg_add_lab(08-mesh-basics
        TITLE   "Meshes: polyline boundaries, edge uses, boundary loops, manifold and orientation checks, edge collapse and swap"
        HEADER  mesh_basics.h
        STUDENT mesh_basics.cpp
        GIVEN   pictures.cpp study.cpp
        LIBS    cg_mesh
        TEST_LIBS OpenMeshCore
        DRIVER_LIBS cg_viewer
        WINDOW_TEST boundary.png
        PICTURE boundary.png)
endif()

# Lab 25's tests hold the student's half-edge topology against OpenMesh (valences, boundary
# loops, Euler characteristic, genus), the QEM simplification against meshoptimizer's
# meshopt_simplify (distance to the original at the same budget) and the vertex-cache work
# against meshopt_analyzeVertexCache and meshopt_optimizeVertexCache (TEST_LIBS). The driver's
# --study and the benchmark race meshopt_simplify too (DRIVER_LIBS; the rubric's
# reference_headers refuses a submission that includes meshoptimizer.h). Eigen does the sparse
# least-squares solve of the given solver.cpp.
if(EXISTS ${CMAKE_SOURCE_DIR}/labs/25-mesh-processing)
    find_package(OpenMesh REQUIRED)
    find_package(meshoptimizer REQUIRED)
    find_package(Eigen3 3.3 REQUIRED NO_MODULE)
    cg_add_lab(25-mesh-processing
        TITLE   "Meshes: half-edges, topology and genus, QEM level of detail, Laplacian smoothing and coordinates, vertex-cache order"
        HEADER  mesh_processing.h
        STUDENT mesh_processing.cpp
        GIVEN   shapes.cpp solver.cpp distance.cpp pictures.cpp
        LIBS    cg_mesh Eigen3::Eigen
        TEST_LIBS OpenMeshCore meshoptimizer::meshoptimizer
        BENCHMARK benchmark.cpp
        DRIVER_LIBS cg_viewer meshoptimizer::meshoptimizer
        WINDOW_TEST lod_live.png --width 96
        PICTURE lod.png)
endif()

cg_add_lab(10-transform2d
    TITLE   "Transformations in two dimensions: matrices, windowing, SVD, frames, normals"
    HEADER  transform2d.h
    STUDENT transform2d.cpp
    GIVEN   scene.cpp
    PICTURE lamp.png)

cg_add_lab(11-rotations
    TITLE   "Rotations in three dimensions: Euler angles, axis-angle, quaternions, slerp, arcball"
    HEADER  rotations.h
    STUDENT rotations.cpp
    PICTURE pose_strip.png)

cg_add_lab(12-typed-geometry
    TITLE   "A transformation library whose types know points from vectors and normals"
    HEADER  typed_geometry.h
    STUDENT typed_geometry.cpp
    PICTURE normals.png
    MUST_NOT_COMPILE must-not-compile
    BENCHMARK benchmark.cpp)

cg_add_lab(13-camera
    TITLE   "Camera specifications and transformations: view, perspective and orthographic matrices"
    HEADER  camera_matrices.h
    STUDENT camera_matrices.cpp
    PICTURE corner.png)

# Lab 14's tests hold the half-float encoding against Imath's half (the type OpenEXR and
# OpenImageIO store halves in) and its premultiplied over against OpenImageIO's
# ImageBufAlgo::over: TEST_LIBS, and both headers in its rubric's reference_headers. Its
# pictures see the scene through the framework's ray queries (cg_mesh).
if(EXISTS ${CMAKE_SOURCE_DIR}/labs/14-approximations)
    find_package(Imath 3 REQUIRED CONFIG)
    cg_add_lab(14-approximations
        TITLE   "Standard approximations: 8-bit and half buffers, normalized Blinn-Phong, coverage, one model for omni, spot and directional lights"
        HEADER  approximations.h
        STUDENT approximations.cpp
        GIVEN   scene.cpp
        LIBS    cg_mesh
        TEST_LIBS Imath::Imath OpenImageIO::OpenImageIO
        DRIVER_LIBS cg_viewer
        WINDOW_TEST lights.png --width 64 --height 48
        PICTURE lights.png)
endif()

cg_add_lab(15-raycast-raster
    TITLE   "Ray casting and rasterization: one scene, rendered pixels-first and triangles-first"
    HEADER  raycast_raster.h
    STUDENT raycast_raster.cpp
    GIVEN   renderer.cpp study.cpp
    DRIVER_LIBS cg_viewer
    WINDOW_TEST raycast.png --width 64 --height 48
    PICTURE raycast.png
    BENCHMARK benchmark.cpp)

cg_add_lab(16-opengl
    TITLE   "Real-time platforms: an OpenGL program with buffers, shaders, a matrix stack and picking"
    HEADER  opengl.h
    STUDENT opengl.cpp shade.vert shade.frag
    GIVEN   renderer.cpp study.cpp
    LIBS    cg_gl
    DRIVER_LIBS cg_viewer
    WINDOW_TEST lamp.png --width 96 --height 72
    PICTURE lamp.png)

# Lab 17's tests hold the student's compositing against OpenImageIO's ImageBufAlgo (over,
# premult, resize, ...), and its study rounds buffers by OpenImageIO's own conversions: LIBS.
cg_add_lab(17-compositing
    TITLE   "Image compositing: premultiplied alpha, Porter-Duff operators, linear light, MIP pyramids"
    HEADER  compositing.h
    STUDENT compositing.cpp
    GIVEN   pictures.cpp study.cpp
    LIBS    OpenImageIO::OpenImageIO
    DRIVER_LIBS cg_viewer
    WINDOW_TEST linear_vs_encoded.png
    PICTURE operators.png)

# Lab 18's tests hold the student's DFT against FFTW's and the border modes against the
# framework's (cg_border), and its benchmark races the DFT against FFTW: TEST_LIBS, so that a
# student file calling either does not link.
if(EXISTS ${CMAKE_SOURCE_DIR}/labs/18-sampling)
    pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)
    cg_add_lab(18-sampling
        TITLE   "Sampling and signal processing: convolution, border modes, the DFT, reconstruction, aliasing"
        HEADER  sampling.h
        STUDENT sampling.cpp
        GIVEN   study.cpp
        TEST_LIBS PkgConfig::FFTW3 cg_border
        BENCHMARK benchmark.cpp
        DRIVER_LIBS cg_viewer
        WINDOW_TEST zoneplate.png --size 64
        PICTURE zoneplate.png)
endif()

# Lab 19's student code reads past an image's edges through the framework's border indexing
# (cg_border: LIBS); its tests and benchmark hold the resize against OpenImageIO's
# ImageBufAlgo::resize (TEST_LIBS).
cg_add_lab(19-resample
    TITLE   "Enlarging and shrinking images: pixel centres, band-limited separable resampling"
    HEADER  resample.h
    STUDENT resample.cpp
    GIVEN   study.cpp
    LIBS    cg_border
    TEST_LIBS OpenImageIO::OpenImageIO
    BENCHMARK benchmark.cpp
    DRIVER_LIBS cg_viewer
    WINDOW_TEST resized.png --factor 0.5
    PICTURE shrunk.png)

if(EXISTS ${CMAKE_SOURCE_DIR}/labs/20-texturing)
    cg_add_lab(20-texturing
        TITLE   "Textures: nearest, bilinear and trilinear lookup, MIP levels from derivatives, wrap modes, bump and environment maps, Perlin noise"
        HEADER  texture.h
        STUDENT texture.cpp
        GIVEN   perlin_table.cpp study.cpp
        LIBS    cg_border
        TEST_LIBS OpenImageIO::OpenImageIO
        DRIVER_LIBS cg_viewer
        WINDOW_TEST board.png --width 64
        PICTURE plane.png)
endif()

# Lab 21's tests hold the two-finger similarity against Eigen's umeyama (the least-squares
# similarity of two point sets, exact for two points): TEST_LIBS, and the rubric refuses Eigen's
# headers, which linking alone cannot keep out of a student file. Its rotations are held to
# GLM's quaternion functions (glm::rotation, glm::angleAxis).
if(EXISTS ${CMAKE_SOURCE_DIR}/labs/21-manipulators)
    find_package(Eigen3 3.3 REQUIRED NO_MODULE)
    cg_add_lab(21-manipulators
        TITLE   "Interaction techniques: two-finger similarities, the trackball, the arcball held to an axis, Unicam"
        HEADER  manipulators.h
        STUDENT manipulators.cpp
        GIVEN   geometry.cpp interactor.cpp pictures.cpp
        LIBS    cg_mesh
        TEST_LIBS Eigen3::Eigen
        DRIVER_LIBS cg_viewer
        WINDOW_TEST live.png
        PICTURE drift.png)
endif()

cg_add_lab(22-splines
    TITLE   "Spline curves: Hermite, Bezier, Catmull-Rom and its parameterizations, B-splines, subdivision"
    HEADER  splines.h
    STUDENT splines.cpp
    DRIVER_LIBS cg_viewer
    WINDOW_TEST parameterizations.png
    PICTURE parameterizations.png)

# Lab 23's tests hold the student's Catmull-Clark against OpenSubdiv's Far refinement and limit
# masks on the same control meshes (TEST_LIBS: a student file that calls OpenSubdiv does not
# link); its benchmark races the student's refinement against OpenSubdiv's (a benchmark links
# TEST_LIBS too).
if(EXISTS ${CMAKE_SOURCE_DIR}/labs/23-subdivision)
    # Debian 12's OpenSubdivConfig.cmake names static libraries its package does not ship
    # (libosdCPU.a), so find_package(OpenSubdiv) stops there: the shared library and the headers
    # of libosd-dev are found directly instead.
    find_library(CG_OSD_CPU osdCPU REQUIRED)
    find_path(CG_OSD_INCLUDE opensubdiv/far/topologyRefiner.h REQUIRED)
    add_library(cg_opensubdiv INTERFACE)
    target_link_libraries(cg_opensubdiv INTERFACE ${CG_OSD_CPU})
    target_include_directories(cg_opensubdiv SYSTEM INTERFACE ${CG_OSD_INCLUDE})
    cg_add_lab(23-subdivision
        TITLE   "Subdivision surfaces: Bezier patches, Catmull-Clark with extraordinary vertices, creases and limit positions"
        HEADER  subdivision.h
        STUDENT subdivision.cpp
        GIVEN   mesh_file.cpp pictures.cpp
        LIBS    cg_mesh
        TEST_LIBS cg_opensubdiv
        BENCHMARK benchmark.cpp
        DRIVER_LIBS cg_viewer
        WINDOW_TEST refined.png --width 240
        PICTURE refined.png)
endif()

# Lab 24's tests hold the student's marching cubes against OpenVDB's volumeToMesh on the same
# grid (TEST_LIBS: the student's file cannot call it). OpenVDB's own FindOpenVDB.cmake asks for
# Boost.Iostreams, which volumeToMesh does not need: the library, its headers and Imath (its
# half type) are found directly instead.
if(EXISTS ${CMAKE_SOURCE_DIR}/labs/24-implicits)
    find_path(CG_OPENVDB_INCLUDE_DIR openvdb/tools/VolumeToMesh.h REQUIRED)
    find_library(CG_OPENVDB_LIBRARY openvdb REQUIRED)
    find_package(Imath CONFIG REQUIRED)
    add_library(cg_openvdb INTERFACE)
    target_include_directories(cg_openvdb SYSTEM INTERFACE ${CG_OPENVDB_INCLUDE_DIR})
    target_link_libraries(cg_openvdb INTERFACE ${CG_OPENVDB_LIBRARY} Imath::Imath TBB::tbb)
    cg_add_lab(24-implicits
        TITLE   "Implicit surfaces: marching squares and cubes, blobby sums, sphere tracing"
        HEADER  implicits.h
        STUDENT implicits.cpp
        GIVEN   grid.cpp scene.cpp pictures.cpp
        LIBS    cg_mesh cg_eyeray
        TEST_LIBS cg_openvdb
        DRIVER_LIBS cg_viewer
        WINDOW_TEST slice.png --width 32 --height 32 --resolution 12
        PICTURE traced.png
        BENCHMARK benchmark.cpp)
endif()

# Lab 28's tests hold the student's colour conversions against LittleCMS 2 (its sRGB profile, its
# Lab and XYZ arithmetic and its tone curves): TEST_LIBS, so that a student file calling
# LittleCMS does not link. The CIE's tables come from the framework (cg_spectrum).
if(EXISTS ${CMAKE_SOURCE_DIR}/labs/26-radiometry)
    # Boost.Math's quadrature (header-only) is the tests' reference for the irradiance integral.
    find_package(Boost 1.71 REQUIRED)
    cg_add_lab(26-radiometry
        TITLE   "Radiometry: solid angle, irradiance from a disk light by closed form and by Monte Carlo, Fresnel and Schlick"
        HEADER  radiometry.h
        STUDENT radiometry.cpp
        TEST_LIBS Boost::headers
        DRIVER_LIBS cg_viewer
        WINDOW_TEST irradiance.png --width 32 --spp 4
        PICTURE irradiance.png)
endif()

if(EXISTS ${CMAKE_SOURCE_DIR}/labs/27-brdfs)
    # Boost.Math: the chi-square p-values (cg_chisquare) and the quadrature the tests integrate
    # the BRDFs and densities with; both only in the tests.
    find_package(Boost 1.71 REQUIRED)
    cg_add_lab(27-brdfs
        TITLE   "BRDFs: Lambertian, normalized Phong and Blinn-Phong, Cook-Torrance with GGX, Oren-Nayar, and their importance sampling"
        HEADER  brdfs.h
        STUDENT brdfs.cpp
        GIVEN   material.cpp gallery.cpp
        LIBS    cg_eyeray
        TEST_LIBS cg_chisquare
        PICTURE gallery.png)
endif()

if(EXISTS ${CMAKE_SOURCE_DIR}/labs/28-color)
    pkg_check_modules(LCMS2 REQUIRED IMPORTED_TARGET lcms2)
    cg_add_lab(28-color
        TITLE   "Color: spectra to CIE XYZ, chromaticity, sRGB and its gamut, L*a*b*, HSV and HLS, interpolation"
        HEADER  color.h
        STUDENT color.cpp
        GIVEN   spectrum_file.cpp
        LIBS    cg_spectrum
        TEST_LIBS PkgConfig::LCMS2
        DRIVER_LIBS cg_viewer
        WINDOW_TEST chromaticity.png --size 120
        PICTURE chromaticity.png)
endif()

if(EXISTS ${CMAKE_SOURCE_DIR}/labs/29-light-transport)
    # Boost.Math: the chi-square p-values of the scattering test (cg_chisquare), tests only.
    cg_add_lab(29-light-transport
        TITLE   "Light transport: the rendering equation on a sphere, its series of bounces, path tracing and Heckbert's path classes"
        HEADER  light_transport.h
        STUDENT light_transport.cpp
        LIBS    cg_eyeray
        TEST_LIBS cg_chisquare
        DRIVER_LIBS cg_viewer
        WINDOW_TEST series.png --width 16 --spp 2
        PICTURE series.png)
endif()

cg_add_lab(30-monte-carlo
    TITLE   "Probability and Monte Carlo integration: estimators, importance sampling, mixtures"
    HEADER  monte_carlo.h
    STUDENT monte_carlo.cpp
    TEST_LIBS cg_chisquare
    PICTURE hemispheres.png)

# Lab 31's tests hold the student's iterations against Eigen's direct solve of (I - rho F) B = E
# (TEST_LIBS: header-only, so the rubric's reference_headers refuses it in a submission), and
# its form factors against Howell's closed forms, written out in the tests.
if(EXISTS ${CMAKE_SOURCE_DIR}/labs/31-radiosity)
    find_package(Eigen3 3.3 REQUIRED NO_MODULE)
    cg_add_lab(31-radiosity
        TITLE   "Radiosity: form factors by quadrature and by Lambert's contour integral, Jacobi and Gauss-Seidel"
        HEADER  radiosity.h
        STUDENT radiosity.cpp
        GIVEN   box.cpp picture.cpp
        LIBS    cg_mesh
        TEST_LIBS Eigen3::Eigen
        DRIVER_LIBS cg_viewer
        WINDOW_TEST box.png --width 64 --height 64 --subdivisions 3
        PICTURE box.png)
endif()

cg_add_lab(32-path-tracer
    TITLE   "A path tracer: next-event estimation, multiple importance sampling, Russian roulette"
    HEADER  path_tracer.h
    STUDENT path_tracer.cpp
    GIVEN   tracer.cpp study.cpp
    LIBS    cg_raytrace cg_eyeray
    BENCHMARK benchmark.cpp
    DRIVER_LIBS cg_viewer
    WINDOW_TEST cornell.png --width 32 --height 32 --spp 4
    PICTURE cornell.png)

cg_add_lab(33-shaders
    TITLE   "Shaders: Gouraud and Phong shading, a mirror, toon, Gooch and XToon"
    HEADER  shading.h
    STUDENT shading.cpp gouraud.vert phong.frag envmap.frag toon.frag gooch.frag xtoon.frag
    GIVEN   renderer.cpp study.cpp shade.vert colour.frag sky.vert sky.frag
    LIBS    cg_gl
    DRIVER_LIBS cg_viewer
    WINDOW_TEST phong.png --shader phong --width 96 --height 96
    PICTURE shaders.png)

# Lab 34's tests hold the student's edges, normals and dihedral angles against OpenMesh's
# (libopenmesh-dev: its halfedge mesh's boundary flags, face normals and calc_dihedral_angle;
# TEST_LIBS, so a student file that calls OpenMesh does not link).
if(EXISTS ${CMAKE_SOURCE_DIR}/labs/34-npr)
    find_package(OpenMesh REQUIRED)
    cg_add_lab(34-npr
        TITLE   "Expressive rendering: contours, creases, ridges and valleys on meshes, drawn as tapered strokes"
        HEADER  npr.h
        STUDENT npr.cpp
        GIVEN   surfaces.cpp drawing.cpp
        LIBS    cg_mesh
        TEST_LIBS OpenMeshCore
        DRIVER_LIBS cg_viewer
        WINDOW_TEST lines_live.png --width 96
        PICTURE lines.png)
endif()

# Lab 35's tests hold the student's integrators against Boost.Odeint's runge_kutta4 and its
# adaptive runge_kutta_dopri5 on the same systems (TEST_LIBS: header-only, so the rubric's
# reference_headers refuses a submission that includes it). One test file includes it.
if(EXISTS ${CMAKE_SOURCE_DIR}/labs/35-dynamics)
    find_package(Boost 1.65 REQUIRED)
    add_library(cg_odeint INTERFACE)
    target_link_libraries(cg_odeint INTERFACE Boost::headers)
    cg_add_lab(35-dynamics
        TITLE   "Motion: key poses, particles and springs, collisions, ODE integrators"
        HEADER  dynamics.h
        STUDENT dynamics.cpp
        TEST_LIBS cg_odeint
        DRIVER_LIBS cg_viewer
        WINDOW_TEST particles.png --steps-per-second 200
        PICTURE particles.png)
endif()

# Lab 36's tests hold the depth encodings to GLM's own packing (glm::packUnorm1x16 and float's
# rounding; header-only, so the rubric's reference_headers refuses glm/gtc/packing.hpp in a
# submission) and the z-fighting it measures to the tests' own count by ray and plane.
if(EXISTS ${CMAKE_SOURCE_DIR}/labs/36-visibility)
    cg_add_lab(36-visibility
        TITLE   "Visibility: depth encodings, supersampling, culling and clipping, painter's and BSP orders"
        HEADER  visibility.h
        STUDENT visibility.cpp
        GIVEN   pipeline.cpp
        TEST_LIBS cg_mesh
        DRIVER_LIBS cg_viewer
        WINDOW_TEST zfight_live.png --width 64 --height 64 --spp 1
        PICTURE scene.png)
endif()

# Lab 37's tests hold the student's four structures against Embree 3's rtcIntersect1 and
# rtcOccluded1 on the same triangles and rays (TEST_LIBS: a student file that calls Embree does
# not link; the rubric's reference_headers refuses embree3/); its benchmark races the solution's
# BVH against Embree on one thread (a benchmark links TEST_LIBS too).
if(EXISTS ${CMAKE_SOURCE_DIR}/labs/37-bvh)
    find_package(embree 3 REQUIRED)
    cg_add_lab(37-bvh
        TITLE   "Spatial data structures: a list, a uniform grid, a binned-SAH BVH and a kd-tree behind one ray query"
        HEADER  accel.h
        STUDENT bvh.cpp
        GIVEN   query.cpp scenes.cpp pictures.cpp
        LIBS    cg_eyeray
        TEST_LIBS embree
        BENCHMARK benchmark.cpp
        DRIVER_LIBS cg_viewer
        WINDOW_TEST heatmap.png --width 64 --height 64 --triangles 2000
        PICTURE heatmap.png)
endif()

# Lab 38's binned rasterizer is held to lab 15's rasterizer, pixel for pixel: the triangle
# each pixel shows, made by lab 15's SOLUTION (target lab15_solution) on lab 38's scenes and
# committed as tests/38-gpu-architecture/lab15/*.ids, so that lab 38's tests carry no
# rasterizer of their own (tests/38-gpu-architecture/lab15/README.md). The tool is an
# instructor's, built only where solutions/ is; the check below fails when a committed file
# no longer matches what lab 15's solution makes.
if(EXISTS ${CMAKE_SOURCE_DIR}/labs/38-gpu-architecture)
    cg_add_lab(38-gpu-architecture
        TITLE   "Modern graphics hardware: binned rasterization in quads, texture caches, divergence, deferred shading"
        HEADER  gpu.h
        STUDENT gpu.cpp
        GIVEN   scene.cpp render.cpp study.cpp
        BENCHMARK benchmark.cpp
        PICTURE ids.png)
    if(TARGET lab15_solution)
        set(lab38_tests ${CMAKE_SOURCE_DIR}/tests/38-gpu-architecture)
        add_executable(lab38_lab15_ids ${lab38_tests}/lab15/lab15_ids.cpp
                       ${CMAKE_SOURCE_DIR}/labs/38-gpu-architecture/scene.cpp)
        target_include_directories(lab38_lab15_ids PRIVATE
                                   ${CMAKE_SOURCE_DIR}/labs/15-raycast-raster
                                   ${CMAKE_SOURCE_DIR}/labs/38-gpu-architecture)
        target_link_libraries(lab38_lab15_ids PRIVATE lab15_solution cg)
        set_target_properties(lab38_lab15_ids PROPERTIES OUTPUT_NAME 38-lab15-ids
                              RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
        file(GLOB lab38_scenes CONFIGURE_DEPENDS ${lab38_tests}/scenes/*.txt)
        file(GLOB lab38_hidden_scenes CONFIGURE_DEPENDS ${lab38_tests}/hidden/scenes/*.txt)
        add_test(NAME meta.38-gpu-architecture.lab15_ids_reproduced
                 COMMAND ${CMAKE_COMMAND} -DTOOL=$<TARGET_FILE:lab38_lab15_ids>
                         -DWORK=${CMAKE_BINARY_DIR}/test-output/38-gpu-architecture/lab15-ids
                         -DTESTS=${lab38_tests}
                         -P ${lab38_tests}/lab15/Reproduce.cmake)
        set_tests_properties(meta.38-gpu-architecture.lab15_ids_reproduced PROPERTIES
                             LABELS "38-gpu-architecture;meta" TIMEOUT 120)
    endif()
endif()

cg_write_lab_manifest()

# A driver copied out of the build's bin/ cannot find the kit (cg-source-root.txt is beside it):
# one line and exit 1, not an abort (common/src/cli.cpp ends any uncaught exception so).
if(TARGET lab03_run)
    add_test(NAME common.driver_away_from_its_build
             COMMAND ${CMAKE_COMMAND} -DDRIVER=$<TARGET_FILE:lab03_run> -DAWAY=ON
                     "-DEXPECT=cg-source-root.txt is missing" -DNAME=driver-away
                     -DWORK=${CMAKE_BINARY_DIR}/test-output/driver-away
                     -P ${CMAKE_SOURCE_DIR}/common/cmake/BadInput.cmake)
    set_tests_properties(common.driver_away_from_its_build PROPERTIES LABELS "common" TIMEOUT 60)
endif()

# The student release (tools/labs release into build/release-check) builds, tests in student
# mode, grades the starter at zero and holds no solution code.
if(CG_HAVE_SOLUTIONS)
    add_test(NAME meta.release
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tools/labs.py meta release
                     --out ${CMAKE_BINARY_DIR}/release-check)
    # The Gradescope zip, unpacked into a fake /autograder, builds and grades.
    add_test(NAME meta.gradescope
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tools/labs.py meta gradescope
                     --lab 03-durer --out ${CMAKE_BINARY_DIR}/gradescope-check)
    # A class graded at once: the gradebook, no submission's score moved by another's, the
    # copies listed as alike, a rerun regrading none (tools/batch.py).
    add_test(NAME meta.batch
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tools/labs.py meta batch
                     --lab 03-durer --out ${CMAKE_BINARY_DIR}/batch-check)
    # The GitHub Classroom template's grade.sh (what its workflow runs) on the starter and the
    # solution.
    add_test(NAME meta.classroom
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tools/labs.py meta classroom
                     --lab 03-durer --out ${CMAKE_BINARY_DIR}/classroom-check)
    add_test(NAME meta.compare_exit_codes
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tools/labs.py meta compare)
    # Every book citation (§N.M, Eq. N.M, Figure N.M, ...) in handouts/, labs/, solutions/,
    # tests/, common/ and README.md names a section of handouts/book/contents.txt (the rule is
    # in tools/labs.py, meta_citations). The planted fixture (tools/fixtures/citations/) proves
    # the check bites: the self-test wants exactly its expected.txt, and the plain check on it
    # must fail.
    cg_planted_meta_check(citations PLAIN)
    # Each handout's points table, and what it says of hidden checks, agrees with its lab's
    # rubric (tools/labs.py, points_problems); the planted fixture (tools/fixtures/points/)
    # proves it bites, as the citations' does.
    cg_planted_meta_check(points PLAIN)
    # Each lab's task ids agree with its rubric's visible tasks: its driver's TaskSurvey, its
    # handout's '## Task NN.k' headings and its student files' opening comments (tools/labs.py,
    # tasks_problems). One test per lab, labelled with it, so that tools/labs test LAB runs it;
    # the planted fixture (tools/fixtures/tasks/) proves it bites, as the citations' does.
    get_property(cg_labs GLOBAL PROPERTY CG_LABS)
    foreach(lab IN LISTS cg_labs)
        add_test(NAME meta.tasks.${lab}
                 COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tools/labs.py meta tasks
                         --lab ${lab})
        set_tests_properties(meta.tasks.${lab} PROPERTIES LABELS "meta;${lab}" TIMEOUT 900)
    endforeach()
    cg_planted_meta_check(tasks)
    # No given file (what the release and the Gradescope zip ship) holds a solution function's
    # logic, its names changed or its lines reflowed: tokens compared, names aside
    # (tools/labs.py, token_leak). The planted fixture (tools/fixtures/leaks/: lab 15's old
    # renderer.cpp, with Task 15.7's loops in it) proves it bites, as the citations' does.
    cg_planted_meta_check(leaks PLAIN)
    # Every picture of a lab's handout folder is a reference's copy (the same bytes) or has a
    # recipe in its pictures.txt, whose lines all parse and name a picture that is there
    # (tools/labs.py, pictures_problems; tools/labs pictures remakes them); the planted fixture
    # (tools/fixtures/pictures/) proves it bites, as the citations' does.
    cg_planted_meta_check(pictures PLAIN)
    # A mutant's check reads its patch's header when it runs: copies of lab 03's x-not-flipped
    # with a planted fault each (Expect or Caught-by edited, Caught-by gone, the diff edited and
    # not rebuilt, a context that no longer applies) must fail for that fault's own reason,
    # with no rebuild, and the build's script must say one line for the patch that no longer
    # applies (tools/labs.py, meta_mutant_planted).
    add_test(NAME meta.mutants.planted
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tools/labs.py meta mutant
                     --self-test --lab 03-durer
                     --patch ${CMAKE_SOURCE_DIR}/tests/03-durer/mutants/x-not-flipped.patch
                     --built ${CMAKE_BINARY_DIR}/mutants/03-durer/x-not-flipped
                     --binary $<TARGET_FILE:lab03_mutant_x_not_flipped_tests>)
    set_tests_properties(meta.mutants.planted PROPERTIES ENVIRONMENT
                         "CG_TEST_OUT=${CMAKE_BINARY_DIR}/test-output/03-durer/mutant-planted")
    set_tests_properties(meta.release meta.gradescope meta.compare_exit_codes meta.citations
                         meta.citations.planted meta.citations.planted_fails
                         meta.mutants.planted meta.points meta.points.planted
                         meta.points.planted_fails meta.tasks.planted meta.tasks.planted_fails
                         meta.leaks meta.leaks.planted meta.leaks.planted_fails
                         meta.batch meta.classroom
                         meta.pictures meta.pictures.planted meta.pictures.planted_fails
                         PROPERTIES LABELS "meta" TIMEOUT 900)
    # The release's own test run starts window tests under xvfb-run -a: one xvfb at a time.
    # The two longest tests (80 s and 40 s) start first (COST), so that they run beside the
    # short ones instead of after them: begun last, they were the suite's last minute alone.
    set_tests_properties(meta.release PROPERTIES RESOURCE_LOCK xvfb COST 1000)
    # The release is built from scratch at another path (about 470 s on a fresh 2-core clone,
    # most of it compiling): a time-out that a busy machine reaches is a false red.
    set_tests_properties(meta.release PROPERTIES TIMEOUT 1800)
    set_tests_properties(meta.gradescope PROPERTIES COST 900)
    # Both grade lab 03 (about 45 s and 55 s here), the classroom check after a build of its
    # own: started early, beside the short tests.
    set_tests_properties(meta.batch meta.classroom PROPERTIES COST 800)
    # The parsers of untrusted input under libFuzzer (lab 03's model parser is the solution's).
    include(tests/fuzz/Fuzz.cmake)
endif()
