// Lab 24-implicits: marching cubes held against a reference no one here wrote: OpenVDB's
// volumeToMesh (openvdb/tools/VolumeToMesh.h, Debian's libopenvdb-dev) on the same samples.
// Only the tests link OpenVDB (TEST_LIBS), so a student's file cannot call it.
#include "support.h"

#include <openvdb/openvdb.h>
#include <openvdb/tools/VolumeToMesh.h>

using namespace implicits;
using namespace imptest;

namespace {

// OpenVDB's mesh of the zero level of the grid's values, in the grid's coordinates. Its voxels
// are the lattice points (voxel (i, j, k) holds the value at point (i, j, k)); the background,
// far outside, covers what the grid does not. It returns quads and triangles; each quad is two
// triangles here (the area of a non-planar quad depends on the split, by O(h^2) only).
cg::TriMesh openVdbMesh(const Grid3& g) {
    openvdb::initialize();
    openvdb::FloatGrid::Ptr grid = openvdb::FloatGrid::create(1e30f);
    openvdb::FloatGrid::Accessor acc = grid->getAccessor();
    for (int k = 0; k <= g.nz; ++k)
        for (int j = 0; j <= g.ny; ++j)
            for (int i = 0; i <= g.nx; ++i)
                acc.setValue(openvdb::Coord(i, j, k), float(g.at(i, j, k)));
    std::vector<openvdb::Vec3s> points;
    std::vector<openvdb::Vec3I> triangles;
    std::vector<openvdb::Vec4I> quads;
    openvdb::tools::volumeToMesh(*grid, points, triangles, quads, 0.0, 0.0);
    cg::TriMesh m;
    for (const openvdb::Vec3s& p : points)
        m.positions.push_back(g.origin + g.spacing * Vec3(p.x(), p.y(), p.z()));
    for (const openvdb::Vec3I& t : triangles)
        m.triangles.push_back({int(t[0]), int(t[1]), int(t[2])});
    for (const openvdb::Vec4I& q : quads) {
        m.triangles.push_back({int(q[0]), int(q[1]), int(q[2])});
        m.triangles.push_back({int(q[0]), int(q[2]), int(q[3])});
    }
    return m;
}

} // namespace

// At 40 cells the solution is within 0.13% (area) and 0.23% (volume) of OpenVDB on the sphere
// and 0.30% and 0.62% on the torus; both converge to the closed forms at second order, OpenVDB
// from a little further. The tolerance, 1% in area and 2% in volume, is stated in the handout.
TEST(Unit, Task2_AgreesWithOpenVdb) {
    for (const auto& [name, grid] :
         {std::pair{"sphere", sphereGrid(40)}, std::pair{"torus", torusGrid(40)}}) {
        const cg::TriMesh mine = marchingCubes(grid), theirs = openVdbMesh(grid);
        ASSERT_EQ(badEdges(theirs), 0u) << "OpenVDB's own mesh of the " << name << " is closed";
        const double da = meshArea(mine) / meshArea(theirs) - 1;
        const double dv = std::fabs(meshVolume(mine)) / std::fabs(meshVolume(theirs)) - 1;
        EXPECT_LT(std::fabs(da), 0.01)
            << name << ": your area differs from OpenVDB's volumeToMesh by " << da * 100
            << "% on the same grid (1% allowed). Check the edge crossing (Task 24.1) and that "
            << "no cell's loops are missing or doubled (§24.6.1)";
        EXPECT_LT(std::fabs(dv), 0.02)
            << name << ": your volume differs from OpenVDB's by " << dv * 100 << "% (2% allowed)";
    }
}
