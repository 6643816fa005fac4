// Lab 16 unit tests: each task's code on inputs whose answer is known by construction.
#include "support.h"

#include <cg/testing.h>
#include <cmath>
#include <glm/geometric.hpp>
#include <gtest/gtest.h>
#include <stdexcept>

using namespace lab16;
using namespace lab16test;

namespace {

constexpr glm::vec3 kProbeNormal(0.25f, 0.5f, 0.75f); // a "normal" that reads as a colour

// A mesh whose triangles exist only through its indices: six vertices, of which the last two
// sit on top of vertex 0. Drawn by index (0 1 2, 0 2 3) it covers the whole clip square; drawn
// in vertex order (0 1 2, 3 4 5) only half of it.
MeshData indexedSquare() {
    MeshData m;
    m.positions = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}, {-1, -1, 0}, {-1, -1, 0}};
    m.normals.assign(6, kProbeNormal);
    m.indices = {0, 1, 2, 0, 2, 3};
    return m;
}

long pixelsOfColour(const cg::Image& image, glm::vec3 colour) {
    long n = 0;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x)
            n += glm::length(image.rgb(x, y) - colour) < 1e-5f;
    return n;
}

// ---- Task 16.1 ----------------------------------------------------------------------------

// The indexed square through your uploadMesh and drawMesh, on a 16 x 12 target, coloured by
// the probe shader with its normal; the index count your upload recorded in `indexCount`.
cg::Image probedSquare(int& indexCount) {
    context();
    const cg::gl::RenderTarget target(16, 12, true);
    target.clear({0, 0, 0, 1});
    const cg::gl::Program probe = attributeProbe();
    probe.use();
    GpuMesh mesh = uploadMesh(indexedSquare());
    indexCount = mesh.indexCount;
    drawMesh(mesh);
    deleteMesh(mesh);
    return target.read();
}

TEST(Unit, Task1_AttributesArePositionAndNormal) {
    int indexCount = 0;
    const cg::Image image = probedSquare(indexCount);
    const glm::vec3 centre = image.rgb(8, 6);
    EXPECT_LT(glm::length(centre - kProbeNormal), 1e-5f)
        << "the centre pixel is (" << centre.x << ", " << centre.y << ", " << centre.z
        << "), not the normal (0.25, 0.5, 0.75): attribute 0 must be the positions and "
           "attribute 1 the normals, three floats each (glVertexAttribPointer, "
           "glEnableVertexAttribArray; §16.3)";
}

TEST(Unit, Task1_DrawsTheIndexedTriangles) {
    int indexCount = 0;
    const cg::Image image = probedSquare(indexCount);
    EXPECT_EQ(indexCount, 6) << "task 16.1: indexCount, three per triangle (§16.3)";
    const long covered = pixelsOfColour(image, kProbeNormal);
    EXPECT_EQ(covered, 16 * 12)
        << covered
        << " of 192 pixels covered: the square's two triangles exist only in its "
           "index buffer; draw with glDrawElements over the element buffer the vertex array "
           "recorded (§16.3), not glDrawArrays";
}

TEST(Unit, Task1_MeshesAreIndependent) {
    // Two meshes uploaded one after the other: the second must not overwrite the first's
    // buffers or vertex array (a vertex array records its buffers when it is bound).
    context();
    const cg::gl::RenderTarget target(16, 12, true);
    target.clear({0, 0, 0, 1});
    const cg::gl::Program probe = attributeProbe();
    probe.use();
    MeshData other = indexedSquare();
    other.normals.assign(6, glm::vec3(1, 0, 0));
    GpuMesh first = uploadMesh(indexedSquare());
    GpuMesh second = uploadMesh(other);
    EXPECT_NE(first.vao, second.vao)
        << "task 16.1: each mesh needs a vertex array of its own (glGenVertexArrays in every "
           "upload; §16.3)";
    drawMesh(first);
    const glm::vec3 c = target.read().rgb(8, 6);
    deleteMesh(first);
    deleteMesh(second);
    EXPECT_LT(glm::length(c - kProbeNormal), 1e-5f)
        << "drawing the first mesh shows the second's normals: give each mesh its own "
           "buffers and vertex array (§16.3)";
}

