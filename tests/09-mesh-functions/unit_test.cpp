// Lab 09-mesh-functions: Unit tests (worked values and independent checks) and Images (the
// pictures against the references made by the solution). The library references (Embree,
// OpenImageIO, meshoptimizer) are in reference_test.cpp; extremes and bad input in
// extremes_test.cpp. Test names carry the task id (Task4_ = Task 09.4).
#include "support.h"

#include "pictures.h"

using namespace meshfntest;

// ---------------------------------------------------------------- Task 09.1

// (1/4, 1/4) in the unit right triangle: the sub-triangle opposite a = (0, 0) has area 1/4 of
// the whole (1/2 of 1/2), those opposite b and c 1/8 each: (1/2, 1/4, 1/4). Listed clockwise,
// both areas change sign and the ratios stay.
TEST(Unit, Task1_WorkedWeights) {
    const glm::dvec2 a(0, 0), b(1, 0), c(0, 1), p(0.25, 0.25);
    const glm::dvec3 got = barycentricWeights(p, a, b, c);
    EXPECT_NEAR(got.x, 0.5, 1e-15) << "alpha: area(p, b, c) / area(a, b, c) (§9.2)";
    EXPECT_NEAR(got.y, 0.25, 1e-15) << "beta: area(p, c, a) / area(a, b, c) (§9.2)";
    EXPECT_NEAR(got.z, 0.25, 1e-15) << "gamma: area(p, a, b) / area(a, b, c) (§9.2)";
    const glm::dvec3 cw = barycentricWeights(p, a, c, b);
    EXPECT_NEAR(cw.x, 0.5, 1e-15) << "a clockwise triangle has the same weights (§9.2)";
    EXPECT_NEAR(cw.y, 0.25, 1e-15) << "a clockwise triangle: the weight of its second corner, c";
}

// Outside the triangle the weight of the vertex across the crossed edge is negative: p = (1, 1)
// is beyond edge bc, alpha = area(p, b, c) / area(a, b, c) = -1/2 / (1/2) = -1.
TEST(Unit, Task1_OutsidePointsHaveNegativeWeights) {
    const glm::dvec3 w = barycentricWeights({1, 1}, {0, 0}, {1, 0}, {0, 1});
    EXPECT_NEAR(w.x, -1.0, 1e-15)
        << (std::fabs(w.x - 1.0) < 1e-12
                ? "alpha is +1 for a point beyond edge bc: weights from unsigned areas; the "
                  "areas are signed, negative for a point on the far side of the edge (§9.2)"
                : "alpha = area(p, b, c) / area(a, b, c), signed (§9.2)");
    EXPECT_NEAR(w.y, 1.0, 1e-15) << "beta for (1, 1) (§9.2)";
    EXPECT_NEAR(w.z, 1.0, 1e-15) << "gamma for (1, 1) (§9.2)";
}

// The weights sum to 1 everywhere, inside and out (the three sub-areas add up to the whole).
TEST(Unit, Task1_WeightsSumToOne) {
    cg::Rng rng(911, 9);
    for (int k = 0; k < 1000; ++k) {
        const auto t = randomTriangle(rng, -3, 3);
        const glm::dvec2 p(-5 + 10 * rng.uniformDouble(), -5 + 10 * rng.uniformDouble());
        const glm::dvec3 w = barycentricWeights(p, t[0], t[1], t[2]);
        const double sum = w.x + w.y + w.z;
        ASSERT_NEAR(sum, 1.0, 1e-12)
            << "weights that do not sum to 1 (they sum to " << sum
            << "): not normalized: each sub-triangle's area must be divided by the whole "
               "triangle's (§9.2, §9.2.1)";
    }
}

