// Mesh files: a triangle mesh read from a Wavefront OBJ (through tinyobjloader) or an ASCII PLY
// file, as written. Nothing is welded, repaired, reoriented or dropped: a vertex no face uses, a
// face written twice, a face turned inside out and a non-manifold edge all reach the lab, which
// may be about finding them (lab 08). What a file gets wrong as a file (a truncated line, a face
// naming a vertex that does not exist, a number that is not finite) is an InputError naming the
// file and line ("bunny.ply:14: vertex 9 does not exist (8 vertices)").
// Library cg_mesh: cg_add_lab(... LIBS cg_mesh).
#pragma once
#include "cg/mesh.h"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <string>
#include <vector>

namespace cg {

// A mesh file's contents. The triangles are the file's faces fanned from their first corner
// (triangulatePolygons: drawnEdges keeps the polygons' sides); the per-corner lists follow the
// triangles, three entries per triangle, and are empty when the file gives no such data (or
// gives it for only some corners).
struct MeshFile {
    TriMesh mesh;
    std::vector<glm::dvec2> cornerUVs;     // OBJ "vt" of each triangle corner
    std::vector<glm::dvec3> cornerNormals; // OBJ "vn" of each triangle corner (as written)
    std::vector<std::vector<int>> polylines; // OBJ "l" lines: vertex indices (0-based)
    std::vector<int> faceOfTriangle;         // which face of the file each triangle came from
    std::vector<int> faceLine;               // the line of the file each face is written on
};

// By the extension (.obj or .ply, any case). OBJ: v (x y z, an optional w or r g b), vt, vn,
// f (3 or more corners "i", "i/t", "i//n", "i/t/n", negative counting back), l, and the
// statements a mesh file carries without geometry (o, g, s, usemtl, mtllib: materials are not
// read). PLY: "format ascii 1.0", an element "vertex" with float properties x, y, z, an
// element "face" with a list property vertex_indices (or vertex_index), other elements and
// properties read and skipped. Throws cg::InputError("file:line: why").
//
// What a lab cannot do without, refused when missing: faces, at least one; textureCoordinates,
// a "vt" at every face corner (refused by the line that lacks one; so an OBJ file, since PLY
// carries none here), and faces too.
struct MeshNeeds {
    bool faces = false;
    bool textureCoordinates = false;
};
MeshFile readMeshFile(const std::string& path, MeshNeeds needs = {});

// readMeshFile(path).mesh.
TriMesh loadMesh(const std::string& path);

// Writes positions and triangles as an ASCII PLY (the OBJ writer is cg::saveObj, cg/mesh.h).
void savePly(const TriMesh& mesh, const std::string& path);

} // namespace cg