// ---- Task 16.2 ----------------------------------------------------------------------------

// Normals are covectors: n' = N n must stay perpendicular to every tangent t' = M t.
TEST(Unit, Task2_NormalMatrixKeepsNormalsPerpendicular) {
    glm::mat4 m = glm::rotate(glm::mat4(1.0f), 0.7f, glm::normalize(glm::vec3(1, 2, 3)));
    m = glm::scale(m, glm::vec3(3.0f, 0.5f, 1.0f));
    m[1][0] = 0.4f;                // a shear too
    m[3] = glm::vec4(5, -2, 1, 1); // translation does not touch normals
    const glm::mat3 n = normalMatrix(m);
    const glm::vec3 normal = glm::normalize(glm::vec3(1, 1, 1));
    for (const glm::vec3 t : {glm::vec3(1, -1, 0), glm::vec3(0, 1, -1), glm::vec3(1, 0, -1)}) {
        const glm::vec3 tw = glm::vec3(m * glm::vec4(t, 0.0f));
        const double c = glm::dot(glm::normalize(n * normal), glm::normalize(tw));
        EXPECT_NEAR(c, 0.0, 1e-5) << "the transformed normal is not perpendicular to the "
                                     "transformed surface: the normal matrix is the inverse "
                                     "transpose of the model's 3 x 3 part (§16.3, Chapter 10)";
    }
    // A rotation is its own normal matrix.
    const glm::mat4 r = glm::rotate(glm::mat4(1.0f), 1.1f, glm::vec3(0, 1, 0));
    const glm::mat3 nr = normalMatrix(r);
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            EXPECT_NEAR(nr[i][j], r[i][j], 1e-6)
                << "task 16.2: a rotation is its own normal matrix (§16.3, Chapter 10); column "
                << i << ", row " << j;
}

// The student's shaders on one flat square facing the camera, with every uniform set by the
// test: view and projection the identity, so world space is clip space.
struct ShaderRig {
    ShaderRig() {
        context();
        target = std::make_unique<cg::gl::RenderTarget>(16, 12, true);
        target->clear({0, 0, 0, 1}, 99);
        program =
            std::make_unique<cg::gl::Program>(cg::gl::Program::fromLab("shade.vert", "shade.frag"));
        program->use();
        for (const char* name : {"view", "projection", "model"})
            setMat4(*program, name, glm::mat4(1.0f));
        setNormalMatrix(glm::mat3(1.0f));
        setVec3("albedo", albedo);
        setVec3("lightColour", light);
        setVec3("ambient", ambient);
        glUniform1ui(program->uniform("partId"), 42u);
    }
    void setVec3(const char* name, glm::vec3 v) { glUniform3fv(program->uniform(name), 1, &v.x); }
    void setNormalMatrix(const glm::mat3& n) {
        glUniformMatrix3fv(program->uniform("normalMatrix"), 1, GL_FALSE, &n[0][0]);
    }
    glm::vec3 drawAndReadCentre(const MeshData& mesh) {
        unrolled(mesh)->draw(); // not through Task 16.1: these checks are the shaders'
        return target->read().rgb(8, 6);
    }
    const glm::vec3 albedo{0.8f, 0.4f, 0.2f}, light{0.9f}, ambient{0.1f};
    std::unique_ptr<cg::gl::RenderTarget> target;
    std::unique_ptr<cg::gl::Program> program;
};

MeshData facing(glm::vec3 normal) {
    MeshData m = indexedSquare();
    m.normals.assign(6, normal);
    return m;
}