// Linear precision: sum w_i v_i is p itself, inside and out.
TEST(Unit, Task1_ReproducesThePoint) {
    cg::Rng rng(912, 9);
    for (int k = 0; k < 1000; ++k) {
        const auto t = randomTriangle(rng, -3, 3);
        const glm::dvec2 p(-5 + 10 * rng.uniformDouble(), -5 + 10 * rng.uniformDouble());
        const glm::dvec3 w = barycentricWeights(p, t[0], t[1], t[2]);
        const glm::dvec2 q = w.x * t[0] + w.y * t[1] + w.z * t[2];
        ASSERT_NEAR(q.x, p.x, 1e-11) << "alpha a + beta b + gamma c must be p (§9.2.1)";
        ASSERT_NEAR(q.y, p.y, 1e-11) << "alpha a + beta b + gamma c must be p (§9.2.1)";
    }
}

// ---------------------------------------------------------------- Task 09.2

namespace {

// Two triangles sharing the diagonal of the square [0, 2] x [0, 1], plus one beside them.
PlanarMesh strip() {
    return {{{0, 0}, {2, 0}, {2, 1}, {0, 1}, {3, 0.5}}, {{0, 1, 2}, {0, 2, 3}, {1, 4, 2}}};
}

double plane(glm::dvec2 p) {
    return 2 * p.x - 3 * p.y + 1;
}

} // namespace

// The piecewise-linear extension reproduces a linear function exactly (§9.2): values from the
// plane 2x - 3y + 1 at the vertices give that plane everywhere on the mesh.
TEST(Unit, Task2_ReproducesALinearFunction) {
    const PlanarMesh m = strip();
    std::vector<glm::dvec3> values;
    for (glm::dvec2 q : m.positions)
        values.push_back(glm::dvec3(plane(q), -plane(q), 0.5));
    cg::Rng rng(921, 9);
    for (int k = 0; k < 500; ++k) {
        const glm::dvec2 p(2 * rng.uniformDouble(), rng.uniformDouble());
        const std::optional<glm::dvec3> v = extend(m, values, p);
        ASSERT_TRUE(v.has_value()) << "(" << p.x << ", " << p.y << ") is on the mesh (§9.2)";
        ASSERT_NEAR(v->x, plane(p), 1e-12)
            << "the weights times the corners' values: a linear function is reproduced (§9.2)";
        ASSERT_NEAR(v->y, -plane(p), 1e-12) << "each component of the value alike (§9.2)";
        ASSERT_NEAR(v->z, 0.5, 1e-12) << "a constant stays constant: the weights sum to 1";
    }
}

// Which triangle: the first whose weights are all >= 0; outside every triangle, none.
TEST(Unit, Task2_LocatesTheTriangle) {
    const PlanarMesh m = strip();
    EXPECT_EQ(locate(m, {1.5, 0.25}).triangle, 0) << "below the diagonal: triangle 0 (§9.2)";
    EXPECT_EQ(locate(m, {0.5, 0.75}).triangle, 1) << "above the diagonal: triangle 1 (§9.2)";
    EXPECT_EQ(locate(m, {2.5, 0.5}).triangle, 2) << "beside the square: triangle 2 (§9.2)";
    EXPECT_EQ(locate(m, {2.5, 0.9}).triangle, -1) << "off the mesh: -1";
    EXPECT_FALSE(extend(m, std::vector<glm::dvec3>(5, glm::dvec3(1)), {-1, 0}).has_value())
        << "off the mesh the extension has no value";
    const Location at = locate(m, {1.5, 0.25});
    EXPECT_NEAR(at.weights.x + at.weights.y + at.weights.z, 1.0, 1e-12) << "its weights";
}

