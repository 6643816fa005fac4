// The framework's scene loader (cg::loadScene, common/src/scene.cpp) on arbitrary bytes, with
// every feature a lab may allow (orthographic cameras, point lights, glossy and emissive
// materials): a scene whose normals are unit (or zero, for a degenerate triangle), or a
// cg::InputError naming the file and line. The input is written to
// scene.json in a scratch folder that also holds the meshes the seeds name (tri.obj, cube.obj).
#include "cg/scene.h"
#include "fuzz.h"

#include <cmath>
#include <cstring>
#include <glm/geometric.hpp>

namespace {

const char* const kTri = "v -1 -1 0\nv 1 -1 0\nv 0 1 0\nf 1 2 3\n";
const char* const kCube = "v -0.5 -0.5 -0.5\nv 0.5 -0.5 -0.5\nv 0.5 0.5 -0.5\nv -0.5 0.5 -0.5\n"
                          "v -0.5 -0.5 0.5\nv 0.5 -0.5 0.5\nv 0.5 0.5 0.5\nv -0.5 0.5 0.5\n"
                          "vn 0 0 -1\nvn 0 0 1\n"
                          "f 1//1 3//1 2//1\nf 1//1 4//1 3//1\nf 5//2 6//2 7//2\nf 5//2 7//2 8//2\n"
                          "f 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n";

} // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    cg_fuzz::writeFile(cg_fuzz::scratch() / "tri.obj", kTri, std::strlen(kTri));
    cg_fuzz::writeFile(cg_fuzz::scratch() / "cube.obj", kCube, std::strlen(kCube));
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string path = (cg_fuzz::scratch() / "scene.json").string();
    cg_fuzz::writeFile(path, reinterpret_cast<const char*>(data), size);
    cg::SceneFeatures all;
    all.orthographic = all.pointLights = all.glossy = all.emission = true;
    try {
        const cg::Scene s = cg::loadScene(path, all);
        cg_fuzz::check(!s.triangles.empty(), "a scene without triangles, and no error");
        cg_fuzz::check(*cg::cameraProblem(s.camera) == '\0', "a camera that cannot see");
        for (const cg::Triangle& t : s.triangles) {
            cg_fuzz::check(t.material >= 0 && size_t(t.material) < s.materials.size(),
                           "a triangle's material does not exist");
            for (const glm::dvec3& n : t.n) {
                const double len = glm::length(n);
                cg_fuzz::check(len == 0.0 || std::abs(len - 1.0) < 1e-6,
                               "a normal that is neither unit nor zero (or not finite)");
            }
        }
    } catch (const cg::InputError& e) {
        cg_fuzz::checkRefusal(e, path);
    }
    return 0;
}
