// Lab 33 unit tests: the C++ of task 33.1, checked by what the matrices must do.
#include "shading.h"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

using namespace lab33;

namespace {

glm::mat4 squashedModelView() {
    glm::mat4 m = glm::lookAt(glm::vec3(1, 2, 3), glm::vec3(0), glm::vec3(0, 1, 0));
    m = glm::rotate(m, 0.7f, glm::normalize(glm::vec3(1, 1, 0)));
    return glm::scale(m, glm::vec3(2.0f, 0.25f, 1.0f));
}

// A plane through the origin with normal n, its tangents t1, t2: after the transformation the
// transformed normal must still be perpendicular to both transformed tangents.
TEST(Unit, Task1_NormalStaysPerpendicularUnderUnevenScale) {
    const glm::mat4 mv = squashedModelView();
    const glm::mat3 n = normalMatrix(mv);
    const glm::vec3 normal = glm::normalize(glm::vec3(1, 1, 1));
    const glm::vec3 t1 = glm::normalize(glm::vec3(1, -1, 0)), t2 = glm::cross(normal, t1);
    const glm::vec3 nn = glm::normalize(n * normal);
    const glm::vec3 m1 = glm::normalize(glm::mat3(mv) * t1),
                    m2 = glm::normalize(glm::mat3(mv) * t2);
    EXPECT_NEAR(glm::dot(nn, m1), 0.0f, 1e-5f)
        << "task 33.1: the normal matrix bends normals off the surface under a scale of "
           "(2, 0.25, 1): the upper 3x3 alone is right only for rotations (§10.12)";
    EXPECT_NEAR(glm::dot(nn, m2), 0.0f, 1e-5f)
        << "task 33.1: as above, for the second tangent (§10.12)";
}

TEST(Unit, Task1_NormalMatrixOfARotationIsTheRotation) {
    const glm::mat4 view = glm::lookAt(glm::vec3(3, -1, 2), glm::vec3(0.5f), glm::vec3(0, 0, 1));
    const glm::mat3 n = normalMatrix(view);
    const glm::mat3 r(view);
    for (int c = 0; c < 3; ++c)
        for (int k = 0; k < 3; ++k)
            EXPECT_NEAR(n[c][k], r[c][k], 1e-5f)
                << "task 33.1: for a rotation and a translation the normal matrix is the "
                   "rotation itself; the translation must not enter (§10.12; column "
                << c << ")";
}

TEST(Unit, Task1_EyeToWorldUndoesTheView) {
    const glm::mat4 view =
        glm::lookAt(glm::vec3(-2, 1, 4), glm::vec3(0.3f, 0, -1), glm::vec3(0, 1, 0));
    const glm::mat3 back = eyeToWorld(view);
    for (const glm::vec3 d : {glm::vec3(1, 0, 0), glm::vec3(0.2f, -0.7f, 0.4f)}) {
        const glm::vec3 eye = glm::vec3(view * glm::vec4(d, 0.0f));
        const glm::vec3 world = back * eye;
        EXPECT_NEAR(glm::length(world - d), 0.0f, 1e-5f)
            << "task 33.1: eyeToWorld(view) applied to an eye-space direction must give the "
               "world direction it came from (the inverse of the view's rotation; §33.6)";
    }
    // The eye looks down its -z axis: in the world, that is from the eye towards the target.
    const glm::vec3 forward = back * glm::vec3(0, 0, -1);
    const glm::vec3 expected = glm::normalize(glm::vec3(0.3f, 0, -1) - glm::vec3(-2, 1, 4));
    EXPECT_NEAR(glm::dot(forward, expected), 1.0f, 1e-5f)
        << "task 33.1: eye-space -z must map to the direction the camera looks (§33.6)";
}

} // namespace