// The extension is continuous across an edge (§9.3): just either side of the shared diagonal
// the values agree to the step's size, for any vertex values.
TEST(Unit, Task2_ContinuousAcrossEdges) {
    const PlanarMesh m = strip();
    const std::vector<glm::dvec3> values{glm::dvec3(3), glm::dvec3(-1), glm::dvec3(7),
                                         glm::dvec3(0.5), glm::dvec3(2)};
    for (double s : {0.1, 0.37, 0.8}) {
        const glm::dvec2 on(2 * s, s), across(0.5e-9, -1e-9); // across the diagonal y = x / 2
        const std::optional<glm::dvec3> below = extend(m, values, on + across);
        const std::optional<glm::dvec3> above = extend(m, values, on - across);
        ASSERT_TRUE(below && above);
        EXPECT_NEAR(below->x, above->x, 1e-7)
            << "both triangles give the shared edge the same values (§9.3)";
    }
}

// ---------------------------------------------------------------- Task 09.3

namespace {

// A plane of values over the image, g(x, y) per channel, which interpolation reproduces exactly.
glm::dvec3 linearValue(glm::dvec2 q) {
    return {0.01 * q.x + 0.02 * q.y, 1 - 0.015 * q.x, 0.3 + 0.005 * q.y - 0.002 * q.x};
}

} // namespace

// Every covered pixel must carry the plane through the corners' values at its centre: linear
// along the two edges the row crosses and then along the span reproduces it exactly.
TEST(Unit, Task3_MatchesTheLinearFunction) {
    cg::Rng rng(931, 9);
    for (int k = 0; k < 60; ++k) {
        const auto t = randomTriangle(rng, -4, 44);
        ValueImage image(40, 40);
        scanlineTriangle(image, t, {linearValue(t[0]), linearValue(t[1]), linearValue(t[2])});
        const double midY = std::max(std::min(t[0].y, t[1].y),
                                     std::min(std::max(t[0].y, t[1].y), t[2].y)); // the middle
        for (int y = 0; y < 40; ++y)
            for (int x = 0; x < 40; ++x) {
                const size_t i = size_t(y) * 40 + size_t(x);
                if (!image.covered[i]) continue;
                const glm::dvec3 want = linearValue({x + 0.5, y + 0.5});
                ASSERT_NEAR(image.values[i].x, want.x, 1e-9)
                    << "triangle " << k << ", pixel (" << x << ", " << y << ")"
                    << (y + 0.5 > midY ? ", below the middle vertex" : ", above the middle vertex")
                    << ": not the plane through the corners' values. Interpolate linearly along "
                       "the long edge and the short edge the row crosses to the crossings, then "
                       "along the span between them (§9.2.2)";
                ASSERT_NEAR(image.values[i].y, want.y, 1e-9) << "each channel alike (§9.2.2)";
                ASSERT_NEAR(image.values[i].z, want.z, 1e-9) << "each channel alike (§9.2.2)";
            }
    }
}

// The pixels written are those whose centres lie inside the triangle, judged here by signed
// areas (centres within 1e-9 of an edge are left out: either answer is right there).
TEST(Unit, Task3_CoversThePixelCentresInside) {
    cg::Rng rng(932, 9);
    for (int k = 0; k < 60; ++k) {
        const auto t = randomTriangle(rng, -4, 44);
        ValueImage image(40, 40);
        scanlineTriangle(image, t, {glm::dvec3(1), glm::dvec3(1), glm::dvec3(1)});
        const double whole = twiceArea(t[0], t[1], t[2]);
        for (int y = 0; y < 40; ++y)
            for (int x = 0; x < 40; ++x) {
                const glm::dvec2 c(x + 0.5, y + 0.5);
                const double w0 = twiceArea(c, t[1], t[2]) / whole,
                             w1 = twiceArea(c, t[2], t[0]) / whole,
                             w2 = twiceArea(c, t[0], t[1]) / whole;
                const double nearest = std::min({w0, w1, w2});
                if (std::fabs(nearest) < 1e-9) continue;
                ASSERT_EQ(bool(image.covered[size_t(y) * 40 + size_t(x)]), nearest > 0)
                    << "triangle " << k << ", pixel (" << x << ", " << y << ") is "
                    << (nearest > 0 ? "inside but not written" : "outside but written")
                    << ": each row's span runs from the long edge to the short edge the row "
                       "crosses, the upper one above the middle vertex and the lower one below "
                       "it (a span out to the wrong short edge, extended past the middle "
                       "vertex?); pixel centres at x + 1/2, rows at y + 1/2 (§9.2.2)";
            }
    }
}

