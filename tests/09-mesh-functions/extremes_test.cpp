// Lab 09-mesh-functions: Extremes (slivers, points exactly on edges and vertices, seams,
// horizontal edges, coordinates far outside the texture) and BadInput (what each function must
// refuse). Each test says the failure it guards against.
#include "support.h"

using namespace meshfntest;
using cg::testing::expectRefused;

// ---------------------------------------------------------------- Task 09.1

// Guards against: an absolute tolerance on the area ("< 1e-9 is degenerate"). A sliver whose
// area is 2^-41, about 4.5e-13 of its bounding box (the unit square), its corners exact binary fractions, so
// that every cross product is exact: p, halfway from the long edge's midpoint to c, has weights
// exactly (1/4, 1/4, 1/2).
TEST(Extremes, Task1_SliverOfArea1e12OfItsBox) {
    const double h = std::ldexp(1.0, -40); // c's height above the diagonal: area 2^-41 ~ 4.5e-13
    const glm::dvec2 a(0, 0), b(1, 1), c(0.5, 0.5 + h), p(0.5, 0.5 + h / 2);
    glm::dvec3 w(0.0);
    try {
        w = barycentricWeights(p, a, b, c);
    } catch (const cg::InputError& e) {
        FAIL() << "a sliver of area 4.5e-13 (of its box, the unit square) refused (" << e.what()
               << "): an absolute tolerance on the area? Only exactly zero area has no weights "
                  "(§9.2)";
    }
    EXPECT_EQ(w.x, 0.25) << "alpha of the sliver: an absolute tolerance or a lost digit (§9.2)";
    EXPECT_EQ(w.y, 0.25) << "beta of the sliver (§9.2)";
    EXPECT_EQ(w.z, 0.5) << "gamma of the sliver (§9.2)";
}

// Guards against: sub-areas taken about a vertex instead of about p (area(p, b, c) as
// area(a, b, c) - ...), which leaves a rounding error where the weight should be exactly 0.
// On an edge the opposite weight is exactly 0; at a vertex the weights are exactly one-hot.
TEST(Extremes, Task1_PointsExactlyOnEdgesAndVertices) {
    const glm::dvec2 a(0.1, 0.3), b(1.7, 0.3), c(0.1, 2.3);
    EXPECT_EQ(barycentricWeights(a, a, b, c), glm::dvec3(1, 0, 0)) << "at a: exactly (1, 0, 0)";
    EXPECT_EQ(barycentricWeights(b, a, b, c), glm::dvec3(0, 1, 0)) << "at b: exactly (0, 1, 0)";
    EXPECT_EQ(barycentricWeights(c, a, b, c), glm::dvec3(0, 0, 1)) << "at c: exactly (0, 0, 1)";
    for (double s : {0.25, 0.5, 0.8125}) {
        EXPECT_EQ(barycentricWeights({0.1 + 1.6 * s, 0.3}, a, b, c).z, 0.0)
            << "on edge ab gamma is exactly 0: take each sub-area about p (§9.2)";
        EXPECT_EQ(barycentricWeights({0.1, 0.3 + 2 * s}, a, b, c).y, 0.0)
            << "on edge ca beta is exactly 0: take each sub-area about p (§9.2)";
    }
}

// ---------------------------------------------------------------- Task 09.2

// Guards against: a strict inside test (w > 0), which loses the points on the mesh's edges and
// at its vertices: the boundary, and the diagonals between triangles.
TEST(Extremes, Task2_PointsOnEdgesAndVerticesAreOnTheMesh) {
    const PlanarMesh m{{{0, 0}, {1, 0}, {1, 1}, {0, 1}}, {{0, 1, 2}, {0, 2, 3}}};
    const std::vector<glm::dvec3> values{glm::dvec3(1), glm::dvec3(2), glm::dvec3(3),
                                         glm::dvec3(4)};
    for (size_t v = 0; v < 4; ++v) {
        const std::optional<glm::dvec3> at = extend(m, values, m.positions[v]);
        ASSERT_TRUE(at.has_value())
            << "vertex " << v << " is on the mesh: a point on an edge or at a vertex has "
            << "weights >= 0, not > 0 (§9.2)";
        EXPECT_EQ(at->x, values[v].x) << "at a vertex, exactly its value (§9.2)";
    }
    for (glm::dvec2 p : {glm::dvec2(0.5, 0), {1, 0.25}, {0.5, 0.5}, {0, 0.75}, {0.5, 1}}) {
        ASSERT_TRUE(extend(m, values, p).has_value())
            << "(" << p.x << ", " << p.y << ") is on an edge: weights >= 0, not > 0 (§9.2)";
    }
    EXPECT_EQ(extend(m, values, {0.5, 0.5})->x, 2.0) << "the diagonal's midpoint: (1 + 3) / 2";
}

