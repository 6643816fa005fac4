// Lab 34-npr: the extremes of the input domain (handouts/34-npr.md, "How you are graded"):
// faces exactly at grazing (n . v = 0), flat regions, open meshes, folds too slight for acos,
// an eye very far away, and strokes with too few points. Each test says what it guards against.
#include "support.h"

using namespace npr;
using namespace nprtest;

// Guards against a front-facing test with >= : looking straight at a cube's face in an
// orthographic view, its four side faces are exactly edge-on (n . v = 0). They are not front,
// so the contour is the front square, not the back one.
TEST(Extremes, Task2_GrazingFacesAreNotFront) {
    const cg::TriMesh c = cube();
    const Edges edges = edgesFromOpenMesh(c);
    const Pairs got = pairsOf(contourEdges(c, edges, orthographicAlong({0, 0, -1})));
    const Pairs want = {{4, 5}, {5, 7}, {6, 7}, {4, 6}};
    EXPECT_EQ(got, want) << "the cube seen along -z: its side faces are exactly edge-on "
                            "(n . v = 0), which is not front-facing (n . v > 0, strictly); got "
                         << describe(got) << " (§34.5)";
    for (int f = 0; f < 8; ++f)
        EXPECT_FALSE(frontFacing(c, f, orthographicAlong({0, 0, -1})))
            << "triangle " << f << " is edge-on (n . v = 0) or faces away: not front (§34.5)";
}

// Guards against contours inside a flat region: a plane has no contour but its rim, from above,
// from below, and from an eye in its own plane (every face exactly edge-on).
TEST(Extremes, Task2_FlatGridHasOnlyItsRim) {
    const int n = 4;
    const cg::TriMesh g = flatGrid(n);
    const Edges edges = edgesFromOpenMesh(g);
    for (const View& v : {perspectiveFrom({0.3, 0.2, 3}), perspectiveFrom({0, 0, -2}),
                          perspectiveFrom({5, 0, 0}), orthographicAlong({1, 1, 0})}) {
        const Edges contour = contourEdges(g, edges, v);
        EXPECT_EQ(contour.size(), std::size_t(4 * n))
            << "a flat grid's contour is its rim of " << 4 * n << " edges only (§34.5)";
        for (const Edge& e : contour)
            EXPECT_LT(e.face1, 0) << "an inner edge of a flat grid is never a contour";
    }
}

// Guards against an eye so far away that eye - p loses the point's digits: from 1e6 the
// sphere's contour is within a band of the equator... of the circle at height 1e-6.
TEST(Extremes, Task2_EyeVeryFarAway) {
    const cg::TriMesh s = uvSphere(32, 16);
    const Edges contour = contourEdges(s, edgesFromOpenMesh(s), perspectiveFrom({0, 0, 1e6}));
    const Pairs got = pairsOf(contour);
    Pairs equator; // ring 8 of 16 stacks: vertices 1 + 7 * 32 ...
    for (int j = 0; j < 32; ++j) {
        const int a = 1 + 7 * 32 + j, b = 1 + 7 * 32 + (j + 1) % 32;
        equator.insert({std::min(a, b), std::max(a, b)});
    }
    EXPECT_EQ(got, equator) << "from 1e6 away the sphere's contour is its equator ring; got "
                            << describe(got) << " (§34.5)";
}

// Guards against acos(n0 . n1), which returns 0 (or NaN, past 1) for a fold of 1e-7 degrees,
// and against a NaN on a flat edge.
TEST(Extremes, Task3_SlightFoldsKeepTheirAngle) {
    for (double degrees : {1e-7, 1e-3, 179.9}) {
        const cg::TriMesh m = foldedSheet(degrees);
        const Edges edges = edgesFromOpenMesh(m);
        for (const Edge& e : edges)
            if (e.v0 == 1 && e.v1 == 4) {
                EXPECT_NEAR(dihedralAngle(m, e), degrees * kPi / 180, 1e-3 * degrees * kPi / 180)
                    << "a fold of " << degrees << " degrees: acos of the normals' dot product "
                    << "loses a slight fold; atan2(|n0 x n1|, n0 . n1) keeps it (§34.5)";
            }
    }
    const cg::TriMesh g = flatGrid(3);
    for (const Edge& e : edgesFromOpenMesh(g))
        EXPECT_EQ(dihedralAngle(g, e), 0.0) << "a flat region bends 0, exactly, never NaN";
}