// ---------------------------------------------------------------- Task 09.4

// The grid's layout as the header gives it: vertex (i, j) at (i / n, j / n), index j (n + 1)
// + i; cell k's two triangles 2k and 2k + 1, inside the cell, counter-clockwise, half its area
// each, and split along the named diagonal.
TEST(Unit, Task4_GridLayout) {
    const int n = 3;
    for (Diagonal d : {Diagonal::Rising, Diagonal::Falling}) {
        const PlanarMesh g = triangulateGrid(n, d, ridge);
        ASSERT_EQ(g.positions.size(), size_t((n + 1) * (n + 1))) << "(n + 1)^2 vertices";
        ASSERT_EQ(g.triangles.size(), size_t(2 * n * n)) << "two triangles per cell";
        for (int j = 0; j <= n; ++j)
            for (int i = 0; i <= n; ++i)
                ASSERT_EQ(g.positions[size_t(j * (n + 1) + i)],
                          glm::dvec2(double(i) / n, double(j) / n))
                    << "vertex (i, j) at (i / n, j / n), index j (n + 1) + i";
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i) {
                const int k = j * n + i;
                const int ll = j * (n + 1) + i, ur = ll + n + 2, lr = ll + 1, ul = ll + n + 1;
                for (int t : {2 * k, 2 * k + 1}) {
                    const glm::ivec3 v = g.triangles[size_t(t)];
                    const double a = twiceArea(g.positions[size_t(v[0])], g.positions[size_t(v[1])],
                                               g.positions[size_t(v[2])]);
                    ASSERT_NEAR(a, 1.0 / (n * n), 1e-12)
                        << diagonalName(d) << ", cell " << k << ", triangle " << t
                        << (a < 0 ? ": clockwise; triangles are counter-clockwise"
                                  : ": half the cell (twice its area is 1 / n^2)");
                    std::set<int> corners{v[0], v[1], v[2]};
                    const bool rising = corners.count(ll) && corners.count(ur);
                    const bool falling = corners.count(lr) && corners.count(ul);
                    ASSERT_TRUE(std::all_of(corners.begin(), corners.end(), [&](int c) {
                        return c == ll || c == lr || c == ur || c == ul;
                    })) << "cell k's triangles are 2k and 2k + 1, from its own corners";
                    ASSERT_TRUE(d == Diagonal::Rising ? rising : falling)
                        << "cell " << k << " is cut along the " << diagonalName(d)
                        << " diagonal: both triangles have its two ends as corners (§9.3.1)";
                }
            }
    }
}

// §9.3.1: one square, 1 at (0, 0) and (1, 1) and 0 at the other corners. Cut along the rising
// diagonal (whose ends are the two 1s) the centre is 1, a ridge; along the falling one it is 0,
// a valley: the same vertex values, two different functions.
TEST(Unit, Task4_RidgeOrValley) {
    const std::vector<double> corners{1, 0, 0, 1};
    EXPECT_NEAR(gridValue(triangulateGrid(1, Diagonal::Rising, ridge), 1, corners, {0.5, 0.5}), 1.0,
                1e-12)
        << "cut along the rising diagonal the centre lies on the edge between the two 1s (§9.3.1)";
    EXPECT_NEAR(gridValue(triangulateGrid(1, Diagonal::Falling, ridge), 1, corners, {0.5, 0.5}),
                0.0, 1e-12)
        << "cut along the falling diagonal the centre lies on the edge between the two 0s (§9.3.1)";
}

