// Lab 16: an OpenGL core-profile program (Chapter 16, §16.2-16.4). A desk lamp of five parts
// drawn by the GPU: meshes uploaded into buffers and a vertex array (Task 16.1), shaders in
// GLSL (Task 16.2, shade.vert and shade.frag), the camera as uniforms and a depth range that
// fits the scene (Task 16.3), the lamp's joints composed with a matrix stack (Task 16.4), and
// the part under a pixel found through an id buffer (Task 16.5).
// Your files: opengl.cpp, shade.vert, shade.frag. Given: this header, renderer.cpp, study.cpp.
#pragma once
#include <cg/camera.h>

#include <cstdint>
#include <functional>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <string>
#include <vector>

namespace cg::gl {
class Program;
class RenderTarget;
} // namespace cg::gl

namespace lab16 {

// ---- Task 16.1: buffers and vertex arrays (§16.3) --------------------------------------------

// An indexed triangle mesh in the computer's memory: three indices per triangle, each into
// `positions` and `normals` alike. 32-bit indices, so a mesh may have more than 65,536 vertices.
struct MeshData {
    std::vector<glm::vec3> positions; // object space
    std::vector<glm::vec3> normals;   // unit length, one per position
    std::vector<uint32_t> indices;    // counter-clockwise seen from outside
};

// The same mesh in the GPU's memory: the names GL gave its objects.
struct GpuMesh {
    unsigned vao = 0;            // vertex array object: attribute 0 position, 1 normal
    unsigned positionBuffer = 0; // GL_ARRAY_BUFFER of vec3
    unsigned normalBuffer = 0;   // GL_ARRAY_BUFFER of vec3
    unsigned indexBuffer = 0;    // GL_ELEMENT_ARRAY_BUFFER of uint32
    int indexCount = 0;          // 3 per triangle
};

GpuMesh uploadMesh(const MeshData& mesh); // needs a current GL context
void drawMesh(const GpuMesh& mesh);       // all its triangles, with the program in use
void deleteMesh(GpuMesh& mesh);           // given (renderer.cpp): frees what uploadMesh made

// ---- Task 16.2: shaders (§16.3; shade.vert, shade.frag) --------------------------------------

// The matrix that carries object-space normals to world space for a model matrix (its upper
// 3 x 3 part's inverse transpose): normals stay perpendicular to surfaces under any scale.
glm::mat3 normalMatrix(const glm::mat4& model);

// The uniforms the shaders read (renderer.cpp sets them; keep these names):
//   mat4 model, view, projection;  mat3 normalMatrix;
//   vec3 albedo;                   reflectance of the part, linear RGB
//   vec3 lightDirection;           unit vector towards the directional light, world space
//   vec3 lightColour, ambient;     irradiance-like scale of the light, and a constant floor
//   uint partId;                   the id written to fragment output 1 (Task 16.5)
// Shading: colour = albedo * (ambient + lightColour * max(0, dot(n, lightDirection))).

// ---- Task 16.3: the camera as uniforms (§16.2.5) -----------------------------------------------

// Near and far planes for a scene inside a bounding sphere.
struct DepthRange {
    double zNear = 0, zFar = 0; // distances along the view direction, 0 < zNear < zFar
};
// The far-to-near ratio never exceeds this: the depth buffer's 24 bits then resolve depths to
// about 1e-4 of the distance anywhere in the range (handout, "depth fighting").
constexpr double kMaxFarOverNear = 1000.0;

DepthRange depthRange(const cg::Camera& camera, const glm::dvec3& centre, double radius);
// Sets the uniforms view (world to camera) and projection (camera to clip) of `program`, which
// is in use, from the camera and the picture's aspect ratio (width / height).
void setCameraUniforms(const cg::gl::Program& program, const cg::Camera& camera, double aspect);

// ---- Task 16.4: a hierarchical model and a matrix stack (§16.2) ------------------------------

// A stack of model matrices; the top is the current transformation from the part being drawn
// to the world. It starts with the identity alone.
class MatrixStack {
public:
    MatrixStack();
    void push();                       // a copy of the top goes on top
    void pop();                        // back to the matrix below; std::logic_error if only one
    void multiply(const glm::mat4& m); // top = top * m: m acts first, in the part's own frame
    const glm::mat4& top() const;
    size_t depth() const;

private:
    std::vector<glm::mat4> stack_;
};

// The parts, as the id buffer names them. 0 is the background.
enum Part : uint32_t {
    kBackground = 0,
    kDesk = 1,
    kBase = 2,
    kLowerArm = 3,
    kUpperArm = 4,
    kShade = 5
};
constexpr int kPartCount = 6;
const char* partName(uint32_t id); // "lower arm"; "?" for an id that is no part

// The lamp's joints, in degrees.
struct LampPose {
    double baseYaw = 30;   // the base about the world's y axis
    double shoulder = -30; // the lower arm about the base's z axis, at the top of the base
    double elbow = 100;    // the upper arm about the lower arm's z axis, at its top
    double head = 120;     // the shade about the upper arm's z axis, at its top
};

// Sizes (world units). Each part's mesh is a unit shape centred at the origin, axis y, from
// y = -0.5 to 0.5 (box, cylinder, cone frustum); scaling it gives the part its size.
constexpr double kBaseRadius = 0.35, kBaseHeight = 0.08;
constexpr double kArmWidth = 0.06, kLowerArmLength = 1.0, kUpperArmLength = 0.8;
constexpr double kShadeRadius = 0.22, kShadeLength = 0.35;

// Called once per part with its id and its full model matrix (mesh to world). drawLamp calls
// it for the base, the lower arm, the upper arm and the shade, each joint turning everything
// after it (handout, Task 16.4); it draws under the stack's top and leaves the stack as it was.
using PartDrawer = std::function<void(uint32_t part, const glm::mat4& model)>;
void drawLamp(const LampPose& pose, MatrixStack& stack, const PartDrawer& draw);

// ---- Task 16.5: picking through an id buffer (§16.2.10) ---------------------------------------

// The id at pixel (x, y) of the target's id buffer, row 0 at the top (as in the kit's images).
// std::out_of_range for a pixel outside the target.
uint32_t pick(const cg::gl::RenderTarget& target, int x, int y);

} // namespace lab16
