// Lab 09-mesh-functions (given): functions on meshes (chapter 9). A value known at each vertex
// (a colour, a height, a texture coordinate) is extended over each triangle by barycentric
// interpolation (§9.2), by scanlines as a rasterizer does (§9.2.2), over a grid whose diagonals
// change the result (§9.3.1), with values that differ from one corner of a vertex to another
// (§9.5), and as texture coordinates into an image (§9.6). Your file is mesh_functions.cpp.
#pragma once
#include "cg/error.h"
#include "cg/image.h"
#include "cg/todo.h"

#include <array>
#include <cstdint>
#include <functional>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <optional>
#include <vector>

namespace meshfn {

// ---------------------------------------------------------------- Task 09.1 (§9.2, §9.2.1)

// The barycentric weights (alpha, beta, gamma) of p with respect to the triangle a, b, c: each
// weight is the signed area of the triangle p makes with the opposite edge, over the signed
// area of the whole triangle, so that p = alpha a + beta b + gamma c and the weights sum to 1.
// Outside the triangle a weight is negative. A point exactly on an edge has weight exactly 0
// for the opposite vertex; at a vertex the weights are exactly (1, 0, 0) in some order.
// Throws cg::InputError, its message containing "zero area", for a triangle of zero area
// (exactly 0: a sliver of any positive area, however small, has weights).
glm::dvec3 barycentricWeights(glm::dvec2 p, glm::dvec2 a, glm::dvec2 b, glm::dvec2 c);

// ---------------------------------------------------------------- Task 09.2 (§9.2, §9.3)

// A triangle mesh in the plane: positions and counter-clockwise triangles of indices into them.
struct PlanarMesh {
    std::vector<glm::dvec2> positions;
    std::vector<glm::ivec3> triangles;
};

struct Location {
    int triangle = -1;       // index into PlanarMesh::triangles; -1: outside the mesh
    glm::dvec3 weights{0.0}; // p's barycentric weights in that triangle
};

// Where p lies: the first triangle (lowest index) whose three weights are all >= 0, a point
// on an edge or a vertex included. Triangles of zero area are skipped; -1 when none holds p.
Location locate(const PlanarMesh& mesh, glm::dvec2 p);

// The piecewise-linear extension of the vertex values (one per position) to p: the values of
// p's triangle's corners weighted by p's weights; empty outside the mesh. Throws
// cg::InputError, its message containing "values", when there is not one value per position.
std::optional<glm::dvec3> extend(const PlanarMesh& mesh, const std::vector<glm::dvec3>& values,
                                 glm::dvec2 p);

// ---------------------------------------------------------------- Task 09.3 (§9.2.2)

// Values over a grid of pixels, row 0 at the top: pixel (x, y) is values[y * width + x] and
// its centre is the point (x + 1/2, y + 1/2), y growing downward.
struct ValueImage {
    int width = 0, height = 0;
    std::vector<glm::dvec3> values;    // 0 where nothing covers the pixel
    std::vector<std::uint8_t> covered; // 1 where a triangle wrote the pixel
    ValueImage(int w, int h)
        : width(w), height(h), values(size_t(w) * size_t(h), glm::dvec3(0.0)),
          covered(size_t(w) * size_t(h), 0) {}
};

// Scanline interpolation: writes the triangle's interpolated values f into every pixel whose
// centre lies inside it or on its boundary. Row by row: the row's centre line y + 1/2 crosses
// the triangle's long edge (the one from its top vertex to its bottom vertex) and one of the
// two short edges; the values are interpolated along those two edges to the crossings, then
// along the span between them to each pixel centre. A triangle of zero height writes nothing.
void scanlineTriangle(ValueImage& image, const std::array<glm::dvec2, 3>& p,
                      const std::array<glm::dvec3, 3>& f);

// ---------------------------------------------------------------- Task 09.4 (§9.3.1)

// How each square cell of a grid is cut into two triangles.
enum class Diagonal {
    Rising,  // along the diagonal from the cell's lower-left corner to its upper-right
    Falling, // from its lower-right corner to its upper-left
    Adaptive // the one whose two ends' mean value is nearer f at the cell's centre (ties: Rising)
};
const char* diagonalName(Diagonal d); // "rising", "falling", "adaptive"

// The unit square cut into n x n cells, each into two counter-clockwise triangles. Vertex
// (i, j), 0 <= i, j <= n, is at (i / n, j / n) with index j (n + 1) + i; cell (i, j) (its
// lower-left corner is vertex (i, j)) is cell k = j n + i, and its triangles are 2k and 2k + 1.
// f is only read for Diagonal::Adaptive, at the cell's four corners and its centre. Throws
// cg::InputError for n < 1, its message naming n ("n = 0" for n = 0).
PlanarMesh triangulateGrid(int n, Diagonal diagonal, const std::function<double(glm::dvec2)>& f);

// ---------------------------------------------------------------- Task 09.5 (§9.5)

// A mesh as an OBJ file has it: each triangle corner names a position and, separately, a
// texture coordinate, so one position can have several texture coordinates (a seam, §9.5).
struct CornerMesh {
    std::vector<glm::dvec3> positions;
    std::vector<glm::dvec2> uvs;
    std::vector<glm::ivec3> positionIndex; // per triangle, counter-clockwise from the front
    std::vector<glm::ivec3> uvIndex;       // per triangle, the same corners' uvs
};

// A mesh whose vertices carry one texture coordinate each: what a renderer (and cg::TriMesh)
// takes. positions and uvs have one entry per vertex.
struct TexturedMesh {
    std::vector<glm::dvec3> positions;
    std::vector<glm::dvec2> uvs;
    std::vector<glm::ivec3> triangles;
};

// One vertex per distinct (position index, uv index) pair, numbered in the order the pairs
// first appear, triangle by triangle and corner by corner: a position on a seam becomes as
// many vertices as it has texture coordinates, each keeping its own. Throws cg::InputError
// when the two index lists differ in length (its message containing "uvs") or an index is out
// of range (containing "out of range").
TexturedMesh splitSeams(const CornerMesh& mesh);

// ---------------------------------------------------------------- Task 09.6 (§9.6)

// The texture coordinate at a point of a triangle, from its barycentric weights b1 and b2 for
// corners 1 and 2 (corner 0's is 1 - b1 - b2), as cg::MeshHit gives them.
glm::dvec2 textureCoordinate(const TexturedMesh& mesh, int triangle, double b1, double b2);

// Bilinear texture lookup, repeating: u runs across the image and v up it (v = 0 is the bottom
// edge of the bottom row, OBJ's convention), texel (i, j) (row j from the top) has its centre at
// u = (i + 1/2) / w, v = 1 - (j + 1/2) / h, and coordinates outside [0, 1) wrap around.
// Throws cg::InputError, its message containing "empty", for a texture without texels.
glm::vec3 sampleTexture(const cg::Image& texture, glm::dvec2 uv);

} // namespace meshfn
