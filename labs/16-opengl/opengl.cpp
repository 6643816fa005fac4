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
    CG_TODO("Task 16.1: upload positions, normals and 32-bit indices; a vertex array with "
            "attributes 0 and 1");
}

// Task 16.1: one draw call for the whole mesh, its indices read as 32-bit integers.
void drawMesh(const GpuMesh& mesh) {
    CG_TODO("Task 16.1: draw the mesh's indexed triangles");
}

// Task 16.2: the normal matrix, (M^-1)^T of the model matrix's linear part (§16.3; Chapter 10
// derives it): a plane's normal n is a covector, and n^T M^-1 keeps n^T (M t) = 0.
glm::mat3 normalMatrix(const glm::mat4& model) {
    CG_TODO("Task 16.2: the normal matrix of a model matrix");
}

// Task 16.3: near and far planes that hug the bounding sphere (§16.2.5). Along the view
// direction the sphere spans d - r to d + r; the near plane never comes closer than
// zFar / kMaxFarOverNear, so the depth buffer keeps its precision (and so that an eye inside
// the sphere still gets a positive near distance).
DepthRange depthRange(const cg::Camera& camera, const glm::dvec3& centre, double radius) {
    CG_TODO("Task 16.3: near and far planes around the bounding sphere");
}

// Task 16.3: the camera as two uniforms (§16.2.5): view carries world to camera space, projection
// camera to clip space. GLSL wants floats, column by column, as GLM stores them.
void setCameraUniforms(const cg::gl::Program& program, const cg::Camera& camera, double aspect) {
    CG_TODO("Task 16.3: set the view and projection uniforms");
}

// Task 16.4: the matrix stack (§16.2).
MatrixStack::MatrixStack() : stack_{glm::mat4(1.0f)} {}

void MatrixStack::push() {
    CG_TODO("Task 16.4: push a copy of the top");
}

void MatrixStack::pop() {
    CG_TODO("Task 16.4: pop the top (never the last matrix)");
}

void MatrixStack::multiply(const glm::mat4& m) {
    CG_TODO("Task 16.4: top = top * m");
}

const glm::mat4& MatrixStack::top() const {
    CG_TODO("Task 16.4: the top of the stack");
}

size_t MatrixStack::depth() const {
    CG_TODO("Task 16.4: how many matrices the stack holds");
}

// Task 16.4: the lamp as a hierarchy (§16.2). Each joint is a rotation about its parent's z axis
// (the base: about y) at the end of the parent part; each part's mesh is its unit shape scaled
// to size and moved so that it runs from its joint along +y, under a push so that the scale
// does not reach the parts below it. The stack ends as it began.
void drawLamp(const LampPose& pose, MatrixStack& stack, const PartDrawer& draw) {
    CG_TODO("Task 16.4: the lamp's parts through the matrix stack");
}

// Task 16.5: the id under a pixel (§16.2.10). Read one texel of colour attachment 1 as an
// unsigned integer; GL counts rows from the bottom, the kit's pictures from the top.
uint32_t pick(const cg::gl::RenderTarget& target, int x, int y) {
    CG_TODO("Task 16.5: the id under pixel (x, y)");
}

} // namespace lab16
