// Lab 16: an OpenGL core-profile program (Chapter 16). Your file: tasks 16.1 and 16.3-16.5 in
// C++, and the normal matrix of Task 16.2 (the shaders are shade.vert and shade.frag).
// renderer.cpp calls these; read it, do not edit it.
#include "opengl.h"

#include <cg/gl.h>
#include <cg/todo.h>

#include <algorithm>
#include <epoxy/gl.h>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <stdexcept>

namespace lab16 {

// Task 16.1: buffers and a vertex array (§16.3). Copy positions and normals into two array
// buffers and the indices into an element buffer; the vertex array records attribute 0 (the
// positions) and 1 (the normals), three floats each, and the element buffer bound while it is.
GpuMesh uploadMesh(const MeshData& mesh) {
    GpuMesh g;
    glGenVertexArrays(1, &g.vao);
    glBindVertexArray(g.vao);
    const std::vector<glm::vec3>* attributes[2] = {&mesh.positions, &mesh.normals};
    unsigned* names[2] = {&g.positionBuffer, &g.normalBuffer};
    for (GLuint attribute = 0; attribute < 2; ++attribute) {
        const std::vector<glm::vec3>& values = *attributes[attribute];
        glGenBuffers(1, names[attribute]);
        glBindBuffer(GL_ARRAY_BUFFER, *names[attribute]);
        glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(values.size() * sizeof(glm::vec3)), values.data(),
                     GL_STATIC_DRAW);
        glVertexAttribPointer(attribute, 3, GL_FLOAT, GL_FALSE, 0, nullptr); // packed vec3s
        glEnableVertexAttribArray(attribute);
    }
    glGenBuffers(1, &g.indexBuffer);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, g.indexBuffer); // recorded by the vertex array
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(mesh.indices.size() * sizeof(uint32_t)),
                 mesh.indices.data(), GL_STATIC_DRAW);
    glBindVertexArray(0);
    g.indexCount = int(mesh.indices.size());
    return g;
}

// Task 16.1: one draw call for the whole mesh, its indices read as 32-bit integers.
void drawMesh(const GpuMesh& mesh) {
    glBindVertexArray(mesh.vao);
    glDrawElements(GL_TRIANGLES, mesh.indexCount, GL_UNSIGNED_INT, nullptr);
    glBindVertexArray(0);
}

// Task 16.2: the normal matrix, (M^-1)^T of the model matrix's linear part (§16.3; Chapter 10
// derives it): a plane's normal n is a covector, and n^T M^-1 keeps n^T (M t) = 0.
glm::mat3 normalMatrix(const glm::mat4& model) {
    return glm::inverseTranspose(glm::mat3(model));
}

// Task 16.3: near and far planes that hug the bounding sphere (§16.2.5). Along the view
// direction the sphere spans d - r to d + r; the near plane never comes closer than
// zFar / kMaxFarOverNear, so the depth buffer keeps its precision (and so that an eye inside
// the sphere still gets a positive near distance).
DepthRange depthRange(const cg::Camera& camera, const glm::dvec3& centre, double radius) {
    const glm::dvec3 forward = glm::normalize(camera.target - camera.position);
    const double d = glm::dot(centre - camera.position, forward);
    DepthRange r;
    r.zFar = std::max(d + radius, 1e-6);
    r.zNear = std::max(d - radius, r.zFar / kMaxFarOverNear);
    return r;
}

// Task 16.3: the camera as two uniforms (§16.2.5): view carries world to camera space, projection
// camera to clip space. GLSL wants floats, column by column, as GLM stores them.
void setCameraUniforms(const cg::gl::Program& program, const cg::Camera& camera, double aspect) {
    const glm::mat4 view(camera.worldToCamera());
    const glm::mat4 projection(camera.cameraToClip(aspect));
    glUniformMatrix4fv(program.uniform("view"), 1, GL_FALSE, glm::value_ptr(view));
    glUniformMatrix4fv(program.uniform("projection"), 1, GL_FALSE, glm::value_ptr(projection));
}

// Task 16.4: the matrix stack (§16.2).
MatrixStack::MatrixStack() : stack_{glm::mat4(1.0f)} {}

void MatrixStack::push() {
    stack_.push_back(stack_.back());
}

void MatrixStack::pop() {
    if (stack_.size() == 1) throw std::logic_error("MatrixStack::pop: only the base matrix left");
    stack_.pop_back();
}

void MatrixStack::multiply(const glm::mat4& m) {
    stack_.back() = stack_.back() * m;
}

const glm::mat4& MatrixStack::top() const {
    return stack_.back();
}

size_t MatrixStack::depth() const {
    return stack_.size();
}

// Task 16.4: the lamp as a hierarchy (§16.2). Each joint is a rotation about its parent's z axis
// (the base: about y) at the end of the parent part; each part's mesh is its unit shape scaled
// to size and moved so that it runs from its joint along +y, under a push so that the scale
// does not reach the parts below it. The stack ends as it began.
void drawLamp(const LampPose& pose, MatrixStack& stack, const PartDrawer& draw) {
    const glm::vec3 y(0, 1, 0), z(0, 0, 1);
    auto part = [&](uint32_t id, float width, float length) { // from the joint along +y
        stack.push();
        stack.multiply(glm::translate(glm::mat4(1.0f), 0.5f * length * y));
        stack.multiply(glm::scale(glm::mat4(1.0f), glm::vec3(width, length, width)));
        draw(id, stack.top());
        stack.pop();
    };
    stack.push();
    stack.multiply(glm::rotate(glm::mat4(1.0f), glm::radians(float(pose.baseYaw)), y));
    part(kBase, float(2 * kBaseRadius), float(kBaseHeight));
    stack.multiply(glm::translate(glm::mat4(1.0f), float(kBaseHeight) * y));
    stack.multiply(glm::rotate(glm::mat4(1.0f), glm::radians(float(pose.shoulder)), z));
    part(kLowerArm, float(kArmWidth), float(kLowerArmLength));
    stack.multiply(glm::translate(glm::mat4(1.0f), float(kLowerArmLength) * y));
    stack.multiply(glm::rotate(glm::mat4(1.0f), glm::radians(float(pose.elbow)), z));
    part(kUpperArm, float(kArmWidth), float(kUpperArmLength));
    stack.multiply(glm::translate(glm::mat4(1.0f), float(kUpperArmLength) * y));
    stack.multiply(glm::rotate(glm::mat4(1.0f), glm::radians(float(pose.head)), z));
    part(kShade, float(2 * kShadeRadius), float(kShadeLength));
    stack.pop();
}

// Task 16.5: the id under a pixel (§16.2.10). Read one texel of colour attachment 1 as an
// unsigned integer; GL counts rows from the bottom, the kit's pictures from the top.
uint32_t pick(const cg::gl::RenderTarget& target, int x, int y) {
    if (x < 0 || y < 0 || x >= target.width() || y >= target.height())
        throw std::out_of_range("pick: pixel outside the target");
    target.bind();
    glReadBuffer(GL_COLOR_ATTACHMENT1);
    GLuint id = 0;
    glReadPixels(x, target.height() - 1 - y, 1, 1, GL_RED_INTEGER, GL_UNSIGNED_INT, &id);
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    return id;
}

} // namespace lab16
