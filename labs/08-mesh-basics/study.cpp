// Lab 08-mesh-basics (given): study.h says what is measured.
#include "study.h"
#include "cg/plot.h"
#include "cg/progress.h"
#include "cg/timing.h"

#include <array>
#include <cstdio>
#include <map>
#include <string>

namespace mb {

TriMesh holedSheet(int n) {
    TriMesh m;
    for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i) m.positions.emplace_back(double(i) / n, double(j) / n, 0.0);
    auto at = [n](int i, int j) { return j * (n + 1) + i; };
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            const double x = (i + 0.5) / n - 0.5, y = (j + 0.5) / n - 0.5;
            if (x * x + y * y < 0.09) continue; // the hole: radius 0.3
            m.triangles.emplace_back(at(i, j), at(i + 1, j), at(i + 1, j + 1));
            m.triangles.emplace_back(at(i, j), at(i + 1, j + 1), at(i, j + 1));
        }
    m.positions.shrink_to_fit();
    m.triangles.shrink_to_fit();
    return m; // the vertices inside the hole stay, in no triangle: they cost memory too
}

namespace {

using Soup = std::vector<std::array<glm::dvec3, 3>>;

template <typename T> double bytes(const std::vector<T>& v) { return double(v.capacity() * sizeof(T)); }

// The sides of a soup that no other triangle has, matched by their end points.
std::size_t soupBoundary(const Soup& soup) {
    std::map<std::array<double, 6>, int> sides;
    for (const auto& t : soup)
        for (int k = 0; k < 3; ++k) {
            glm::dvec3 p = t[std::size_t(k)], q = t[std::size_t((k + 1) % 3)];
            if (std::array<double, 3>{q.x, q.y, q.z} < std::array<double, 3>{p.x, p.y, p.z})
                std::swap(p, q);
            sides[{p.x, p.y, p.z, q.x, q.y, q.z}] += 1;
        }
    std::size_t once = 0;
    for (const auto& s : sides) once += s.second == 1;
    return once;
}

std::size_t adjacencyBoundary(const std::vector<glm::ivec3>& across) {
    std::size_t none = 0;
    for (const glm::ivec3& t : across) none += (t.x < 0) + (t.y < 0) + (t.z < 0);
    return none;
}

} // namespace

void runStudy(const std::filesystem::path& out, bool quiet) {
    cg::CsvTable csv({"structure", "triangles", "bytes_per_triangle", "seconds",
                      "seconds_per_triangle", "boundary_edges"});
    const std::vector<int> sizes = {16, 32, 64, 128, 256};
    std::map<std::string, std::vector<double>> tris, secs; // per structure
    cg::LogLogPlot plot("Finding the boundary: memory against time, per mesh size",
                        "bytes per triangle (as allocated)",
                        "seconds per triangle (median of 3 runs)");
    cg::Progress progress("study", long(sizes.size()), quiet);
    if (!quiet) std::printf("\n%-10s %10s %16s %12s %10s\n", "structure", "triangles", "bytes/triangle", "ms (median)", "boundary");
    for (int n : sizes) {
        const TriMesh mesh = holedSheet(n);
        Soup soup;
        for (const glm::ivec3& t : mesh.triangles)
            soup.push_back({mesh.positions[std::size_t(t.x)], mesh.positions[std::size_t(t.y)],
                            mesh.positions[std::size_t(t.z)]});
        soup.shrink_to_fit();
        const std::vector<glm::ivec3> across = triangleNeighbours(mesh);
        const double f = double(mesh.triangles.size());
        const double indexedBytes = bytes(mesh.positions) + bytes(mesh.triangles);
        std::size_t found[3] = {0, 0, 0};
        const double t[3] = {
            cg::medianSeconds(3, [&] { found[0] = soupBoundary(soup); }),
            cg::medianSeconds(3, [&] { found[1] = boundaryEdges(mesh).size(); }),
            cg::medianSeconds(3, [&] { found[2] = adjacencyBoundary(across); }),
        };
        const double b[3] = {bytes(soup) / f, indexedBytes / f, (indexedBytes + bytes(across)) / f};
        const char* names[3] = {"soup", "indexed", "adjacency"};
        std::vector<double> xs, ys;
        for (int s = 0; s < 3; ++s) {
            csv.addRow({names[s], std::to_string(mesh.triangles.size()), cg::CsvTable::number(b[s]),
                        cg::CsvTable::number(t[s]), cg::CsvTable::number(t[s] / f),
                        std::to_string(found[s])});
            tris[names[s]].push_back(f);
            secs[names[s]].push_back(t[s]);
            xs.push_back(b[s]);
            ys.push_back(t[s] / f);
            if (!quiet)
                std::printf("%-10s %10zu %16.1f %12.3g %10zu\n", names[s], mesh.triangles.size(), b[s],
                            t[s] * 1e3, found[s]);
        }
        plot.add(std::to_string(mesh.triangles.size()) + " triangles: soup, indexed, adjacency", xs, ys);
        progress.advance();
    }
    plot.setLegendCorner(cg::Corner::BottomLeft);
    cg::LogLogPlot sizesPlot("Finding the boundary: time against mesh size", "triangles",
                             "seconds (median of 3 runs)");
    for (const char* s : {"soup", "indexed", "adjacency"}) sizesPlot.add(s, tris[s], secs[s]);
    sizesPlot.setLegendCorner(cg::Corner::BottomRight);
    cg::saveStudy(out, csv, {{"study.png", plot}, {"study_sizes.png", sizesPlot}});
}

} // namespace mb
