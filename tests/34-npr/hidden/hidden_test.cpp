// Hidden variants of lab 34-npr (instructor only: left out of the student release). Other
// meshes and views than the visible tests use, each answer worked out here, so that a
// submission that special-cases the visible cases loses these points. Every mesh is built in
// this file or by the given surfaces.cpp (the grader runs these without the hidden/ folder).
#include "../support.h"

using namespace npr;
using namespace nprtest;

// A tetrahedron with the faces counter-clockwise from outside: 4 faces, 6 edges, each with two.
namespace {
cg::TriMesh tetrahedron() {
    cg::TriMesh m;
    m.positions = {{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}};
    m.triangles = {{0, 1, 2}, {0, 3, 1}, {0, 2, 3}, {1, 3, 2}};
    return m;
}
} // namespace

TEST(Hidden, Task1_TetrahedronAndAnOpenStrip) {
    const Edges t = meshEdges(tetrahedron());
    ASSERT_EQ(t.size(), 6u) << "a hidden variant: a tetrahedron has 6 edges";
    for (const Edge& e : t)
        EXPECT_GE(e.face1, 0) << "a hidden variant: a closed tetrahedron";
    cg::TriMesh strip; // three triangles in a row: 7 edges, 5 of them on the boundary
    strip.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {0, 2, 0}};
    strip.triangles = {{0, 1, 2}, {1, 3, 2}, {2, 3, 4}};
    const Edges s = meshEdges(strip);
    ASSERT_EQ(s.size(), 7u) << "a hidden variant: a strip of three triangles";
    EXPECT_EQ(std::count_if(s.begin(), s.end(), [](const Edge& e) { return e.face1 < 0; }), 5)
        << "a hidden variant: five boundary edges";
    const glm::dvec3 n = faceNormal(tetrahedron(), 3);
    EXPECT_NEAR(glm::distance(n, glm::normalize(glm::dvec3(-1, -1, -1))), 0.0, 1e-14)
        << "a hidden variant: the face opposite (1, 1, 1) faces (-1, -1, -1)";
}

// The cube from (-3, 4, -2): the faces x = -1, y = 1 and z = -1 face the eye; the hexagon
// through the corners other than 2 (their common corner) and 5 (the opposite one).
TEST(Hidden, Task2_CubeFromAnotherCorner) {
    const cg::TriMesh c = cube();
    const Pairs got = pairsOf(contourEdges(c, edgesFromOpenMesh(c), perspectiveFrom({-3, 4, -2})));
    const Pairs want = {{0, 1}, {1, 3}, {3, 7}, {6, 7}, {4, 6}, {0, 4}};
    EXPECT_EQ(got, want) << "a hidden variant: the cube from (-3, 4, -2); got " << describe(got);
}

// The sphere from an eye at distance 1.5 below it: the contour at height 1/1.5 towards the eye.
TEST(Hidden, Task2_SphereFromBelow) {
    const cg::TriMesh s = uvSphere(40, 20);
    const glm::dvec3 eye(0.3, 0.4, -1.4);
    const Edges contour = contourEdges(s, edgesFromOpenMesh(s), perspectiveFrom(eye));
    ASSERT_FALSE(contour.empty());
    const glm::dvec3 e = glm::normalize(eye);
    for (const Edge& x : contour)
        for (int v : {x.v0, x.v1})
            ASSERT_NEAR(glm::dot(s.positions[std::size_t(v)], e), 1 / glm::length(eye), kPi / 20)
                << "a hidden variant: the sphere from (0.3, 0.4, -1.4)";
}

