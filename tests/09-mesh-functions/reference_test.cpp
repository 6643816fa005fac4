// Lab 09-mesh-functions: the student's functions held to the field's own libraries: the
// weights and the triangle found against Embree's (cg::meshHits casts the rays), the texture
// lookup against OpenImageIO's, the split seams against meshoptimizer's vertex remap.
#include "support.h"

#include "cg/mesh.h"

#include <OpenImageIO/imagebuf.h>
#include <meshoptimizer.h>

namespace meshfntest {

glm::vec3 oiioBilinear(const cg::Image& texture, double s, double t) {
    OIIO::ImageSpec spec(texture.width, texture.height, 3, OIIO::TypeDesc::FLOAT);
    OIIO::ImageBuf buf(spec);
    buf.set_pixels(OIIO::ROI::All(), OIIO::TypeDesc::FLOAT, texture.data.data());
    float rgb[3];
    buf.interppixel_NDC(float(s), float(t), rgb, OIIO::ImageBuf::WrapPeriodic);
    return {rgb[0], rgb[1], rgb[2]};
}

std::vector<unsigned> meshoptRemap(const CornerMesh& mesh, size_t& vertexCount) {
    std::vector<int> stream; // (position index, uv index) per corner
    for (size_t t = 0; t < mesh.positionIndex.size(); ++t)
        for (int k = 0; k < 3; ++k) {
            stream.push_back(mesh.positionIndex[t][k]);
            stream.push_back(mesh.uvIndex[t][k]);
        }
    const size_t corners = stream.size() / 2;
    std::vector<unsigned> remap(corners);
    vertexCount = meshopt_generateVertexRemap(remap.data(), nullptr, corners, stream.data(),
                                              corners, 2 * sizeof(int));
    return remap;
}

} // namespace meshfntest

using namespace meshfntest;

namespace {

// A fan of triangles in the plane z = 0 over [-1, 1]^2, some thin, seen straight down by an
// orthographic camera, 64 x 64 rays.
PlanarMesh fan() {
    PlanarMesh m;
    m.positions = {{0.05, -0.1}, {-0.9, -0.95}, {0.95, -0.9},
                   {0.9, 0.97},  {-0.2, 0.9},   {-0.95, 0.3}};
    m.triangles = {{0, 1, 2}, {0, 2, 3}, {0, 3, 4}, {0, 4, 5}, {0, 5, 1}};
    return m;
}

} // namespace

// Embree (through cg::meshHits) finds a triangle and its barycentrics along each ray; the
// student's locate and weights at the hit point must agree. Embree works in float: the hit
// point carries about 1e-7 of error, so weights agree to 1e-5, and points within 1e-5 of an
// edge (where either triangle is right) are left out.
TEST(Unit, Task2_LocateMatchesEmbree) {
    const PlanarMesh m = fan();
    cg::TriMesh tri;
    for (glm::dvec2 q : m.positions)
        tri.positions.push_back({q.x, q.y, 0.0});
    tri.triangles = m.triangles;
    cg::Camera cam;
    cam.projection = cg::Camera::Projection::Orthographic;
    cam.position = {0, 0, 2};
    cam.target = {0, 0, 0};
    cam.orthoHeight = 2.2;
    const int n = 64;
    const std::vector<cg::MeshHit> hits = cg::meshHits(tri, cam, n, n);
    int compared = 0;
    double worst = 0;
    for (const cg::MeshHit& h : hits) {
        const glm::dvec3 q = h.origin + h.t * h.direction;
        const glm::dvec2 p(q.x, q.y);
        if (h.triangle < 0) continue;
        const double b0 = 1 - h.b1 - h.b2;
        if (std::min({b0, h.b1, h.b2}) < 1e-5) continue; // near an edge: either side is right
        const Location at = locate(m, p);
        ASSERT_EQ(at.triangle, h.triangle)
            << "at (" << p.x << ", " << p.y << ") Embree's ray hits triangle " << h.triangle
            << ": the triangle whose three weights are >= 0 (§9.2)";
        ASSERT_NEAR(at.weights.y, h.b1, 1e-5)
            << "beta against Embree's: signed areas over the whole triangle's (§9.2)";
        ASSERT_NEAR(at.weights.z, h.b2, 1e-5)
            << "gamma against Embree's: signed areas over the whole triangle's (§9.2)";
        ASSERT_NEAR(at.weights.x, b0, 1e-5) << "alpha against Embree's 1 - b1 - b2 (§9.2)";
        worst = std::max({worst, std::fabs(at.weights.x - b0), std::fabs(at.weights.y - h.b1),
                          std::fabs(at.weights.z - h.b2)});
        ++compared;
    }
    EXPECT_GT(compared, 2000) << "the fan covers most of the picture";
    std::printf("  %d rays compared with Embree's barycentrics: largest difference %.2g\n",
                compared, worst);
}

