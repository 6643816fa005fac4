// An indexed triangle mesh and a picture of it: the mesh layer the modelling labs share (23
// subdivision and 24 implicits; 08, 09, 25 and 34 build on it), and what each pixel sees of a
// mesh, for a lab that shades it its own way (06). A lab's own surface type (a quad mesh, a
// half-edge structure) is the lab's; it hands a TriMesh here to be drawn, measured or written
// out for another viewer.
// Library cg_mesh (links Embree through cg_raytrace): cg_add_lab(... LIBS cg_mesh).
#pragma once
#include "cg/camera.h"
#include "cg/image.h"

#include <cstdint>
#include <glm/vec3.hpp>
#include <string>
#include <vector>

namespace cg {

struct TriMesh {
    std::vector<glm::dvec3> positions;
    std::vector<glm::ivec3> triangles; // indices into positions, counter-clockwise from the front
    // Which edges a picture draws, one mask per triangle: bit k for the edge from corner k to
    // corner k + 1 (mod 3). Empty: every edge. triangulatePolygons fills it so that a polygon's
    // own sides are drawn and the diagonals it was cut along are not.
    std::vector<std::uint8_t> drawnEdges;
};

// A polygon mesh as triangles: each face (3 or more indices into positions, counter-clockwise)
// is fanned from its first corner, and only the faces' sides are marked as drawn edges. Throws
// cg::InputError for a face of fewer than 3 corners.
TriMesh triangulatePolygons(std::vector<glm::dvec3> positions,
                            const std::vector<std::vector<int>>& faces);

// Why a mesh cannot be drawn or measured ("triangle 12 names vertex 40 of 38", "vertex 3 is not
// a finite point", a drawnEdges list of the wrong length), or empty if it can. Degenerate
// (zero-area) triangles are allowed.
std::string meshProblem(const TriMesh& mesh);

// The axis-aligned box around the positions: lo and hi corners (both 0 for an empty mesh).
void meshBounds(const TriMesh& mesh, glm::dvec3& lo, glm::dvec3& hi);

// A perspective camera that sees the whole mesh: it looks at the centre of the mesh's bounding
// box from `direction` (need not be unit), far enough that the box's bounding sphere fills
// `fill` of the smaller side of the view.
Camera frameMesh(const TriMesh& mesh, const glm::dvec3& direction = {1.0, 0.8, 1.6},
                 double verticalFovDegrees = 30.0, double fill = 0.85);

// The unit sphere as an icosahedron subdivided `levels` times, each triangle into four with the
// new vertices pushed out to the sphere: 20 * 4^levels triangles and 10 * 4^levels + 2 vertices,
// counter-clockwise seen from outside, every vertex of valence 5 or 6.
TriMesh icosphere(int levels);

// Pictures in a row, top-aligned, `gap` pixels of `fill` apart (RGB): a mesh lab's before and
// after, or its levels of detail.
Image sideBySide(const std::vector<Image>& panels, int gap = 4, float fill = 1.0f);

struct MeshPicture {
    int width = 256;
    int height = 256;
    glm::vec3 front{0.80f, 0.62f, 0.42f};   // linear albedo of the front side
    glm::vec3 back{0.25f, 0.35f, 0.80f};    // the back side: a hole or a flipped face shows blue
    glm::vec3 background{1.0f, 1.0f, 1.0f};
    bool edges = true;                      // draw the edges (TriMesh::drawnEdges), one pixel wide
    glm::vec3 edgeColour{0.08f, 0.08f, 0.08f};
    // Edges a lab marks (a boundary, an edge about to collapse), drawn two pixels wide in
    // markColour whether or not `edges` is on: one mask per triangle as TriMesh::drawnEdges
    // (bit k: corner k to k + 1). Empty: none.
    std::vector<std::uint8_t> markedEdges;
    glm::vec3 markColour{0.85f, 0.10f, 0.10f};
};

// Draws the mesh from `camera`: one ray per pixel centre (Embree, cg/raytrace.h), flat shading
// by a light at the eye (|n.v| times the side's albedo, plus 0.15 ambient), so facets show
// exactly the triangles the mesh has. Linear RGB; saveImage(..., "x.png") encodes it.
// Throws cg::InputError with meshProblem() if the mesh cannot be drawn.
Image renderMesh(const TriMesh& mesh, const Camera& camera, const MeshPicture& style = {});

// What one pixel of a mesh's picture sees: the nearest triangle along the ray through the pixel's
// centre (the same rays renderMesh casts), its barycentric weights and the ray. A lab that
// shades a mesh its own way (flat, Gouraud, per-pixel normals) takes the visibility from here
// and decides the colour itself.
struct MeshHit {
    int triangle = -1;     // index into TriMesh::triangles; -1: the ray hits nothing
    double b1 = 0, b2 = 0; // barycentric weights of the triangle's corners 1 and 2 (corner 0's
                           // is 1 - b1 - b2)
    double t = 0;          // origin + t * direction is the hit point
    glm::dvec3 origin{0.0};    // the ray: the eye (perspective) or a point of the view window
    glm::dvec3 direction{0.0}; // unit, world space
};

// One MeshHit per pixel, row by row from the top (pixel (x, y) is hits[y * width + x]); rays
// start at camera.zNear as renderMesh's do. Throws cg::InputError as renderMesh does.
std::vector<MeshHit> meshHits(const TriMesh& mesh, const Camera& camera, int width, int height);

// Writes the mesh as a Wavefront OBJ (v and f lines, 1-based), for a viewer such as Blender or
// MeshLab. Throws cg::InputError naming the path if it cannot be written.
void saveObj(const TriMesh& mesh, const std::string& path);

} // namespace cg
