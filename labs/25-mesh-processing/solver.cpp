// Lab 25-mesh-processing (given): solver.h says what it solves.
#include "solver.h"

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#include <stdexcept>
#include <string>

namespace mp {

std::vector<glm::dvec3> solveLeastSquares(int rows, int cols, const std::vector<Entry>& a,
                                          const std::vector<glm::dvec3>& b) {
    if (rows < 0 || cols < 0 || b.size() != std::size_t(rows))
        throw std::invalid_argument("solveLeastSquares: " + std::to_string(b.size()) +
                                    " right-hand sides for " + std::to_string(rows) + " rows");
    std::vector<Eigen::Triplet<double>> triplets;
    triplets.reserve(a.size());
    for (const Entry& e : a) {
        if (e.row < 0 || e.row >= rows || e.col < 0 || e.col >= cols)
            throw std::invalid_argument("solveLeastSquares: entry (" + std::to_string(e.row) + ", " +
                                        std::to_string(e.col) + ") is outside the " +
                                        std::to_string(rows) + " x " + std::to_string(cols) +
                                        " matrix");
        triplets.emplace_back(e.row, e.col, e.value);
    }
    Eigen::SparseMatrix<double> m(rows, cols);
    m.setFromTriplets(triplets.begin(), triplets.end());
    const Eigen::SparseMatrix<double> normal = m.transpose() * m;
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(normal);
    if (ldlt.info() != Eigen::Success)
        throw std::runtime_error("solveLeastSquares: A^T A is singular");
    std::vector<glm::dvec3> x(std::size_t(cols), glm::dvec3(0.0));
    for (int c = 0; c < 3; ++c) {
        Eigen::VectorXd rhs(rows);
        for (int r = 0; r < rows; ++r) rhs[r] = b[std::size_t(r)][c];
        const Eigen::VectorXd solution = ldlt.solve(m.transpose() * rhs);
        if (ldlt.info() != Eigen::Success)
            throw std::runtime_error("solveLeastSquares: the solve failed");
        for (int i = 0; i < cols; ++i) x[std::size_t(i)][c] = solution[i];
    }
    return x;
}

} // namespace mp
