// Hidden variants of lab 06-scene-graph-3d (instructor only: left out of the student release).
// A robot arm built in code, not from the lab's scene files, so that a submission tuned to the
// camel fails: one link component reused at three joints, each turned about its own axis.
#include "../support.h"

using namespace s3test;

namespace {

// A base, then three links; each link is a component holding its mesh and the next link, so
// the joints turn with everything beyond them (§6.6.2).
Scene robot(double shoulder, double elbow, double wrist) {
    Scene s;
    s.camera.position = {3.0, 2.9, 4.4};
    s.camera.target = {0.4, 1.7, 0.0};
    s.camera.verticalFovDegrees = 45;
    s.camera.zNear = 0.01;
    s.lighting.ambient = Colour(0.15);
    s.lighting.directional.push_back({{-0.3, -1.0, -0.6}, {0.8, 0.8, 0.75}});
    s.lighting.point.push_back({{2, 3, 2}, {0.4, 0.4, 0.5}, 1, 0.05, 0.02});
    Material steel;
    steel.diffuse = {0.55, 0.6, 0.7};
    steel.specular = Colour(0.6);
    steel.specularPower = 35;
    Material paint;
    paint.diffuse = {0.85, 0.45, 0.1};
    paint.specular = Colour(0.3);
    paint.specularPower = 10;
    s.materials = {steel, paint};
    s.meshes = {cylinderMesh(16, true), sphereMesh(16, 8, true), boxMesh(false)};
    // Component 0: the hand, a box. Component k (1..3): a link of length 1 along its y, its
    // joint ball at the bottom, the next component at its top turned by that joint's angle.
    Part hand = meshPart(2, place({0.15, 0.1, 0.25}, {0, 1, 0}, 0, {0, 0.1, 0}));
    s.graph.components.push_back({"hand", {hand}});
    const double angles[3] = {wrist, elbow, shoulder};
    for (int k = 1; k <= 3; ++k) {
        Part tube = meshPart(0, place({0.08, 0.5, 0.08}, {0, 1, 0}, 0, {0, 0.5, 0}));
        Part joint = meshPart(1, place({0.13, 0.13, 0.13}, {0, 1, 0}, 0, {0, 0, 0}));
        joint.material = 1;
        Part next = usePart(k - 1, place({1, 1, 1}, {0, 0, 1}, angles[k - 1], {0, 1, 0}));
        if (k == 1) next.transform = place({1, 1, 1}, {0, 1, 0}, angles[0], {0, 1, 0});
        s.graph.components.push_back({"link" + std::to_string(k), {tube, joint, next}});
    }
    Part base = meshPart(2, place({0.5, 0.1, 0.5}, {0, 1, 0}, 0, {0, 0.1, 0}));
    base.material = 1;
    s.graph.components.push_back(
        {"robot", {base, usePart(3, place({1, 1, 1}, {0, 0, 1}, 0, {0, 0.2, 0}))}});
    s.graph.root = 4;
    return s;
}

TEST(Hidden, Task2_RobotArmJoints) {
    const Scene s = robot(-30, 50, 70);
    const std::vector<Instance> got = flatten(s.graph);
    ASSERT_EQ(got.size(), 1u + 3u * 2u + 1u);
    // The hand's world matrix, as GLM's product from the root down.
    glm::dmat4 w = glmLocal(place({1, 1, 1}, {0, 0, 1}, 0, {0, 0.2, 0}));  // robot -> link3
    w = w * glmLocal(place({1, 1, 1}, {0, 0, 1}, -30, {0, 1, 0}));         // link3 -> link2
    w = w * glmLocal(place({1, 1, 1}, {0, 0, 1}, 50, {0, 1, 0}));          // link2 -> link1
    w = w * glmLocal(place({1, 1, 1}, {0, 1, 0}, 70, {0, 1, 0}));          // link1 -> hand
    w = w * glmLocal(place({0.15, 0.1, 0.25}, {0, 1, 0}, 0, {0, 0.1, 0})); // the hand's box
    EXPECT_EQ(got.back().mesh, 2);
    EXPECT_LE(maxDifference(got.back().world, w), 1e-12)
        << "the hand is not where the joints put it: world = parent * local, root first (§6.6.3)";
    // The wrist's ball (instance 6): one link above the elbow at (0, 1.2, 0), along the
    // elbow's link turned by -30 degrees about z.
    const glm::dvec3 elbow(got[6].world * glm::dvec4(0, 0, 0, 1));
    const double a = glm::radians(-30.0);
    EXPECT_TRUE(near(elbow, {-std::sin(a), 1.2 + std::cos(a), 0}, 1e-12))
        << "the wrist at " << str(elbow);
}

TEST(Hidden, Task6_RobotPhong) {
    cg::testing::expectMatchesReferenceIn(
        CG_LAB_HIDDEN_REF_DIR, "robot_phong", picture(robot(-30, 50, 70), Shading::Phong),
        "the robot arm differs: check the Unit tests first", cg::testing::labThresholds());
}

TEST(Hidden, Task6_RobotGouraud) {
    cg::testing::expectMatchesReferenceIn(
        CG_LAB_HIDDEN_REF_DIR, "robot_gouraud", picture(robot(20, -60, 10), Shading::Gouraud),
        "the robot arm differs: check the Unit tests first", cg::testing::labThresholds());
}

} // namespace
