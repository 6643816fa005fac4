// Hidden variants of lab 08-mesh-basics (instructor only: left out of the student release).
// Other meshes than the visible tests', so that a submission tuned to those fails: an annulus
// and a torus with a face cut out (boundary loops, Euler characteristic), two cones joined at
// their apex (a non-manifold vertex whose fans are both closed, so no boundary edge shows it),
// and collapses and swaps on a finer sphere and on the torus, each held against OpenMesh as the
// visible tests are. Everything they need is made here: the grader runs them without this folder.
#include "../support.h"

using namespace mb;
using namespace mbtest;

namespace {

// A flat ring of n quads (each two triangles) between radii 1 and 2: two boundary loops of n.
TriMesh annulus(int n) {
    TriMesh m;
    for (int i = 0; i < n; ++i) {
        const double a = 2 * std::numbers::pi * i / n;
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

// Two closed cones of n triangles each on one apex (vertex 0), one above, one below.
TriMesh doubleCone(int n) {
    TriMesh m;
    m.positions.push_back({0, 0, 0});
    for (int side = 0; side < 2; ++side) {
        const double z = side ? -1.0 : 1.0;
        const int base = int(m.positions.size());
        for (int i = 0; i < n; ++i) {
            const double a = 2 * std::numbers::pi * i / n;
            m.positions.push_back({std::cos(a), std::sin(a), z});
        }
        m.positions.push_back({0, 0, z});
        const int centre = base + n;
        for (int i = 0; i < n; ++i) {
            const int p = base + i, q = base + (i + 1) % n;
            if (side == 0) {
                m.triangles.push_back({0, q, p});
                m.triangles.push_back({centre, p, q});
            } else {
                m.triangles.push_back({0, p, q});
                m.triangles.push_back({centre, q, p});
            }
        }
    }
    return m;
}

TriMesh torusWithHole() {
    TriMesh m = dataMesh("torus.obj");
    m.triangles.erase(m.triangles.begin() + 40);
    m.drawnEdges.clear();
    return m;
}

} // namespace

TEST(Hidden, Task3_OtherSurfaces) {
    for (const auto& [name, mesh, chi] : std::vector<std::tuple<std::string, TriMesh, int>>{
             {"annulus(12)", annulus(12), 0}, {"torus.obj less a triangle", torusWithHole(), -1}}) {
        const OmView om = openMeshView(mesh);
        EXPECT_EQ(eulerCharacteristic(mesh), chi) << name << " (§8.3.1)";
        EXPECT_EQ(eulerCharacteristic(mesh), om.euler) << name << omHint("§8.3.1");
        std::vector<int> lengths;
        for (const auto& loop : boundaryLoops(mesh)) lengths.push_back(int(loop.size()));
        std::sort(lengths.begin(), lengths.end());
        EXPECT_EQ(intList(lengths), intList(om.loopLengths)) << name << omHint("§8.3.1");
    }
}

TEST(Hidden, Task4_ClosedFansAtOneVertex) {
    // The apex's triangles are two closed fans: no boundary edge comes near it, and every edge is
    // used twice, once each way; only the fans show it is not a manifold.
    const MeshReport r = checkMesh(doubleCone(6));
    EXPECT_EQ(intList(r.nonmanifoldVertices), "0")
        << "two closed fans meet at vertex 0: count the fans, not the boundary edges (§8.3.2)";
    EXPECT_EQ(edgeList(r.nonmanifoldEdges), "none");
    EXPECT_TRUE(r.oriented()) << "both cones face out";
    EXPECT_EQ(eulerCharacteristic(doubleCone(6)), 3) << "15 - 36 + 24: two spheres less one vertex";
}

TEST(Hidden, Task5_TorusWithHole) {
    const TriMesh m = torusWithHole();
    const OmView om = openMeshView(m);
    EXPECT_EQ(triangleNeighbours(m), om.neighbours) << omHint("§8.3.3");
}

TEST(Hidden, Task6_FinerSphere) {
    const TriMesh mesh = icosphere(2);
    int compared = 0;
    for (const EdgeUse& e : edgeUses(mesh)) {
        if ((e.a * 7 + e.b) % 11) continue;
        const glm::dvec3 to = 0.25 * mesh.positions[std::size_t(e.a)] + 0.75 * mesh.positions[std::size_t(e.b)];
        TriMesh mine = mesh;
        const EditResult r = collapseEdge(mine, e.b, e.a, to);
        const OmEdit om = openMeshCollapse(mesh, e.b, e.a, to);
        ASSERT_EQ(r.done, om.ok) << "collapse " << e.a << " into " << e.b << ": " << r.reason << omHint("§8.3.5");
        if (r.done) {
            EXPECT_EQ(shapes(mine), om.after) << "collapse " << e.a << " into " << e.b << omHint("§8.3.5");
        }
        ++compared;
    }
    EXPECT_GT(compared, 10);
}

TEST(Hidden, Task7_Torus) {
    const TriMesh mesh = dataMesh("torus.obj");
    int done = 0;
    for (const EdgeUse& e : edgeUses(mesh)) {
        if ((e.a + e.b) % 5) continue;
        TriMesh mine = mesh;
        const EditResult r = swapEdge(mine, e.b, e.a);
        if (!r.done && r.reason.find("fold") != std::string::npos) continue;
        const OmEdit om = openMeshFlip(mesh, e.b, e.a);
        ASSERT_EQ(r.done, om.ok) << "swap " << e.b << "-" << e.a << ": " << r.reason << omHint("§8.3.6");
        if (r.done) {
            EXPECT_EQ(shapes(mine), om.after) << "swap " << e.b << "-" << e.a << omHint("§8.3.6");
        }
        done += r.done;
    }
    EXPECT_GT(done, 5);
}
