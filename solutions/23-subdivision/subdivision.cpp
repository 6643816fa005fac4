// Lab 23-subdivision: your file. Book chapter 23, "Splines and Subdivision Surfaces" (§23.2-23.3).
//
// Tasks, in order (handouts/23-subdivision.md has the details and the pictures):
//   23.1 bezierPatchPoint     a bicubic Bézier patch from its 16 control points
//   23.2 buildEdges           the edge table: each edge once, its faces, sharp or smooth
//   23.3 facePoints           the centroid of each face
//   23.4 edgePoints           smooth edges: ends and face points averaged; sharp: the midpoint
//   23.5 vertexPoints         smooth, crease and corner rules, any valence
//   23.6 refine               one Catmull-Clark step, and several under a face budget
//   23.7 limitPositions       where each vertex of a quad mesh ends up after infinitely many steps
//
// Each CG_TODO throws "not implemented" until you replace it with your code.
#include "subdivision.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <string>
#include <utility>

namespace subdiv {

// Task 23.1 (§23.2): the tensor product: cubic Bernstein weights in u and in v, summed over the
// 4 x 4 control points.
Point bezierPatchPoint(const BezierPatch& patch, double u, double v) {
    if (!(u >= 0 && u <= 1) || !(v >= 0 && v <= 1))
        throw cg::InputError("a Bezier patch is evaluated at (u, v) in [0, 1]^2, not (" +
                             std::to_string(u) + ", " + std::to_string(v) + ")");
    auto basis = [](double t) {
        const double s = 1 - t;
        return std::array<double, 4>{s * s * s, 3 * t * s * s, 3 * t * t * s, t * t * t};
    };
    const std::array<double, 4> bu = basis(u), bv = basis(v);
    Point p(0.0);
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j)
            p += bu[i] * bv[j] * patch.control[std::size_t(4 * i + j)];
    return p;
}

// Task 23.2 (§23.3): walk every face's corners, find or add the edge (a map from the sorted
// vertex pair), record the face on it, then number the edges in sorted order.
EdgeTable buildEdges(const ControlMesh& mesh) {
    const int nv = int(mesh.positions.size());
    std::map<std::pair<int, int>, Edge> found;
    for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
        const std::vector<int>& face = mesh.faces[f];
        if (face.size() < 3)
            throw cg::InputError("face " + std::to_string(f) + " has " +
                                 std::to_string(face.size()) + " vertices; a face needs 3");
        for (std::size_t i = 0; i < face.size(); ++i) {
            const int a = face[i], b = face[(i + 1) % face.size()];
            if (a < 0 || a >= nv)
                throw cg::InputError("face " + std::to_string(f) + " names vertex " +
                                     std::to_string(a) + " of " + std::to_string(nv));
            if (a == b)
                throw cg::InputError("face " + std::to_string(f) + " has the edge " +
                                     std::to_string(a) + "-" + std::to_string(b) +
                                     " from a vertex to itself");
            const std::pair<int, int> key(std::min(a, b), std::max(a, b));
            auto [it, added] =
                found.try_emplace(key, Edge{{key.first, key.second}, {-1, -1}, true});
            Edge& e = it->second;
            const std::string name = std::to_string(key.first) + "-" + std::to_string(key.second);
            if (added) {
                e.faces[0] = int(f);
                continue;
            }
            if (e.faces[1] >= 0)
                throw cg::InputError("edge " + name + " is in more than two faces");
            // The first face ran a -> b; a consistent second face runs b -> a.
            const std::vector<int>& first = mesh.faces[std::size_t(e.faces[0])];
            bool sameWay = false;
            for (std::size_t j = 0; j < first.size(); ++j)
                if (first[j] == a && first[(j + 1) % first.size()] == b) sameWay = true;
            if (sameWay)
                throw cg::InputError("edge " + name + " runs the same way in two faces (" +
                                     std::to_string(e.faces[0]) + " and " + std::to_string(f) +
                                     "): they disagree about which side is out");
            e.faces[1] = int(f);
            e.sharp = false;
        }
    }
    for (const std::array<int, 2>& c : mesh.creases) {
        auto it = found.find({std::min(c[0], c[1]), std::max(c[0], c[1])});
        if (it == found.end())
            throw cg::InputError("the crease " + std::to_string(c[0]) + "-" + std::to_string(c[1]) +
                                 " is not an edge of the mesh");
        it->second.sharp = true;
    }
    EdgeTable table;
    std::map<std::pair<int, int>, int> index;
    for (const auto& [key, e] : found) {
        index[key] = int(table.edges.size());
        table.edges.push_back(e);
    }
    table.faceEdges.resize(mesh.faces.size());
    for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
        const std::vector<int>& face = mesh.faces[f];
        for (std::size_t i = 0; i < face.size(); ++i) {
            const int a = face[i], b = face[(i + 1) % face.size()];
            table.faceEdges[f].push_back(index.at({std::min(a, b), std::max(a, b)}));
        }
    }
    return table;
}

