# System packages only (common/README.md): tools/labs installs them on Debian/Ubuntu.
find_package(PkgConfig REQUIRED)
find_package(glm REQUIRED)
find_package(OpenImageIO REQUIRED)
find_package(TBB REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED) # scene files (comments allowed)
find_package(tinyobjloader REQUIRED) # OBJ meshes
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED) # Google Benchmark: labs with a BENCHMARK (cg_add_lab)
find_package(Python3 REQUIRED COMPONENTS Interpreter)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
find_path(PCG_INCLUDE_DIR pcg_random.hpp REQUIRED)
find_program(PATCH_EXECUTABLE patch REQUIRED)

# Debian 12's OpenImageIO target lists /usr/include/opencv4, which exists only when OpenCV's
# headers are installed: keep the include directories that exist (common/README.md, platform notes).
get_target_property(_oiio_inc OpenImageIO::OpenImageIO INTERFACE_INCLUDE_DIRECTORIES)
set(_oiio_kept "")
foreach(_dir IN LISTS _oiio_inc)
    if(EXISTS "${_dir}" OR _dir MATCHES "^\\$<")
        list(APPEND _oiio_kept "${_dir}")
    endif()
endforeach()
set_target_properties(OpenImageIO::OpenImageIO PROPERTIES
                      INTERFACE_INCLUDE_DIRECTORIES "${_oiio_kept}")

# The viewer window (cg_viewer): GLFW, Dear ImGui (Debian's libimgui.a has the GLFW and OpenGL3
# backends compiled in), libepoxy for GL functions.
find_package(Threads REQUIRED)
find_package(glfw3 REQUIRED)
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)

# Ray queries for the labs after chapter 15 (cg_raytrace): Embree 3.
find_package(embree 3 REQUIRED)
