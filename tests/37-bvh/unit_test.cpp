// Lab 37-bvh: unit tests, task by task. Every structure is held to the brute force over your
// own intersectTriangle, hit for hit; intersectTriangle and the BVH are held to Embree 3.
#include "support.h"

using namespace bvhtest;

namespace {

const Triangle kUnit = {{0, 0, 2}, {1, 0, 2}, {0, 1, 2}};

} // namespace

// ---- Task 37.1 ---------------------------------------------------------------------------------

// The ray (0.2, 0.3, -1) + t (0, 0, 1) meets z = 2 at t = 3, at the point 0.2 p1 + 0.3 p2 + 0.5 p0.
TEST(Unit, Task1_HitsAKnownTriangle) {
    Hit h;
    ASSERT_TRUE(
        intersectTriangle(prepareRay(rayFrom({0.2f, 0.3f, -1}, {0, 0, 1})), kUnit, kInfinity, h))
        << "a ray straight through the middle of a triangle missed it (§15.4.3)";
    EXPECT_NEAR(h.t, 3.0f, 1e-6f) << "t is the distance along the direction (§15.4.3)";
    EXPECT_NEAR(h.b1, 0.2f, 1e-6f) << "b1 is p1's barycentric weight: V / (U + V + W)";
    EXPECT_NEAR(h.b2, 0.3f, 1e-6f) << "b2 is p2's barycentric weight: W / (U + V + W)";
}

TEST(Unit, Task1_BothSidesAndTheOpenInterval) {
    Hit h;
    EXPECT_TRUE(
        intersectTriangle(prepareRay(rayFrom({0.2f, 0.3f, 5}, {0, 0, -2})), kUnit, kInfinity, h))
        << "the triangle seen from above (z = 5, looking down) was missed: a triangle seen from "
           "behind must be hit too, where U, V and W are all negative (§15.4.3)";
    EXPECT_NEAR(h.t, 1.5f, 1e-6f) << "t along a direction of length 2";
    EXPECT_TRUE(
        intersectTriangle(prepareRay(rayFrom({0.2f, 0.3f, -1}, {0, 0, 1})), kUnit, kInfinity, h))
        << "the triangle seen from below (z = -1, looking up) was missed: a triangle seen from "
           "behind must be hit too, where U, V and W are all negative (§15.4.3)";
    EXPECT_FALSE(
        intersectTriangle(prepareRay(rayFrom({0.2f, 0.3f, -1}, {0, 0, 1})), kUnit, 2.5f, h))
        << "a hit at t = 3 with tMax = 2.5 must not count";
    EXPECT_FALSE(intersectTriangle(prepareRay(rayFrom({0.2f, 0.3f, -1}, {0, 0, 1}, 3.5f)), kUnit,
                                   kInfinity, h))
        << "a hit at t = 3 with tMin = 3.5 must not count";
    EXPECT_FALSE(
        intersectTriangle(prepareRay(rayFrom({0.2f, 0.3f, 3}, {0, 0, 1})), kUnit, kInfinity, h))
        << "a triangle behind the origin (t < 0) must not count";
    EXPECT_FALSE(
        intersectTriangle(prepareRay(rayFrom({0.8f, 0.8f, -1}, {0, 0, 1})), kUnit, kInfinity, h))
        << "the point (0.8, 0.8) is outside the triangle's long edge";
}

