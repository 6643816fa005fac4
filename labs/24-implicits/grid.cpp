// Lab 24-implicits (given): sampling a field on a grid, and the checks every task that takes a
// grid makes first.
#include "implicits.h"

#include <cmath>
#include <string>

namespace implicits {

namespace {

std::string cellsProblem(std::initializer_list<int> cells, double spacing, std::size_t values,
                         std::size_t expected, bool finiteValues) {
    for (int n : cells)
        if (n < 1 || n > kMaxCells)
            return "a grid needs 1 to " + std::to_string(kMaxCells) +
                   " cells along each axis, not " + std::to_string(n);
    if (!(spacing > 0) || !std::isfinite(spacing))
        return "the grid's spacing must be a finite number > 0";
    if (values != expected)
        return "the grid's values hold " + std::to_string(values) + " numbers, not " +
               std::to_string(expected);
    if (!finiteValues) return "a grid value is not a finite number";
    return "";
}

template <typename Values> bool allFinite(const Values& v) {
    for (double x : v)
        if (!std::isfinite(x)) return false;
    return true;
}

} // namespace

std::string gridProblem(const Grid2& g) {
    const std::size_t expected =
        g.nx < 1 || g.ny < 1 ? 0 : std::size_t(g.nx + 1) * std::size_t(g.ny + 1);
    return cellsProblem({g.nx, g.ny}, g.spacing, g.values.size(), expected, allFinite(g.values));
}

std::string gridProblem(const Grid3& g) {
    const std::size_t expected =
        g.nx < 1 || g.ny < 1 || g.nz < 1
            ? 0
            : std::size_t(g.nx + 1) * std::size_t(g.ny + 1) * std::size_t(g.nz + 1);
    return cellsProblem({g.nx, g.ny, g.nz}, g.spacing, g.values.size(), expected,
                        allFinite(g.values));
}

Grid2 sampleGrid(const Field2& f, Vec2 lo, double spacing, int nx, int ny) {
    Grid2 g{lo, spacing, nx, ny, {}};
    if (const std::string why = cellsProblem({nx, ny}, spacing, 0, 0, true); !why.empty())
        throw cg::InputError("sampleGrid: " + why);
    g.values.resize(std::size_t(nx + 1) * std::size_t(ny + 1));
    for (int j = 0; j <= ny; ++j)
        for (int i = 0; i <= nx; ++i)
            g.values[std::size_t(i + (nx + 1) * j)] = f(g.point(i, j));
    return g;
}

Grid3 sampleGrid(const Field3& f, Vec3 lo, double spacing, int nx, int ny, int nz) {
    Grid3 g{lo, spacing, nx, ny, nz, {}};
    if (const std::string why = cellsProblem({nx, ny, nz}, spacing, 0, 0, true); !why.empty())
        throw cg::InputError("sampleGrid: " + why);
    g.values.resize(std::size_t(nx + 1) * std::size_t(ny + 1) * std::size_t(nz + 1));
    for (int k = 0; k <= nz; ++k)
        for (int j = 0; j <= ny; ++j)
            for (int i = 0; i <= nx; ++i)
                g.values[g.index(i, j, k)] = f(g.point(i, j, k));
    return g;
}

} // namespace implicits