// Guards against: skipping thin triangles as if they were degenerate, and against dividing by
// a zero area. A mesh with a sliver (area 1e-12 of its box) and a zero-area triangle: points in
// the sliver are found in it; the zero-area one is skipped, never located.
TEST(Extremes, Task2_SliverAndZeroAreaTriangles) {
    const double h = std::ldexp(1.0, -40);
    const PlanarMesh m{{{0, 0}, {1, 1}, {0.5, 0.5 + h}, {2, 2}}, {{0, 1, 3}, {0, 1, 2}}};
    const Location at = locate(m, {0.5, 0.5 + h / 2});
    EXPECT_EQ(at.triangle, 1) << "inside the sliver: triangle 1; triangle 0 (a segment) has no "
                                 "area and is skipped (§9.2)";
    EXPECT_EQ(at.weights, glm::dvec3(0.25, 0.25, 0.5)) << "the sliver's exact weights (§9.2)";
}

// ---------------------------------------------------------------- Task 09.3

// Guards against: dividing by a horizontal edge's zero height. Triangles with a flat top and a
// flat bottom, their values still the plane through the corners.
TEST(Extremes, Task3_FlatTopAndFlatBottom) {
    auto g = [](glm::dvec2 q) { return glm::dvec3(0.1 * q.x + 0.05 * q.y); };
    for (const std::array<glm::dvec2, 3>& t :
         {std::array<glm::dvec2, 3>{glm::dvec2(2.2, 3.0), {17.9, 3.0}, {9.3, 18.6}},
          std::array<glm::dvec2, 3>{glm::dvec2(9.1, 1.3), {18.4, 16.0}, {1.7, 16.0}}}) {
        ValueImage image(20, 20);
        scanlineTriangle(image, t, {g(t[0]), g(t[1]), g(t[2])});
        int written = 0;
        for (int y = 0; y < 20; ++y)
            for (int x = 0; x < 20; ++x) {
                const size_t i = size_t(y) * 20 + size_t(x);
                if (!image.covered[i]) continue;
                ++written;
                ASSERT_TRUE(std::isfinite(image.values[i].x))
                    << "a horizontal edge has zero height: never divide by it (§9.2.2)";
                ASSERT_NEAR(image.values[i].x, g({x + 0.5, y + 0.5}).x, 1e-9)
                    << "pixel (" << x << ", " << y << ") of a triangle with a horizontal edge";
            }
        EXPECT_GT(written, 60) << "the triangle covers about 110 pixels";
    }
}

// Guards against: writing outside the image (a triangle hanging over every side) and a
// triangle of zero height writing anything.
TEST(Extremes, Task3_ClippedToTheImageAndZeroHeight) {
    ValueImage image(8, 6);
    scanlineTriangle(image, {glm::dvec2(-30, -20), {40, -10}, {4, 50}},
                     {glm::dvec3(1), glm::dvec3(1), glm::dvec3(1)});
    for (size_t i = 0; i < image.covered.size(); ++i)
        ASSERT_EQ(image.covered[i], 1) << "a triangle over the whole image covers every pixel";
    ValueImage flat(8, 6);
    scanlineTriangle(flat, {glm::dvec2(-1, 2.5), {9, 2.5}, {4, 2.5}},
                     {glm::dvec3(1), glm::dvec3(1), glm::dvec3(1)});
    for (size_t i = 0; i < flat.covered.size(); ++i)
        ASSERT_EQ(flat.covered[i], 0) << "a triangle of zero height writes nothing (§9.2.2)";
}

// ---------------------------------------------------------------- Task 09.5

