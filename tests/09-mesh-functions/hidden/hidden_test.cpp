// Hidden variants of lab 09-mesh-functions (instructor only: left out of the student release).
// Other triangles, image sizes, meshes and textures than the visible tests use, so that a
// submission that special-cases the visible cases loses these points. They run without this
// folder's files: the mesh they read is written out from this source.
#include "../support.h"

#include "pictures.h"

#include <fstream>

using namespace meshfntest;

namespace {

const char* kHint = "a hidden variant: check the task against other inputs than the visible tests";

// A square pyramid whose four sides and base each have their own square of the texture: the
// apex has four texture coordinates, each base corner three (§9.5).
const char* kPyramidObj = R"(# a pyramid: base 2 x 2 at y = -1, apex at y = 1
v -1 -1  1
v  1 -1  1
v  1 -1 -1
v -1 -1 -1
v  0  1  0
vt 0.0 0.0
vt 0.5 0.0
vt 0.25 0.5
vt 0.5 0.0
vt 1.0 0.0
vt 0.75 0.5
vt 0.0 0.5
vt 0.5 0.5
vt 0.25 1.0
vt 0.5 0.5
vt 1.0 0.5
vt 0.75 1.0
vt 0.6 0.6
vt 0.9 0.6
vt 0.9 0.9
vt 0.6 0.9
f 1/1 2/2 5/3
f 2/4 3/5 5/6
f 3/7 4/8 5/9
f 4/10 1/11 5/12
f 4/13 3/14 2/15 1/16
)";

std::string writePyramid() {
    const std::string path = cg::testing::artifactDir() + "/pyramid.obj";
    std::ofstream(path) << kPyramidObj;
    return path;
}

} // namespace

TEST(Hidden, Task1_FarFromTheOrigin) {
    cg::Rng rng(9901, 9);
    for (int k = 0; k < 500; ++k) {
        auto t = randomTriangle(rng, -2, 2);
        for (glm::dvec2& q : t)
            q += glm::dvec2(1000.0, -500.0);
        const glm::dvec2 p = glm::dvec2(1000.0, -500.0) +
                             glm::dvec2(-3 + 6 * rng.uniformDouble(), -3 + 6 * rng.uniformDouble());
        const glm::dvec3 w = barycentricWeights(p, t[0], t[1], t[2]);
        ASSERT_NEAR(w.x + w.y + w.z, 1.0, 1e-9) << kHint;
        const glm::dvec2 q = w.x * t[0] + w.y * t[1] + w.z * t[2];
        ASSERT_NEAR(q.x, p.x, 1e-8) << kHint;
        ASSERT_NEAR(q.y, p.y, 1e-8) << kHint;
    }
}

TEST(Hidden, Task3_OtherImageSize) {
    cg::Rng rng(9902, 9);
    auto g = [](glm::dvec2 q) { return glm::dvec3(0.03 * q.x - 0.01 * q.y, 0.02 * q.y, 1.0); };
    for (int k = 0; k < 40; ++k) {
        std::array<glm::dvec2, 3> t = randomTriangle(rng, -5, 60);
        for (glm::dvec2& q : t)
            q.y *= 0.5;
        ValueImage image(57, 31);
        scanlineTriangle(image, t, {g(t[0]), g(t[1]), g(t[2])});
        for (int y = 0; y < 31; ++y)
            for (int x = 0; x < 57; ++x) {
                if (!image.covered[size_t(y) * 57 + size_t(x)]) continue;
                ASSERT_NEAR(image.values[size_t(y) * 57 + size_t(x)].x, g({x + 0.5, y + 0.5}).x,
                            1e-9)
                    << kHint;
            }
    }
}

TEST(Hidden, Task5_APyramidsSeams) {
    const CornerMesh c = readCornerObj(writePyramid());
    size_t count = 0;
    const std::vector<unsigned> remap = meshoptRemap(c, count);
    const TexturedMesh m = splitSeams(c);
    ASSERT_EQ(m.positions.size(), count) << kSeamHint << ". " << kHint;
    for (size_t t = 0; t < m.triangles.size(); ++t)
        for (int k = 0; k < 3; ++k)
            ASSERT_EQ(unsigned(m.triangles[t][k]), remap[3 * t + size_t(k)]) << kHint;
}

TEST(Hidden, Task6_APyramidTextured) {
    cg::testing::expectMatchesReferenceIn(
        CG_LAB_HIDDEN_REF_DIR, "pyramid",
        texturedPicture(readCornerObj(writePyramid()), 80, 80, {0.7, 0.9, 1.3}),
        std::string("a pyramid, each side with its own part of the texture (§9.5, §9.6). ") + kHint,
        cg::testing::labThresholds());
}

TEST(Hidden, Task2_AnotherMesh) {
    // a square split into four triangles around an off-centre point, listed from the last
    const PlanarMesh m{{{0, 0}, {3, 0}, {3, 2}, {0, 2}, {1.2, 0.7}},
                       {{3, 4, 2}, {2, 4, 1}, {1, 4, 0}, {0, 4, 3}}};
    std::vector<glm::dvec3> values;
    for (glm::dvec2 q : m.positions)
        values.push_back(glm::dvec3(0.5 * q.x - q.y, 2.0, q.x * 0.25));
    cg::Rng rng(9903, 9);
    for (int k = 0; k < 300; ++k) {
        const glm::dvec2 p(3 * rng.uniformDouble(), 2 * rng.uniformDouble());
        const std::optional<glm::dvec3> v = extend(m, values, p);
        ASSERT_TRUE(v.has_value()) << kHint;
        ASSERT_NEAR(v->x, 0.5 * p.x - p.y, 1e-12) << kHint;
        ASSERT_NEAR(v->z, 0.25 * p.x, 1e-12) << kHint;
    }
    EXPECT_FALSE(extend(m, values, {3.5, 1}).has_value()) << kHint;
}

TEST(Hidden, Task4_OtherGridSize) {
    const int n = 7;
    const PlanarMesh g = triangulateGrid(n, Diagonal::Falling, ridge);
    ASSERT_EQ(g.positions.size(), size_t((n + 1) * (n + 1))) << kHint;
    ASSERT_EQ(g.triangles.size(), size_t(2 * n * n)) << kHint;
    double total = 0;
    for (const glm::ivec3& t : g.triangles) {
        const double a = twiceArea(g.positions[size_t(t[0])], g.positions[size_t(t[1])],
                                   g.positions[size_t(t[2])]);
        ASSERT_GT(a, 0) << "counter-clockwise. " << kHint;
        total += a / 2;
    }
    EXPECT_NEAR(total, 1.0, 1e-12) << "the triangles tile the unit square. " << kHint;
    // 1 at the first cell's lower-left and upper-right corners: cut falling, its centre is 0
    std::vector<double> values(g.positions.size(), 0.0);
    values[0] = values[size_t(n + 2)] = 1.0;
    EXPECT_NEAR(gridValue(g, n, values, {0.5 / n, 0.5 / n}), 0.0, 1e-12) << kHint;
}
