// Lab 06-scene-graph-3d: the edges of the input domain (course page: deep hierarchies, zero
// scale), each test naming the failure it guards against.
#include "support.h"

#include <complex>

using namespace s3test;

namespace {

bool finite(const glm::dvec3& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// Guards against: precision lost down a deep hierarchy (world matrices accumulated in float,
// or rebuilt by a long chain of inverses). A chain of 1000 components, each its parent's mesh
// plus the next component moved by one unit and turned by theta = 2 pi / 1000 about z: the
// mesh k levels down sits at sum_{j<k} (cos j theta, sin j theta, 0), the closed form
// (1 - e^{i k theta}) / (1 - e^{i theta}), and is turned by k theta.
TEST(Extremes, Task2_ThousandDeepChainStaysPrecise) {
    constexpr int kDepth = 1000;
    const double theta = 360.0 / kDepth;
    SceneGraph g;
    g.components.push_back({"c0", {meshPart(0)}});
    for (int k = 1; k <= kDepth; ++k)
        g.components.push_back(
            {"c" + std::to_string(k),
             {meshPart(0), usePart(k - 1, place({1, 1, 1}, {0, 0, 1}, theta, {1, 0, 0}))}});
    g.root = kDepth;
    const std::vector<Instance> got = flatten(g);
    ASSERT_EQ(got.size(), size_t(kDepth + 1));
    // The same chain composed in float, as a renderer that keeps float matrices would.
    glm::mat4 inFloat(1.0f);
    const glm::mat4 stepFloat(glmLocal(place({1, 1, 1}, {0, 0, 1}, theta, {1, 0, 0})));
    double worstDouble = 0, worstFloat = 0;
    using C = std::complex<long double>;
    const C turn = std::polar(1.0L, 2.0L * std::numbers::pi_v<long double> / kDepth);
    C power = 1.0L; // e^{i k theta}
    for (int k = 0; k <= kDepth; ++k) {
        const C exact = (1.0L - power) / (1.0L - turn);
        const glm::dvec3 origin(got[size_t(k)].world * glm::dvec4(0, 0, 0, 1));
        const glm::dvec3 axisX(got[size_t(k)].world * glm::dvec4(1, 0, 0, 0));
        const double e =
            std::max(std::hypot(origin.x - double(exact.real()), origin.y - double(exact.imag())),
                     std::hypot(axisX.x - double(power.real()), axisX.y - double(power.imag())));
        worstDouble = std::max(worstDouble, e);
        const glm::vec4 f = inFloat * glm::vec4(0, 0, 0, 1);
        worstFloat =
            std::max(worstFloat, double(std::hypot(f.x - exact.real(), f.y - exact.imag())));
        inFloat = inFloat * stepFloat;
        power *= turn;
    }
    EXPECT_LE(worstDouble, 1e-10)
        << "1000 levels down the world matrices are off by " << worstDouble
        << " (the same chain in float: " << worstFloat
        << "): compose in double, each level once, parent * local (§6.6.3)";
    std::ostringstream both;
    both << "double " << worstDouble << ", float " << worstFloat;
    RecordProperty("largest_error", both.str());
}

// Guards against: a reused component copied when the graph is flattened the first time, so an
// edit to it shows on one use only (or none).
TEST(Extremes, Task2_ComponentEditedOnceIsSeenEverywhere) {
    Scene s = dataScene("camel.scene");
    int leg = -1;
    for (size_t c = 0; c < s.graph.components.size(); ++c)
        if (s.graph.components[c].name == "leg") leg = int(c);
    ASSERT_GE(leg, 0);
    const size_t before = flatten(s.graph).size();
    // Longer hooves: one edit to the leg component, seen by all eight legs of both camels.
    s.graph.components[size_t(leg)].parts[3].transform.scale.z = 0.3;
    const std::vector<Instance> after = flatten(s.graph);
    ASSERT_EQ(after.size(), before);
    int longer = 0;
    for (const Instance& i : after)
        if (s.meshes[size_t(i.mesh)].name == "hoof")
            longer += glm::length(glm::dvec3(i.world[2])) > 0.29 * 0.5; // the calf is half size
    EXPECT_EQ(longer, 8) << "the edited leg shows in " << longer
                         << " of 8 legs: flatten must walk the components as they are now (§6.6.4)";
}

// Guards against: NaN normals from a zero scale (the inverse transpose of a singular matrix
// is infinite). Scaled to nothing in y, a sphere is a flat disc: the cofactor matrix turns
// every normal to +y or -y (or zero at the rim), finite all the same.
TEST(Extremes, Task3_ZeroScaleGivesNoNaNNormals) {
    const Mesh sphere = sphereMesh(12, 6, true);
    for (glm::dvec3 scale : {glm::dvec3(1, 0, 1), glm::dvec3(0, 0, 2), glm::dvec3(0, 0, 0)}) {
        const glm::dmat3 n = normalMatrix(glmLocal(place(scale, {1, 0, 0}, 20, {0, 1, 0})));
        for (int c = 0; c < 3; ++c)
            ASSERT_TRUE(finite(n[c])) << "scale " << str(scale) << ": the normal matrix is not "
                                      << "finite; use the cofactor matrix, not the inverse "
                                         "transpose (§10.12)";
        for (const glm::dvec3& p : sphere.positions) {
            const glm::dvec3 m = transformNormal(n, p);
            ASSERT_TRUE(finite(m)) << "scale " << str(scale) << ": a NaN normal";
            const double length = glm::length(m);
            EXPECT_TRUE(length == 0.0 || std::abs(length - 1.0) < 1e-12)
                << "a carried normal is unit, or zero where nothing is left: " << length;
        }
    }
    const glm::dmat3 flat = normalMatrix(glm::scale(glm::dmat4(1.0), {1.0, 0.0, 1.0}));
    EXPECT_TRUE(near(transformNormal(flat, glm::normalize(glm::dvec3(1, 1, 1))), {0, 1, 0}))
        << "a disc squashed flat in y faces +y everywhere";
}

// Guards against: a NaN pixel (magenta in the picture) where a part is scaled to nothing.
TEST(Extremes, Task6_ZeroScalePartDrawsNoNaN) {
    Scene s = dataScene("shapes.scene");
    int shapes = s.graph.root;
    s.graph.components[size_t(shapes)].parts[2].transform.scale = {0.4, 0.0, 0.4}; // a flat box
    s.graph.components[size_t(shapes)].parts[4].transform.scale = {0.0, 0.0, 0.0};
    for (Shading how : {Shading::Flat, Shading::Gouraud, Shading::Phong}) {
        const cg::Image img = picture(s, how, 64, 48);
        int bad = 0;
        for (int y = 0; y < img.height; ++y)
            for (int x = 0; x < img.width; ++x)
                bad += img.rgb(x, y) == glm::vec3(1, 0, 1);
        EXPECT_EQ(bad, 0) << bad << " NaN pixels (magenta) with zero-scaled parts";
    }
}

// Guards against: a NaN normal from a triangle of no area, or a vertex in none.
TEST(Extremes, Task4_DegenerateTrianglesGiveZeroNotNaN) {
    EXPECT_EQ(faceNormal({1, 1, 1}, {2, 2, 2}, {3, 3, 3}), glm::dvec3(0.0))
        << "a triangle on a line has no normal: zero, not NaN";
    EXPECT_EQ(faceNormal({1, 1, 1}, {1, 1, 1}, {1, 1, 1}), glm::dvec3(0.0));
    const std::vector<glm::dvec3> p = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {5, 5, 5}};
    const std::vector<glm::dvec3> n = vertexNormals(p, {{0, 1, 2}});
    ASSERT_EQ(n.size(), 4u);
    for (const glm::dvec3& v : n)
        EXPECT_EQ(v, glm::dvec3(0.0)) << "vertices in no triangle of any area get zero, not NaN";
}

// Guards against: a flipped normal where a mirror (a negative scale) turns the faces inside
// out: the cofactor matrix turns the normal with the faces, so it still points out.
TEST(Extremes, Task3_MirrorKeepsNormalsOutward) {
    const glm::dmat4 mirror = glm::scale(glm::dmat4(1.0), {-1.0, 1.0, 1.0});
    const Mesh box = boxMesh(false);
    for (const glm::ivec3& t : box.triangles) {
        glm::dvec3 q[3];
        for (int k = 0; k < 3; ++k)
            q[k] = glm::dvec3(mirror * glm::dvec4(box.positions[size_t(t[k])], 1));
        const glm::dvec3 before =
            glm::normalize(glm::cross(box.positions[size_t(t[1])] - box.positions[size_t(t[0])],
                                      box.positions[size_t(t[2])] - box.positions[size_t(t[0])]));
        const glm::dvec3 carried = transformNormal(normalMatrix(mirror), before);
        const glm::dvec3 wound = glm::normalize(glm::cross(q[1] - q[0], q[2] - q[0]));
        EXPECT_TRUE(near(carried, wound, 1e-12))
            << "mirrored, the carried normal " << str(carried) << " disagrees with the mirrored "
            << "triangle's own " << str(wound) << " (the cofactor matrix keeps them together)";
    }
}

// Guards against: NaN from a light at the lit point, or from a zero normal.
TEST(Extremes, Task5_LightAtThePointAndZeroNormal) {
    Material m;
    m.specular = Colour(0.5);
    m.specularPower = 20;
    Lighting l;
    l.ambient = Colour(0.2);
    l.point.push_back({{1, 2, 3}, Colour(1.0), 1, 0, 0});
    const Colour at = reflectance(m, l, {1, 2, 3}, {0, 0, 1}, {0, 0, 9});
    EXPECT_TRUE(finite(at)) << "a point light exactly at the point: " << str(at);
    const Colour none = reflectance(m, l, {0, 0, 0}, {0, 0, 0}, {0, 0, 9});
    EXPECT_TRUE(near(none, l.ambient * m.diffuse, 1e-15))
        << "a zero normal (a part scaled to nothing) gets the ambient light only: " << str(none);
}

// Guards against: a highlight at grazing light (n . l = 0 exactly) or a negative power base.
TEST(Extremes, Task5_GrazingLightAddsNothing) {
    Material m;
    m.diffuse = Colour(0.5);
    m.specular = Colour(1.0);
    m.specularPower = 0.5; // a fractional power of a negative r . v would be NaN
    Lighting l;
    l.directional.push_back({{-1.0, 0.0, 0.0}, Colour(1.0)});
    const Colour c = reflectance(m, l, {0, 0, 0}, {0, 0, 1}, {-1, 0, 0.01});
    EXPECT_TRUE(near(c, Colour(0.0), 1e-15)) << "light along the surface adds nothing: " << str(c);
    l.directional[0].direction = {-1.0, 0.0, -1.0};
    const Colour back = reflectance(m, l, {0, 0, 0}, {0, 0, 1}, {1, 0, 0.01}); // r . v < 0
    EXPECT_TRUE(finite(back)) << "clamp r . v at 0 before the power: " << str(back);
}

// Guards against: an index past the texture from a coordinate far outside [0, 1] or exactly on
// a tile's edge.
TEST(Extremes, Task7_FarAndEdgeCoordinates) {
    Texture t;
    t.width = 2;
    t.height = 2;
    t.texels = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1}};
    t.mode = TextureMode::Tile;
    t.tiles = 4;
    for (glm::dvec2 uv : {glm::dvec2(1e9 + 0.01, -1e9 - 0.01), glm::dvec2(0.25, 0.5),
                          glm::dvec2(-0.25, 1.0), glm::dvec2(-1e-17, 1 - 1e-17)}) {
        const Colour c = texel(t, uv);
        EXPECT_TRUE(c == t.texels[0] || c == t.texels[1] || c == t.texels[2] || c == t.texels[3])
            << "(" << uv.x << ", " << uv.y << "): not one of the texels";
    }
    t.mode = TextureMode::Stretch;
    EXPECT_EQ(texel(t, {-1e300, 1e300}), t.texels[0]) << "far off the upper left corner";
    EXPECT_EQ(texel(t, {1e300, -1e300}), t.texels[3]) << "far off the lower right corner";
}

// Guards against: a crash on a graph that draws nothing.
TEST(BadInput, Task2_NoRootDrawsNothing) {
    SceneGraph g;
    g.components.push_back({"lonely", {meshPart(0)}});
    EXPECT_TRUE(flatten(g).empty()) << "a graph with no root (-1) draws nothing";
}

// Guards against: a part's axis of zero length turning to NaN when it is not turned at all.
TEST(BadInput, Task1_ZeroAngleIgnoresTheAxis) {
    const glm::dmat4 m = localMatrix(place({2, 2, 2}, {0, 0, 0}, 0, {1, 2, 3}));
    EXPECT_LE(maxDifference(
                  m, glm::scale(glm::translate(glm::dmat4(1.0), {1.0, 2.0, 3.0}), {2.0, 2.0, 2.0})),
              1e-15)
        << "an angle of 0 is no rotation whatever the axis (a zero axis normalized is NaN)";
}

} // namespace