// Guards against: merging corners by position alone (every cube edge is a seam of the cross
// layout) and against splitting too much (one vertex per corner). box.obj's 14 texture
// coordinates each belong to one position: 14 vertices, not 8 and not 36.
TEST(Extremes, Task5_TheBoxsSeams) {
    const TexturedMesh m = splitSeams(readCornerObj(std::string(CG_LAB_DATA_DIR) + "/box.obj"));
    EXPECT_EQ(m.positions.size(), 14u)
        << (m.positions.size() == 8    ? "one vertex per position: seam values averaged instead of "
                                         "kept per corner; "
            : m.positions.size() == 36 ? "one vertex per corner: equal "
                                         "pairs are one vertex; "
                                       : "")
        << kSeamHint;
    EXPECT_EQ(m.triangles.size(), 12u) << "six squares, two triangles each";
}

// ---------------------------------------------------------------- Task 09.6

// Guards against: wrapping by int() truncation (wrong on the negative side) and against float
// coordinates (u = 1e6 + 0.3 keeps only 1/16 of a texel in float): far out, the lookup repeats.
TEST(Extremes, Task6_CoordinatesFarOutside) {
    cg::Image tex(5, 3);
    cg::Rng rng(961, 9);
    for (float& v : tex.data)
        v = float(rng.uniformDouble());
    for (glm::dvec2 uv : {glm::dvec2(0.3, 0.45), {0.93, 0.05}, {0.02, 0.71}}) {
        const glm::vec3 here = sampleTexture(tex, uv);
        for (glm::dvec2 shift : {glm::dvec2(1e6, 0), {-1e6, 3}, {-7, -1e6}, {1, 1}}) {
            const glm::vec3 there = sampleTexture(tex, uv + shift);
            for (int c = 0; c < 3; ++c)
                ASSERT_NEAR(there[c], here[c], 1e-5)
                    << "(" << uv.x + shift.x << ", " << uv.y + shift.y
                    << ") is a whole number of repeats from (" << uv.x << ", " << uv.y
                    << "): wrap with floor in double, never int() or float (§9.6.2, §9.6.3)";
        }
    }
}

// Guards against: a lookup that reads past the edge of a one-texel texture.
TEST(Extremes, Task6_OneTexelTexture) {
    cg::Image tex(1, 1);
    tex.setRgb(0, 0, {0.2f, 0.4f, 0.6f});
    for (glm::dvec2 uv : {glm::dvec2(0, 0), {0.5, 0.5}, {0.99, 0.01}, {-3.3, 7.7}})
        EXPECT_NEAR(sampleTexture(tex, uv).y, 0.4f, 1e-6) << "one texel is a constant";
}

// ---------------------------------------------------------------- BadInput

TEST(BadInput, Task1_ZeroAreaTriangle) {
    expectRefused(
        [] {
            barycentricWeights({0, 0}, {0, 0}, {1, 1}, {2, 2});
        },
        "zero area", "a triangle whose corners lie on one line");
    expectRefused(
        [] {
            barycentricWeights({0, 0}, {1, 1}, {1, 1}, {1, 1});
        },
        "zero area", "a triangle whose corners are one point");
}

TEST(BadInput, Task2_NotOneValuePerVertex) {
    const PlanarMesh m{{{0, 0}, {1, 0}, {0, 1}}, {{0, 1, 2}}};
    expectRefused(
        [&] {
            extend(m, {glm::dvec3(0), glm::dvec3(1)}, {0.2, 0.2});
        },
        "values", "two values for three vertices");
}

TEST(BadInput, Task4_NoCells) {
    expectRefused([] { triangulateGrid(0, Diagonal::Rising, ridge); }, "n = 0", "a 0 x 0 grid");
}

TEST(BadInput, Task5_IndicesOutOfRange) {
    CornerMesh c;
    c.positions = {glm::dvec3(0), {1, 0, 0}, {0, 1, 0}};
    c.uvs = {glm::dvec2(0), {1, 0}};
    c.positionIndex = {{0, 1, 2}};
    c.uvIndex = {{0, 1, 2}}; // uv 2 does not exist
    expectRefused([&] { splitSeams(c); }, "out of range", "a uv index past the last uv");
    c.uvIndex = {};
    expectRefused([&] { splitSeams(c); }, "uvs", "uv triangles missing");
}

TEST(BadInput, Task6_EmptyTexture) {
    expectRefused([] { sampleTexture(cg::Image(0, 0), {0.5, 0.5}); }, "empty", "a 0 x 0 texture");
}
