// Lab 25-mesh-processing (given): how far a simplified mesh is from the original, as the tests
// and the study measure it: points spread evenly over each surface (every vertex, and points
// on each triangle in proportion to its area), each point's distance to the nearest point of
// the other surface, both ways. The Hausdorff distance is the largest of those distances, the
// RMS distance their root mean square, weighted by the area each point stands for.
#pragma once
#include "mesh_processing.h"

namespace mp {

struct MeshDistance {
    double hausdorff = 0;
    double rms = 0;
};

// The symmetric distance between a and b with about `samples` points on each (plus their
// vertices). Throws std::invalid_argument when either has no triangles.
MeshDistance meshDistance(const TriMesh& a, const TriMesh& b, int samples = 20000);

// The diagonal of the mesh's bounding box: distances are reported as a share of it.
double boxDiagonal(const TriMesh& mesh);

} // namespace mp