// Embree's robust intersector against yours on random rays at a soup of random triangles: the
// same triangle at the same t (to 1e-5 relative) for all but rays that graze an edge.
TEST(Unit, Task1_MatchesEmbree) {
    const Triangles soup = randomTriangles(300, 0.2f, 1);
    const Embree embree(soup);
    const std::vector<Ray> rays = raysAt(soup, 3000, 2);
    int differ = 0;
    std::string first;
    for (const Ray& r : rays) {
        const std::optional<Hit> mine = bruteForce(soup, r), theirs = embree.closest(r);
        const bool same = mine.has_value() == theirs.has_value() &&
                          (!mine || (mine->triangle == theirs->triangle &&
                                     std::abs(mine->t - theirs->t) <= 1e-5f * theirs->t &&
                                     std::abs(mine->b1 - theirs->b1) <= 1e-4f &&
                                     std::abs(mine->b2 - theirs->b2) <= 1e-4f));
        if (!same && ++differ == 1)
            first = describe(r) + ": yours " +
                    (mine ? "triangle " + std::to_string(mine->triangle) +
                                " at t = " + std::to_string(mine->t)
                          : std::string("no hit")) +
                    ", Embree's " +
                    (theirs ? "triangle " + std::to_string(theirs->triangle) +
                                  " at t = " + std::to_string(theirs->t)
                            : std::string("no hit"));
    }
    EXPECT_LE(differ, 3) << differ << " of " << rays.size()
                         << " rays differ from Embree's rtcIntersect1 (3 allowed, for rays that "
                            "graze an edge); the first: "
                         << first
                         << ". Check the shear (kz the largest |d|, kx ky swapped when d[kz] < 0), "
                            "the signs of U, V, W and t = T / det (§15.4.3)";
}

// ---- Task 37.2 ---------------------------------------------------------------------------------

TEST(Unit, Task2_SlabEntry) {
    const Box box{{0, 0, 0}, {1, 1, 1}};
    float t = -1;
    ASSERT_TRUE(boxEntry(prepareRay(rayFrom({-1, 0.5f, 0.5f}, {1, 0, 0})), box, kInfinity, t))
        << "a ray straight at a face must enter the box";
    EXPECT_NEAR(t, 1.0f, 1e-6f) << "it enters at the face x = 0, t = 1";
    ASSERT_TRUE(boxEntry(prepareRay(rayFrom({0.5f, 0.5f, 0.5f}, {0.3f, -1, 0.2f}, 0.25f)), box,
                         kInfinity, t))
        << "a ray that starts inside meets the box";
    EXPECT_EQ(t, 0.25f) << "a ray that starts inside enters at its own tMin";
    EXPECT_FALSE(boxEntry(prepareRay(rayFrom({-1, 0.5f, 0.5f}, {1, 0, 0})), box, 0.5f, t))
        << "with tMax = 0.5 the ray stops before the face at t = 1";
    EXPECT_FALSE(boxEntry(prepareRay(rayFrom({-1, 0.5f, 0.5f}, {-1, 0, 0})), box, kInfinity, t))
        << "a box behind the ray must not be met";
    EXPECT_FALSE(boxEntry(prepareRay(rayFrom({-1, 2.5f, 0.5f}, {1, 1, 0})), box, kInfinity, t))
        << "the ray passes the box's corner (it reaches y = 1 before x = 0): the slabs' "
           "intervals do not overlap";
}

// ---- Task 37.3 ---------------------------------------------------------------------------------

TEST(Unit, Task3_ListClosestIsTheNearest) {
    const Triangles t = stack(20);
    TraceStats s;
    const std::optional<Hit> h =
        traceList(t, rayFrom({0.1f, 0.2f, 0}, {0, 0, 1}), Query::Closest, s);
    ASSERT_TRUE(h) << "twenty squares in front of the ray, and no hit";
    EXPECT_EQ(h->t, 1.0f) << "the closest hit is the square at z = 1: keep the least t, and test "
                             "each later triangle only up to it (§37.2.1)";
    EXPECT_EQ(s.trianglesTested, 40) << "the list tests every triangle once (§37.5)";
}

TEST(Unit, Task3_AnyHitRespectsTMax) {
    const Triangles t = stack(5); // squares at z = 1 ... 5
    TraceStats s;
    EXPECT_FALSE(traceList(t, rayFrom({0.1f, 0.2f, 0}, {0, 0, 1}, 0, 0.5f), Query::Any, s))
        << "any hit with tMax = 0.5 before squares at z >= 1 said yes: the any-hit query ignores "
           "tMax (a shadow ray stops at its light, §37.2.1)";
    EXPECT_TRUE(traceList(t, rayFrom({0.1f, 0.2f, 0}, {0, 0, 1}, 0, 1.5f), Query::Any, s))
        << "any hit with tMax = 1.5 past the square at z = 1 said no";
}