// OpenImageIO's interppixel_NDC(s, t) reads the image with t down from the top row; Task 09.6's
// v runs up, so (u, v) is (s, t) = (u, 1 - v). Both are bilinear between texel centres and
// repeat; OpenImageIO forms its coordinates in float, so they agree to 1e-5 on values in [0, 1].
TEST(Unit, Task6_LookupMatchesOpenImageIO) {
    cg::Rng rng(901, 9);
    for (auto [w, h] : {std::pair{7, 5}, std::pair{16, 16}}) {
        cg::Image tex(w, h);
        for (float& v : tex.data)
            v = float(rng.uniformDouble());
        double worst = 0;
        for (int k = 0; k < 500; ++k) {
            const glm::dvec2 uv(-2 + 5 * rng.uniformDouble(), -2 + 5 * rng.uniformDouble());
            const glm::vec3 got = sampleTexture(tex, uv);
            const glm::vec3 want = oiioBilinear(tex, uv.x, 1 - uv.y);
            const glm::vec3 flipped = oiioBilinear(tex, uv.x, uv.y);
            for (int c = 0; c < 3; ++c) {
                worst = std::max(worst, double(std::fabs(got[c] - want[c])));
                ASSERT_NEAR(got[c], want[c], 1e-5)
                    << w << " x " << h << " texture at (u, v) = (" << uv.x << ", " << uv.y << ")"
                    << (std::fabs(got[c] - flipped[c]) < 1e-5
                            ? ": that is the value at (u, 1 - v), texture v flipped: v = 0 is "
                              "the bottom row, so the row from the top is (1 - v) h - 1/2 "
                              "(§9.6.2)"
                            : ": bilinear between texel centres at x = u w - 1/2, y = (1 - v) "
                              "h - 1/2, wrapped (§9.6.2)");
            }
        }
        std::printf("  %d x %d: largest difference from OpenImageIO %.2g\n", w, h, worst);
    }
}

// meshoptimizer's remap gives each distinct (position, uv) corner one vertex, numbered in order
// of first appearance: the student's split must be the same mesh, triangle for triangle.
TEST(Unit, Task5_MatchesMeshoptimizer) {
    std::vector<std::pair<std::string, CornerMesh>> meshes{
        {"box.obj", readCornerObj(std::string(CG_LAB_DATA_DIR) + "/box.obj")},
        {"the cylinder", cylinderMesh(9, 3)}};
    cg::Rng rng(902, 9); // and a random one: 20 triangles over 10 positions and 6 uvs
    CornerMesh r;
    for (int i = 0; i < 10; ++i)
        r.positions.push_back({rng.uniformDouble(), rng.uniformDouble(), rng.uniformDouble()});
    for (int i = 0; i < 6; ++i)
        r.uvs.push_back({rng.uniformDouble(), rng.uniformDouble()});
    for (int t = 0; t < 20; ++t) {
        glm::ivec3 p, u;
        for (int k = 0; k < 3; ++k)
            p[k] = int(rng.uniformDouble() * 10), u[k] = int(rng.uniformDouble() * 6);
        r.positionIndex.push_back(p);
        r.uvIndex.push_back(u);
    }
    meshes.push_back({"a random corner mesh", r});
    for (const auto& [name, m] : meshes) {
        size_t count = 0;
        const std::vector<unsigned> remap = meshoptRemap(m, count);
        const TexturedMesh got = splitSeams(m);
        ASSERT_EQ(got.positions.size(), count)
            << name << ": meshoptimizer finds " << count << " distinct (position, uv) pairs"
            << (got.positions.size() < count
                    ? ": fewer vertices means seam values averaged or one of them dropped; "
                    : ": ")
            << kSeamHint;
        ASSERT_EQ(got.uvs.size(), count) << name << ": one uv per vertex";
        ASSERT_EQ(got.triangles.size(), m.positionIndex.size()) << name;
        for (size_t t = 0; t < got.triangles.size(); ++t)
            for (int k = 0; k < 3; ++k) {
                const unsigned want = remap[3 * t + size_t(k)];
                ASSERT_EQ(unsigned(got.triangles[t][k]), want)
                    << name << ", triangle " << t << " corner " << k
                    << ": vertices numbered in the order their pairs first appear";
                ASSERT_EQ(got.positions[want], m.positions[size_t(m.positionIndex[t][k])]) << name;
                ASSERT_EQ(got.uvs[want], m.uvs[size_t(m.uvIndex[t][k])])
                    << name << ", triangle " << t << " corner " << k << ": " << kSeamHint;
            }
    }
}
