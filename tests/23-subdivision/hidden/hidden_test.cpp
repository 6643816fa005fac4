// Hidden variants of lab 23-subdivision (instructor only: left out of the student release).
// Other control meshes, so that a submission tuned to the visible ones fails: a fan of valence
// 7, a creased hexagonal tower with an apex of valence 6, a ring (a closed mesh of genus 1), each
// held against OpenSubdiv as the visible tests are.
#include "../support.h"

using namespace subdiv;
using namespace sdtest;

namespace {

// A hexagonal tower: a hexagon below, six quads, six triangles to an apex (valence 6), with
// the hexagon's rim creased.
ControlMesh hexTower() {
    ControlMesh m;
    const int n = 6;
    for (int k = 0; k < 2; ++k)
        for (int i = 0; i < n; ++i) {
            const double a = 2 * std::numbers::pi * i / n;
            m.positions.push_back({std::cos(a), k ? 0.8 : -1.0, -std::sin(a)});
        }
    m.positions.push_back({0.2, 1.7, 0.1});
    std::vector<int> bottom;
    for (int i = 0; i < n; ++i)
        bottom.push_back((n - i) % n);
    m.faces.push_back(bottom);
    for (int i = 0; i < n; ++i) {
        const int j = (i + 1) % n;
        m.faces.push_back({i, j, n + j, n + i});
        m.creases.push_back({i, j});
    }
    for (int i = 0; i < n; ++i)
        m.faces.push_back({n + i, n + (i + 1) % n, 2 * n});
    return m;
}

// A torus of 8 x 4 quads with one quad split into two triangles along a diagonal: closed, no
// boundary; the diagonal's two ends have valence 5, and after one step the triangles' face
// points have valence 3.
ControlMesh ring() {
    ControlMesh m;
    const int nu = 8, nv = 4;
    for (int i = 0; i < nu; ++i)
        for (int j = 0; j < nv; ++j) {
            const double a = 2 * std::numbers::pi * i / nu, b = 2 * std::numbers::pi * j / nv;
            const double r = 1.0 + 0.4 * std::cos(b) * (i == 0 ? 0.5 : 1.0);
            m.positions.push_back({r * std::cos(a), 0.4 * std::sin(b), -r * std::sin(a)});
        }
    auto at = [&](int i, int j) { return ((i + nu) % nu) * nv + (j + nv) % nv; };
    for (int i = 0; i < nu; ++i)
        for (int j = 0; j < nv; ++j) {
            if (i == 3 && j == 1) { // the split quad
                m.faces.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
                m.faces.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
                continue;
            }
            m.faces.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)});
        }
    return m;
}

} // namespace

TEST(Hidden, Task5_OtherValences) {
    expectVertexPoints(fan(7), "a fan of 7 quads");
    expectVertexPoints(hexTower(), "a creased hexagonal tower");
    expectVertexPoints(ring(), "a ring with one split quad");
}

TEST(Hidden, Task6_OtherMeshes) {
    expectRefinementMatches(fan(7), 2, "a fan of 7 quads");
    expectRefinementMatches(hexTower(), 2, "a creased hexagonal tower");
    expectRefinementMatches(ring(), 2, "a ring with one split quad");
}

TEST(Hidden, Task6_HexTowerPicture) {
    cg::testing::expectMatchesReferenceIn(
        CG_LAB_HIDDEN_REF_DIR, "hextower", meshPicture(toTriMesh(refineUniform(hexTower(), 3))),
        "the creased hexagonal tower differs (§23.3)", cg::testing::labThresholds());
}

TEST(Hidden, Task7_OtherMeshes) {
    expectLimit(fan(7), 1, "a fan of 7 quads");
    expectLimit(hexTower(), 1, "a creased hexagonal tower");
    expectLimit(ring(), 1, "a ring with one split quad");
}