TEST(Unit, Task3_ListMatchesBruteForce) {
    const Triangles soup = randomTriangles(200, 0.2f, 3);
    const auto q = makeQuery(Structure::List, soup);
    const Agreement a = agreeWithBruteForce(*q, soup, raysAt(soup, 300, 4));
    EXPECT_EQ(a.closestWrong + a.anyWrong, 0) << a.first;
}

// ---- Task 37.4 ---------------------------------------------------------------------------------

TEST(Unit, Task4_GridResolution) {
    // 1000 triangles in a unit cube at 2 cells a triangle: cubes of side (1 / 2000)^(1/3), about
    // 12.6 cells along each side: 13 once rounded up.
    const glm::ivec3 cube = gridResolution(Box{{0, 0, 0}, {1, 1, 1}}, 1000, 2.0f);
    EXPECT_TRUE(cube.x == cube.y && cube.y == cube.z && cube.x >= 12 && cube.x <= 14)
        << "a unit cube with 1000 triangles at 2 cells a triangle needs about 12.6 cells a side, "
           "found "
        << cube.x << " x " << cube.y << " x " << cube.z
        << ": the cell side is the cube root of volume / (density n) (§37.7.3)";
    // A 4 x 1 x 1 box: cubic cells, four times as many along x.
    const glm::ivec3 slab = gridResolution(Box{{0, 0, 0}, {4, 1, 1}}, 1000, 2.0f);
    const long cells = long(slab.x) * slab.y * slab.z;
    EXPECT_TRUE(cells >= 2000 && cells <= 3500 && std::abs(slab.x - 4 * slab.y) <= 4)
        << "a 4 x 1 x 1 box with 1000 triangles: about 2000 cubic cells, four times as many "
           "along x, found "
        << slab.x << " x " << slab.y << " x " << slab.z
        << ": the side is the cube root of volume / (density n) (§37.7.3)";
}

TEST(Unit, Task4_GridResolutionOfFlatScenes) {
    const glm::ivec3 flat = gridResolution(Box{{0, 0, 0}, {1, 1, 0}}, 800, 2.0f);
    EXPECT_EQ(flat.z, 1) << "a box of no depth gets one cell along z";
    EXPECT_TRUE(flat.x == flat.y && flat.x >= 40 && flat.x <= 41)
        << "a flat unit square with 800 triangles at 2 cells a triangle: 1600 square cells, 40 "
           "a side, found "
        << flat.x << " x " << flat.y << ": over the axes that have an extent, a square root";
    const glm::ivec3 point = gridResolution(Box{{1, 1, 1}, {1, 1, 1}}, 1000, 2.0f);
    EXPECT_EQ(point, glm::ivec3(1)) << "a box of no extent at all is one cell";
}

TEST(Unit, Task4_GridListsEveryOverlap) {
    const Triangles soup = randomTriangles(100, 0.3f, 5);
    const Grid g = buildGrid(soup);
    ASSERT_EQ(g.cellStart.size(), std::size_t(g.resolution.x) * g.resolution.y * g.resolution.z + 1)
        << "cellStart has one entry per cell and one more (§37.7.1)";
    ASSERT_EQ(std::size_t(g.cellStart.back()), g.cellTriangles.size());
    // Each corner of each triangle lies in a cell that must list it.
    for (std::size_t i = 0; i < soup.size(); ++i)
        for (const glm::vec3& p : {soup[i].p0, soup[i].p1, soup[i].p2}) {
            glm::ivec3 c;
            for (int a = 0; a < 3; ++a)
                c[a] = std::clamp(int((p[a] - g.bounds.lo[a]) / g.cellSize[a]), 0,
                                  g.resolution[a] - 1);
            const int cell = c.x + g.resolution.x * (c.y + g.resolution.y * c.z);
            const auto begin = g.cellTriangles.begin() + g.cellStart[std::size_t(cell)];
            const auto end = g.cellTriangles.begin() + g.cellStart[std::size_t(cell) + 1];
            ASSERT_NE(std::find(begin, end, int(i)), end)
                << "triangle " << i << " has a corner in cell (" << c.x << ", " << c.y << ", "
                << c.z << ") but that cell does not list it (§37.7.1)";
        }
}

