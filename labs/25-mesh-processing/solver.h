// Lab 25-mesh-processing (given): the sparse least-squares solve of Task 25.6, by Eigen 3. The
// lesson is the system (which rows, which weights); the solve is the library's.
#pragma once
#include "mesh_processing.h"

#include <glm/vec3.hpp>
#include <vector>

namespace mp {

// The x (cols of them) minimizing |A x - b|^2 for each of the three coordinates at once, A the
// rows x cols sparse matrix of `a` (entries with the same row and column are summed) and b one
// point per row: the normal equations A^T A x = A^T b by Eigen's SimplicialLDLT. Throws
// std::invalid_argument when an entry is outside the matrix or b has another length, and
// std::runtime_error when A^T A is singular (a vertex neither the Laplacian nor an anchor ties).
std::vector<glm::dvec3> solveLeastSquares(int rows, int cols, const std::vector<Entry>& a,
                                          const std::vector<glm::dvec3>& b);

} // namespace mp