// Guards against reading triangle -1 on a boundary edge, and against a flat region's edges
// being creases at threshold 0 (the test is strictly more than the threshold).
TEST(Extremes, Task3_OpenAndFlatMeshes) {
    const cg::TriMesh h = hemisphere(12, 3);
    for (const Edge& e : edgesFromOpenMesh(h))
        if (e.face1 < 0) {
            EXPECT_EQ(dihedralAngle(h, e), 0.0) << "a boundary edge has one triangle: angle 0";
            EXPECT_EQ(signedDihedralAngle(h, e), 0.0) << "a boundary edge: signed angle 0";
        }
    const cg::TriMesh g = flatGrid(3);
    EXPECT_TRUE(creaseEdges(g, edgesFromOpenMesh(g), 0.0).empty())
        << "a flat grid has no creases even at threshold 0: a crease bends more than it (§34.5)";
    const RidgesAndValleys rv = ridgesAndValleys(g, edgesFromOpenMesh(g), 0.0);
    EXPECT_TRUE(rv.ridges.empty() && rv.valleys.empty())
        << "a flat region has neither ridges nor valleys (§34.5.1)";
}

// Guards against the sign of a slight bend coming out by rounding: folds of 1e-6 degrees
// either way.
TEST(Extremes, Task4_SlightFoldsKeepTheirSign) {
    for (double fold : {1e-6, -1e-6}) {
        const cg::TriMesh m = foldedSheet(fold);
        for (const Edge& e : edgesFromOpenMesh(m))
            if (e.v0 == 1 && e.v1 == 4) {
                const double a = signedDihedralAngle(m, e);
                EXPECT_TRUE(fold > 0 ? a < 0 : a > 0)
                    << "a fold of " << fold << " degrees: " << a << " radians, "
                    << (fold > 0 ? "concave (negative)" : "convex (positive)") << " (§34.5.1)";
            }
    }
}

// Guards against dividing by a zero length: a stroke of one point, of one point repeated, and
// a zero-length stroke's width.
TEST(Extremes, Task5_DegenerateStrokes) {
    EXPECT_TRUE(strokeOutline({{1, 2}}, 1.0, 0.3).empty()) << "one point: no outline";
    EXPECT_TRUE(strokeOutline({{1, 2}, {1, 2}, {1, 2}}, 1.0, 0.3).empty())
        << "one point repeated: no outline (and no NaN from normalizing a zero segment)";
    const std::vector<glm::vec2> o = strokeOutline({{0, 0}, {0, 0}, {4, 0}, {4, 0}}, 1.0, 0.0);
    ASSERT_EQ(o.size(), 4u) << "repeated points are dropped before the outline is made";
    for (const glm::vec2& p : o)
        EXPECT_TRUE(std::isfinite(p.x) && std::isfinite(p.y)) << "no NaN in the outline";
    EXPECT_NEAR(std::abs(polygonArea(o)), 4.0, 1e-6);
    EXPECT_EQ(strokeWidth(0, 0, 1, 0.3), 0.0) << "a stroke of length 0 has no width to taper";
    EXPECT_EQ(strokeWidth(0.5, 1, 1, 0.5), 1.0)
        << "taper 0.5: the full width is reached at the middle only; 0 there means the taper is "
           "inverted (§34.3)";
}

// Guards against a chain that runs past a junction, or stops in the middle of a path: a
// vertex where four edges meet (an X) gives four chains; and against an empty set.
TEST(Extremes, Task5_ChainsAtAJunctionOfFour) {
    // The centre (5) has the highest index, so chains reach it from the arms' ends first.
    const Edges x = {{1, 5, 0, -1}, {2, 5, 0, -1}, {3, 5, 0, -1}, {4, 5, 0, -1}};
    EXPECT_EQ(chainEdges(x).size(), 4u)
        << "an X: four chains, one per arm; a chain that runs on through the junction (a vertex "
           "of three or more edges) joins two arms into one (§34.3)";
    EXPECT_TRUE(chainEdges({}).empty()) << "no edges: no chains";
}