// Task 23.3 (§23.3): the sum of a face's vertices over their count.
std::vector<Point> facePoints(const ControlMesh& mesh) {
    std::vector<Point> points;
    points.reserve(mesh.faces.size());
    for (const std::vector<int>& face : mesh.faces) {
        Point sum(0.0);
        for (int v : face)
            sum += mesh.positions[std::size_t(v)];
        points.push_back(sum / double(face.size()));
    }
    return points;
}

// Task 23.4 (§23.3): (V_0 + V_1 + F_0 + F_1) / 4 on a smooth edge, (V_0 + V_1) / 2 on a sharp
// one.
std::vector<Point> edgePoints(const ControlMesh& mesh, const EdgeTable& edges,
                              const std::vector<Point>& facePts) {
    std::vector<Point> points;
    points.reserve(edges.edges.size());
    for (const Edge& e : edges.edges) {
        const Point ends =
            mesh.positions[std::size_t(e.v[0])] + mesh.positions[std::size_t(e.v[1])];
        if (e.sharp)
            points.push_back(ends / 2.0);
        else
            points.push_back(
                (ends + facePts[std::size_t(e.faces[0])] + facePts[std::size_t(e.faces[1])]) / 4.0);
    }
    return points;
}

// Task 23.5 (§23.3): gather each vertex's edges, faces and sharp edges, then choose the rule by
// the number of sharp edges.
std::vector<Point> vertexPoints(const ControlMesh& mesh, const EdgeTable& edges,
                                const std::vector<Point>& facePts) {
    const std::size_t nv = mesh.positions.size();
    std::vector<std::vector<int>> vertexEdges(nv), vertexFaces(nv);
    for (std::size_t k = 0; k < edges.edges.size(); ++k)
        for (int end : edges.edges[k].v)
            vertexEdges[std::size_t(end)].push_back(int(k));
    for (std::size_t f = 0; f < mesh.faces.size(); ++f)
        for (int v : mesh.faces[f])
            vertexFaces[std::size_t(v)].push_back(int(f));
    std::vector<Point> points(nv);
    for (std::size_t v = 0; v < nv; ++v) {
        const Point V = mesh.positions[v];
        const std::vector<int>& ve = vertexEdges[v];
        auto far = [&](const Edge& e) {
            return mesh.positions[std::size_t(e.v[0] == int(v) ? e.v[1] : e.v[0])];
        };
        std::vector<Point> sharpEnds;
        for (int k : ve)
            if (edges.edges[std::size_t(k)].sharp)
                sharpEnds.push_back(far(edges.edges[std::size_t(k)]));
        const bool corner = sharpEnds.size() >= 3 || vertexFaces[v].size() == 1;
        if (ve.empty() || corner) {
            points[v] = V;
        } else if (sharpEnds.size() == 2) {
            points[v] = (sharpEnds[0] + 6.0 * V + sharpEnds[1]) / 8.0;
        } else {
            const double n = double(ve.size());
            Point Q(0.0), R(0.0);
            for (int f : vertexFaces[v])
                Q += facePts[std::size_t(f)];
            Q /= double(vertexFaces[v].size());
            for (int k : ve)
                R += (V + far(edges.edges[std::size_t(k)])) / 2.0;
            R /= n;
            points[v] = (Q + 2.0 * R + (n - 3) * V) / n;
        }
    }
    return points;
}

