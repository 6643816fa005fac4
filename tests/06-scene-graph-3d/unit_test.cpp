// Lab 06-scene-graph-3d: unit tests and pictures, by task. Expected values come from GLM's own
// matrices in double, from closed forms, and from the formula of scene_graph.h written out
// (support.h); the pictures from tests/06-scene-graph-3d/ref/.
#include "support.h"

using namespace s3test;

namespace {

// ---------------------------------------------------------------- Task 06.1

TEST(Unit, Task1_HandWorkedPoint) {
    // Scale x by 2, turn 90 degrees about z, move by (1, 0, 0): (1, 0, 0) -> (2, 0, 0) ->
    // (0, 2, 0) -> (1, 2, 0).
    const glm::dmat4 m = localMatrix(place({2, 1, 1}, {0, 0, 1}, 90, {1, 0, 0}));
    const glm::dvec3 p(m * glm::dvec4(1, 0, 0, 1));
    EXPECT_TRUE(near(p, {1, 2, 0}, 1e-12))
        << "(1, 0, 0) went to " << str(p) << ", not (1, 2, 0): the order is translate * rotate * "
        << "scale, so the scale acts first and the translation last (§6.6.3). (3, 0, 0) or "
        << "(0, 3, 0) means the scale or the translation was applied in the wrong place";
}

TEST(Unit, Task1_MatchesGlmProducts) {
    const Transform cases[] = {
        place({1, 1, 1}, {0, 1, 0}, 0, {0, 0, 0}),
        place({0.5, 2, 3}, {1, 2, 3}, 37, {4, -5, 6}),
        place({-1, 1, 1}, {0, 0, 1}, -120, {0.1, 0.2, 0.3}),
        place({1e-3, 1e3, 1}, {1, 1, 0}, 359, {-7, 0, 1e4}),
    };
    for (const Transform& t : cases) {
        const glm::dmat4 want = glmLocal(t);
        const double d = maxDifference(localMatrix(t), want);
        EXPECT_LE(d, kTolerance * std::max(1.0, maxDifference(want, glm::dmat4(0.0))))
            << "not glm::translate * glm::rotate * glm::scale (largest difference " << d
            << "): check the order (scale first), the angle in radians, and the axis (§6.6.3)";
    }
}

TEST(Unit, Task1_AxisNeedNotBeUnit) {
    const glm::dmat4 a = localMatrix(place({1, 1, 1}, {0, 0, 5}, 30, {0, 0, 0}));
    const glm::dmat4 b = localMatrix(place({1, 1, 1}, {0, 0, 1}, 30, {0, 0, 0}));
    EXPECT_LE(maxDifference(a, b), 1e-14)
        << "an axis of length 5 must turn as far as a unit one: normalize it (glm::rotate does)";
}

// ---------------------------------------------------------------- Task 06.2

// Three levels whose transforms do not commute: a base, an arm on it, a hand on the arm.
SceneGraph arm() {
    SceneGraph g;
    g.components.push_back(
        {"hand", {meshPart(2, place({0.5, 0.5, 0.5}, {1, 0, 0}, 90, {0, 1, 0}))}});
    g.components.push_back({"arm",
                            {meshPart(1, place({1, 2, 1}, {0, 1, 0}, 0, {0, 1, 0})),
                             usePart(0, place({1, 1, 1}, {0, 0, 1}, -30, {0, 2, 0}))}});
    g.components.push_back(
        {"base", {meshPart(0), usePart(1, place({2, 1, 1}, {0, 1, 0}, 45, {3, 0, 0}))}});
    g.root = 2;
    return g;
}

TEST(Unit, Task2_WorldIsParentTimesLocal) {
    const SceneGraph g = arm();
    const std::vector<Instance> got = flatten(g);
    ASSERT_EQ(got.size(), 3u) << "the base, the arm and the hand: one instance per mesh part";
    const glm::dmat4 base(1.0);
    const glm::dmat4 armWorld = glmLocal(g.components[2].parts[1].transform);
    const glm::dmat4 handWorld = armWorld * glmLocal(g.components[1].parts[1].transform) *
                                 glmLocal(g.components[0].parts[0].transform);
    const glm::dmat4 want[3] = {base, armWorld * glmLocal(g.components[1].parts[0].transform),
                                handWorld};
    const int meshes[3] = {0, 1, 2};
    for (int i = 0; i < 3; ++i) {
        EXPECT_EQ(got[size_t(i)].mesh, meshes[i]) << "depth first, in the order parts are listed";
        const double d = maxDifference(got[size_t(i)].world, want[i]);
        EXPECT_LE(d, 1e-12) << "instance " << i << ": the world matrix differs by " << d
                            << " from the product parent * local from the root down; local * "
                            << "parent (the wrong order) turns the hand about the wrong point "
                            << "(§6.6.3)";
    }
}

TEST(Unit, Task2_RootWorldComesFirst) {
    const glm::dmat4 root =
        glm::rotate(glm::translate(glm::dmat4(1.0), {0, 0, -4.0}), 0.3, glm::dvec3(1, 0, 0));
    const std::vector<Instance> plain = flatten(arm()), moved = flatten(arm(), root);
    ASSERT_EQ(plain.size(), moved.size());
    for (size_t i = 0; i < plain.size(); ++i)
        EXPECT_LE(maxDifference(moved[i].world, root * plain[i].world), 1e-12)
            << "rootWorld is the leftmost factor of every world matrix";
}

TEST(Unit, Task2_ReusedComponentAppearsEachTime) {
    // A table: one leg component used at four corners, its foot one mesh part below the hip.
    SceneGraph g;
    g.components.push_back({"leg", {meshPart(7, place({0.1, 1, 0.1}, {0, 1, 0}, 0, {0, -1, 0}))}});
    Component table{"table", {meshPart(3)}};
    for (glm::dvec3 corner :
         {glm::dvec3(1, 2, 1), glm::dvec3(-1, 2, 1), glm::dvec3(-1, 2, -1), glm::dvec3(1, 2, -1)})
        table.parts.push_back(usePart(0, place({1, 1, 1}, {0, 1, 0}, 0, corner)));
    g.components.push_back(table);
    g.root = 1;
    const std::vector<Instance> got = flatten(g);
    ASSERT_EQ(got.size(), 5u) << "the top and the leg four times: a reused component is walked "
                                 "once for every use (§6.6.4)";
    EXPECT_EQ(got[0].mesh, 3);
    for (size_t i = 1; i < 5; ++i) {
        EXPECT_EQ(got[i].mesh, 7);
        const glm::dvec3 hip(got[i].world * glm::dvec4(0, 1, 0, 1)); // the leg's top
        EXPECT_NEAR(hip.y, 2.0, 1e-12) << "leg " << i << "'s top is not at the corner";
        EXPECT_NEAR(std::abs(hip.x) + std::abs(hip.z), 2.0, 1e-12);
    }
}

TEST(Unit, Task2_CamelStandsOnTheGround) {
    // data/camel.scene: 2 parts of the world and two camels of 4 parts, a head of 3 and four
    // legs of 4; every hoof's sole (the hoof box's y = -1 face) on y = 0.
    const Scene s = dataScene("camel.scene");
    const std::vector<Instance> got = flatten(s.graph);
    EXPECT_EQ(got.size(), 2u + 2u * (4u + 3u + 4u * 4u));
    int hooves = 0;
    for (const Instance& i : got) {
        if (s.meshes[size_t(i.mesh)].name != "hoof") continue;
        ++hooves;
        const glm::dvec3 sole(i.world * glm::dvec4(0, -1, 0, 1));
        EXPECT_NEAR(sole.y, 0.0, 1e-12) << "a hoof at " << str(sole) << ", not on the ground";
    }
    EXPECT_EQ(hooves, 8) << "two camels, four legs each";
}

// ---------------------------------------------------------------- Task 06.3

TEST(Unit, Task3_CarriesCrossProducts) {
    // The cofactor matrix N of M has N (a x b) = (M a) x (M b): a triangle's normal after the
    // transform is N times its normal before.
    const glm::dmat4 w = glmLocal(place({0.5, 2, -3}, {1, 2, 3}, 40, {1, 2, 3}));
    const glm::dmat3 n = normalMatrix(w), m(w);
    const glm::dvec3 a(1, 0.5, -0.25), b(-0.3, 2, 1);
    const glm::dvec3 want = glm::cross(m * a, m * b), got = n * glm::cross(a, b);
    EXPECT_TRUE(near(got, want, 1e-12 * glm::length(want)))
        << "N (a x b) is " << str(got) << ", (M a) x (M b) is " << str(want)
        << ": N is the cofactor matrix, det(M) times the inverse transpose; its columns are "
           "m1 x m2, m2 x m0 and m0 x m1 (§10.12)";
}

TEST(Unit, Task3_AgreesWithInverseTranspose) {
    // Where M is invertible with det > 0, N n points where GLM's inverse transpose takes n.
    const glm::dmat4 w = glmLocal(place({3, 0.2, 1.5}, {0, 1, 1}, 65, {-2, 0, 9}));
    const glm::dmat3 glmN = glm::inverseTranspose(glm::dmat3(w));
    for (glm::dvec3 n : {glm::dvec3(1, 0, 0), glm::dvec3(0, 1, 0), glm::dvec3(0.6, 0, 0.8)}) {
        const glm::dvec3 got = transformNormal(normalMatrix(w), n);
        const glm::dvec3 want = glm::normalize(glmN * n);
        EXPECT_TRUE(near(got, want, 1e-12))
            << str(n) << " went to " << str(got) << ", not " << str(want)
            << " (glm::inverseTranspose): normals are carried by the inverse transpose, not "
               "by the matrix itself, once the scale is not uniform (§10.12)";
    }
}

TEST(Unit, Task3_EllipsoidNormals) {
    // The unit sphere scaled by (a, b, c) and turned: at the image of p its outward normal is
    // R (p.x / a, p.y / b, p.z / c), made unit (the gradient of the ellipsoid's equation).
    const glm::dvec3 s(2.0, 0.5, 1.25);
    const Transform t = place(s, {1, 1, 0}, 25, {0, 3, 0});
    const glm::dmat4 w = glmLocal(t);
    const glm::dmat3 rotate(glm::rotate(glm::dmat4(1.0), glm::radians(25.0), glm::dvec3(1, 1, 0)));
    const Mesh sphere = sphereMesh(16, 8, true);
    double worst = 0;
    for (const glm::dvec3& p : sphere.positions) {
        const glm::dvec3 want = glm::normalize(rotate * (p / s));
        worst = std::max(worst, glm::length(transformNormal(normalMatrix(w), p) - want));
    }
    EXPECT_LE(worst, 1e-12) << "the normals of a scaled sphere are off by up to " << worst
                            << ": carried by the matrix itself, a normal leans with the "
                               "stretch instead of against it; use the inverse transpose "
                               "(its cofactor matrix) (§10.12)";
}

TEST(Unit, Task3_TranslationLeavesNormalsAlone) {
    const glm::dmat4 w = glm::translate(glm::dmat4(1.0), {5.0, -7.0, 100.0});
    EXPECT_TRUE(near(transformNormal(normalMatrix(w), {0, 0, 1}), {0, 0, 1}))
        << "a normal is a direction: only the upper-left 3 x 3 block carries it";
    const glm::dvec3 n =
        transformNormal(normalMatrix(glm::scale(glm::dmat4(1.0), {3.0, 3.0, 3.0})), {0.6, 0.8, 0});
    EXPECT_NEAR(glm::length(n), 1.0, 1e-14) << "transformNormal must return a unit normal";
}

// ---------------------------------------------------------------- Task 06.4

TEST(Unit, Task4_FaceNormalIsCounterClockwise) {
    EXPECT_TRUE(near(faceNormal({0, 0, 0}, {2, 0, 0}, {0, 3, 0}), {0, 0, 1}))
        << "(p1 - p0) x (p2 - p0), made unit: counter-clockwise from the front is +z here";
    EXPECT_TRUE(near(faceNormal({0, 0, 0}, {0, 3, 0}, {2, 0, 0}), {0, 0, -1}));
    EXPECT_TRUE(near(faceNormal({1, 1, 1}, {1, 1, 5}, {1, 3, 1}), {-1, 0, 0}));
}

TEST(Unit, Task4_SmoothNormalsWeighByArea) {
    // Vertex 0 is in a big triangle in z = 0 (twice its area: 16) and a small one in x = 0
    // (twice its area: 1): their unnormalized normals (0, 0, 16) and (-1, 0, 0) sum to
    // (-1, 0, 16). Unweighted, the unit normals would sum to (-1, 0, 1): 45 degrees off.
    const std::vector<glm::dvec3> p = {{0, 0, 0}, {4, 0, 0}, {0, 4, 0}, {0, 0, 1}, {0, 1, 0}};
    const std::vector<glm::ivec3> t = {{0, 1, 2}, {0, 3, 4}};
    const std::vector<glm::dvec3> n = vertexNormals(p, t);
    ASSERT_EQ(n.size(), p.size());
    const glm::dvec3 want = glm::normalize(glm::dvec3(-1, 0, 16));
    EXPECT_TRUE(near(n[0], want, 1e-12))
        << "vertex 0's normal is " << str(n[0]) << ", not " << str(want)
        << ": sum the unnormalized face normals (each weighs by its area); summing unit "
           "normals gives (-1, 0, 1) / sqrt 2 (§6.3.2)";
    EXPECT_TRUE(near(n[1], {0, 0, 1})) << "a vertex in one triangle takes its normal";
    EXPECT_TRUE(near(n[3], {-1, 0, 0}));
}

TEST(Unit, Task4_SmoothNormalsAreUnit) {
    const Mesh box = boxMesh(true); // 8 shared corners, each in three faces
    const std::vector<glm::dvec3> n = vertexNormals(box.positions, box.triangles);
    ASSERT_EQ(n.size(), 8u);
    for (size_t i = 0; i < 8; ++i) {
        EXPECT_NEAR(glm::length(n[i]), 1.0, 1e-14)
            << "vertex " << i << ": the sum of face normals must be normalized (§6.3.2)";
        // Each face's share is one or two of its triangles, so the normal leans off the
        // diagonal, but it points out of all three faces.
        EXPECT_TRUE(n[i].x * box.positions[i].x > 0.2 && n[i].y * box.positions[i].y > 0.2 &&
                    n[i].z * box.positions[i].z > 0.2)
            << "corner " << str(box.positions[i]) << " has normal " << str(n[i])
            << ": a shared corner of a cube faces out of its three faces";
    }
}

TEST(Unit, Task4_SphereNormalsApproachTheRadius) {
    // On the smooth sphere mesh each vertex normal is close to the exact normal p / |p|: by
    // symmetry it lies in the plane of the axis and the vertex, and it tilts by at most a
    // fraction of a stack's angle: under 0.03 radians at 48 x 24 (0.022, next to the poles).
    const Mesh sphere = sphereMesh(48, 24, true);
    const std::vector<glm::dvec3> n = vertexNormals(sphere.positions, sphere.triangles);
    ASSERT_EQ(n.size(), sphere.positions.size());
    double worst = 0;
    for (size_t i = 0; i < n.size(); ++i)
        worst = std::max(worst, std::acos(std::min(1.0, glm::dot(n[i], sphere.positions[i]))));
    EXPECT_LE(worst, 0.03) << "the smooth sphere's normals are up to " << worst
                           << " radians from the exact ones: check the sum and its sign "
                              "(counter-clockwise faces point out) (§6.3.2)";
}

TEST(Unit, Task4_FacetedMeshGetsFaceNormals) {
    // The faceted box's faces share no vertices, so each vertex takes its own face's normal.
    const Mesh box = boxMesh(false);
    const std::vector<glm::dvec3> n = vertexNormals(box.positions, box.triangles);
    ASSERT_EQ(n.size(), box.positions.size());
    for (const glm::ivec3& t : box.triangles)
        for (int k = 0; k < 3; ++k) {
            const glm::dvec3 p = box.positions[size_t(t[0])];
            const glm::dvec3 f =
                faceNormal(p, box.positions[size_t(t[1])], box.positions[size_t(t[2])]);
            EXPECT_TRUE(near(n[size_t(t[k])], f, 1e-12))
                << "a vertex of one face only: its normal is the face's (§6.3.2)";
        }
}

// ---------------------------------------------------------------- Task 06.5

Material plastic() {
    Material m;
    m.diffuse = {0.6, 0.4, 0.2};
    m.specular = {0.5, 0.5, 0.5};
    m.specularPower = 8;
    return m;
}

TEST(Unit, Task5_AmbientReflectsTheDiffuseColour) {
    Lighting l;
    l.ambient = {0.5, 0.25, 1.0};
    const Colour c = reflectance(plastic(), l, {0, 0, 0}, {0, 0, 1}, {0, 0, 5});
    EXPECT_TRUE(near(c, {0.3, 0.1, 0.2}, 1e-15))
        << "with no lights, the colour is ambient * diffuse (per channel): " << str(c)
        << " (§6.5.3)";
}

TEST(Unit, Task5_DiffuseFollowsTheCosine) {
    Material m = plastic();
    m.specular = Colour(0.0);
    Lighting l;
    // Light arriving 60 degrees from the normal: cos = 1/2, whatever the eye.
    l.directional.push_back({{-std::sqrt(3.0), 0.0, -1.0}, {1.0, 1.0, 1.0}});
    for (glm::dvec3 eye : {glm::dvec3(0, 0, 3), glm::dvec3(2, 2, 1)}) {
        const Colour c = reflectance(m, l, {0, 0, 0}, {0, 0, 1}, eye);
        EXPECT_TRUE(near(c, 0.5 * m.diffuse, 1e-15))
            << "diffuse light is colour * diffuse * (n . l), l the unit direction TO the light "
               "(minus the way it travels): got "
            << str(c) << " (§6.5.3)";
    }
}

TEST(Unit, Task5_NothingFromBehind) {
    Lighting l;
    l.directional.push_back({{0.0, 0.2, 1.0}, {1.0, 1.0, 1.0}}); // travelling away from n's side
    const Colour c = reflectance(plastic(), l, {0, 0, 0}, {0, 0, 1}, {0, 0, 1});
    EXPECT_TRUE(near(c, Colour(0.0), 1e-15))
        << "a light behind the surface adds neither diffuse (clamp n . l at 0) nor a highlight: "
        << str(c) << " (§6.5.3)";
}

TEST(Unit, Task5_SpecularAboutTheMirrorDirection) {
    // n = +z, the light towards (1, 0, 1) / sqrt 2: its mirror about n is r = (-1, 0, 1) / sqrt 2.
    Material m = plastic();
    m.diffuse = Colour(0.0);
    Lighting l;
    l.directional.push_back({{-1.0, 0.0, -1.0}, {1.0, 1.0, 1.0}});
    const Colour atMirror = reflectance(m, l, {0, 0, 0}, {0, 0, 1}, {-2, 0, 2});
    EXPECT_TRUE(near(atMirror, m.specular, 1e-14))
        << "an eye along r = 2 (n . l) n - l sees the whole specular colour, got " << str(atMirror)
        << ": check the reflection vector (§6.5.3)";
    // 30 degrees from r, in the plane of n and l: (r . v)^8 = cos^8(30).
    const double a = glm::radians(135.0 - 30.0);
    const Colour off = reflectance(m, l, {0, 0, 0}, {0, 0, 1}, {std::cos(a), 0, std::sin(a)});
    EXPECT_TRUE(near(off, m.specular * std::pow(std::cos(glm::radians(30.0)), 8), 1e-14))
        << "30 degrees from the mirror direction the highlight is specular * cos^power(30): got "
        << str(off)
        << "; l itself, -r or the half vector in place of r move the highlight (§6.5.3)";
    const Colour atLight = reflectance(m, l, {0, 0, 0}, {0, 0, 1}, {2, 0, 2});
    EXPECT_TRUE(near(atLight, Colour(0.0), 1e-14))
        << "an eye beside the light sees no highlight (r . v = 0): wrong reflection vector";
}

TEST(Unit, Task5_PointLightDirectionAndAttenuation) {
    Material m = plastic();
    Lighting l;
    PointLight p;
    p.position = {0, 0, 2};
    p.colour = {0.9, 0.9, 0.9};
    p.constant = 1;
    p.linear = 0.5;
    p.quadratic = 0.25; // at d = 2: 1 + 1 + 1 = 3
    l.point.push_back(p);
    // The light straight above, the eye too: n . l = 1 and r . v = 1.
    const Colour c = reflectance(m, l, {0, 0, 0}, {0, 0, 1}, {0, 0, 4});
    EXPECT_TRUE(near(c, (m.diffuse + m.specular) * 0.3, 1e-14))
        << "a point light's colour divided by C + L d + Q d^2 = 3 here: got " << str(c)
        << " (§6.5.2)";
    // Beside the point: l towards the light, from the point.
    const Colour side = reflectance(m, l, {2, 0, 0}, {0, 0, 1}, {2, 0, 4});
    EXPECT_TRUE(near(side, expectedReflectance(m, l, {2, 0, 0}, {0, 0, 1}, {2, 0, 4}), 1e-14))
        << "l is the unit vector from the point to the light: got " << str(side);
}

TEST(Unit, Task5_LightsAdd) {
    Lighting l;
    l.ambient = {0.1, 0.1, 0.1};
    l.directional.push_back({{0.3, -1.0, -0.5}, {0.5, 0.6, 0.7}});
    l.directional.push_back({{-1.0, -0.2, -0.4}, {0.2, 0.2, 0.2}});
    l.point.push_back({{1.0, 3.0, 2.0}, {0.4, 0.3, 0.2}, 0.5, 0.1, 0.05});
    const glm::dvec3 n = glm::normalize(glm::dvec3(0.2, 1, 0.4)), p(0.5, 0, 0.2), eye(1, 4, 6);
    const Colour c = reflectance(plastic(), l, p, n, eye);
    const Colour want = expectedReflectance(plastic(), l, p, n, eye);
    EXPECT_TRUE(near(c, want, 1e-13))
        << "three lights and the ambient: " << str(c) << ", not " << str(want)
        << ": every light adds its own diffuse and specular terms (§6.5.3)";
}

// ---------------------------------------------------------------- Task 06.6

// A triangle whose corners' normals lean outwards, lit from straight above.
SurfaceSample leaningTriangle(std::array<double, 3> w) {
    SurfaceSample s;
    s.corners = {{{{-1, 0, 0}, glm::normalize(glm::dvec3(-1, 0, 1))},
                  {{1, 0, 0}, glm::normalize(glm::dvec3(1, 0, 1))},
                  {{0, 1, 0.5}, glm::normalize(glm::dvec3(0, 1, 1))}}};
    s.weights = w;
    s.material = plastic();
    s.eye = {0, 0.3, 5};
    return s;
}

Lighting fromAbove() {
    Lighting l;
    l.ambient = {0.1, 0.1, 0.1};
    l.directional.push_back({{0.0, 0.0, -1.0}, {1.0, 1.0, 1.0}});
    return l;
}

TEST(Unit, Task6_FlatIsOneColourPerTriangle) {
    const SurfaceSample s = leaningTriangle({0.2, 0.3, 0.5});
    const glm::dvec3 a = s.corners[0].position, b = s.corners[1].position,
                     d = s.corners[2].position;
    const glm::dvec3 centroid = (a + b + d) / 3.0;
    const glm::dvec3 n = glm::normalize(glm::cross(b - a, d - a));
    const Colour want = expectedReflectance(s.material, fromAbove(), centroid, n, s.eye);
    for (std::array<double, 3> w :
         {std::array<double, 3>{0.2, 0.3, 0.5}, {1, 0, 0}, {0, 0.5, 0.5}}) {
        const Colour got = shade(Shading::Flat, leaningTriangle(w), fromAbove());
        EXPECT_TRUE(near(got, want, 1e-14))
            << "flat shading is the model once per triangle, at its centroid with its face normal "
               "(not the corners' normals): got "
            << str(got) << ", want " << str(want) << " (§6.3.1)";
    }
}

TEST(Unit, Task6_GouraudBlendsTheCornerColours) {
    const Lighting l = fromAbove();
    const std::array<double, 3> w = {0.2, 0.3, 0.5};
    const SurfaceSample s = leaningTriangle(w);
    Colour want(0.0);
    for (size_t k = 0; k < 3; ++k)
        want += w[k] * expectedReflectance(s.material, l, s.corners[k].position,
                                           s.corners[k].normal, s.eye);
    const Colour got = shade(Shading::Gouraud, s, l);
    EXPECT_TRUE(near(got, want, 1e-14))
        << "Gouraud shading lights the three corners with their own normals and blends the "
           "colours by the weights: got "
        << str(got) << ", want " << str(want) << " (§6.3.1)";
    EXPECT_TRUE(
        near(shade(Shading::Gouraud, leaningTriangle({0, 1, 0}), l),
             expectedReflectance(s.material, l, s.corners[1].position, s.corners[1].normal, s.eye),
             1e-14))
        << "at a corner, Gouraud shading is the model at that corner";
}

TEST(Unit, Task6_PhongRenormalizesTheNormal) {
    // Halfway between corners 0 and 1 the blended normal is (0, 0, 1) / sqrt 2: shorter than 1.
    const Lighting l = fromAbove();
    const SurfaceSample s = leaningTriangle({0.5, 0.5, 0});
    const Colour want = expectedReflectance(s.material, l, {0, 0, 0}, {0, 0, 1}, s.eye);
    const Colour got = shade(Shading::Phong, s, l);
    EXPECT_TRUE(near(got, want, 1e-14))
        << "Phong shading blends the normals and makes the result unit again before the model: "
           "got "
        << str(got) << ", want " << str(want)
        << "; not renormalized, the middle of a smooth surface comes out too dark (§33.5)";
}

TEST(Unit, Task6_PhongBlendsThePosition) {
    // A point light near the surface: the lit point is the blended position, not a corner.
    Lighting l;
    l.point.push_back({{0.3, 0.2, 0.6}, {1.0, 1.0, 1.0}, 1, 0, 0});
    const std::array<double, 3> w = {0.2, 0.3, 0.5};
    const SurfaceSample s = leaningTriangle(w);
    glm::dvec3 p(0.0), n(0.0);
    for (size_t k = 0; k < 3; ++k) {
        p += w[k] * s.corners[k].position;
        n += w[k] * s.corners[k].normal;
    }
    const Colour want = expectedReflectance(s.material, l, p, glm::normalize(n), s.eye);
    EXPECT_TRUE(near(shade(Shading::Phong, s, l), want, 1e-14))
        << "the model at the blended position with the blended, renormalized normal (§33.5)";
}

// ---------------------------------------------------------------- Task 06.7

// A 4 x 3 texture whose texel (i, j) is (i, j, 0) / 10: each tells where it is.
Texture numbered(TextureMode mode, double tiles = 1) {
    Texture t;
    t.width = 4;
    t.height = 3;
    for (int j = 0; j < 3; ++j)
        for (int i = 0; i < 4; ++i)
            t.texels.push_back({i / 10.0, j / 10.0, 0.0});
    t.mode = mode;
    t.tiles = tiles;
    return t;
}

TEST(Unit, Task7_StretchCoversTheFaceOnce) {
    const Texture t = numbered(TextureMode::Stretch);
    EXPECT_TRUE(near(texel(t, {0.01, 0.01}), {0.0, 0.2, 0.0}))
        << "(0, 0) is the lower left corner: column 0 of the bottom row, row 2 (§6.4.2)";
    EXPECT_TRUE(near(texel(t, {0.99, 0.99}), {0.3, 0.0, 0.0})) << "(1, 1) is the upper right";
    EXPECT_TRUE(near(texel(t, {0.3, 0.5}), {0.1, 0.1, 0.0}))
        << "u = 0.3 is in column floor(0.3 * 4) = 1; v = 0.5 in row floor((1 - 0.5) * 3) = 1";
    EXPECT_TRUE(near(texel(t, {1.0, 1.0}), {0.3, 0.0, 0.0})) << "u = 1 is the last column";
    EXPECT_TRUE(near(texel(t, {1.7, -0.4}), {0.3, 0.2, 0.0}))
        << "stretched, coordinates past the face keep the nearest edge texel";
}

TEST(Unit, Task7_TileRepeats) {
    const Texture t = numbered(TextureMode::Tile, 3);
    for (glm::dvec2 uv : {glm::dvec2(0.1, 0.05), glm::dvec2(0.3, 0.25), glm::dvec2(0.05, 0.2)}) {
        const Colour once = texel(t, uv);
        for (glm::dvec2 step : {glm::dvec2(1.0 / 3, 0), glm::dvec2(0, 2.0 / 3), glm::dvec2(-1, -1)})
            EXPECT_TRUE(near(texel(t, uv + step), once))
                << "tiled 3 times, the texture repeats every 1/3 of u and v, also below 0 (§6.4.1)";
    }
    EXPECT_TRUE(near(texel(t, {0.1, 0.05}), texel(numbered(TextureMode::Stretch), {0.3, 0.15})))
        << "tile k: (u, v) lands where (k u, k v) does once, less its whole part (§6.4.1)";
}

// ---------------------------------------------------------------- pictures

const char* kPictureHint =
    "the picture differs from the reference: check the Unit.Task* tests first (the world "
    "matrices, the normals, the reflectance, then the shading); diff.png shows where";

TEST(Images, Task2_CamelStructure) {
    // The bare meshes where the graph puts them, drawn by the framework: Tasks 06.1 and 06.2.
    const Scene s = dataScene("camel.scene");
    cg::TriMesh all;
    for (const Instance& i : flatten(s.graph)) {
        const Mesh& m = s.meshes[size_t(i.mesh)];
        const int base = int(all.positions.size());
        for (const glm::dvec3& p : m.positions)
            all.positions.push_back(glm::dvec3(i.world * glm::dvec4(p, 1)));
        for (const glm::ivec3& t : m.triangles)
            all.triangles.push_back(t + base);
    }
    cg::MeshPicture style;
    style.width = kPictureWidth;
    style.height = kPictureHeight;
    style.edges = false; // edges of a few pixels decide on a hair; the placement is what counts
    style.background = glm::vec3(kBackground);
    cg::testing::expectMatchesReference("structure", cg::renderMesh(all, s.camera, style),
                                        "the parts are not where the scene graph puts them: "
                                        "check Unit.Task1_* and Unit.Task2_* (§6.6)");
}

TEST(Images, Task6_CamelFlat) {
    cg::testing::expectMatchesReference("flat", picture(dataScene("camel.scene"), Shading::Flat),
                                        kPictureHint);
}

TEST(Images, Task6_CamelGouraud) {
    cg::testing::expectMatchesReference(
        "gouraud", picture(dataScene("camel.scene"), Shading::Gouraud), kPictureHint);
}

TEST(Images, Task6_CamelPhong) {
    cg::testing::expectMatchesReference("phong", picture(dataScene("camel.scene"), Shading::Phong),
                                        kPictureHint);
}

TEST(Images, Task6_FacetedAndSmoothShapes) {
    cg::testing::expectMatchesReference(
        "shapes", picture(dataScene("shapes.scene"), Shading::Gouraud), kPictureHint);
}

} // namespace
