// Lab 37-bvh: the edges of the domain (handouts/37-bvh.md, "Extremes"): rays along box faces
// and edges, direction components of 0, triangles of zero area, 10^5 triangles in one point,
// one huge triangle among tiny ones, an empty scene. Each test names the failure it guards
// against.
#include "support.h"

using namespace bvhtest;

namespace {

// Every structure but the list, each against the brute force.
void expectAllAgree(const Triangles& t, const std::vector<Ray>& rays, const std::string& what,
                    std::initializer_list<Structure> which = {Structure::Grid, Structure::Bvh,
                                                              Structure::KdTree}) {
    for (Structure s : which) {
        const auto q = makeQuery(s, t);
        const Agreement a = agreeWithBruteForce(*q, t, rays);
        EXPECT_EQ(a.closestWrong + a.anyWrong, 0)
            << structureName(s) << ", " << what << ": " << a.closestWrong << " closest and "
            << a.anyWrong << " any-hit answers wrong of " << rays.size()
            << "; the first: " << a.first;
    }
}

// Rays straight down onto the flat grid's corners and edge midpoints (whole and half numbers):
// each lies in the planes of box faces and cell walls, its x and y directions 0.
std::vector<Ray> raysDownTheGrid(int n) {
    std::vector<Ray> rays;
    for (int j = 0; j <= 2 * n; ++j)
        for (int i = 0; i <= 2 * n; ++i)
            rays.push_back(rayFrom({0.5f * float(i), 0.5f * float(j), 3}, {0, 0, -1}));
    return rays;
}

// The cases every structure meets, each run for one structure so that it counts for that
// structure's task (the grid 37.5, the BVH 37.7, the kd-tree 37.8) and waits on no later one.

// A wall of squares at z = 0 on whole numbers, rays straight down its corners and edges, in the
// planes of every box face and cell wall there (the slab test of Task 37.2, inside a structure).
void raysAlongFaces(Structure s) {
    expectAllAgree(flatGrid(6), raysDownTheGrid(6),
                   "rays down the corners and edges of a flat grid (in face planes)", {s});
}

// One triangle larger than the scene among small ones: its box is the root's, and the structure
// must still separate the rest.
void oneHugeAmongTiny(Structure s) {
    Triangles t = randomTriangles(2000, 0.01f, 32);
    t.push_back({{-50, -50, 0.1f}, {50, -50, 0.1f}, {0, 60, 0.1f}});
    expectAllAgree(t, raysAt(randomTriangles(50, 0.5f, 33), 400, 34),
                   "2000 tiny triangles and one huge one", {s});
}

// Zero-area triangles scattered among real ones: no NaN, no hit on them, the rest unchanged.
void zeroAreaInTheScene(Structure s) {
    Triangles t = randomTriangles(300, 0.1f, 35);
    for (int k = 0; k < 300; k += 3) {
        const glm::vec3 p = t[std::size_t(k)].p0;
        t[std::size_t(k)] = k % 2 ? Triangle{p, p, p} : Triangle{p, p + 0.1f, p + 0.2f};
    }
    expectAllAgree(t, raysAt(t, 300, 36), "a soup with 100 triangles of zero area", {s});
}

// Rays with every combination of zero direction components over a soup, from inside and out:
// an inverse of infinity in every traversal step (no NaN from 0 * infinity).
void axisParallelRays(Structure s) {
    const Triangles t = randomTriangles(400, 0.15f, 37);
    std::vector<Ray> rays;
    const std::vector<Ray> base = raysAt(t, 210, 38);
    for (std::size_t k = 0; k < base.size(); ++k) {
        glm::vec3 d = base[k].direction;
        const int pattern = int(k % 6);
        if (pattern < 3)
            d[pattern] = 0; // one component 0
        else
            d[(pattern + 1) % 3] = d[(pattern + 2) % 3] = 0; // two components 0
        if (d == glm::vec3(0.0f)) continue;
        rays.push_back(rayFrom(base[k].origin, d));
    }
    expectAllAgree(t, rays, "rays with one or two direction components 0", {s});
}

} // namespace

// ---- Task 37.1 ---------------------------------------------------------------------------------

