// Lab 34-npr: unit and image tests. Test names carry the task ids of handouts/34-npr.md
// (Task1_ is Task 34.1). Expected values are exact answers worked out in the comments, or
// OpenMesh's (support.h), never the solution's. Tasks 34.2-34.4 take their edge lists from
// OpenMesh, so that a mistake in Task 34.1 does not fail them too.
#include "support.h"

using namespace npr;
using namespace nprtest;

// ---------------------------------------------------------------- Task 34.1: edges and normals

TEST(Unit, Task1_CubeFaceNormalsAreTheAxes) {
    const cg::TriMesh c = cube();
    const glm::dvec3 axes[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    for (int f = 0; f < 12; ++f) {
        const glm::dvec3 n = faceNormal(c, f);
        EXPECT_NEAR(glm::distance(n, axes[f / 2]), 0.0, 1e-15)
            << "triangle " << f << " of the cube: normal (" << n.x << ", " << n.y << ", " << n.z
            << "); it must be the unit (p1 - p0) x (p2 - p0): pointing outwards, length 1 "
               "(§34.5: the sign of n . v decides which side faces the eye)";
    }
}

TEST(Unit, Task1_FaceNormalsMatchOpenMesh) {
    for (const cg::TriMesh& m : {torus(1, 0.4, 16, 8), readMesh(dataFile("vase.obj"))}) {
        OMesh om = toOpenMesh(m);
        for (auto fh : om.faces()) {
            const auto r = om.normal(fh);
            const glm::dvec3 n = faceNormal(m, fh.idx());
            ASSERT_NEAR(glm::distance(n, glm::dvec3(r[0], r[1], r[2])), 0.0, 1e-12)
                << "triangle " << fh.idx() << ": your normal differs from OpenMesh's; "
                << "normalize (p1 - p0) x (p2 - p0), in that order (§34.5)";
        }
    }
}

// Euler's formula: a closed mesh of F triangles has E = 3F / 2 edges, each with two triangles.
TEST(Unit, Task1_EdgesMatchOpenMesh) {
    for (const cg::TriMesh& m :
         {cube(), torus(1, 0.4, 12, 6), uvSphere(10, 6), hemisphere(8, 3), flatGrid(3)}) {
        const Edges got = meshEdges(m);
        const std::vector<ReferenceEdge> want = referenceEdges(toOpenMesh(m));
        ASSERT_EQ(got.size(), want.size())
            << "a mesh of " << m.triangles.size() << " triangles has " << want.size()
            << " edges (OpenMesh); each edge is listed once, whichever way its triangles name it "
               "(v0 < v1), boundary edges too (§34.5)";
        for (std::size_t k = 0; k < got.size(); ++k) {
            EXPECT_EQ(std::make_pair(got[k].v0, got[k].v1), std::make_pair(want[k].v0, want[k].v1))
                << "edge " << k << ": edges sorted by (v0, v1), with v0 < v1";
            std::set<int> faces = {got[k].face0};
            if (got[k].face1 >= 0) faces.insert(got[k].face1);
            EXPECT_EQ(faces, want[k].faces)
                << "edge " << want[k].v0 << "-" << want[k].v1 << ": the triangles beside it";
            EXPECT_EQ(got[k].face1 < 0, want[k].boundary)
                << "edge " << want[k].v0 << "-" << want[k].v1
                << ": a boundary edge has face1 = -1, an inner edge two triangles";
            if (got[k].face1 >= 0) {
                EXPECT_LT(got[k].face0, got[k].face1) << "face0 is the lower triangle index";
            }
        }
    }
}

TEST(Unit, Task1_CubeHasEighteenEdges) {
    const Edges e = meshEdges(cube());
    EXPECT_EQ(e.size(), 18u) << "the cube: 12 sides and 6 diagonals (one per square face)";
    for (const Edge& x : e)
        EXPECT_GE(x.face1, 0) << "the cube is closed: every edge has two triangles";
}

// ---------------------------------------------------------------- Task 34.2: contours

// From (0, 0, 5) only the face z = 1 is in front: the contour is its square, 4-5-7-6.
TEST(Unit, Task2_CubeFromInFront) {
    const cg::TriMesh c = cube();
    const Pairs got = pairsOf(contourEdges(c, edgesFromOpenMesh(c), perspectiveFrom({0, 0, 5})));
    const Pairs want = {{4, 5}, {5, 7}, {6, 7}, {4, 6}};
    EXPECT_EQ(got, want) << "the cube from (0, 0, 5): the contour is the front square; got "
                         << describe(got) << ". A contour test n . v < 0 where it should be > 0 "
                            "gives the same square only by luck of symmetry (§34.5)";
}

// From (4, 3, 5) the faces x = 1, y = 1 and z = 1 are in front: the contour is the hexagon
// through the six corners other than 0 and 7.
TEST(Unit, Task2_CubeFromACorner) {
    const cg::TriMesh c = cube();
    const Edges edges = edgesFromOpenMesh(c);
    const Pairs got = pairsOf(contourEdges(c, edges, perspectiveFrom({4, 3, 5})));
    const Pairs want = {{1, 3}, {2, 3}, {2, 6}, {4, 6}, {4, 5}, {1, 5}};
    EXPECT_EQ(got, want) << "the cube from (4, 3, 5): the hexagon 1-3-2-6-4-5; got "
                         << describe(got) << " (§34.5)";
    int front = 0;
    for (int f = 0; f < 12; ++f)
        front += frontFacing(c, f, perspectiveFrom({4, 3, 5}));
    EXPECT_EQ(front, 6) << "three square faces (six triangles) face (4, 3, 5); a contour test "
                           "with the wrong sign counts the other six as front (§34.5)";
    EXPECT_TRUE(frontFacing(c, 0, perspectiveFrom({4, 3, 5})))
        << "the face x = 1 faces an eye at x = 4: n . (eye - p) > 0 is front (§34.5)";
}

// The unit sphere from an eye at distance d: the eye sees it down to the circle where
// n . (eye - p) = 0, that is p . e = 1 / d (e the unit direction to the eye). The mesh's
// contour lies within one band of it; every contour vertex meets two contour edges (a loop).
TEST(Unit, Task2_SphereContourFromAnEye) {
    const cg::TriMesh s = uvSphere(48, 24);
    const Edges edges = edgesFromOpenMesh(s);
    for (const glm::dvec3 eye : {glm::dvec3(0, 0, 2), glm::dvec3(1.2, -0.9, 1.3)}) {
        const Edges contour = contourEdges(s, edges, perspectiveFrom(eye));
        ASSERT_FALSE(contour.empty()) << "a sphere seen from outside has a contour";
        const glm::dvec3 e = glm::normalize(eye);
        const double want = 1 / glm::length(eye), band = kPi / 24;
        for (const Edge& x : contour)
            for (int v : {x.v0, x.v1}) {
                const double h = glm::dot(s.positions[std::size_t(v)], e);
                ASSERT_NEAR(h, want, band)
                    << "eye at distance " << glm::length(eye) << ": the contour is the circle at "
                    << "height 1/d = " << want << " towards the eye, this vertex is at " << h
                    << "; a contour at height 0 (the equator) means the view vector was taken "
                       "from the origin, not from the eye to the face (eye - p, §34.5)";
            }
        for (int d : degrees(contour, s.positions.size()))
            ASSERT_TRUE(d == 0 || d == 2) << "the contour of a sphere is one closed loop (§34.5)";
    }
}

// Looking down the torus's axis the contours are its outer and inner equators (rings j = 0 and
// j = minor / 2), exactly: the faces above them face up, those below face down.
TEST(Unit, Task2_TorusFromItsAxis) {
    const int major = 24, minor = 12;
    const cg::TriMesh t = torus(1, 0.4, major, minor);
    const Pairs got =
        pairsOf(contourEdges(t, edgesFromOpenMesh(t), orthographicAlong({0, 0, -1})));
    Pairs want;
    for (int i = 0; i < major; ++i)
        for (int j : {0, minor / 2}) {
            const int a = i * minor + j, b = ((i + 1) % major) * minor + j;
            want.insert({std::min(a, b), std::max(a, b)});
        }
    EXPECT_EQ(got, want) << "the torus seen along its axis (orthographic): the outer and inner "
                            "equators; got " << describe(got)
                         << ". In an orthographic view v = -direction everywhere (§34.5)";
}

// An open surface's rim is drawn from every view, even where both sides of it would not be a
// contour (it has one side only).
TEST(Unit, Task2_BoundaryEdgesAreInTheContour) {
    const cg::TriMesh h = hemisphere(16, 4);
    const Edges edges = edgesFromOpenMesh(h);
    for (const View& v : {perspectiveFrom({0, 0, 4}), perspectiveFrom({3, 1, 0.5}),
                          orthographicAlong({0, 1, 0})}) {
        const Pairs got = pairsOf(contourEdges(h, edges, v));
        int rim = 0;
        for (const Edge& e : edges)
            if (e.face1 < 0) {
                ++rim;
                EXPECT_TRUE(got.count({e.v0, e.v1}))
                    << "boundary edge " << e.v0 << "-" << e.v1 << " is missing: boundary edges "
                    << "(face1 = -1) belong to the contour of an open mesh; they were dropped "
                       "(§34.5)";
            }
        EXPECT_EQ(rim, 16);
    }
}

// ---------------------------------------------------------------- Task 34.3: creases

// The cube at 30 degrees: its 12 sides (90 degrees each) and none of the diagonals (0).
TEST(Unit, Task3_CubeCreases) {
    const cg::TriMesh c = cube();
    const Edges edges = edgesFromOpenMesh(c);
    const Pairs got = pairsOf(creaseEdges(c, edges, 30 * kPi / 180));
    EXPECT_EQ(got.size(), 12u) << "the cube's 12 sides are creases at 30 degrees, its diagonals "
                                  "not; got " << describe(got) << " (§34.5)";
    for (const Edge& e : edges) {
        const double a = dihedralAngle(c, e);
        const bool diagonal = got.count({e.v0, e.v1}) == 0;
        EXPECT_NEAR(a, diagonal ? 0.0 : kPi / 2, 1e-12)
            << "edge " << e.v0 << "-" << e.v1 << ": the angle between the face normals, radians";
    }
}

// A UV sphere of 24 x 12 bends at most 15 degrees (0.26 radians) across any edge: at 0.3 radians
// nothing is a crease. A threshold taken as degrees and converted again (0.3 degrees) makes
// nearly every edge one.
TEST(Unit, Task3_ThresholdIsInRadians) {
    const cg::TriMesh s = uvSphere(24, 12);
    const Edges got = creaseEdges(s, edgesFromOpenMesh(s), 0.3);
    EXPECT_TRUE(got.empty()) << got.size() << " creases on a smooth sphere at 0.3 radians (17 "
                             << "degrees): the threshold is in radians already; converting it "
                                "as if it were degrees makes it 60 times smaller (§34.5)";
    const cg::TriMesh fold = foldedSheet(40);
    const Edges edges = edgesFromOpenMesh(fold);
    EXPECT_EQ(creaseEdges(fold, edges, 39 * kPi / 180).size(), 1u)
        << "a sheet folded 40 degrees has one crease at 39 degrees";
    EXPECT_EQ(creaseEdges(fold, edges, 41 * kPi / 180).size(), 0u)
        << "a sheet folded 40 degrees has no crease at 41 degrees";
}

// OpenMesh takes the angle as acos(n0 . n1), which near 0 is off by up to sqrt(2 eps), 2.1e-8
// (the flat edges inside the vase's bottom): the tolerance is 3e-8.
constexpr double kOpenMeshAngleError = 3e-8;

TEST(Unit, Task3_DihedralAnglesMatchOpenMesh) {
    for (const cg::TriMesh& m : {torus(1, 0.4, 16, 8), readMesh(dataFile("vase.obj"))}) {
        const Edges edges = edgesFromOpenMesh(m);
        const std::vector<ReferenceEdge> want = referenceEdges(toOpenMesh(m));
        for (std::size_t k = 0, n = edges.size(); k < n; ++k)
            ASSERT_NEAR(dihedralAngle(m, edges[k]), std::abs(want[k].dihedral), kOpenMeshAngleError)
                << "edge " << edges[k].v0 << "-" << edges[k].v1
                << ": the angle between the two face normals, in radians, against OpenMesh's "
                   "calc_dihedral_angle (§34.5)";
    }
}

// ---------------------------------------------------------------- Task 34.4: ridges and valleys

// Lifting one half of the sheet towards its front makes a valley; pushing it back, a ridge.
TEST(Unit, Task4_FoldedSheets) {
    for (double fold : {40.0, -40.0, 120.0, -120.0}) {
        const cg::TriMesh m = foldedSheet(fold);
        const Edges edges = edgesFromOpenMesh(m);
        const Edge* middle = nullptr;
        for (const Edge& e : edges)
            if (e.v0 == 1 && e.v1 == 4) middle = &e;
        ASSERT_NE(middle, nullptr);
        EXPECT_NEAR(signedDihedralAngle(m, *middle), -fold * kPi / 180, 1e-12)
            << "a sheet folded " << fold << " degrees towards its front: "
            << (fold > 0 ? "a valley (concave): negative" : "a ridge (convex): positive")
            << "; the sign says whether face1's far corner is behind face0's plane (§34.5.1)";
        const RidgesAndValleys rv = ridgesAndValleys(m, edges, 0.5);
        EXPECT_EQ(rv.ridges.size(), fold < 0 ? 1u : 0u) << "fold " << fold << ": ridges";
        EXPECT_EQ(rv.valleys.size(), fold > 0 ? 1u : 0u) << "fold " << fold << ": valleys";
    }
}

TEST(Unit, Task4_CubeSidesAreRidges) {
    const cg::TriMesh c = cube();
    const RidgesAndValleys rv = ridgesAndValleys(c, edgesFromOpenMesh(c), 0.5);
    EXPECT_EQ(rv.ridges.size(), 12u) << "a convex solid's creases are all ridges (§34.5.1)";
    EXPECT_TRUE(rv.valleys.empty()) << "a convex solid has no valleys: ridges and valleys swapped "
                                       "(the sign of the bend is backwards, §34.5.1)";
}

TEST(Unit, Task4_SignedAnglesMatchOpenMesh) {
    for (const cg::TriMesh& m : {torus(1, 0.4, 16, 8), readMesh(dataFile("vase.obj"))}) {
        const Edges edges = edgesFromOpenMesh(m);
        const std::vector<ReferenceEdge> want = referenceEdges(toOpenMesh(m));
        for (std::size_t k = 0, n = edges.size(); k < n; ++k)
            ASSERT_NEAR(signedDihedralAngle(m, edges[k]), want[k].dihedral, kOpenMeshAngleError)
                << "edge " << edges[k].v0 << "-" << edges[k].v1
                << ": against OpenMesh's calc_dihedral_angle, positive where convex (a ridge), "
                   "negative where concave (a valley) (§34.5.1)";
    }
}

// The vase's foot has a sharp convex rim (profile point 2) above a concave waist (point 3).
TEST(Unit, Task4_VaseRimAndWaist) {
    const std::vector<glm::dvec2> profile = vaseProfile();
    const int slices = 24;
    const cg::TriMesh m = lathe(profile, slices);
    const RidgesAndValleys rv = ridgesAndValleys(m, edgesFromOpenMesh(m), 30 * kPi / 180);
    const Pairs ridges = pairsOf(rv.ridges), valleys = pairsOf(rv.valleys);
    // Ring k (k >= 1) of the lathe is vertices 1 + (k - 1) slices ... (profile point 0 is a pole).
    for (int j = 0; j < slices; ++j) {
        const int rim = 1 + slices + j, rimNext = 1 + slices + (j + 1) % slices;
        const int waist = 1 + 2 * slices + j, waistNext = 1 + 2 * slices + (j + 1) % slices;
        EXPECT_TRUE(ridges.count({std::min(rim, rimNext), std::max(rim, rimNext)}))
            << "the foot's rim is a ridge (convex) at 30 degrees (§34.5.1)";
        EXPECT_TRUE(valleys.count({std::min(waist, waistNext), std::max(waist, waistNext)}))
            << "the waist above the foot is a valley (concave) at 30 degrees (§34.5.1)";
    }
}

// ---------------------------------------------------------------- Task 34.5: strokes

namespace {
Edge edge(int a, int b) { return Edge{std::min(a, b), std::max(a, b), 0, -1}; }

// Whether the chains use every edge exactly once, each step along an edge.
void expectChainsCover(const std::vector<std::vector<int>>& chains, const Edges& edges) {
    std::multiset<std::pair<int, int>> used;
    for (const auto& c : chains) {
        ASSERT_GE(c.size(), 2u) << "a chain has at least one edge";
        for (std::size_t k = 0; k + 1 < c.size(); ++k)
            used.insert({std::min(c[k], c[k + 1]), std::max(c[k], c[k + 1])});
    }
    std::multiset<std::pair<int, int>> want;
    for (const Edge& e : edges)
        want.insert({e.v0, e.v1});
    EXPECT_EQ(used, want) << "the chains must use every edge exactly once, stepping along edges "
                             "(§34.3)";
}
} // namespace

TEST(Unit, Task5_ChainsOfAPathALoopAndAJunction) {
    // A path 7-3-5-9 (listed out of order), a triangle loop 10-11-12, and a star at 20.
    const Edges edges = {edge(3, 5), edge(7, 3), edge(10, 11), edge(5, 9), edge(11, 12),
                         edge(20, 21), edge(12, 10), edge(20, 22), edge(20, 23)};
    const auto chains = chainEdges(edges);
    expectChainsCover(chains, edges);
    EXPECT_EQ(chains.size(), 5u) << "a path (one chain), a loop (one chain) and a star of three "
                                    "arms (three chains: a chain stops at a junction, §34.3)";
    bool path = false, loop = false;
    for (const auto& c : chains) {
        if (c.size() == 4 && std::set<int>(c.begin(), c.end()) == std::set<int>{3, 5, 7, 9}) {
            path = (c.front() == 7 && c.back() == 9) || (c.front() == 9 && c.back() == 7);
        }
        if (c.size() == 4 && c.front() == c.back()) loop = true;
    }
    EXPECT_TRUE(path) << "the path 7-3-5-9 must be one chain from end to end: start chains at the "
                         "vertices that do not have two edges (§34.3)";
    EXPECT_TRUE(loop) << "the triangle 10-11-12 is a closed loop: four vertices, its first repeated "
                         "at the end";
}

TEST(Unit, Task5_TorusContourIsTwoLoops) {
    const cg::TriMesh t = torus(1, 0.4, 24, 12);
    const Edges contour =
        contourEdges(t, edgesFromOpenMesh(t), orthographicAlong({0, 0, -1}));
    const auto chains = chainEdges(contour);
    expectChainsCover(chains, contour);
    ASSERT_EQ(chains.size(), 2u) << "the torus from its axis: two loops, the outer and inner "
                                    "equators (§34.3, §34.5)";
    for (const auto& c : chains)
        EXPECT_EQ(c.front(), c.back()) << "a loop ends at the vertex it started from";
}

// Width 2, length 10, taper 0.2: 0 at the ends, rising linearly to 2 at s = 2, even to s = 8.
TEST(Unit, Task5_StrokeWidthProfile) {
    const std::pair<double, double> sw[] = {{0, 0}, {1, 1}, {2, 2}, {5, 2}, {8, 2}, {9, 1}, {10, 0}};
    for (auto [s, w] : sw)
        EXPECT_NEAR(strokeWidth(s, 10, 2, 0.2), w, 1e-12)
            << "s = " << s << " on a stroke of length 10, width 2, taper 0.2: a stroke is thin at "
            << "its ends and full in the middle; a taper inverted (full at the ends, thin in the "
               "middle) is the mistake to look for (§34.3)";
    EXPECT_NEAR(strokeWidth(0, 10, 2, 0), 2.0, 1e-15) << "taper 0: even width";
}

// A straight stroke of length L, width W and taper t covers W L (1 - t): the middle W L (1 - 2t)
// and two ends of W t L / 2 each (the points fall on the taper's corners, so the outline is
// exact).
TEST(Unit, Task5_StraightStrokeCoversItsWidth) {
    std::vector<glm::vec2> points;
    for (int k = 0; k <= 10; ++k)
        points.push_back({float(k), 3.0f});
    for (double t : {0.0, 0.2, 0.5}) {
        const std::vector<glm::vec2> outline = strokeOutline(points, 1.5, t);
        ASSERT_EQ(outline.size(), 22u) << "the left side's 11 points, then the right side's";
        EXPECT_NEAR(std::abs(polygonArea(outline)), 1.5 * 10 * (1 - t), 1e-4)
            << "taper " << t << ": the outline's area must be W L (1 - t) (§34.3)";
        EXPECT_NEAR(outline[5].y - 3.0f, 0.75, 1e-5)
            << "the left side is offset by half the width along the left normal (-dy, dx)";
        EXPECT_NEAR(outline[16].y - 3.0f, -0.75, 1e-5) << "the right side, back from the end";
    }
    const std::vector<glm::vec2> tapered = strokeOutline(points, 1.5, 0.3);
    EXPECT_NEAR(glm::distance(tapered[0], tapered[21]), 0.0, 1e-6)
        << "a tapered stroke comes to a point at its start (width 0); an inverted taper is widest "
           "there (§34.3)";
    EXPECT_NEAR(glm::distance(tapered[5], tapered[16]), 1.5, 1e-5)
        << "a tapered stroke has its full width in the middle (§34.3)";
}

// A closed stroke around a circle of radius 10 has no ends: even width, a ring of area
// about 2 pi R W.
TEST(Unit, Task5_ClosedStrokeIsNotTapered) {
    std::vector<glm::vec2> points;
    for (int k = 0; k <= 64; ++k) {
        const double a = 2 * kPi * (k % 64) / 64;
        points.push_back({float(10 * std::cos(a)), float(10 * std::sin(a))});
    }
    const std::vector<glm::vec2> outline = strokeOutline(points, 1.0, 0.5);
    const double ring = std::abs(polygonArea(outline));
    EXPECT_NEAR(ring, 2 * kPi * 10 * 1.0, 0.01 * 2 * kPi * 10)
        << "a closed stroke (last point = first) is not tapered: its ring's area is 2 pi R W "
           "(§34.3)";
}

// ---------------------------------------------------------------- Images

// The torus's contours drawn as strokes: Task 34.5's check, the last task it needs.
TEST(Images, Task5_TorusContours) {
    const cg::TriMesh t = torus(1, 0.4, 48, 24);
    const cg::Camera camera = orbitCamera(t, 30, 35);
    LineSet lines;
    lines.contours = contourEdges(t, edgesFromOpenMesh(t), viewOf(camera));
    LineStyle style;
    style.taper = 0;
    cg::testing::expectMatchesReference(
        "torus", drawLines(t, camera, lines, style).render(3.0f),
        "the torus's contours from (30, 35) degrees, hidden ones left out: check the contour test "
        "(Task 34.2) and the strokes (Task 34.5)");
}

TEST(Images, Task5_Vase) {
    const cg::TriMesh m = readMesh(dataFile("vase.obj"));
    const cg::Camera camera = orbitCamera(m, 25, 20);
    cg::testing::expectMatchesReference(
        "vase",
        drawLines(m, camera, extractLines(m, meshEdges(m), viewOf(camera), 35 * kPi / 180))
            .render(3.0f),
        "the vase as the driver draws it (lines.png): contours, ridges and valleys, tapered "
        "strokes; check Tasks 34.1-34.4 first, then the stroke's width and taper (34.5)");
}
