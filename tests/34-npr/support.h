// Lab 34-npr: what the tests share: OpenMesh's halfedge mesh built from the same triangles (the
// reference for the edges, the normals and the dihedral angles: a library no one here wrote),
// edge sets as sorted vertex pairs, and the lab's meshes.
#pragma once
#include "cg/testing.h"
#include "drawing.h"
#include "npr.h"
#include "surfaces.h"

// OpenMesh's headers warn under -Wextra (its kernel's handles): not the lab's code.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#pragma GCC diagnostic pop
#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace nprtest {

using namespace npr;

constexpr double kPi = std::numbers::pi;

inline std::string dataFile(const std::string& name) {
    return std::string(CG_LAB_DATA_DIR) + "/" + name;
}

// ---- OpenMesh ---------------------------------------------------------------------------------

struct DoubleTraits : OpenMesh::DefaultTraits {
    typedef OpenMesh::Vec3d Point;
    typedef OpenMesh::Vec3d Normal;
};
using OMesh = OpenMesh::TriMesh_ArrayKernelT<DoubleTraits>;

// The same mesh in OpenMesh: vertex k is vertex k, face f is triangle f.
inline OMesh toOpenMesh(const cg::TriMesh& m) {
    OMesh om;
    std::vector<OMesh::VertexHandle> v;
    for (const glm::dvec3& p : m.positions)
        v.push_back(om.add_vertex(OMesh::Point(p.x, p.y, p.z)));
    for (const glm::ivec3& t : m.triangles)
        om.add_face(v[std::size_t(t.x)], v[std::size_t(t.y)], v[std::size_t(t.z)]);
    om.request_face_normals();
    om.update_face_normals();
    return om;
}

// One edge as OpenMesh sees it.
struct ReferenceEdge {
    int v0, v1;
    bool boundary;
    std::set<int> faces;
    double dihedral; // OpenMesh's calc_dihedral_angle: signed, 0 on a boundary
};

inline std::vector<ReferenceEdge> referenceEdges(const OMesh& om) {
    std::vector<ReferenceEdge> out;
    for (auto eh : om.edges()) {
        const auto h0 = om.halfedge_handle(eh, 0), h1 = om.halfedge_handle(eh, 1);
        int a = om.from_vertex_handle(h0).idx(), b = om.to_vertex_handle(h0).idx();
        ReferenceEdge r{std::min(a, b), std::max(a, b), om.is_boundary(eh), {}, 0.0};
        for (auto h : {h0, h1})
            if (om.face_handle(h).is_valid()) r.faces.insert(om.face_handle(h).idx());
        r.dihedral = om.calc_dihedral_angle(eh);
        out.push_back(r);
    }
    std::sort(out.begin(), out.end(), [](const ReferenceEdge& x, const ReferenceEdge& y) {
        return std::make_pair(x.v0, x.v1) < std::make_pair(y.v0, y.v1);
    });
    return out;
}

// ---- edge sets --------------------------------------------------------------------------------

using Pairs = std::set<std::pair<int, int>>;

inline Pairs pairsOf(const Edges& edges) {
    Pairs p;
    for (const Edge& e : edges)
        p.insert({std::min(e.v0, e.v1), std::max(e.v0, e.v1)});
    return p;
}

inline std::string describe(const Pairs& p, std::size_t most = 12) {
    std::ostringstream o;
    o << p.size() << " edges {";
    std::size_t k = 0;
    for (const auto& [a, b] : p) {
        if (k++ == most) {
            o << " ...";
            break;
        }
        o << " " << a << "-" << b;
    }
    o << " }";
    return o.str();
}

// The edge list worked out without the student's meshEdges: OpenMesh's, as Edges.
inline Edges edgesFromOpenMesh(const cg::TriMesh& m) {
    Edges out;
    for (const ReferenceEdge& r : referenceEdges(toOpenMesh(m))) {
        Edge e{r.v0, r.v1, *r.faces.begin(), r.faces.size() > 1 ? *r.faces.rbegin() : -1};
        out.push_back(e);
    }
    return out;
}

// How many edges of the set meet at each vertex.
inline std::vector<int> degrees(const Edges& edges, std::size_t vertices) {
    std::vector<int> d(vertices, 0);
    for (const Edge& e : edges) {
        ++d[std::size_t(e.v0)];
        ++d[std::size_t(e.v1)];
    }
    return d;
}

// The twice-signed area of a polygon (shoelace): a stroke outline's ink.
inline double polygonArea(const std::vector<glm::vec2>& p) {
    double a = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        const glm::dvec2 u(p[i]), v(p[(i + 1) % p.size()]);
        a += u.x * v.y - v.x * u.y;
    }
    return a / 2;
}

inline View perspectiveFrom(glm::dvec3 eye) { return View{true, eye, {}}; }
inline View orthographicAlong(glm::dvec3 direction) { return View{false, {}, direction}; }

} // namespace nprtest
