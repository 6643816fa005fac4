// Lab 25-mesh-processing: OpenMesh's and meshoptimizer's sides of support.h, and no tests. The
// one file that includes their headers. OpenMesh's positions in double (its default is float).
#include "support.h"

// OpenMesh's headers warn under -Wmaybe-uninitialized in an unoptimized build (the sanitize
// preset): its kernel's code, not the lab's.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <OpenMesh/Core/System/omstream.hh>
#pragma GCC diagnostic pop
#include <map>
#include <meshoptimizer.h>
#include <set>

namespace mptest {

namespace {

struct Traits : OpenMesh::DefaultTraits {
    using Point = OpenMesh::Vec3d;
    using Normal = OpenMesh::Vec3d;
};
using OmMesh = OpenMesh::TriMesh_ArrayKernelT<Traits>;

std::vector<unsigned> flat(const std::vector<glm::ivec3>& triangles) {
    std::vector<unsigned> out;
    for (const glm::ivec3& t : triangles) out.insert(out.end(), {unsigned(t.x), unsigned(t.y), unsigned(t.z)});
    return out;
}

} // namespace

OmView openMeshView(const TriMesh& mesh) {
    static const bool quiet = [] {
        omerr().disable();
        return true;
    }();
    (void)quiet;
    OmMesh om;
    OmView view;
    std::vector<OmMesh::VertexHandle> vh;
    for (const glm::dvec3& p : mesh.positions) vh.push_back(om.add_vertex(OmMesh::Point(p.x, p.y, p.z)));
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
        const glm::ivec3& f = mesh.triangles[t];
        if (!om.add_face(vh[std::size_t(f.x)], vh[std::size_t(f.y)], vh[std::size_t(f.z)]).is_valid())
            view.refused.push_back(int(t));
    }
    for (const auto v : om.vertices()) {
        view.vertices += !om.is_isolated(v);
        view.valence.push_back(int(om.valence(v)));
        view.boundary.push_back(om.is_boundary(v));
        std::vector<int> ring;
        for (const auto w : om.vv_range(v)) ring.push_back(w.idx());
        view.ring.push_back(ring);
    }
    view.edges = int(om.n_edges());
    view.faces = int(om.n_faces());
    std::set<int> seen;
    for (const auto h : om.halfedges()) {
        if (!om.is_boundary(h) || seen.count(h.idx())) continue;
        int length = 0;
        auto g = h;
        do {
            seen.insert(g.idx());
            ++length;
            g = om.next_halfedge_handle(g);
        } while (g != h && length <= int(om.n_halfedges()));
        view.loopLengths.push_back(length);
    }
    std::sort(view.loopLengths.begin(), view.loopLengths.end());
    std::vector<char> reached(om.n_faces(), 0);
    for (const auto f : om.faces()) {
        if (reached[std::size_t(f.idx())]) continue;
        ++view.components;
        std::vector<OmMesh::FaceHandle> stack{f};
        reached[std::size_t(f.idx())] = 1;
        while (!stack.empty()) {
            const auto g = stack.back();
            stack.pop_back();
            for (const auto n : om.ff_range(g))
                if (!reached[std::size_t(n.idx())]) {
                    reached[std::size_t(n.idx())] = 1;
                    stack.push_back(n);
                }
        }
    }
    return view;
}

TriMesh meshoptSimplify(const TriMesh& mesh, int target) {
    std::vector<float> xyz;
    for (const glm::dvec3& p : mesh.positions) xyz.insert(xyz.end(), {float(p.x), float(p.y), float(p.z)});
    const std::vector<unsigned> indices = flat(mesh.triangles);
    std::vector<unsigned> out(indices.size());
    const std::size_t n = meshopt_simplify(out.data(), indices.data(), indices.size(), xyz.data(),
                                           mesh.positions.size(), 3 * sizeof(float),
                                           3 * std::size_t(target), 1.0f, 0, nullptr);
    TriMesh m;
    std::map<unsigned, int> index;
    for (std::size_t i = 0; i < n; ++i)
        if (index.emplace(out[i], int(index.size())).second) m.positions.push_back(mesh.positions[out[i]]);
    for (std::size_t i = 0; i + 2 < n; i += 3)
        m.triangles.emplace_back(index[out[i]], index[out[i + 1]], index[out[i + 2]]);
    return m;
}