// ---- Task 37.5 ---------------------------------------------------------------------------------

TEST(Unit, Task5_GridMatchesBruteForce) {
    const Triangles soup = randomTriangles(400, 0.15f, 6);
    const auto q = makeQuery(Structure::Grid, soup);
    const Agreement a = agreeWithBruteForce(*q, soup, raysAt(soup, 400, 7));
    EXPECT_EQ(a.closestWrong + a.anyWrong, 0)
        << a.first
        << " (a hit in a later cell than the ray's current one is not yet the closest: walk on "
           "until the next wall is beyond it, §37.7.2)";
}

TEST(Unit, Task5_GridWalksOnlyTheCellsTheRayCrosses) {
    const Triangles soup = randomTriangles(1000, 0.02f, 8);
    const Grid g = buildGrid(soup);
    TraceStats s;
    traceGrid(g, rayFrom({-2, 0.013f, 0.021f}, {1, 0, 0}, 0, kInfinity), Query::Closest, s);
    EXPECT_LE(s.nodesVisited, g.resolution.x)
        << "a ray along x crosses at most " << g.resolution.x << " cells, but " << s.nodesVisited
        << " were entered: step across one wall at a time (§37.7.2)";
}

// ---- Task 37.6 ---------------------------------------------------------------------------------

namespace {

// Checks the BVH's shape; returns the first problem.
std::string bvhProblem(const Bvh& bvh, std::size_t n, int maxLeaf) {
    if (bvh.nodes.empty()) return "no nodes";
    if (bvh.triangles.size() != n || bvh.ids.size() != n)
        return "triangles or ids do not hold each input triangle once";
    std::vector<int> seen(n, 0);
    for (int id : bvh.ids)
        if (id < 0 || std::size_t(id) >= n || seen[std::size_t(id)]++)
            return "ids is not a permutation of the input's indices";
    std::vector<int> referenced(n, 0);
    struct Item {
        int node, depth;
    };
    std::vector<Item> work = {{0, 0}};
    std::size_t visited = 0;
    while (!work.empty()) {
        const Item it = work.back();
        work.pop_back();
        ++visited;
        if (it.depth >= kMaxBvhDepth) return "deeper than kMaxBvhDepth";
        const BvhNode& node = bvh.nodes[std::size_t(it.node)];
        const Box box{node.lo, node.hi};
        if (node.count > 0) {
            if (node.count > maxLeaf && it.depth < kMaxBvhDepth - 1) {
                bool sameCentroid = true;
                for (int k = 1; k < node.count; ++k)
                    sameCentroid &= centroidOf(bvh.triangles[std::size_t(node.offset + k)]) ==
                                    centroidOf(bvh.triangles[std::size_t(node.offset)]);
                if (!sameCentroid)
                    return "a leaf of " + std::to_string(node.count) +
                           " triangles, more than maxLeafSize " + std::to_string(maxLeaf);
            }
            for (int j = 0; j < node.count; ++j) {
                const int k = node.offset + j;
                if (k < 0 || std::size_t(k) >= n) return "a leaf reaches past the triangles";
                ++referenced[std::size_t(k)];
                const Box t = boxOf(bvh.triangles[std::size_t(k)]);
                if (glm::any(glm::lessThan(t.lo, box.lo)) ||
                    glm::any(glm::greaterThan(t.hi, box.hi)))
                    return "a leaf's box does not hold its triangles";
            }
        } else {
            if (node.offset <= it.node || std::size_t(node.offset) + 1 >= bvh.nodes.size())
                return "an inner node's children are not after it in nodes";
            for (int c : {node.offset, node.offset + 1}) {
                const BvhNode& ch = bvh.nodes[std::size_t(c)];
                if (glm::any(glm::lessThan(ch.lo, box.lo)) ||
                    glm::any(glm::greaterThan(ch.hi, box.hi)))
                    return "a child's box is not inside its parent's";
                work.push_back({c, it.depth + 1});
            }
        }
    }
    for (std::size_t i = 0; i < n; ++i)
        if (referenced[i] != 1) return "a triangle is in no leaf, or in two";
    if (visited != bvh.nodes.size()) return "nodes that no path from the root reaches";
    return "";
}

} // namespace

