// Mesh files through the framework (cg::readMeshFile, common/src/mesh_io.cpp: OBJ by the kit's
// line check then tinyobjloader, ASCII PLY by its own reader): triangles whose indices name
// positions that exist, finite positions, per-corner lists of three entries per triangle or
// none, polylines in range; or a cg::InputError naming the file. An input that starts with "ply"
// is written as mesh.ply, any other as mesh.obj.
#include "cg/mesh_io.h"
#include "fuzz.h"

#include <cmath>
#include <cstring>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const bool ply = size >= 3 && std::memcmp(data, "ply", 3) == 0;
    const std::string path = (cg_fuzz::scratch() / (ply ? "mesh.ply" : "mesh.obj")).string();
    cg_fuzz::writeFile(path, reinterpret_cast<const char*>(data), size);
    try {
        const cg::MeshFile f = cg::readMeshFile(path);
        const std::size_t n = f.mesh.positions.size(), t = f.mesh.triangles.size();
        for (const glm::dvec3& p : f.mesh.positions)
            cg_fuzz::check(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z),
                           "a position that is not finite");
        for (const glm::ivec3& tri : f.mesh.triangles)
            for (int k = 0; k < 3; ++k)
                cg_fuzz::check(tri[k] >= 0 && std::size_t(tri[k]) < n,
                               "a triangle names a vertex that does not exist");
        cg_fuzz::check(f.cornerUVs.empty() || f.cornerUVs.size() == 3 * t, "a UV list of the wrong length");
        cg_fuzz::check(f.cornerNormals.empty() || f.cornerNormals.size() == 3 * t,
                       "a normal list of the wrong length");
        cg_fuzz::check(f.faceOfTriangle.size() == t, "faceOfTriangle of the wrong length");
        for (const auto& line : f.polylines)
            for (int v : line)
                cg_fuzz::check(v >= 0 && std::size_t(v) < n, "a polyline names a vertex that does not exist");
    } catch (const cg::InputError& e) {
        cg_fuzz::checkRefusal(e, path);
    }
    return 0;
}