// Adaptive: the diagonal whose ends' mean is nearer f at the centre. Along a ridge that follows
// the rising diagonal it cuts along the ridge; along one that follows the falling diagonal,
// along that one.
TEST(Unit, Task4_AdaptiveFollowsTheData) {
    const int n = 4;
    auto falling = [](glm::dvec2 p) { return std::exp(-8 * (p.x + p.y - 1) * (p.x + p.y - 1)); };
    for (int which = 0; which < 2; ++which) {
        const PlanarMesh g = which == 0 ? triangulateGrid(n, Diagonal::Adaptive, ridge)
                                        : triangulateGrid(n, Diagonal::Adaptive, falling);
        for (int i = 0; i < n; ++i) {
            const int j = which == 0 ? i : n - 1 - i; // the cells the ridge runs through
            const int k = j * n + i;
            const int ll = j * (n + 1) + i, ur = ll + n + 2;
            const glm::ivec3 v = g.triangles[size_t(2 * k)];
            const bool rising = (v[0] == ll || v[1] == ll || v[2] == ll) &&
                                (v[0] == ur || v[1] == ur || v[2] == ur);
            ASSERT_EQ(rising, which == 0)
                << "cell (" << i << ", " << j << ") on a ridge along the "
                << (which == 0 ? "rising" : "falling")
                << " diagonal: adaptive cuts along the ridge, the diagonal whose ends' mean is "
                   "nearer f at the centre; the farther one folds the ridge down (§9.3.1)";
        }
    }
}

// ---------------------------------------------------------------- Task 09.5

// The cylinder's seam: column 8 of an 8-column cylinder has the positions of column 0 but u = 1.
// Split, each of those positions is two vertices, one with u = 0 and one with u = 1, and each
// triangle at the seam takes the one its corner names.
TEST(Unit, Task5_SeamKeepsBothValues) {
    const CornerMesh c = cylinderMesh(8, 1);
    const TexturedMesh m = splitSeams(c);
    ASSERT_EQ(m.positions.size(), 18u)
        << "16 positions, 18 (position, uv) pairs: "
        << (m.positions.size() == 16 ? "one vertex per position: seam values averaged instead "
                                       "of kept per corner; "
                                     : "")
        << kSeamHint;
    for (size_t t = 0; t < c.positionIndex.size(); ++t)
        for (int k = 0; k < 3; ++k) {
            const glm::dvec2 want = c.uvs[size_t(c.uvIndex[t][k])];
            const glm::dvec2 got = m.uvs[size_t(m.triangles[t][k])];
            ASSERT_EQ(got, want) << "triangle " << t << ", corner " << k << ": u = " << got.x
                                 << (got.x == 0.5 ? ", the mean of 0 and 1: seam values averaged "
                                                    "instead of kept per corner; "
                                                  : " instead of its own; ")
                                 << kSeamHint;
            ASSERT_EQ(m.positions[size_t(m.triangles[t][k])],
                      c.positions[size_t(c.positionIndex[t][k])])
                << "the corner's position";
        }
}