TEST(Unit, Task6_BvhIsWellFormed) {
    const Triangles soup = randomTriangles(500, 0.1f, 9);
    for (int leaf : {1, 4}) {
        const Bvh bvh = buildBvh(soup, BuildOptions{16, leaf});
        const std::string p = bvhProblem(bvh, soup.size(), leaf);
        EXPECT_EQ(p, "") << "maxLeafSize " << leaf << ": " << p << " (§37.6.3)";
    }
}

// Small scenes whose best hierarchy is known by trying every one: the binned SAH, greedy from
// the top, must come within 25% of it (the solution's largest ratio over these 40 scenes is in
// the handout). A SAH that forgets to divide by the parent's area compares areas with counts
// and makes the wrong choice between leaf and split.
TEST(Unit, Task6_SahNearTheExhaustiveOptimum) {
    double worst = 1;
    for (int scene = 0; scene < 40; ++scene) {
        Triangles t = randomTriangles(4 + scene % 5, 0.15f + 0.1f * (scene % 3), 100 + scene);
        for (Triangle& x : t) // a scene a few units across
            x = {8.0f * x.p0, 8.0f * x.p1, 8.0f * x.p2};
        const Bvh bvh = buildBvh(t, BuildOptions{32, 16});
        ASSERT_EQ(bvhProblem(bvh, t.size(), 16), "");
        worst = std::max(worst, sahCost(bvh) / optimalSahCost(t));
    }
    EXPECT_LE(worst, 1.25) << "the SAH cost of your trees is up to " << worst
                           << " times the best possible: a split's cost is kT + (A_L N_L + A_R "
                              "N_R) kI / A, divided by the parent's area A so it compares with "
                              "the leaf's N kI (§37.6.3)";
}

// Units must not change the tree: every cost the SAH compares is a ratio of areas.
TEST(Unit, Task6_SahDoesNotDependOnUnits) {
    const Triangles soup = randomTriangles(200, 0.1f, 10);
    auto scaled = [&](float s) {
        Triangles t = soup;
        for (Triangle& x : t)
            x = {s * x.p0, s * x.p1, s * x.p2};
        return t;
    };
    const Bvh a = buildBvh(scaled(0.01f)), b = buildBvh(scaled(100.0f));
    EXPECT_EQ(a.nodes.size(), b.nodes.size())
        << "the same scene in centimetres and in metres gives trees of " << a.nodes.size()
        << " and " << b.nodes.size()
        << " nodes: divide the children's areas by the parent's area (§37.6.3)";
    EXPECT_EQ(a.ids, b.ids) << "the same scene at two scales is split differently";
}

TEST(Unit, Task6_BuildIsDeterministic) {
    const Triangles soup = randomTriangles(300, 0.1f, 11);
    const Bvh a = buildBvh(soup), b = buildBvh(soup);
    ASSERT_EQ(a.nodes.size(), b.nodes.size()) << "two builds of one scene differ";
    EXPECT_EQ(std::memcmp(a.nodes.data(), b.nodes.data(), a.nodes.size() * sizeof(BvhNode)), 0)
        << "two builds of one scene give different nodes: nothing in a build may depend on "
           "addresses, timing or unseeded randomness";
    EXPECT_EQ(a.ids, b.ids);
}

// ---- Task 37.7 ---------------------------------------------------------------------------------

TEST(Unit, Task7_BvhMatchesBruteForce) {
    const Triangles soup = randomTriangles(500, 0.15f, 12);
    for (int leaf : {1, 4}) {
        const auto q = makeQuery(Structure::Bvh, soup, BuildOptions{16, leaf});
        const Agreement a = agreeWithBruteForce(*q, soup, raysAt(soup, 500, 13));
        EXPECT_EQ(a.closestWrong + a.anyWrong, 0)
            << "maxLeafSize " << leaf << ": " << a.first
            << " (the closest hit may be in a node visited later: stopping at the first hit is "
               "the any-hit query, §37.2.1)";
    }
}

