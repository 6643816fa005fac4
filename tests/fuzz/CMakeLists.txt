# The fuzz targets: a small project of its own, built with clang++ (libFuzzer) into build/fuzz
# by the CTest test fuzz.build (tests/fuzz/Fuzz.cmake), or by `tools/labs fuzz`. Each target is
# one parser of untrusted input with only the framework sources it needs, compiled with
# -fsanitize=fuzzer,address,undefined (OpenImageIO, Cairo and the rest stay out).
cmake_minimum_required(VERSION 3.22)
project(cg_fuzz LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
get_filename_component(KIT ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)

if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "the fuzz targets need clang++ (libFuzzer); configure with "
                        "-DCMAKE_CXX_COMPILER=clang++")
endif()
# -O1 with line tables: fast enough for millions of runs, readable sanitizer reports. Every
# undefined behaviour is fatal, so it is a finding and not a line of noise.
set(CG_FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all
                  -fno-omit-frame-pointer)
add_compile_options(-O1 -g1 -Wall -Wextra -Wpedantic ${CG_FUZZ_FLAGS})
add_link_options(${CG_FUZZ_FLAGS})
include(CheckCXXSourceCompiles)
set(CMAKE_REQUIRED_FLAGS "-fsanitize=fuzzer")
check_cxx_source_compiles([[
#include <cstddef>
#include <cstdint>
extern "C" int LLVMFuzzerTestOneInput(const uint8_t*, size_t) { return 0; }]] CG_HAVE_LIBFUZZER)
unset(CMAKE_REQUIRED_FLAGS)
if(NOT CG_HAVE_LIBFUZZER)
    message(FATAL_ERROR "clang++ cannot link -fsanitize=fuzzer: install libFuzzer's runtime "
                        "(Debian/Ubuntu: libclang-rt-dev; tools/labs setup installs it)")
endif()

find_package(glm REQUIRED)
find_package(nlohmann_json REQUIRED)
find_path(TINYOBJ_INCLUDE_DIR tiny_obj_loader.h REQUIRED)

# The scene loader and the OBJ loader (common/src/scene.cpp), with tinyobjloader compiled in
# (instrumented too), in doubles as the main build's tinyobjloader_double.
add_library(fuzz_scene_lib STATIC ${KIT}/common/src/scene.cpp ${KIT}/common/src/camera.cpp
                                  ${KIT}/common/src/error.cpp
                                  ${CMAKE_CURRENT_SOURCE_DIR}/tinyobj_impl.cpp)
target_include_directories(fuzz_scene_lib PUBLIC ${KIT}/common/include)
target_include_directories(fuzz_scene_lib SYSTEM PRIVATE ${TINYOBJ_INCLUDE_DIR})
target_compile_definitions(fuzz_scene_lib PRIVATE TINYOBJLOADER_USE_DOUBLE)
target_link_libraries(fuzz_scene_lib PUBLIC glm::glm PRIVATE nlohmann_json::nlohmann_json)

add_executable(fuzz_scene scene_fuzz.cpp)
target_link_libraries(fuzz_scene PRIVATE fuzz_scene_lib)
add_executable(fuzz_obj obj_fuzz.cpp)
target_link_libraries(fuzz_obj PRIVATE fuzz_scene_lib)

# The mesh files (common/src/mesh_io.cpp: OBJ and PLY), with tinyobjloader from
# fuzz_scene_lib and mesh_stubs.cpp for the one mesh.cpp function the readers call.
add_executable(fuzz_mesh mesh_fuzz.cpp mesh_stubs.cpp ${KIT}/common/src/mesh_io.cpp)
target_include_directories(fuzz_mesh SYSTEM PRIVATE ${TINYOBJ_INCLUDE_DIR})
target_compile_definitions(fuzz_mesh PRIVATE TINYOBJLOADER_USE_DOUBLE)
target_link_libraries(fuzz_mesh PRIVATE fuzz_scene_lib)

# The points file reader (common/src/points_file.cpp). Its writer calls plot.cpp (Cairo), which
# is left out: stubs.cpp stands in for the one function it uses.
add_library(fuzz_stubs OBJECT stubs.cpp)
target_include_directories(fuzz_stubs PRIVATE ${KIT}/common/include)
target_link_libraries(fuzz_stubs PRIVATE glm::glm)
add_executable(fuzz_points points_fuzz.cpp $<TARGET_OBJECTS:fuzz_stubs>
                           ${KIT}/common/src/points_file.cpp ${KIT}/common/src/error.cpp)
target_include_directories(fuzz_points PRIVATE ${KIT}/common/include)
target_link_libraries(fuzz_points PRIVATE glm::glm)

# Lab 03's model file parser, from the instructor's solution (its drawing on a cg::Canvas goes
# to stubs.cpp too).
add_executable(fuzz_durer durer_fuzz.cpp $<TARGET_OBJECTS:fuzz_stubs>
                          ${KIT}/solutions/03-durer/durer.cpp)
target_include_directories(fuzz_durer PRIVATE ${KIT}/labs/03-durer ${KIT}/common/include)
target_link_libraries(fuzz_durer PRIVATE glm::glm)
