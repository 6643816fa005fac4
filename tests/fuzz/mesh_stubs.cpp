// The one function of common/src/mesh.cpp that the mesh file readers call: mesh.cpp itself draws
// through Embree, which the fuzz targets leave out. The same fan from each face's first corner
// (cg/mesh.h says what it returns); the drawing's edge masks are not fuzzed.
#include "cg/error.h"
#include "cg/mesh.h"

namespace cg {

TriMesh triangulatePolygons(std::vector<glm::dvec3> positions,
                            const std::vector<std::vector<int>>& faces) {
    TriMesh mesh;
    mesh.positions = std::move(positions);
    for (const std::vector<int>& face : faces) {
        if (face.size() < 3) throw InputError("triangulatePolygons: a face of fewer than 3 corners");
        for (std::size_t i = 1; i + 1 < face.size(); ++i)
            mesh.triangles.emplace_back(face[0], face[i], face[i + 1]);
    }
    return mesh;
}

} // namespace cg