// Guards against a test with an epsilon, or one that drops edge hits: rays through the shared
// edges and corners of a mesh must hit one of the triangles there (watertight, §15.4.3).
TEST(Extremes, Task1_WatertightOnSharedEdges) {
    const Triangles grid = flatGrid(8);
    int holes = 0;
    std::string first;
    for (int j = 1; j < 16; ++j)
        for (int i = 1; i < 16; ++i) {
            // Slanted rays aimed at the corners, edge midpoints and diagonals' midpoints.
            const glm::vec3 target(0.5f * float(i), 0.5f * float(j), 0);
            const glm::vec3 d = glm::normalize(glm::vec3(0.3f, -0.2f, -1));
            const Ray r = rayFrom(target - 2.0f * d, d);
            if (!bruteForce(grid, r) && ++holes == 1) first = describe(r);
        }
    EXPECT_EQ(holes, 0) << holes << " of 225 rays aimed at shared edges and corners of a closed "
                        << "grid of triangles went through it, the first " << first
                        << ": the test is not watertight (no epsilon; U, V or W = 0 is inside; "
                           "recompute in double when one is 0, §15.4.3)";
}

// Guards against NaN from 0 / 0 in a triangle of zero area (collinear corners, or one point).
TEST(Extremes, Task1_ZeroAreaTrianglesAreNeverHit) {
    Hit h;
    const Triangle line = {{0, 0, 1}, {1, 1, 1}, {2, 2, 1}},
                   point = {{1, 1, 1}, {1, 1, 1}, {1, 1, 1}};
    for (const Ray& r : {rayFrom({1, 1, 0}, {0, 0, 1}), rayFrom({0.5f, 0.5f, 0}, {0, 0, 1}),
                         rayFrom({-1, -1, 1}, {1, 1, 0})}) {
        EXPECT_FALSE(intersectTriangle(prepareRay(r), line, kInfinity, h))
            << describe(r)
            << " hits a triangle of collinear corners: det = U + V + W = 0 is a "
               "miss";
        EXPECT_FALSE(intersectTriangle(prepareRay(r), point, kInfinity, h))
            << describe(r) << " hits a triangle that is a single point";
    }
}

// ---- Task 37.2 ---------------------------------------------------------------------------------

// Guards against 0 * infinity = NaN: a ray with direction x = 0 that starts in the plane of the
// box's face x = 0 lies on that face, and must meet the box.
TEST(Extremes, Task2_RayAlongABoxFace) {
    const Box box{{0, 0, 0}, {1, 1, 1}};
    float t = -1;
    EXPECT_TRUE(boxEntry(prepareRay(rayFrom({0.5f, -1, 0}, {0.25f, 1, 0})), box, kInfinity, t))
        << "a ray along the face z = 0 (its z direction 0, its origin's z on the face) missed "
           "the box: (lo.z - o.z) / d.z is 0 * infinity = NaN, and a NaN must leave the interval "
           "as it was (std::max(tNear, t0) returns the NaN; write t0 = tNear > t0 ? tNear : t0)";
    EXPECT_TRUE(boxEntry(prepareRay(rayFrom({0, 0.5f, -1}, {0, 0, 1})), box, kInfinity, t))
        << "a ray along the face x = 0 (its x direction 0, its origin's x on the face) missed "
           "the box: (lo.x - o.x) / d.x is 0 * infinity = NaN, and a NaN must leave the interval "
           "as it was (write t0 = tNear > t0 ? tNear : t0)";
    EXPECT_EQ(t, 1.0f) << "it enters through the face z = 0 at t = 1";
    EXPECT_TRUE(boxEntry(prepareRay(rayFrom({0.5f, 1, 2}, {0, 0, -1})), box, kInfinity, t))
        << "a ray along the face y = 1 (its y direction 0, its origin on the face) missed the box: "
           "0 * infinity = NaN";
}

TEST(Extremes, Task2_RayAlongABoxEdge) {
    const Box box{{0, 0, 0}, {1, 1, 1}};
    float t = -1;
    EXPECT_TRUE(boxEntry(prepareRay(rayFrom({0, 0, -1}, {0, 0, 1})), box, kInfinity, t))
        << "a ray along the box's edge x = y = 0 missed it: two slabs give 0 * infinity = NaN";
    EXPECT_TRUE(boxEntry(prepareRay(rayFrom({1, -1, 1}, {0, 1, 0})), box, kInfinity, t))
        << "a ray along the edge x = z = 1 missed the box: 0 * infinity = NaN";
}