// No seam, no split: when every position has one uv, the vertices are the positions.
TEST(Unit, Task5_NoSeamNoSplit) {
    CornerMesh c;
    c.positions = {glm::dvec3(0), {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    c.uvs = {glm::dvec2(0), {1, 0}, {1, 1}, {0, 1}};
    c.positionIndex = c.uvIndex = {{0, 1, 2}, {0, 2, 3}};
    const TexturedMesh m = splitSeams(c);
    EXPECT_EQ(m.positions.size(), 4u) << "four pairs, four vertices (§9.5)";
    ASSERT_EQ(m.triangles.size(), 2u);
    EXPECT_EQ(m.triangles[1], glm::ivec3(0, 2, 3)) << "numbered in order of first appearance";
}

// ---------------------------------------------------------------- Task 09.6

// At the corners the weights pick a corner's uv; at the centroid, the mean.
TEST(Unit, Task6_TextureCoordinateWorked) {
    const TexturedMesh m{
        {glm::dvec3(0), {1, 0, 0}, {0, 1, 0}}, {{0.1, 0.2}, {0.7, 0.2}, {0.1, 0.9}}, {{0, 1, 2}}};
    EXPECT_EQ(textureCoordinate(m, 0, 0, 0), glm::dvec2(0.1, 0.2)) << "b1 = b2 = 0: corner 0";
    EXPECT_EQ(textureCoordinate(m, 0, 1, 0), glm::dvec2(0.7, 0.2)) << "b1 = 1: corner 1";
    EXPECT_EQ(textureCoordinate(m, 0, 0, 1), glm::dvec2(0.1, 0.9)) << "b2 = 1: corner 2";
    const glm::dvec2 c = textureCoordinate(m, 0, 1.0 / 3, 1.0 / 3);
    EXPECT_NEAR(c.x, 0.3, 1e-12) << "the centroid: the mean of the corners' uvs (§9.6)";
    EXPECT_NEAR(c.y, 1.3 / 3, 1e-12) << "the centroid: the mean of the corners' uvs (§9.6)";
}

// At a texel's centre the lookup is that texel: (i + 1/2) / w across, 1 - (j + 1/2) / h up for
// row j from the top.
TEST(Unit, Task6_TexelCentres) {
    cg::Image tex(4, 2);
    for (int j = 0; j < 2; ++j)
        for (int i = 0; i < 4; ++i)
            tex.setRgb(i, j, glm::vec3(float(i), float(j), 0.5f));
    for (int j = 0; j < 2; ++j)
        for (int i = 0; i < 4; ++i) {
            const glm::vec3 v = sampleTexture(tex, {(i + 0.5) / 4, 1 - (j + 0.5) / 2});
            EXPECT_NEAR(v.x, float(i), 1e-6) << "texel " << i << " across: u = (i + 1/2) / w";
            EXPECT_NEAR(v.y, float(j), 1e-6)
                << "row " << j << " from the top at v = 1 - (j + 1/2) / h"
                << (std::fabs(v.y - float(1 - j)) < 1e-6
                        ? ": the other row: texture v flipped (v = 0 is the bottom) (§9.6.2)"
                        : " (§9.6.2)");
        }
}

// ---------------------------------------------------------------- Images

TEST(Images, Task2_Interpolation) {
    cg::testing::expectMatchesReference(
        "interpolation", interpolationPicture(96),
        "six triangles around a pale centre, each vertex colour blending smoothly to its "
        "neighbours, dark lines along the edges: wrong blends are Task 09.1 or 09.2 (§9.2)");
}

TEST(Images, Task3_Scanline) {
    cg::testing::expectMatchesReference(
        "scanline", scanlinePicture(96),
        "three triangles filled row by row from their corners' colours: a smear or a missing "
        "part below a triangle's middle vertex is the wrong short edge (§9.2.2)");
}

TEST(Images, Task4_Diagonals) {
    cg::testing::expectMatchesReference(
        "diagonals", diagonalsPicture(48),
        "top: one square cut along each diagonal, a ridge then a valley; bottom: the ridge on a "
        "5 x 5 grid cut along each, smooth then notched (§9.3.1)");
}

TEST(Images, Task6_TexturedBox) {
    cg::testing::expectMatchesReference(
        "textured",
        texturedPicture(readCornerObj(std::string(CG_LAB_DATA_DIR) + "/box.obj"), 96, 96,
                        {1.0, 0.8, 1.6}),
        "the box with the cross of six squares folded around it, cells brighter upward: a "
        "picture upside down is v flipped, scrambled faces are the seams (§9.5, §9.6)");
}

TEST(Images, Task6_Cylinder) {
    cg::testing::expectMatchesReference(
        "cylinder", texturedPicture(cylinderMesh(16, 4), 96, 96, {0.35, 0.5, 1.0}),
        "the cylinder with its seam facing you: the board's last column meets its first; the "
        "whole texture squeezed into one column there is seam values averaged (§9.5, §9.6)");
}