// 256 squares stacked along z, the ray along +z from below: the nearest square is hit in the
// first leaf reached when the nearer child is visited first, and every other node then starts
// beyond the hit.
TEST(Unit, Task7_VisitsNearerChildFirst) {
    const Triangles t = stack(256);
    const auto q = makeQuery(Structure::Bvh, t, BuildOptions{16, 1});
    const TraceStats s = traced(*q, rayFrom({0.1f, 0.2f, 0}, {0, 0, 1}));
    EXPECT_LE(s.nodesVisited, 40)
        << s.nodesVisited << " nodes visited to find the nearest of 256 stacked squares (a "
        << "path of about 10 nodes and a few beside it): visit the nearer child first, and skip "
           "a node that starts beyond the closest hit (§37.6.3)";
    EXPECT_LE(s.trianglesTested, 12) << s.trianglesTested << " triangles tested";
}

TEST(Unit, Task7_BvhMatchesEmbreeOnTheSphere) {
    const Triangles sphere = bumpySphere(4000);
    const Embree embree(sphere);
    const auto q = makeQuery(Structure::Bvh, sphere);
    const std::vector<Ray> rays = raysAt(sphere, 2000, 14);
    int differ = 0, anyDiffer = 0;
    for (const Ray& r : rays) {
        TraceStats s;
        const std::optional<Hit> mine = q->closestHit(r, s), theirs = embree.closest(r);
        differ += mine.has_value() != theirs.has_value() ||
                  (mine && std::abs(mine->t - theirs->t) > 1e-5f * theirs->t);
        anyDiffer += q->anyHit(r, s) != embree.any(r);
    }
    EXPECT_LE(differ, 2) << differ << " of " << rays.size()
                         << " closest hits differ from Embree's rtcIntersect1 (2 allowed, "
                            "rays grazing an edge)";
    EXPECT_LE(anyDiffer, 2) << anyDiffer << " of " << rays.size()
                            << " any-hit answers differ from Embree's rtcOccluded1";
}

// ---- Task 37.8 ---------------------------------------------------------------------------------

TEST(Unit, Task8_KdTreeMatchesBruteForce) {
    const Triangles soup = randomTriangles(500, 0.15f, 15);
    const auto q = makeQuery(Structure::KdTree, soup);
    const Agreement a = agreeWithBruteForce(*q, soup, raysAt(soup, 500, 16));
    EXPECT_EQ(a.closestWrong + a.anyWrong, 0) << a.first;
}

// Long thin triangles across the whole scene straddle every split: each must be listed on both
// sides of every plane it crosses, or rays on one side go through it.
TEST(Unit, Task8_StraddlingTrianglesOnBothSides) {
    Triangles t = randomTriangles(200, 0.05f, 17);
    for (int k = 0; k < 20; ++k) {
        const float y = -0.9f + 0.09f * float(k);
        t.push_back({{-1, y, -1}, {1, y + 0.01f, 1}, {1, y + 0.03f, -1}});
    }
    const auto q = makeQuery(Structure::KdTree, t);
    const Agreement a = agreeWithBruteForce(*q, t, raysAt(t, 600, 18));
    EXPECT_EQ(a.closestWrong + a.anyWrong, 0)
        << a.first
        << ": a triangle that straddles a split plane belongs to both children (§37.6.2)";
}

TEST(Unit, Task8_KdLeavesCoverTheTriangles) {
    const Triangles soup = randomTriangles(300, 0.1f, 19);
    const KdTree tree = buildKdTree(soup, 4);
    std::vector<int> count(soup.size(), 0);
    for (int i : tree.leafTriangles) {
        ASSERT_TRUE(i >= 0 && std::size_t(i) < soup.size()) << "a leaf names triangle " << i;
        ++count[std::size_t(i)];
    }
    for (std::size_t i = 0; i < soup.size(); ++i)
        ASSERT_GT(count[i], 0) << "triangle " << i << " is in no leaf";
    EXPECT_GT(tree.nodes.size(), 1u) << "300 triangles and a tree of one node: split (§37.6.2)";
}