// Guards against a NaN or infinity entry: a direction component of 0 outside the slab misses,
// inside it enters where the other slabs say.
TEST(Extremes, Task2_ZeroDirectionComponents) {
    const Box box{{0, 0, 0}, {1, 1, 1}};
    float t = -1;
    EXPECT_FALSE(boxEntry(prepareRay(rayFrom({2, 0.5f, -1}, {0, 0, 1})), box, kInfinity, t))
        << "a ray parallel to the x slab and outside it (x = 2) met the box";
    ASSERT_TRUE(boxEntry(prepareRay(rayFrom({0.5f, 0.5f, -1}, {0, 0, 1})), box, kInfinity, t));
    EXPECT_EQ(t, 1.0f) << "along z from z = -1: entry at t = 1, finite";
    ASSERT_TRUE(boxEntry(prepareRay(rayFrom({0.5f, -0.0f, -1}, {-0.0f, 0, 1})), box, kInfinity, t))
        << "a direction of -0 is 0: the reciprocal is -infinity and the slab test must not mind";
}

// ---- Task 37.3 ---------------------------------------------------------------------------------

TEST(Extremes, Task3_EmptyScene) {
    TraceStats s;
    EXPECT_FALSE(traceList({}, rayFrom({0, 0, 0}, {0, 0, 1}), Query::Closest, s));
}

// ---- Task 37.5 ---------------------------------------------------------------------------------

