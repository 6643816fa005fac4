// Lab 08-mesh-basics (given): the --study of §8.3.3. Three ways to store the same triangles,
// their bytes per triangle as allocated, and the time each takes to find the boundary:
//   soup       three positions per triangle, no sharing: the boundary by matching the
//              positions of the triangles' sides (a map keyed by both ends);
//   indexed    positions once, triangles as indices (cg::TriMesh): your boundaryEdges;
//   adjacency  indexed plus each triangle's three neighbours (your triangleNeighbours, built
//              before the clock starts): the boundary is the sides with no neighbour.
// On sheets of 16 x 16 to 256 x 256 cells with a hole, 360 to 93984 triangles; writes
// study.csv, study.png (time per triangle against bytes per triangle) and study_sizes.png (time
// against triangles).
#pragma once
#include "mesh_basics.h"

#include <filesystem>

namespace mb {

// A square sheet of n x n cells, two triangles each, with the cells of a central disk left out.
TriMesh holedSheet(int n);

void runStudy(const std::filesystem::path& out, bool quiet);

} // namespace mb