TEST(Unit, Task2_LambertianShadingOfOneLight) {
    ShaderRig rig;
    // Light 60 degrees off the normal: cos = 1/2.
    rig.setVec3("lightDirection", glm::vec3(std::sqrt(3.0f) / 2, 0.0f, 0.5f));
    const glm::vec3 got = rig.drawAndReadCentre(facing({0, 0, 1}));
    const glm::vec3 want = rig.albedo * (rig.ambient + rig.light * 0.5f);
    EXPECT_LT(glm::length(got - want), 2e-3f)
        << "colour (" << got.x << ", " << got.y << ", " << got.z << "), want (" << want.x << ", "
        << want.y << ", " << want.z << ") = albedo * (ambient + lightColour * cos 60): "
        << "Lambert's cosine between the unit normal and lightDirection (§16.3)";
    // The rig.light behind the surface adds nothing, never a negative amount.
    rig.setVec3("lightDirection", glm::vec3(0.0f, 0.0f, -1.0f));
    rig.target->clear({0, 0, 0, 1});
    const glm::vec3 behind = rig.drawAndReadCentre(facing({0, 0, 1}));
    EXPECT_LT(glm::length(behind - rig.albedo * rig.ambient), 2e-3f)
        << "task 16.2: a light behind the surface must leave only the ambient term: "
           "max(0, n . l) (§16.3)";
}

TEST(Unit, Task2_InterpolatedNormalsAreRenormalized) {
    ShaderRig rig;
    // Normals of length 2 at every vertex: the shader must make them unit length again.
    rig.setVec3("lightDirection", glm::vec3(0.0f, 0.0f, 1.0f));
    const glm::vec3 got = rig.drawAndReadCentre(facing({0, 0, 2}));
    const glm::vec3 want = rig.albedo * (rig.ambient + rig.light);
    EXPECT_LT(glm::length(got - want), 2e-3f)
        << "a normal of length 2 shades brighter than a unit one: normalize the interpolated "
           "normal in the fragment shader (§16.3)";
}

TEST(Unit, Task2_NormalsUseTheNormalMatrix) {
    ShaderRig rig;
    // A square in the plane x + z = 0 (normal (1, 0, 1) / sqrt 2), stretched by
    // model = scale(2, 1, 1/2). Its world normal is N n with N = diag(1/2, 1, 2), the inverse
    // transpose: along (1/2, 0, 2). The model matrix itself would tilt it to (2, 0, 1/2).
    MeshData m;
    m.positions = {{-0.5f, -1, 0.5f}, {0.5f, -1, -0.5f}, {0.5f, 1, -0.5f}, {-0.5f, 1, 0.5f}};
    m.normals.assign(4, glm::normalize(glm::vec3(1, 0, 1)));
    m.indices = {0, 1, 2, 0, 2, 3};
    setMat4(*rig.program, "model", glm::scale(glm::mat4(1.0f), glm::vec3(2.0f, 1.0f, 0.5f)));
    rig.setNormalMatrix(glm::mat3(glm::vec3(0.5f, 0, 0), glm::vec3(0, 1, 0), glm::vec3(0, 0, 2)));
    rig.setVec3("lightDirection", glm::normalize(glm::vec3(0.5f, 0.0f, 2.0f))); // along the normal
    const glm::vec3 got = rig.drawAndReadCentre(m);
    const glm::vec3 want = rig.albedo * (rig.ambient + rig.light);
    EXPECT_LT(glm::length(got - want), 2e-3f)
        << "colour (" << got.x << ", " << got.y << ", " << got.z << "), want (" << want.x << ", "
        << want.y << ", " << want.z << ") for a light along the true normal: transform normals "
        << "by the normalMatrix uniform, not by the model matrix (§16.3; the model's non-uniform "
           "scale tilts them)";
}

// ---- Task 16.3 ----------------------------------------------------------------------------

cg::Camera lookingDownMinusZ() {
    cg::Camera c;
    c.position = {0, 0, 0};
    c.target = {0, 0, -1};
    return c;
}