// Guards against cells of size 0 (division by zero) and the resolution's k-th root: every
// triangle at one point.
TEST(Extremes, Task5_GridOfTrianglesInOnePoint) {
    Triangles t(20000, Triangle{{0.5f, 0.5f, 0.5f}, {0.5f, 0.5f, 0.5f}, {0.5f, 0.5f, 0.5f}});
    t.push_back({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
    const Grid g = buildGrid(t);
    EXPECT_LE(long(g.resolution.x) * g.resolution.y * g.resolution.z, 200000);
    expectAllAgree(t, raysAt(t, 20, 31), "20,001 triangles, 20,000 of them at one point",
                   {Structure::Grid});
}

TEST(Extremes, Task5_EmptyGrid) {
    TraceStats s;
    EXPECT_FALSE(traceGrid(buildGrid({}), rayFrom({0, 0, 0}, {0, 0, 1}), Query::Closest, s));
}

// Guards against: the grid losing hits on rays in face planes, under one huge triangle, among
// zero-area ones, or along the axes (the cases of the helpers above).
TEST(Extremes, Task5_RaysAlongFaces) { raysAlongFaces(Structure::Grid); }
TEST(Extremes, Task5_OneHugeTriangleAmongTinyOnes) { oneHugeAmongTiny(Structure::Grid); }
TEST(Extremes, Task5_ZeroAreaTrianglesInTheScene) { zeroAreaInTheScene(Structure::Grid); }
TEST(Extremes, Task5_AxisParallelRays) { axisParallelRays(Structure::Grid); }

// ---- Task 37.6 ---------------------------------------------------------------------------------

// Guards against binning by a centroid extent of 0 (0 / 0) and an endless split: 10^5 triangles
// in one point must build, no deeper than kMaxBvhDepth, with every triangle in a leaf. (The ray
// through that point is Task 37.7's check.)
TEST(Extremes, Task6_HundredThousandTrianglesInOnePoint) {
    const Triangles t(100000, Triangle{{1, 2, 3}, {1, 2, 3}, {1, 2, 3}});
    const Bvh bvh = buildBvh(t);
    ASSERT_FALSE(bvh.nodes.empty());
    ASSERT_EQ(bvh.ids.size(), t.size()) << "every triangle must be in the tree";
    long inLeaves = 0;
    for (const BvhNode& n : bvh.nodes)
        inLeaves += n.count;
    EXPECT_EQ(inLeaves, long(t.size())) << "the leaves must hold every triangle exactly once";
}

// Guards against a build that reads the first triangle of an empty scene: no triangles, no
// nodes.
TEST(Extremes, Task6_EmptyBvh) {
    EXPECT_TRUE(buildBvh({}).nodes.empty()) << "no triangles: no root either (accel.h)";
}

// ---- Task 37.7 ---------------------------------------------------------------------------------

// Guards against a traversal that trips on a tree of one point: the ray through it enters every
// box, tests each of the 10^5 triangles once, and hits none (they have no area).
TEST(Extremes, Task7_HundredThousandTrianglesInOnePoint) {
    const Triangles t(100000, Triangle{{1, 2, 3}, {1, 2, 3}, {1, 2, 3}});
    const Bvh bvh = buildBvh(t);
    TraceStats s;
    EXPECT_FALSE(traceBvh(bvh, rayFrom({1, 2, 0}, {0, 0, 1}), Query::Closest, s))
        << "triangles of zero area are never hit";
    EXPECT_EQ(s.trianglesTested, 100000) << "the ray through the point tests every triangle once";
}

// Guards against a traversal that reads the root of an empty tree.
TEST(Extremes, Task7_EmptyBvh) {
    TraceStats s;
    EXPECT_FALSE(traceBvh(buildBvh({}), rayFrom({0, 0, 0}, {0, 0, 1}), Query::Closest, s));
}

// Guards against: the BVH losing hits on rays in face planes, under one huge triangle, among
// zero-area ones, or along the axes (the cases of the helpers above).
TEST(Extremes, Task7_RaysAlongFaces) { raysAlongFaces(Structure::Bvh); }
TEST(Extremes, Task7_OneHugeTriangleAmongTinyOnes) { oneHugeAmongTiny(Structure::Bvh); }
TEST(Extremes, Task7_ZeroAreaTrianglesInTheScene) { zeroAreaInTheScene(Structure::Bvh); }
TEST(Extremes, Task7_AxisParallelRays) { axisParallelRays(Structure::Bvh); }

// ---- Task 37.8 ---------------------------------------------------------------------------------

// Guards against a kd-tree that splits forever (or duplicates without end) when no plane
// separates anything: 10^5 triangles in one point.
TEST(Extremes, Task8_HundredThousandTrianglesInOnePoint) {
    const Triangles t(100000, Triangle{{1, 2, 3}, {1, 2, 3}, {1, 2, 3}});
    const KdTree tree = buildKdTree(t);
    EXPECT_LE(tree.leafTriangles.size(), 2 * t.size())
        << "a kd-tree of 10^5 triangles in one point holds " << tree.leafTriangles.size()
        << " references: stop splitting when the plane separates nothing (every triangle on both "
           "sides)";
    TraceStats s;
    EXPECT_FALSE(traceKdTree(tree, rayFrom({1, 2, 0}, {0, 0, 1}), Query::Closest, s));
}

TEST(Extremes, Task8_EmptyKdTree) {
    TraceStats s;
    EXPECT_FALSE(traceKdTree(buildKdTree({}), rayFrom({0, 0, 0}, {0, 0, 1}), Query::Closest, s));
}

// Guards against: the kd-tree losing hits on rays in face planes, under one huge triangle, among
// zero-area ones, or along the axes (the cases of the helpers above).
TEST(Extremes, Task8_RaysAlongFaces) { raysAlongFaces(Structure::KdTree); }
TEST(Extremes, Task8_OneHugeTriangleAmongTinyOnes) { oneHugeAmongTiny(Structure::KdTree); }
TEST(Extremes, Task8_ZeroAreaTrianglesInTheScene) { zeroAreaInTheScene(Structure::KdTree); }
TEST(Extremes, Task8_AxisParallelRays) { axisParallelRays(Structure::KdTree); }

// ---- Bad input to the driver -------------------------------------------------------------------

// The driver refuses a rays file line by line (tests/37-bvh/bad/ has one file per mistake); here
// the one check that needs the tasks: a ray with tMin = tMax asks about an empty interval.
TEST(BadInput, Task3_EmptyIntervalIsNoHit) {
    const Triangles t = stack(3);
    TraceStats s;
    EXPECT_FALSE(traceList(t, rayFrom({0, 0, 0}, {0, 0, 1}, 1.0f, 1.0f), Query::Closest, s))
        << "tMin = tMax = 1 leaves no t with tMin < t < tMax, even for the square at z = 1";
}