double meshoptAcmr(const std::vector<glm::ivec3>& triangles, int vertexCount, int cacheSize) {
    const std::vector<unsigned> indices = flat(triangles);
    return double(meshopt_analyzeVertexCache(indices.data(), indices.size(), std::size_t(vertexCount),
                                             unsigned(cacheSize), 0, 0)
                      .acmr);
}

std::vector<glm::ivec3> meshoptOrder(const std::vector<glm::ivec3>& triangles, int vertexCount) {
    const std::vector<unsigned> indices = flat(triangles);
    std::vector<unsigned> out(indices.size());
    meshopt_optimizeVertexCache(out.data(), indices.data(), indices.size(), std::size_t(vertexCount));
    std::vector<glm::ivec3> order;
    for (std::size_t i = 0; i + 2 < out.size(); i += 3) order.emplace_back(out[i], out[i + 1], out[i + 2]);
    return order;
}

std::string halfEdgeProblem(const mp::HalfEdgeMesh& h, const TriMesh& mesh) {
    const int n = h.halfEdgeCount(), F = int(mesh.triangles.size());
    auto say = [](const std::string& s) { return s; };
    if (h.faceCount != F) return say("faceCount is " + std::to_string(h.faceCount) + ", not " + std::to_string(F));
    if (h.vertexCount != int(mesh.positions.size())) return say("vertexCount is not the number of positions");
    for (const auto* v : {&h.twin, &h.next, &h.prev, &h.face})
        if (int(v->size()) != n) return say("to, twin, next, prev and face must have one entry per half-edge");
    if (int(h.outgoing.size()) != h.vertexCount) return say("outgoing must have one entry per vertex");
    if (n < 3 * F) return say("fewer half-edges than 3 per triangle");
    for (int f = 0; f < F; ++f)
        for (int k = 0; k < 3; ++k) {
            const int e = 3 * f + k;
            if (h.to[std::size_t(e)] != mesh.triangles[std::size_t(f)][(k + 1) % 3] || h.face[std::size_t(e)] != f ||
                h.next[std::size_t(e)] != 3 * f + (k + 1) % 3)
                return say("half-edge " + std::to_string(e) + " must run along triangle " + std::to_string(f) +
                           " from corner " + std::to_string(k) + " to corner " + std::to_string((k + 1) % 3) +
                           ", its next the triangle's next side");
        }
    for (int e = 0; e < n; ++e) {
        const int t = h.twin[std::size_t(e)];
        if (t < 0 || t >= n)
            return say("half-edge " + std::to_string(e) + (e >= 3 * F ? " (a boundary one)" : "") +
                       " has no twin: every half-edge needs one, on the boundary too");
        if (h.twin[std::size_t(t)] != e) return say("twin(twin(" + std::to_string(e) + ")) is not itself");
        const int nx = h.next[std::size_t(e)], pv = h.prev[std::size_t(e)];
        if (nx < 0 || nx >= n || pv < 0 || pv >= n) return say("half-edge " + std::to_string(e) + " has no next or prev");
        if (h.prev[std::size_t(nx)] != e) return say("prev(next(" + std::to_string(e) + ")) is not itself");
        if (h.to[std::size_t(t)] != h.to[std::size_t(pv)])
            return say("half-edge " + std::to_string(e) + "'s twin does not point back to where it starts");
        if (e >= 3 * F && h.face[std::size_t(e)] != -1) return say("a boundary half-edge must have face -1");
        if (e >= 3 * F && h.face[std::size_t(t)] < 0) return say("a boundary half-edge's twin must have a face");
        if (h.face[std::size_t(e)] < 0 && h.face[std::size_t(nx)] >= 0)
            return say("boundary half-edge " + std::to_string(e) + "'s next is not on the boundary");
    }
    for (int v = 0; v < h.vertexCount; ++v) {
        const int e = h.outgoing[std::size_t(v)];
        if (e < 0) continue;
        if (e >= n || h.from(e) != v) return say("outgoing[" + std::to_string(v) + "] does not leave vertex " + std::to_string(v));
    }
    return "";
}

} // namespace mptest
