// OBJ meshes through the framework (cg::loadObj, common/src/scene.cpp: the kit's number check,
// then tinyobjloader): triangles with finite positions and finite normals (unit, or zero for a
// degenerate face), or a cg::InputError naming the file. The input is written to a file, as
// loadObj reads one by its path.
#include "cg/scene.h"
#include "fuzz.h"

#include <cmath>

namespace {
bool finite(const glm::dvec3& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string path = (cg_fuzz::scratch() / "mesh.obj").string();
    cg_fuzz::writeFile(path, reinterpret_cast<const char*>(data), size);
    try {
        const std::vector<cg::Triangle> tris = cg::loadObj(path, 7);
        cg_fuzz::check(!tris.empty(), "no triangles, and no error");
        for (const cg::Triangle& t : tris) {
            cg_fuzz::check(t.material == 7, "a triangle lost its material");
            for (int k = 0; k < 3; ++k) {
                cg_fuzz::check(finite(t.p[k]), "a vertex position that is not finite");
                cg_fuzz::check(finite(t.n[k]), "a normal that is not finite");
                const double len = glm::length(t.n[k]);
                cg_fuzz::check(len == 0.0 || std::abs(len - 1.0) < 1e-6,
                               "a normal that is neither unit nor zero");
            }
        }
    } catch (const cg::InputError& e) {
        cg_fuzz::checkRefusal(e, path);
    }
    return 0;
}
