#include "cg/mesh.h"

#include "cg/error.h"
#include "cg/scene.h"
#include "cg/testing.h"

#include <filesystem>
#include <glm/geometric.hpp>
#include <gtest/gtest.h>

namespace {

// The square [-1, 1]^2 in z = 0, facing +z, as two triangles sharing the diagonal.
cg::TriMesh square() {
    cg::TriMesh m;
    m.positions = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
    m.triangles = {{0, 1, 2}, {0, 2, 3}};
    return m;
}

cg::Camera lookingDownZ(double z) {
    cg::Camera c;
    c.position = {0, 0, z};
    c.target = {0, 0, 0};
    c.verticalFovDegrees = 90.0; // the view window at distance z spans [-z, z]
    return c;
}

TEST(Mesh, ProblemsAreNamed) {
    cg::TriMesh m = square();
    EXPECT_EQ(cg::meshProblem(m), "");
    m.triangles.push_back({0, 1, 4});
    EXPECT_EQ(cg::meshProblem(m), "triangle 2 names vertex 4 of 4");
    m = square();
    m.positions[3].y = std::nan("");
    EXPECT_EQ(cg::meshProblem(m), "vertex 3 is not a finite point");
    EXPECT_THROW(cg::renderMesh(m, lookingDownZ(2)), cg::InputError);
}

TEST(Mesh, FrontBackBackgroundAndEdges) {
    // From z = 2 with a 90-degree view the square covers the middle half of a 64 x 64 picture,
    // facing the eye: the front albedo at full light, the background around it, and the shared
    // diagonal, which runs through the centres of pixels (x, 63 - x), drawn as an edge.
    cg::MeshPicture style;
    style.width = style.height = 64;
    // A light at the eye: 0.15 + 0.85 cos(angle between the ray and the normal) of the albedo.
    const auto light = [](int x, int y) {
        const glm::dvec3 ray(2.0 * (x + 0.5) / 64 - 1.0, 1.0 - 2.0 * (y + 0.5) / 64, -1.0);
        return float(0.15 + 0.85 / glm::length(ray));
    };
    const cg::Image front = cg::renderMesh(square(), lookingDownZ(2), style);
    EXPECT_NEAR(front.rgb(40, 40).x, style.front.x * light(40, 40), 1e-5); // in triangle 0
    EXPECT_NEAR(front.rgb(24, 24).z, style.front.z * light(24, 24), 1e-5); // in triangle 1
    EXPECT_EQ(front.rgb(2, 2), style.background);
    int diagonal = 0;
    for (int x = 18; x < 46; ++x) diagonal += front.rgb(x, 63 - x) == style.edgeColour;
    EXPECT_EQ(diagonal, 28) << "of the 28 pixels on the diagonal, only these are drawn as edges";
    EXPECT_NE(front.rgb(40, 30), style.edgeColour); // 7 pixels off the diagonal
    // From behind: the back colour, so a flipped face or a hole is seen at once.
    const cg::Image back = cg::renderMesh(square(), lookingDownZ(-2), style);
    EXPECT_NEAR(back.rgb(24, 40).z, style.back.z * light(24, 40), 1e-5);
    style.edges = false;
    EXPECT_NEAR(cg::renderMesh(square(), lookingDownZ(2), style).rgb(40, 23).x,
                style.front.x * light(40, 23), 1e-5);
}

TEST(Mesh, PolygonsDrawTheirSidesNotTheirDiagonals) {
    // The same square as one quad, shrunk by 1/32 so that its sides run through the centres of
    // pixel rows 16 and 47: its fan diagonal is not drawn, its sides still are.
    std::vector<glm::dvec3> corners = square().positions;
    for (auto& p : corners) p *= 31.0 / 32.0;
    const cg::TriMesh quad = cg::triangulatePolygons(corners, {{0, 1, 2, 3}});
    ASSERT_EQ(quad.triangles.size(), 2u);
    EXPECT_EQ(cg::meshProblem(quad), "");
    cg::MeshPicture style;
    style.width = style.height = 64;
    const cg::Image img = cg::renderMesh(quad, lookingDownZ(2), style);
    int diagonal = 0;
    for (int x = 18; x < 46; ++x) diagonal += img.rgb(x, 63 - x) == style.edgeColour;
    EXPECT_EQ(diagonal, 0) << "pixels of the quad's fan diagonal drawn as an edge";
    int rim = 0; // along the top and bottom sides
    for (int x = 18; x < 46; ++x)
        rim += (img.rgb(x, 16) == style.edgeColour) + (img.rgb(x, 47) == style.edgeColour);
    EXPECT_EQ(rim, 56) << "of the 56 pixels along the quad's top and bottom sides, these are edges";
    // A pentagon: 3 triangles, 5 sides drawn, 2 diagonals not.
    const cg::TriMesh penta =
        cg::triangulatePolygons({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0.5, 2, 0}, {0, 1, 0}},
                                {{0, 1, 2, 3, 4}});
    ASSERT_EQ(penta.drawnEdges.size(), 3u);
    int sides = 0;
    for (std::uint8_t m : penta.drawnEdges) sides += (m & 1) + (m >> 1 & 1) + (m >> 2 & 1);
    EXPECT_EQ(sides, 5);
    EXPECT_THROW(cg::triangulatePolygons(square().positions, {{0, 1}}), cg::InputError);
    cg::TriMesh bad = quad;
    bad.drawnEdges.pop_back();
    EXPECT_EQ(cg::meshProblem(bad), "drawnEdges has 1 masks for 2 triangles");
}