TEST(Unit, Task3_DepthRangeHugsTheSphere) {
    const DepthRange on = depthRange(lookingDownMinusZ(), {0, 0, -10}, 2.0);
    EXPECT_NEAR(on.zNear, 8.0, 1e-9)
        << "task 16.3: a sphere of radius 2 at distance 10 begins at depth 8 (§16.2.5)";
    EXPECT_NEAR(on.zFar, 12.0, 1e-9)
        << "task 16.3: a sphere of radius 2 at distance 10 ends at depth 12 (§16.2.5)";
    // Off to the side: the planes are distances along the view direction, not from the eye
    // (sqrt(109) = 10.44 would cut the sphere).
    const DepthRange off = depthRange(lookingDownMinusZ(), {3, 0, -10}, 2.0);
    EXPECT_NEAR(off.zNear, 8.0, 1e-9) << "measure along the view direction (§16.2.5)";
    EXPECT_NEAR(off.zFar, 12.0, 1e-9) << "measure along the view direction (§16.2.5)";
}

TEST(Unit, Task3_DepthRangeKeepsNearPositiveInsideTheSphere) {
    const DepthRange r = depthRange(lookingDownMinusZ(), {0, 0, -1}, 5.0);
    EXPECT_NEAR(r.zFar, 6.0, 1e-9) << "task 16.3: the far plane is d + r = 1 + 5 (§16.2.5)";
    EXPECT_NEAR(r.zNear, 6.0 / kMaxFarOverNear, 1e-12)
        << "task 16.3: with the eye inside the sphere d - r is negative: the near plane is "
           "then zFar / kMaxFarOverNear, positive and no closer (§16.2.5)";
}

TEST(Unit, Task3_CameraUniformsAreViewAndProjection) {
    context();
    const cg::gl::Program probe = cameraProbe();
    probe.use();
    cg::Camera c = deskCamera();
    c.zNear = 0.5;
    c.zFar = 40.0;
    setCameraUniforms(probe, c, 4.0 / 3.0);
    const glm::mat4 wantView(c.worldToCamera()), wantProjection(c.cameraToClip(4.0 / 3.0));
    glm::mat4 view(0.0f), projection(0.0f);
    glGetUniformfv(probe.id(), probe.uniform("view"), &view[0][0]);
    glGetUniformfv(probe.id(), probe.uniform("projection"), &projection[0][0]);
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) {
            EXPECT_NEAR(view[i][j], wantView[i][j], 1e-5)
                << "view, column " << i << " row " << j << ": world to camera, column by column "
                << "as GLM stores it (transpose = GL_FALSE)";
            EXPECT_NEAR(projection[i][j], wantProjection[i][j], 1e-5)
                << "projection, column " << i << " row " << j << ": camera to clip for this "
                << "aspect ratio, not transposed";
        }
}

// ---- Task 16.4 ----------------------------------------------------------------------------

TEST(Unit, Task4_StackStartsWithIdentityAndPopsBack) {
    MatrixStack s;
    EXPECT_EQ(s.depth(), 1u) << "task 16.4: a new stack holds one matrix (§16.2)";
    EXPECT_EQ(s.top(), glm::mat4(1.0f)) << "task 16.4: a new stack holds the identity (§16.2)";
    s.push();
    EXPECT_EQ(s.depth(), 2u) << "task 16.4: push adds a copy of the top (§16.2)";
    s.multiply(glm::translate(glm::mat4(1.0f), glm::vec3(1, 2, 3)));
    EXPECT_EQ(s.top()[3], glm::vec4(1, 2, 3, 1))
        << "task 16.4: multiply changes the top matrix (§16.2)";
    s.pop();
    EXPECT_EQ(s.depth(), 1u) << "task 16.4: pop removes the top (§16.2)";
    EXPECT_EQ(s.top(), glm::mat4(1.0f))
        << "task 16.4: pop must bring back the matrix under the push (§16.2)";
    EXPECT_THROW(s.pop(), std::logic_error)
        << "task 16.4: popping the last matrix is an error (§16.2)";
}

