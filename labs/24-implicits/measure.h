// Lab 24-implicits (given): what the driver and the tests measure on a mesh: its area, the
// volume it encloses, and whether it is closed (every edge shared by exactly two triangles).
#pragma once
#include "cg/mesh.h"

#include <algorithm>
#include <cstdint>
#include <glm/geometric.hpp>
#include <map>
#include <utility>

namespace implicits {

// The sum of the triangles' areas.
inline double meshArea(const cg::TriMesh& m) {
    double sum = 0;
    for (const glm::ivec3& t : m.triangles) {
        const glm::dvec3 &a = m.positions[std::size_t(t.x)], &b = m.positions[std::size_t(t.y)],
                         &c = m.positions[std::size_t(t.z)];
        sum += glm::length(glm::cross(b - a, c - a)) / 2;
    }
    return sum;
}

// The signed volume: the sum over triangles of a . (b x c) / 6 (the divergence theorem). For a
// closed mesh whose triangles face outwards, the volume inside; facing inwards, its negative.
inline double meshVolume(const cg::TriMesh& m) {
    double sum = 0;
    for (const glm::ivec3& t : m.triangles)
        sum += glm::dot(m.positions[std::size_t(t.x)],
                        glm::cross(m.positions[std::size_t(t.y)], m.positions[std::size_t(t.z)])) /
               6;
    return sum;
}

// How the edges are shared: each undirected edge (by vertex indices) and how many triangles
// use it, and how many of those run it each way.
struct EdgeUse {
    int forward = 0, backward = 0; // a -> b with a < b, and b -> a
};
inline std::map<std::pair<int, int>, EdgeUse> edgeUses(const cg::TriMesh& m) {
    std::map<std::pair<int, int>, EdgeUse> uses;
    for (const glm::ivec3& t : m.triangles)
        for (int e = 0; e < 3; ++e) {
            const int a = t[e], b = t[(e + 1) % 3];
            if (a < b)
                ++uses[{a, b}].forward;
            else
                ++uses[{b, a}].backward;
        }
    return uses;
}

// Edges not shared by exactly two triangles running it opposite ways: 0 for a closed,
// consistently oriented mesh. A crack shows as edges used once.
inline std::size_t badEdges(const cg::TriMesh& m) {
    std::size_t bad = 0;
    for (const auto& [edge, use] : edgeUses(m))
        if (use.forward != 1 || use.backward != 1) ++bad;
    return bad;
}

// V - E + F: 2 for a closed surface of genus 0 (a sphere), 0 for a torus, -2 for genus 2.
inline long eulerCharacteristic(const cg::TriMesh& m) {
    return long(m.positions.size()) - long(edgeUses(m).size()) + long(m.triangles.size());
}

} // namespace implicits
