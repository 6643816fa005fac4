// The lab's pictures (given): pictures.h says what each draws.
#include "pictures.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace subdiv {

cg::TriMesh toTriMesh(const ControlMesh& mesh) {
    return cg::triangulatePolygons(mesh.positions, mesh.faces);
}

std::vector<BezierPatch> examplePatches() {
    constexpr int n = 10; // control points a side: 3 patches of 4, sharing rows
    auto height = [](double x, double y) {
        return 0.45 * std::cos(1.7 * x) * std::cos(1.3 * y) + 0.25 * std::exp(-4 * (x * x + y * y));
    };
    std::vector<BezierPatch> patches;
    for (int pi = 0; pi < 3; ++pi)
        for (int pj = 0; pj < 3; ++pj) {
            BezierPatch p;
            for (int i = 0; i < 4; ++i)
                for (int j = 0; j < 4; ++j) {
                    const double x = -1.5 + 3.0 * (3 * pi + i) / (n - 1);
                    const double y = -1.5 + 3.0 * (3 * pj + j) / (n - 1);
                    p.control[std::size_t(4 * i + j)] = Point(x, height(x, y), -y);
                }
            patches.push_back(p);
        }
    return patches;
}

cg::TriMesh tessellatePatches(const std::vector<BezierPatch>& patches, int n) {
    std::vector<Point> positions;
    std::vector<std::vector<int>> quads;
    for (const BezierPatch& patch : patches) {
        const int base = int(positions.size());
        for (int i = 0; i <= n; ++i)
            for (int j = 0; j <= n; ++j)
                positions.push_back(bezierPatchPoint(patch, double(i) / n, double(j) / n));
        auto at = [&](int i, int j) { return base + i * (n + 1) + j; };
        for (int i = 0; i < n; ++i)
            for (int j = 0; j < n; ++j)
                quads.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)});
    }
    return cg::triangulatePolygons(std::move(positions), quads);
}

cg::Image meshPicture(const cg::TriMesh& mesh, int size) {
    cg::MeshPicture style;
    style.width = style.height = size;
    return cg::renderMesh(mesh, cg::frameMesh(mesh, {1.0, 0.9, 1.6}), style);
}

ControlMesh limitMesh(const ControlMesh& mesh, int levels) {
    ControlMesh fine = refineUniform(mesh, levels);
    fine.positions = limitPositions(fine);
    return fine;
}

} // namespace subdiv