TEST(Unit, Task4_MultiplyAppliesTheNewMatrixFirst) {
    MatrixStack s;
    s.multiply(glm::translate(glm::mat4(1.0f), glm::vec3(1, 0, 0))); // T
    s.multiply(glm::scale(glm::mat4(1.0f), glm::vec3(2.0f)));        // S
    // top = T S: S acts first, in the frame T made. (1,0,0) -> S -> (2,0,0) -> T -> (3,0,0);
    // S T would give (4,0,0).
    const glm::vec4 p = s.top() * glm::vec4(1, 0, 0, 1);
    EXPECT_EQ(p, glm::vec4(3, 0, 0, 1))
        << "wrong multiply order: top = top * m, so the newest matrix acts first, in the "
           "coordinates of the part (§16.2)";
}

void expectAt(const glm::dvec3& got, const glm::dvec3& want, const char* what) {
    EXPECT_LT(glm::length(got - want), 1e-5)
        << what << " is at (" << got.x << ", " << got.y << ", " << got.z << "), want (" << want.x
        << ", " << want.y << ", " << want.z << ")";
}

constexpr glm::vec3 kBottom(0, -0.5f, 0), kTop(0, 0.5f, 0), kSide(0.5f, 0, 0);

TEST(Unit, Task4_LampPartsAtRestPose) {
    MatrixStack s;
    const Recorded r = record(LampPose{0, 0, 0, 0}, s);
    for (uint32_t p : {kBase, kLowerArm, kUpperArm, kShade})
        ASSERT_EQ(r.parts.count(p), 1u)
            << "task 16.4: " << partName(p) << " must be drawn once (§16.2)";
    EXPECT_EQ(r.parts.size(), 4u)
        << "task 16.4: the lamp has four parts (the desk is drawn by the renderer; §16.2)";
    // Straight up: each part starts where its parent ends.
    const double h = kBaseHeight, l1 = h + kLowerArmLength, l2 = l1 + kUpperArmLength;
    expectAt(r.at(kBase, kBottom), {0, 0, 0}, "the base's bottom");
    expectAt(r.at(kBase, kTop), {0, h, 0}, "the base's top");
    expectAt(r.at(kBase, kSide), {kBaseRadius, h / 2, 0}, "the base's rim");
    expectAt(r.at(kLowerArm, kBottom), {0, h, 0}, "the lower arm's bottom");
    expectAt(r.at(kLowerArm, kTop), {0, l1, 0}, "the lower arm's top");
    expectAt(r.at(kLowerArm, kSide), {kArmWidth / 2, (h + l1) / 2, 0}, "the lower arm's side");
    expectAt(r.at(kUpperArm, kBottom), {0, l1, 0}, "the upper arm's bottom");
    expectAt(r.at(kUpperArm, kTop), {0, l2, 0}, "the upper arm's top");
    expectAt(r.at(kUpperArm, kSide), {kArmWidth / 2, (l1 + l2) / 2, 0}, "the upper arm's side");
    expectAt(r.at(kShade, kBottom), {0, l2, 0}, "the shade's narrow end");
    expectAt(r.at(kShade, kTop), {0, l2 + kShadeLength, 0}, "the shade's wide end");
    expectAt(r.at(kShade, kSide), {kShadeRadius, l2 + kShadeLength / 2, 0}, "the shade's side");
}

