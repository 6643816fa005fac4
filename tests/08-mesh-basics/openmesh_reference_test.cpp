// Lab 08-mesh-basics: OpenMesh's side of support.h (openMeshView, openMeshCollapse,
// openMeshFlip), and no tests. The one file that includes OpenMesh's headers. Positions in
// double (OpenMesh's default is float), so that shapes compare exactly.
#include "support.h"

#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <OpenMesh/Core/System/omstream.hh>

namespace mbtest {

namespace {

struct Traits : OpenMesh::DefaultTraits {
    using Point = OpenMesh::Vec3d;
    using Normal = OpenMesh::Vec3d;
};
using OmMesh = OpenMesh::TriMesh_ArrayKernelT<Traits>;

// The mesh added vertex by vertex and face by face; add_face's complaints (printed to omerr) are
// silenced, the faces it refuses listed.
std::vector<OmMesh::VertexHandle> build(const TriMesh& mesh, OmMesh& om, std::vector<int>& refused) {
    static const bool quiet = [] {
        omerr().disable();
        return true;
    }();
    (void)quiet;
    std::vector<OmMesh::VertexHandle> vh;
    for (const glm::dvec3& p : mesh.positions) vh.push_back(om.add_vertex(OmMesh::Point(p.x, p.y, p.z)));
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
        const glm::ivec3& f = mesh.triangles[t];
        if (!om.add_face(vh[std::size_t(f.x)], vh[std::size_t(f.y)], vh[std::size_t(f.z)]).is_valid())
            refused.push_back(int(t));
    }
    return vh;
}

std::vector<Shape> faceShapes(const OmMesh& om) {
    std::vector<std::array<glm::dvec3, 3>> tris;
    for (const auto f : om.faces()) {
        std::array<glm::dvec3, 3> t;
        int k = 0;
        for (const auto v : om.fv_range(f)) {
            const OmMesh::Point& p = om.point(v);
            if (k < 3) t[std::size_t(k)] = {p[0], p[1], p[2]};
            ++k;
        }
        tris.push_back(t);
    }
    return shapes(tris);
}

} // namespace

OmView openMeshView(const TriMesh& mesh) {
    OmMesh om;
    OmView view;
    const auto vh = build(mesh, om, view.refused);
    view.vertices = int(om.n_vertices());
    view.edges = int(om.n_edges());
    view.faces = int(om.n_faces());
    view.euler = view.vertices - view.edges + view.faces;
    std::set<int> seen;
    for (const auto h : om.halfedges()) {
        if (!om.is_boundary(h)) continue;
        // The boundary halfedge has no face: the face beside it runs the other way.
        view.boundary.emplace_back(om.to_vertex_handle(h).idx(), om.from_vertex_handle(h).idx());
        if (seen.count(h.idx())) continue;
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
    std::sort(view.boundary.begin(), view.boundary.end(),
              [](glm::ivec2 p, glm::ivec2 q) { return p.x != q.x ? p.x < q.x : p.y < q.y; });
    for (const auto v : om.vertices())
        if (!om.is_manifold(v)) view.nonmanifoldVertices.push_back(v.idx());
    if (view.refused.empty())
        for (const glm::ivec3& t : mesh.triangles) {
            glm::ivec3 across(-1);
            for (int k = 0; k < 3; ++k) {
                const auto h = om.find_halfedge(vh[std::size_t(t[k])], vh[std::size_t(t[(k + 1) % 3])]);
                across[k] = om.face_handle(om.opposite_halfedge_handle(h)).idx();
            }
            view.neighbours.push_back(across);
        }
    return view;
}

OmEdit openMeshCollapse(const TriMesh& mesh, int a, int b, glm::dvec3 to) {
    OmMesh om;
    std::vector<int> refused;
    const auto vh = build(mesh, om, refused);
    om.request_vertex_status();
    om.request_edge_status();
    om.request_face_status();
    const auto h = om.find_halfedge(vh[std::size_t(b)], vh[std::size_t(a)]);
    OmEdit edit;
    if (!refused.empty() || !h.is_valid() || !om.is_collapse_ok(h)) return edit;
    om.collapse(h);
    om.set_point(vh[std::size_t(a)], OmMesh::Point(to.x, to.y, to.z));
    om.garbage_collection();
    edit.ok = true;
    edit.after = faceShapes(om);
    return edit;
}

OmEdit openMeshFlip(const TriMesh& mesh, int a, int b) {
    OmMesh om;
    std::vector<int> refused;
    const auto vh = build(mesh, om, refused);
    const auto h = om.find_halfedge(vh[std::size_t(a)], vh[std::size_t(b)]);
    OmEdit edit;
    if (!refused.empty() || !h.is_valid() || !om.is_flip_ok(om.edge_handle(h))) return edit;
    om.flip(om.edge_handle(h));
    edit.ok = true;
    edit.after = faceShapes(om);
    return edit;
}

} // namespace mbtest