TEST(Mesh, FramingSeesTheWholeMesh) {
    // A long rectangle, framed from an oblique direction: nothing touches the border.
    cg::TriMesh m = square();
    for (auto& p : m.positions) p *= glm::dvec3(4.0, 1.0, 1.0);
    cg::MeshPicture style;
    style.width = style.height = 48;
    style.edges = false;
    const cg::Image img = cg::renderMesh(m, cg::frameMesh(m), style);
    int covered = 0;
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) {
            const bool border = x == 0 || y == 0 || x == img.width - 1 || y == img.height - 1;
            const bool hit = img.rgb(x, y) != style.background;
            if (border) {
                EXPECT_FALSE(hit) << "the framed mesh touches the border at " << x << "," << y;
            }
            covered += hit;
        }
    EXPECT_GT(covered, 48 * 48 / 10);
}

TEST(Mesh, ObjRoundTripsThroughTheLoader) {
    const std::filesystem::path dir = cg::testing::artifactDir();
    const std::string path = (dir / "square.obj").string();
    cg::TriMesh m = square();
    m.positions[2] = {1.0 / 3.0, 1e-300, 7e12};
    cg::saveObj(m, path);
    const std::vector<cg::Triangle> back = cg::loadObj(path);
    ASSERT_EQ(back.size(), 2u);
    EXPECT_EQ(back[0].p[2], m.positions[2]); // 17 digits: every double comes back exactly
    EXPECT_EQ(back[1].p[2], m.positions[3]);
    EXPECT_THROW(cg::saveObj(m, (dir / "no-such-folder" / "x.obj").string()), cg::InputError);
}

} // namespace

TEST(Mesh, HitsGiveTheTriangleAndItsBarycentricsAtEveryPixel) {
    // The square from z = 2 with a 90-degree view covers pixels 16..47 of a 64 x 64 picture.
    // Each pixel's hit names the triangle renderMesh shows there, and its weights rebuild the
    // point where the pixel's ray meets z = 0: the ray through pixel (x, y) reaches z = 0 at
    // (2 u, 2 v) with u, v the pixel centre on the view window at distance 1.
    const cg::TriMesh m = square();
    const std::vector<cg::MeshHit> hits = cg::meshHits(m, lookingDownZ(2), 64, 64);
    ASSERT_EQ(hits.size(), 64u * 64u);
    cg::MeshPicture style;
    style.width = style.height = 64;
    style.edges = false;
    const cg::Image img = cg::renderMesh(m, lookingDownZ(2), style);
    int covered = 0;
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x) {
            const cg::MeshHit& h = hits[size_t(y) * 64 + size_t(x)];
            EXPECT_EQ(h.triangle >= 0, img.rgb(x, y) != style.background) << x << ", " << y;
            EXPECT_NEAR(glm::length(h.direction), 1.0, 1e-12);
            EXPECT_EQ(h.origin, glm::dvec3(0, 0, 2));
            if (h.triangle < 0) continue;
            ++covered;
            const glm::ivec3 t = m.triangles[size_t(h.triangle)];
            const glm::dvec3 p = (1 - h.b1 - h.b2) * m.positions[size_t(t[0])] +
                                 h.b1 * m.positions[size_t(t[1])] +
                                 h.b2 * m.positions[size_t(t[2])];
            const glm::dvec3 expected(2 * ((x + 0.5) / 32 - 1), 2 * (1 - (y + 0.5) / 32), 0);
            EXPECT_NEAR(glm::distance(p, expected), 0.0, 1e-5) << x << ", " << y;
            EXPECT_NEAR(glm::distance(h.origin + h.t * h.direction, expected), 0.0, 1e-5);
        }
    EXPECT_EQ(covered, 32 * 32);
    EXPECT_THROW(cg::meshHits(m, lookingDownZ(2), 0, 64), cg::InputError);
}