TEST(Unit, Task4_JointsRotateTheirChildren) {
    // Yaw 90 turns the base's +x to the world's -z; the shoulder's 90 about z turns the lower
    // arm from +y to the base's -x, which is the world's +z: it lies flat, towards the camera.
    // The elbow's -90 turns the upper arm back upright, and the shade follows it.
    MatrixStack s;
    const Recorded r = record(LampPose{90, 90, -90, 0}, s);
    const double h = kBaseHeight, l1 = kLowerArmLength, l2 = kUpperArmLength;
    expectAt(r.at(kBase, kSide), {0, h / 2, -kBaseRadius}, "the base's rim (yaw)");
    expectAt(r.at(kLowerArm, kBottom), {0, h, 0}, "the shoulder");
    expectAt(r.at(kLowerArm, kTop), {0, h, l1}, "the elbow (shoulder 90 under yaw 90)");
    expectAt(r.at(kUpperArm, kTop), {0, h + l2, l1}, "the wrist (elbow -90)");
    expectAt(r.at(kShade, kTop), {0, h + l2 + kShadeLength, l1}, "the shade's wide end");
    // And the head joint alone: 90 about z tips the shade from +y to -x.
    MatrixStack s2;
    const Recorded tipped = record(LampPose{0, 0, 0, 90}, s2);
    const double top = h + l1 + l2;
    expectAt(tipped.at(kShade, kTop), {-kShadeLength, top, 0}, "the shade's wide end (head 90)");
}

TEST(Unit, Task4_StackIsBalancedAfterDrawLamp) {
    // The lamp is drawn under whatever the stack holds (here: moved 5 units along x), and
    // leaves the stack as it found it.
    MatrixStack s;
    s.push();
    s.multiply(glm::translate(glm::mat4(1.0f), glm::vec3(5, 0, 0)));
    const Recorded r = record(LampPose{}, s);
    EXPECT_EQ(s.depth(), 2u) << "drawLamp left the stack deeper or shallower than it found it: "
                                "every push needs its pop (§16.2)";
    EXPECT_EQ(s.top()[3], glm::vec4(5, 0, 0, 1)) << "drawLamp changed the matrix it was given";
    expectAt(r.at(kBase, kBottom), {5, 0, 0}, "the base's bottom, under the stack's matrix");
}

// ---- Task 16.5 ----------------------------------------------------------------------------

// The desk scene drawn once, with an id buffer.
struct PickRig {
    PickRig() {
        context();
        target = std::make_unique<cg::gl::RenderTarget>(kWidth, kHeight, true);
        renderer = std::make_unique<LampRenderer>();
        renderer->draw(*target, LampPose{});
        ids = target->readIds();
    }
    uint32_t idAt(glm::ivec2 p) const { return ids[size_t(p.y) * kWidth + size_t(p.x)]; }
    std::unique_ptr<cg::gl::RenderTarget> target;
    std::unique_ptr<LampRenderer> renderer;
    std::vector<unsigned> ids;
};

TEST(Unit, Task5_IdBufferHoldsEachPart) {
    PickRig rig;
    MatrixStack s;
    const Recorded r = record(LampPose{}, s);
    for (uint32_t part : {kLowerArm, kUpperArm, kShade}) {
        const glm::ivec2 p = pixelOf(r.at(part, {0, 0, 0}), kWidth, kHeight);
        EXPECT_EQ(rig.idAt(p), part)
            << "the id buffer at the centre of the " << partName(part) << " (pixel " << p.x << ", "
            << p.y << ") holds " << rig.idAt(p)
            << ": the fragment shader must write the partId uniform to "
               "output 1 (§16.2.10)";
    }
    const glm::ivec2 desk = pixelOf({-0.8, 0.0, 0.3}, kWidth, kHeight);
    EXPECT_EQ(rig.idAt(desk), uint32_t(kDesk))
        << "task 16.5: the id buffer on the desk (pixel " << desk.x << ", " << desk.y
        << ") must hold the desk's id (§16.2.10)";
    EXPECT_EQ(rig.idAt({0, 0}), uint32_t(kBackground))
        << "task 16.5: the sky in the top-left corner keeps the cleared id (§16.2.10)";
}

