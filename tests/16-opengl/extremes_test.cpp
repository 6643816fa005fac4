// Lab 16 extremes: the edges where a real-time pipeline breaks. Each test names the failure.
#include "support.h"

#include <cg/testing.h>
#include <gtest/gtest.h>

using namespace lab16;
using namespace lab16test;

namespace {

// 16-bit indices wrap above 65,535: a mesh of 80,601 vertices drawn with them loses (or
// scrambles) every triangle that uses a vertex past the wrap, the top fifth of this square.
TEST(Extremes, Task1_MoreThan65536VerticesAreNotWrapped) {
    context();
    const MeshData big = tessellatedSquare(400, 200);
    ASSERT_GT(big.positions.size(), 65536u);
    const cg::gl::RenderTarget target(64, 48, true);
    target.clear({0, 0, 0, 1});
    const cg::gl::Program probe = attributeProbe();
    probe.use();
    GpuMesh mesh = uploadMesh(big);
    drawMesh(mesh);
    deleteMesh(mesh);
    const cg::Image image = target.read();
    long uncovered = 0;
    int topmost = image.height;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x)
            if (image.rgb(x, y).z < 0.5f) { // the square's normal (0, 0, 1) is blue
                ++uncovered;
                topmost = std::min(topmost, y);
            }
    EXPECT_EQ(uncovered, 0) << uncovered << " of " << image.width * image.height
                            << " pixels not covered by a square of " << big.positions.size()
                            << " vertices: indices above 65535 wrapped; keep them 32-bit "
                               "(uint32_t, GL_UNSIGNED_INT) from buffer to draw call (§16.3)";
}

// Two parallel squares 0.5 apart, 1000 units away and turned 30 degrees, the front one labelled
// 1 and the back one 2 (drawn first). A 24-bit depth buffer resolves about
// d^2 / (zNear 2^24) in eye-space depth at distance d: 6 units with zNear = 0.01, far more than
// 0.5, so the squares fight; 1e-4 units with the near plane at the scene's sphere.
struct FarPlanes {
    int backPixels = 0, frontPixels = 0;
};

FarPlanes drawFarPlanes(double zNear, double zFar) {
    context();
    const cg::gl::RenderTarget target(64, 48, true);
    target.clear({0, 0, 0, 1}, 0);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    const cg::gl::Program probe = cameraProbe();
    probe.use();
    cg::Camera camera;
    camera.position = {0, 0, 0};
    camera.target = {0, 0, -1};
    camera.zNear = zNear;
    camera.zFar = zFar;
    setCameraUniforms(probe, camera, 64.0 / 48.0);
    const std::unique_ptr<cg::gl::Mesh> square = unrolled(tessellatedSquare(1, 1));
    for (const auto& [label, z] : {std::pair{2u, -1000.5f}, std::pair{1u, -1000.0f}}) {
        glm::mat4 m = glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, z));
        m = glm::rotate(m, glm::radians(30.0f), glm::vec3(0, 1, 0));
        setMat4(probe, "model", glm::scale(m, glm::vec3(300.0f)));
        glUniform1ui(probe.uniform("label"), label);
        square->draw();
    }
    glDisable(GL_DEPTH_TEST);
    FarPlanes f;
    for (unsigned id : target.readIds()) {
        f.backPixels += id == 2;
        f.frontPixels += id == 1;
    }
    return f;
}

TEST(Extremes, Task3_FarAwayPlanesDoNotFight) {
    // The squares' bounding sphere: centre 1000.25 away, radius 300 sqrt 2 + 0.25.
    cg::Camera camera;
    camera.position = {0, 0, 0};
    camera.target = {0, 0, -1};
    const DepthRange r = depthRange(camera, {0, 0, -1000.25}, 300.0 * std::sqrt(2.0) + 0.25);
    const FarPlanes f = drawFarPlanes(r.zNear, r.zFar);
    EXPECT_GT(f.frontPixels, 0) << "the front square is not drawn at all";
    EXPECT_EQ(f.backPixels, 0)
        << "depth fighting: the back square shows through the front one in " << f.backPixels
        << " pixels with zNear = " << r.zNear << ", zFar = " << r.zFar
        << ": push the near plane out to the scene's bounding sphere (§16.2.5; handout, depth "
           "fighting)";
}

// The other side of the same scene: a near plane that is too small does make the squares
// fight, so the test above is a real test of the depth range.
TEST(Extremes, Task3_NaiveNearPlaneFightsAtFarRange) {
    const FarPlanes f = drawFarPlanes(0.01, 2000.0);
    EXPECT_GT(f.backPixels, (f.frontPixels + f.backPixels) / 10)
        << "with zNear = 0.01 the back square should show through in many pixels; it shows in "
        << f.backPixels
        << ": are the camera's near and far planes reaching the projection "
           "uniform (Task 16.3)?";
}

} // namespace
