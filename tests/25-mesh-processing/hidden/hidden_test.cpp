// Hidden variants of lab 25-mesh-processing (instructor only: left out of the student release).
// Other surfaces than the visible tests', so that a submission tuned to those fails: a plate
// with three holes (genus 3) and an annulus (two rims), each held against OpenMesh; a torus
// simplified against meshoptimizer at a tenth of its triangles; a noisy tube smoothed with its
// rims held; the ACMR of other cache sizes and orders against meshopt_analyzeVertexCache; and
// the reordering for caches of 8 and 32 (measured: 1.11 and 0.91 times meshoptimizer's ACMR). Everything they need is made here or
// comes from the lab's given code: the grader runs them without this folder.
#include "../support.h"

#include <cmath>
#include <cstdio>

using namespace mp;
using namespace mptest;

namespace {

// A flat ring of n quads between radii 1 and 2: two boundary loops of n, genus 0.
TriMesh annulus(int n) {
    TriMesh m;
    for (int i = 0; i < n; ++i) {
        const double a = 2 * 3.141592653589793 * i / n;
        m.positions.push_back({std::cos(a), std::sin(a), 0});
        m.positions.push_back({2 * std::cos(a), 2 * std::sin(a), 0});
    }
    for (int i = 0; i < n; ++i) {
        const int j = (i + 1) % n;
        m.triangles.push_back({2 * i, 2 * i + 1, 2 * j + 1});
        m.triangles.push_back({2 * i, 2 * j + 1, 2 * j});
    }
    return m;
}

} // namespace

TEST(Hidden, Task2_OtherSurfaces) {
    const struct {
        std::string name;
        TriMesh mesh;
        int boundaries, genus;
    } cases[] = {{"plate(7, 3) with three holes", plate(7, 3, {{1, 1}, {3, 1}, {5, 1}}), 0, 3},
                 {"annulus(9)", annulus(9), 2, 0}};
    for (const auto& c : cases) {
        const HalfEdgeMesh h = buildHalfEdges(c.mesh);
        const Topology t = topology(h);
        const OmView om = openMeshView(c.mesh);
        EXPECT_EQ(t.edges, om.edges) << c.name << omHint("§25.2.1");
        EXPECT_EQ(t.vertices - t.edges + t.faces, om.vertices - om.edges + om.faces) << c.name;
        EXPECT_EQ(t.boundaries, c.boundaries) << c.name << " (§25.2.1)";
        EXPECT_EQ(t.genus, c.genus) << c.name << ": g = (2 c - chi - b) / 2 (§25.2.3)";
        for (int v = 0; v < h.vertexCount; ++v)
            EXPECT_EQ(int(vertexRing(h, v).size()), om.valence[std::size_t(v)]) << c.name << omHint("§25.2.2");
    }
}

TEST(Hidden, Task4_TorusAgainstMeshoptimizer) {
    const TriMesh mesh = torus(40, 20);
    const TriMesh theirs = meshoptSimplify(mesh, 160);
    const Simplified mine = simplifyQem(mesh, int(theirs.triangles.size()));
    ASSERT_LE(mine.mesh.triangles.size(), theirs.triangles.size()) << "(§25.4)";
    const MeshDistance dm = meshDistance(mesh, mine.mesh, 8000), dt = meshDistance(mesh, theirs, 8000);
    EXPECT_LE(dm.rms, 1.5 * dt.rms) << "the RMS distance to the original torus (§25.4)";
    EXPECT_LE(dm.hausdorff, 1.5 * dt.hausdorff) << "the Hausdorff distance to the original torus (§25.4)";
    const Topology t = topology(buildHalfEdges(mine.mesh));
    EXPECT_EQ(t.genus, 1) << "the torus keeps its hole: the link condition (§25.4.1)";
}

TEST(Hidden, Task7_OtherCaches) {
    const TriMesh m = plate(9, 5, {{2, 2}, {6, 2}});
    const int n = int(m.positions.size());
    for (const std::vector<glm::ivec3>& order : {m.triangles, shuffled(m.triangles), meshoptOrder(m.triangles, n)})
        for (int cache : {4, 5, 12, 24})
            EXPECT_NEAR(acmr(order, n, cache), meshoptAcmr(order, n, cache), 1e-6)
                << "cache of " << cache << " (§25.6.2)";
}

TEST(Hidden, Task5_TubeKeepsItsRims) {
    // A noisy tube smoothed: its two rims (boundary vertices) stay, the inside moves.
    const TriMesh m = withNoise(tube(12, 5), 0.05, 11);
    const HalfEdgeMesh h = buildHalfEdges(m);
    for (Weights w : {Weights::Uniform, Weights::Cotangent}) {
        const std::vector<glm::dvec3> s = smooth(h, m.positions, w, 0.4, 5);
        int moved = 0;
        for (int v = 0; v < h.vertexCount; ++v) {
            const bool rim = h.isBoundary(h.outgoing[std::size_t(v)]);
            if (rim)
                EXPECT_EQ(s[std::size_t(v)], m.positions[std::size_t(v)]) << "vertex " << v << " is on a rim (§25.5.3)";
            else
                moved += s[std::size_t(v)] != m.positions[std::size_t(v)];
        }
        EXPECT_EQ(moved, 12 * 4) << "every inside vertex moves (§25.5.3)";
    }
}

TEST(Hidden, Task8_OtherCaches) {
    const TriMesh m = torus(36, 14);
    const int vertices = int(m.positions.size());
    const std::vector<glm::ivec3> input = shuffled(m.triangles);
    for (int cache : {8, 32}) {
        const double mine = meshoptAcmr(reorderForCache(input, vertices, cache), vertices, cache);
        const double theirs = meshoptAcmr(meshoptOrder(input, vertices), vertices, cache);
        std::printf("[ measured ] torus(36, 14), FIFO cache of %d: ACMR %.3f reordered, "
                    "meshopt_optimizeVertexCache %.3f (ratio %.3f)\n",
                    cache, mine, theirs, mine / theirs);
        EXPECT_LE(mine, 1.25 * theirs) << "cache of " << cache << " (§25.6.2)";
    }
}
