// Lab 33 extremes (handouts/README.md): normals of zero length, and a light at the surface. GLSL's
// normalize() of a zero vector is undefined (NaN on Mesa), and a NaN in one pixel of a real
// renderer spreads through every later pass that filters the picture.
#include "support.h"

#include <gtest/gtest.h>

using namespace lab33;
using namespace lab33test;

namespace {

void expectFiniteWithZeroNormals(Shader s, const char* task) {
    const cg::gl::Mesh m = square(glm::vec3(0));
    const cg::Image image = drawn(s, eyeAtOrigin(), m);
    const std::string bad = firstNonFinite(image);
    EXPECT_EQ(bad, "") << "task " << task << " (" << info(s).fragment << "): a normal of zero "
                       << "length gives a pixel that is not a number at " << bad
                       << ": test its length before dividing by it (handout, Extremes; §33.5)";
}

// Without a normal, a surface can take no light from a direction: each shader shows its
// fallback (handout, "Extremes"), exactly.
void expectZeroNormalsGive(Shader s, const char* task, const glm::vec3& expected, float within,
                           const char* what) {
    expectFiniteWithZeroNormals(s, task);
    const cg::gl::Mesh m = square(glm::vec3(0));
    const glm::vec3 centre = drawn(s, eyeAtOrigin(), m).rgb(kTiny / 2, kTiny / 2);
    EXPECT_NEAR(glm::length(centre - expected), 0.0f, within)
        << "task " << task << ": a surface without a normal shows " << what << " (" << expected.r
        << ", " << expected.g << ", " << expected.b << "), not (" << centre.r << ", " << centre.g
        << ", " << centre.b << ") (handout, Extremes; §33.5)";
}

const Params kDefaults = eyeAtOrigin();

TEST(Extremes, Task2_GouraudZeroNormalsGiveAmbientOnly) {
    expectZeroNormalsGive(Shader::Gouraud, "33.2", kDefaults.ambient * kDefaults.kd, 1e-4f,
                          "the ambient term alone");
}
TEST(Extremes, Task3_PhongZeroNormalsGiveAmbientOnly) {
    expectZeroNormalsGive(Shader::Phong, "33.3", kDefaults.ambient * kDefaults.kd, 1e-4f,
                          "the ambient term alone");
}
TEST(Extremes, Task4_MirrorZeroNormalsGiveAmbientOnly) {
    expectZeroNormalsGive(Shader::EnvMap, "33.4", kDefaults.ambient * kDefaults.kd, 1e-4f,
                          "the ambient term alone (it reflects nothing)");
}
TEST(Extremes, Task5_ToonZeroNormalsGiveInk) {
    expectZeroNormalsGive(Shader::Toon, "33.5", glm::vec3(0), 1e-4f, "ink");
}
// The renderer's cool and warm tones for the default kd (renderer.cpp), halfway between.
TEST(Extremes, Task5_GoochZeroNormalsGiveTheMiddleTone) {
    const glm::vec3 cool = glm::vec3(0, 0, 0.4f) + 0.2f * kDefaults.kd;
    const glm::vec3 warm = glm::vec3(0.4f, 0.4f, 0) + 0.6f * kDefaults.kd;
    expectZeroNormalsGive(Shader::Gooch, "33.5", 0.5f * (cool + warm), 1e-4f,
                          "the tone halfway between cool and warm, t = 1/2");
}
// The square is nearer than detailNear, so D = 1; n.l = 0 without a normal: the texture's
// corner. Its texels sit at the centres of their cells, so the corner texel is 1.6% haze: the
// bound allows for that (the next tone up is 0.3 away).
TEST(Extremes, Task6_XToonZeroNormalsGiveTheDarkestTone) {
    expectZeroNormalsGive(Shader::XToon, "33.6", xtoonTexel(0.0f, 1.0f), 0.03f,
                          "the darkest tone at full detail, the texture at (0, 1)");
}

// The light exactly on a vertex: the vector to the light is zero there, and normalizing it
// is 0/0. The vertex's colour spreads over every triangle that shares it.
TEST(Extremes, Task2_LightOnAVertexStaysFinite) {
    Params p = eyeAtOrigin();
    p.lightWorld = glm::vec3(1, 1, -2); // the square's top-right corner
    const cg::gl::Mesh m = square(glm::vec3(0, 0, 1));
    const cg::Image image = drawn(Shader::Gouraud, p, m);
    const std::string bad = firstNonFinite(image);
    EXPECT_EQ(bad, "") << "task 33.2: with the light on a vertex, the vector to it has length "
                          "0 and normalizing it gives a pixel that is not a number at "
                       << bad << "; choose a direction (the normal) when it is that short "
                       << "(handout, Extremes; §33.4)";
}

// The light a hair above the surface, per fragment: n.l swings from 1 under the light to
// nearly 0 a pixel away, and every pixel must stay finite and within what Blinn-Phong can
// return (ambient kd + kd + ks, with a white light).
TEST(Extremes, Task3_LightOnTheSurfaceStaysBounded) {
    Params p = eyeAtOrigin();
    p.lightWorld = glm::vec3(0.0f, 0.0f, -1.999f); // a millimetre above the square's centre
    const cg::gl::Mesh m = square(glm::vec3(0, 0, 1));
    const cg::Image image = drawn(Shader::Phong, p, m);
    EXPECT_EQ(firstNonFinite(image), "")
        << "task 33.3: the light on the surface gives pixels that are not numbers "
           "(handout, Extremes; §33.5)";
    const glm::vec3 most = p.ambient * p.kd + p.kd + p.ks;
    for (int y = 0; y < kTiny; ++y)
        for (int x = 0; x < kTiny; ++x) {
            const glm::vec3 c = image.rgb(x, y);
            ASSERT_TRUE(c.r <= most.r + 1e-3f && c.g <= most.g + 1e-3f && c.b <= most.b + 1e-3f)
                << "task 33.3: pixel (" << x << ", " << y << ") is " << c.r << ", " << c.g << ", "
                << c.b << ", more than ambient + diffuse + specular can give (§33.5)";
        }
}

} // namespace
