// Lab 34-npr: your file. Book chapter 34, "Expressive Rendering" (§34.3, §34.5, §34.5.1).
//
// Tasks, in order (handouts/34-npr.md has the details and the pictures):
//   34.1 faceNormal, meshEdges                  the edges of a mesh, with the faces beside each
//   34.2 frontFacing, contourEdges              contours: where front and back faces meet
//   34.3 dihedralAngle, creaseEdges             creases: edges bent more than a threshold
//   34.4 signedDihedralAngle, ridgesAndValleys  ridges (convex) and valleys (concave)
//   34.5 chainEdges, strokeWidth, strokeOutline strokes: chains, width and taper
//
// Each CG_TODO throws "not implemented" until you replace it with your code.
#include "npr.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <utility>

namespace npr {

// Task 34.1 (§34.5): (p1 - p0) x (p2 - p0), normalized; the zero vector for a zero-area triangle.
glm::dvec3 faceNormal(const cg::TriMesh& mesh, int face) {
    const glm::ivec3 t = mesh.triangles[std::size_t(face)];
    const glm::dvec3 p0 = mesh.positions[std::size_t(t.x)];
    const glm::dvec3 n =
        glm::cross(mesh.positions[std::size_t(t.y)] - p0, mesh.positions[std::size_t(t.z)] - p0);
    const double length = glm::length(n);
    return length > 0 ? n / length : glm::dvec3(0.0);
}

// Task 34.1 (§34.5): each triangle's three sides as (min, max) pairs; sort them, and each run of
// equal pairs is one edge with its one or two triangles.
Edges meshEdges(const cg::TriMesh& mesh) {
    struct Side {
        int v0, v1, face;
    };
    std::vector<Side> sides;
    sides.reserve(3 * mesh.triangles.size());
    for (std::size_t f = 0; f < mesh.triangles.size(); ++f)
        for (int k = 0; k < 3; ++k) {
            const int a = mesh.triangles[f][k], b = mesh.triangles[f][(k + 1) % 3];
            sides.push_back({std::min(a, b), std::max(a, b), int(f)});
        }
    std::sort(sides.begin(), sides.end(), [](const Side& a, const Side& b) {
        return std::tie(a.v0, a.v1, a.face) < std::tie(b.v0, b.v1, b.face);
    });
    Edges edges;
    for (std::size_t k = 0; k < sides.size(); ++k) {
        if (!edges.empty() && edges.back().v0 == sides[k].v0 && edges.back().v1 == sides[k].v1) {
            edges.back().face1 = sides[k].face;
            continue;
        }
        edges.push_back({sides[k].v0, sides[k].v1, sides[k].face, -1});
    }
    return edges;
}

// Task 34.2 (§34.5): n . v > 0, v = eye - p0 in perspective, -direction in an orthographic view.
bool frontFacing(const cg::TriMesh& mesh, int face, const View& view) {
    const glm::dvec3 n = faceNormal(mesh, face);
    const glm::dvec3 p0 = mesh.positions[std::size_t(mesh.triangles[std::size_t(face)].x)];
    const glm::dvec3 v = view.perspective ? view.eye - p0 : -view.direction;
    return glm::dot(n, v) > 0;
}

// Task 34.2 (§34.5): a boundary edge, or one whose two triangles differ in frontFacing.
Edges contourEdges(const cg::TriMesh& mesh, const Edges& edges, const View& view) {
    Edges contour;
    for (const Edge& e : edges)
        if (e.face1 < 0 || frontFacing(mesh, e.face0, view) != frontFacing(mesh, e.face1, view))
            contour.push_back(e);
    return contour;
}

// Task 34.3 (§34.5): atan2(|n0 x n1|, n0 . n1), which keeps its digits near 0 and near pi
// (acos of the dot product loses them there).
double dihedralAngle(const cg::TriMesh& mesh, const Edge& edge) {
    if (edge.face1 < 0) return 0;
    const glm::dvec3 n0 = faceNormal(mesh, edge.face0), n1 = faceNormal(mesh, edge.face1);
    return std::atan2(glm::length(glm::cross(n0, n1)), glm::dot(n0, n1));
}

// Task 34.3 (§34.5): the edges with dihedralAngle > the threshold (radians).
Edges creaseEdges(const cg::TriMesh& mesh, const Edges& edges, double thresholdRadians) {
    Edges creases;
    for (const Edge& e : edges)
        if (dihedralAngle(mesh, e) > thresholdRadians) creases.push_back(e);
    return creases;
}

// Task 34.4 (§34.5.1): face1's corner off the edge is behind face0's plane where the surface is
// convex (n0 . (q - p) < 0), in front where it is concave.
double signedDihedralAngle(const cg::TriMesh& mesh, const Edge& edge) {
    if (edge.face1 < 0) return 0;
    const glm::ivec3 t = mesh.triangles[std::size_t(edge.face1)];
    int far = t.x;
    for (int k = 0; k < 3; ++k)
        if (t[k] != edge.v0 && t[k] != edge.v1) far = t[k];
    const double side = glm::dot(faceNormal(mesh, edge.face0),
                                 mesh.positions[std::size_t(far)] -
                                     mesh.positions[std::size_t(edge.v0)]);
    const double angle = dihedralAngle(mesh, edge);
    return side < 0 ? angle : side > 0 ? -angle : 0.0;
}

// Task 34.4 (§34.5.1): ridges above the threshold, valleys below minus the threshold.
RidgesAndValleys ridgesAndValleys(const cg::TriMesh& mesh, const Edges& edges,
                                  double thresholdRadians) {
    RidgesAndValleys out;
    for (const Edge& e : edges) {
        const double a = signedDihedralAngle(mesh, e);
        if (a > thresholdRadians)
            out.ridges.push_back(e);
        else if (a < -thresholdRadians)
            out.valleys.push_back(e);
    }
    return out;
}

// Task 34.5 (§34.3): walk from each vertex where the number of edges is not 2, along each of
// its edges not yet taken, until another such vertex; then the loops that are left.
std::vector<std::vector<int>> chainEdges(const Edges& edges) {
    int top = -1;
    for (const Edge& e : edges)
        top = std::max({top, e.v0, e.v1});
    std::vector<std::vector<int>> at(std::size_t(top + 1)); // each vertex's edges, in order
    for (std::size_t k = 0; k < edges.size(); ++k) {
        at[std::size_t(edges[k].v0)].push_back(int(k));
        at[std::size_t(edges[k].v1)].push_back(int(k));
    }
    std::vector<bool> taken(edges.size(), false);
    auto walk = [&](int start, int first) {
        std::vector<int> chain = {start};
        int v = start, e = first;
        while (e >= 0) {
            taken[std::size_t(e)] = true;
            v = edges[std::size_t(e)].v0 == v ? edges[std::size_t(e)].v1 : edges[std::size_t(e)].v0;
            chain.push_back(v);
            e = -1;
            if (at[std::size_t(v)].size() != 2) break;
            for (int next : at[std::size_t(v)])
                if (!taken[std::size_t(next)]) e = next;
        }
        return chain;
    };
    std::vector<std::vector<int>> chains;
    for (std::size_t v = 0; v < at.size(); ++v)
        if (at[v].size() != 2)
            for (int e : at[v])
                if (!taken[std::size_t(e)]) chains.push_back(walk(int(v), e));
    for (std::size_t k = 0; k < edges.size(); ++k)
        if (!taken[k]) chains.push_back(walk(edges[k].v0, int(k)));
    return chains;
}

// Task 34.5 (§34.3): width times min(1, s / (taper L), (L - s) / (taper L)).
double strokeWidth(double s, double length, double width, double taper) {
    if (taper <= 0) return width;
    if (length <= 0) return 0;
    const double end = std::min(s, length - s);
    return width * std::clamp(end / (taper * length), 0.0, 1.0);
}

// Task 34.5 (§34.3): consecutive repeats dropped; each point offset by half its width along its
// normal, left side forwards, right side backwards.
std::vector<glm::vec2> strokeOutline(const std::vector<glm::vec2>& points, double width,
                                     double taper) {
    std::vector<glm::dvec2> p;
    for (const glm::vec2& q : points)
        if (p.empty() || glm::dvec2(q) != p.back()) p.push_back(glm::dvec2(q));
    if (p.size() < 2) return {};
    const bool closed = p.size() > 2 && p.front() == p.back();
    const std::size_t n = p.size();
    std::vector<glm::dvec2> segmentNormal(n - 1);
    std::vector<double> s(n, 0.0);
    for (std::size_t k = 0; k + 1 < n; ++k) {
        const glm::dvec2 d = glm::normalize(p[k + 1] - p[k]);
        segmentNormal[k] = {-d.y, d.x};
        s[k + 1] = s[k] + glm::length(p[k + 1] - p[k]);
    }
    auto mean = [](glm::dvec2 a, glm::dvec2 b) {
        const glm::dvec2 m = a + b;
        return glm::length(m) > 1e-12 ? glm::normalize(m) : b;
    };
    std::vector<glm::vec2> left, right;
    for (std::size_t k = 0; k < n; ++k) {
        glm::dvec2 normal;
        if (k == 0 || k == n - 1)
            normal = closed ? mean(segmentNormal[n - 2], segmentNormal[0])
                            : segmentNormal[k == 0 ? 0 : n - 2];
        else
            normal = mean(segmentNormal[k - 1], segmentNormal[k]);
        const double w = closed ? width : strokeWidth(s[k], s[n - 1], width, taper);
        left.push_back(glm::vec2(p[k] + normal * (w / 2)));
        right.push_back(glm::vec2(p[k] - normal * (w / 2)));
    }
    left.insert(left.end(), right.rbegin(), right.rend());
    return left;
}

} // namespace npr