// Four rectangles of ids 1 to 4 drawn by the test's own program, of different sizes so that
// no row or column mirrors another: picking needs none of the other tasks.
struct IdPattern {
    IdPattern() {
        context();
        target = std::make_unique<cg::gl::RenderTarget>(20, 14, true);
        target->clear({0.2f, 0.4f, 0.6f, 1}, 0);
        const cg::gl::Program probe = cameraProbe();
        probe.use();
        for (const char* name : {"view", "projection", "model"})
            setMat4(probe, name, glm::mat4(1.0f));
        const glm::vec4 boxes[4] = {{-1.0f, 0.2f, -0.3f, 1.0f}, // x0 y0 x1 y1 in clip space
                                    {0.1f, 0.5f, 0.9f, 0.9f},
                                    {-0.8f, -0.9f, 0.0f, -0.1f},
                                    {0.4f, -0.7f, 1.0f, 0.3f}};
        for (unsigned k = 0; k < 4; ++k) {
            const glm::vec4 b = boxes[k];
            const std::vector<glm::vec3> p = {{b.x, b.y, 0}, {b.z, b.y, 0}, {b.z, b.w, 0},
                                              {b.x, b.y, 0}, {b.z, b.w, 0}, {b.x, b.w, 0}};
            glUniform1ui(probe.uniform("label"), k + 1);
            cg::gl::Mesh(p, std::vector<glm::vec3>(6, glm::vec3(0, 0, 1))).draw();
        }
        ids = target->readIds();
    }
    std::unique_ptr<cg::gl::RenderTarget> target;
    std::vector<unsigned> ids;
};

TEST(Unit, Task5_PickAgreesWithTheIdBuffer) {
    const IdPattern rig;
    const int w = rig.target->width(), h = rig.target->height();
    long wrong = 0, seen[5] = {0, 0, 0, 0, 0};
    glm::ivec2 first(-1);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const uint32_t want = rig.ids[size_t(y) * size_t(w) + size_t(x)];
            seen[std::min(want, 4u)]++;
            if (pick(*rig.target, x, y) != want && !wrong++) first = {x, y};
        }
    for (int k = 1; k <= 4; ++k)
        ASSERT_GT(seen[k], 0) << "the test's rectangle " << k;
    EXPECT_EQ(wrong, 0) << wrong << " of " << w * h << " picks differ from the id buffer, the "
                        << "first at pixel (" << first.x << ", " << first.y << "): row 0 is the "
                        << "top of the picture, but GL counts rows from the bottom "
                        << "(glReadPixels at height - 1 - y)";
    const char* outside = "task 16.5: a pixel outside the target is std::out_of_range, not a "
                          "read past the id buffer";
    EXPECT_THROW(pick(*rig.target, w, 0), std::out_of_range) << outside;
    EXPECT_THROW(pick(*rig.target, 0, -1), std::out_of_range) << outside;
    EXPECT_THROW(pick(*rig.target, 0, h), std::out_of_range) << outside;
}

TEST(Unit, Task5_PickLeavesTheColourReadable) {
    const IdPattern rig;
    pick(*rig.target, 3, 3);
    const glm::vec3 sky = rig.target->read().rgb(19, 13); // a corner no rectangle covers
    EXPECT_LT(glm::length(sky - glm::vec3(0.2f, 0.4f, 0.6f)), 1e-6f)
        << "after pick, read() returns (" << sky.x << ", " << sky.y << ", " << sky.z
        << ") instead of the colour: task 16.5, set the read buffer back to "
           "GL_COLOR_ATTACHMENT0 (§16.2.10)";
}

TEST(Unit, Task5_PickNamesTheArmUnderItsCentre) {
    PickRig rig;
    MatrixStack s;
    const Recorded r = record(LampPose{}, s);
    const glm::ivec2 p = pixelOf(r.at(kUpperArm, {0, 0.25f, 0}), kWidth, kHeight);
    EXPECT_EQ(pick(*rig.target, p.x, p.y), uint32_t(kUpperArm))
        << "pick at pixel (" << p.x << ", " << p.y << "), on the upper arm";
}

} // namespace