// Task 23.6 (§23.3): the three kinds of new points in one array, then k quads per face and two
// creases per crease.
ControlMesh refine(const ControlMesh& mesh) {
    const EdgeTable table = buildEdges(mesh);
    const std::vector<Point> fp = facePoints(mesh);
    const std::vector<Point> ep = edgePoints(mesh, table, fp);
    const std::vector<Point> vp = vertexPoints(mesh, table, fp);
    const int edgeBase = int(fp.size()), vertexBase = int(fp.size() + ep.size());
    ControlMesh out;
    out.positions = fp;
    out.positions.insert(out.positions.end(), ep.begin(), ep.end());
    out.positions.insert(out.positions.end(), vp.begin(), vp.end());
    for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
        const std::vector<int>& face = mesh.faces[f];
        const std::size_t k = face.size();
        for (std::size_t i = 0; i < k; ++i)
            out.faces.push_back({vertexBase + face[i], edgeBase + table.faceEdges[f][i], int(f),
                                 edgeBase + table.faceEdges[f][(i + k - 1) % k]});
    }
    for (const std::array<int, 2>& c : mesh.creases) {
        const Edge key{{std::min(c[0], c[1]), std::max(c[0], c[1])}, {0, 0}, true};
        const auto it = std::lower_bound(table.edges.begin(), table.edges.end(), key,
                                         [](const Edge& a, const Edge& b) { return a.v < b.v; });
        const int e = edgeBase + int(it - table.edges.begin());
        out.creases.push_back({vertexBase + c[0], e});
        out.creases.push_back({e, vertexBase + c[1]});
    }
    return out;
}

// Task 23.6: refuse first (a negative level, or a result past the budget), then step.
ControlMesh refineUniform(const ControlMesh& mesh, int levels, std::size_t faceBudget) {
    if (levels < 0) throw cg::InputError("levels must be 0 or more, not " + std::to_string(levels));
    const std::size_t faces = refinedFaceCount(mesh, levels);
    if (faces > faceBudget)
        throw cg::InputError("level " + std::to_string(levels) + " would make " +
                             std::to_string(faces) + " faces, more than the budget of " +
                             std::to_string(faceBudget));
    ControlMesh m = mesh;
    for (int level = 0; level < levels; ++level)
        m = refine(m);
    return m;
}

// Task 23.7 (§23.3): the limit masks: smooth (n^2, 4, 1) / (n (n + 5)), crease (1, 4, 1) / 6,
// corner 1.
std::vector<Point> limitPositions(const ControlMesh& mesh) {
    for (std::size_t f = 0; f < mesh.faces.size(); ++f)
        if (mesh.faces[f].size() != 4)
            throw cg::InputError("limit positions need a quad mesh; face " + std::to_string(f) +
                                 " has " + std::to_string(mesh.faces[f].size()) +
                                 " vertices (refine once first)");
    const EdgeTable table = buildEdges(mesh);
    const std::size_t nv = mesh.positions.size();
    std::vector<std::vector<int>> neighbours(nv), sharpNeighbours(nv), opposite(nv);
    for (const Edge& e : table.edges)
        for (int s = 0; s < 2; ++s) {
            neighbours[std::size_t(e.v[s])].push_back(e.v[1 - s]);
            if (e.sharp) sharpNeighbours[std::size_t(e.v[s])].push_back(e.v[1 - s]);
        }
    for (const std::vector<int>& face : mesh.faces)
        for (std::size_t i = 0; i < 4; ++i)
            opposite[std::size_t(face[i])].push_back(face[(i + 2) % 4]);
    std::vector<Point> limit(nv);
    for (std::size_t v = 0; v < nv; ++v) {
        const Point V = mesh.positions[v];
        const std::vector<int>& sharp = sharpNeighbours[v];
        if (neighbours[v].empty() || sharp.size() >= 3 || opposite[v].size() == 1) {
            limit[v] = V;
        } else if (sharp.size() == 2) {
            limit[v] = (mesh.positions[std::size_t(sharp[0])] + 4.0 * V +
                        mesh.positions[std::size_t(sharp[1])]) /
                       6.0;
        } else {
            const double n = double(neighbours[v].size());
            Point sum = n * n * V;
            for (int w : neighbours[v])
                sum += 4.0 * mesh.positions[std::size_t(w)];
            for (int w : opposite[v])
                sum += mesh.positions[std::size_t(w)];
            limit[v] = sum / (n * (n + 5));
        }
    }
    return limit;
}

} // namespace subdiv