// The torus seen side-on (orthographic along y): the face normals' y changes sign on the rings
// of vertices at the angles 0 and pi about the axis... the contour's vertices are where the
// surface normal is perpendicular to y: within a segment of the circles x = +-(R + r cos phi)
// (theta = 0, pi) or of the tube's top and bottom (phi = +-pi/2).
TEST(Hidden, Task2_TorusSideOn) {
    const int major = 32, minor = 16;
    const cg::TriMesh t = torus(1, 0.4, major, minor);
    const Edges contour = contourEdges(t, edgesFromOpenMesh(t), orthographicAlong({0, 1, 0}));
    ASSERT_FALSE(contour.empty());
    for (const Edge& e : contour)
        for (int v : {e.v0, e.v1}) {
            const glm::dvec3 p = t.positions[std::size_t(v)];
            const double theta = std::atan2(p.y, p.x);
            const double rho = std::hypot(p.x, p.y);
            const double phi = std::atan2(p.z, rho - 1);
            // The smooth torus's normal is (cos phi cos theta, cos phi sin theta, sin phi).
            const double ny = std::cos(phi) * std::sin(theta);
            EXPECT_LT(std::abs(ny), 2 * kPi / minor + 2 * kPi / major)
                << "a hidden variant: the torus side-on, vertex " << v;
        }
}

TEST(Hidden, Task3_TetrahedronCreases) {
    const cg::TriMesh t = tetrahedron();
    const Edges edges = edgesFromOpenMesh(t);
    // Every dihedral angle of the regular tetrahedron's normals is pi - acos(1/3).
    for (const Edge& e : edges)
        EXPECT_NEAR(dihedralAngle(t, e), kPi - std::acos(1.0 / 3), 1e-12)
            << "a hidden variant: the regular tetrahedron";
    EXPECT_EQ(creaseEdges(t, edges, 1.9).size(), 6u) << "a hidden variant: all six at 1.9 rad";
    EXPECT_EQ(creaseEdges(t, edges, 2.0).size(), 0u) << "a hidden variant: none at 2 rad";
}

// A staircase profile lathed: its convex corners ridges, its concave ones valleys.
TEST(Hidden, Task4_SteppedLathe) {
    const std::vector<glm::dvec2> profile = {{0, 0}, {1, 0}, {1, 0.5}, {0.6, 0.5}, {0.6, 1}, {0, 1}};
    const int slices = 20;
    const cg::TriMesh m = lathe(profile, slices);
    const RidgesAndValleys rv = ridgesAndValleys(m, edgesFromOpenMesh(m), 1.0);
    const Pairs ridges = pairsOf(rv.ridges), valleys = pairsOf(rv.valleys);
    auto ring = [&](int k, int j) { return 1 + (k - 1) * slices + j % slices; };
    for (int j = 0; j < slices; ++j) {
        for (int k : {1, 2, 4}) {
            const int a = ring(k, j), b = ring(k, j + 1);
            EXPECT_TRUE(ridges.count({std::min(a, b), std::max(a, b)}))
                << "a hidden variant: the step's outer corner (profile point " << k << ") is a ridge";
        }
        const int a = ring(3, j), b = ring(3, j + 1);
        EXPECT_TRUE(valleys.count({std::min(a, b), std::max(a, b)}))
            << "a hidden variant: the step's inner corner is a valley";
    }
}

TEST(Hidden, Task5_AnLShapedStroke) {
    // An L: (0, 0) to (6, 0) to (6, 6), width 1, taper 0: the outline's area is 12 minus the
    // corner's overlap... with the mean normal at the corner (length 1 / cos 45 not used), the
    // corner's offset points are at half-width along (-1, 1) / sqrt 2 from (6, 0).
    const std::vector<glm::vec2> outline = strokeOutline({{0, 0}, {6, 0}, {6, 6}}, 1.0, 0.0);
    ASSERT_EQ(outline.size(), 6u) << "a hidden variant: 3 points a side";
    const glm::vec2 corner = outline[1];
    EXPECT_NEAR(corner.x, 6 - 0.5 / std::sqrt(2.0), 1e-5) << "a hidden variant: the mean normal";
    EXPECT_NEAR(corner.y, 0.5 / std::sqrt(2.0), 1e-5) << "a hidden variant: the mean normal";
    const auto chains = chainEdges({{2, 5, 0, -1}, {5, 8, 0, -1}, {1, 8, 0, -1}});
    ASSERT_EQ(chains.size(), 1u) << "a hidden variant: a path of three edges is one chain";
    EXPECT_EQ(chains[0].size(), 4u);
    EXPECT_NEAR(strokeWidth(0.75, 10, 3, 0.1), 2.25, 1e-12) << "a hidden variant: a short taper";
}
