// The control-mesh file the driver reads (given): a small part of Wavefront OBJ plus creases.
//
//   # a comment
//   v x y z            a vertex (numbered from 1 in the file, from 0 in ControlMesh)
//   f i j k ...        a face of 3 or more vertices, counter-clockwise seen from outside
//                      ("i/t/n" is read as i; negative indices count back from the last vertex)
//   crease i j         an infinitely sharp edge between vertices i and j (not OBJ: other viewers
//                      ignore the line)
//
// Other OBJ statements (vn, vt, o, g, s, usemtl, mtllib) are skipped. Everything else is an
// error naming the file and line, as is a face naming a vertex not yet read, a repeated vertex
// in a face, an edge in more than two faces or twice in one direction, a crease that is not an
// edge, or a vertex in no face.
#pragma once
#include "subdivision.h"

#include <string>

namespace subdiv {

// Throws cg::InputError("file:line: ...") on anything the format above does not allow.
ControlMesh readControlMesh(const std::string& path);

} // namespace subdiv
