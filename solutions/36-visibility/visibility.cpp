// Lab 36-visibility: your file. Book chapter 36, "Visibility Determination" (§36.3-36.6,
// §36.4.3, §36.9.1).
//
// Tasks, in order (handouts/36-visibility.md has the details and the pictures):
//   36.1 windowDepth, encodeDepth, nearer   depth-buffer encodings: fixed, float, reversed
//   36.2 rasterize                          coverage and the depth test, n x n samples a pixel
//   36.3 resolve                            supersampled antialiasing: the mean of the samples
//   36.4 outsideFrustum, facesAway          frustum and backface culling
//   36.5 clipToFrustum                      clipping to all six planes, in clip space
//   36.6 painterOrder                       the painter's algorithm's order
//   36.7 splitTriangle, buildBsp, bspBackToFront   a BSP tree and its far-to-near order
//
// Each CG_TODO throws "not implemented" until you replace it with your code.
#include "visibility.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

namespace visibility {

// Task 36.1 (§36.3): d = f (distance - n) / ((f - n) distance): OpenGL's z_ndc mapped from
// [-1, 1] to [0, 1].
double windowDepth(double distance, double zNear, double zFar) {
    return zFar * (distance - zNear) / ((zFar - zNear) * distance);
}

// Task 36.1 (§36.3.1): fixed point clamps d to [0, 1], then rounds d (2^bits - 1); float rounds
// d; reversed float rounds 1 - d.
double encodeDepth(Encoding e, double d) {
    switch (e) {
    case Encoding::Fixed16:
    case Encoding::Fixed24: {
        const double top = e == Encoding::Fixed16 ? 65535.0 : 16777215.0; // 2^bits - 1
        return std::round(std::clamp(d, 0.0, 1.0) * top);
    }
    case Encoding::Float32:
        return double(float(d));
    case Encoding::ReversedFloat:
        return double(float(1.0 - d));
    }
    return d;
}

// Task 36.1 (§36.3.1): smaller is nearer, except for reversed depth, where larger is.
bool nearer(Encoding e, double a, double b) {
    return e == Encoding::ReversedFloat ? a > b : a < b;
}

// Task 36.2 (§36.9.1, and lab 15's §15.6 loop): for each triangle, the samples in its bounding
// box: the three edge functions (top-left rule on ties), d by the barycentric weights, encoded,
// and the depth test.
void rasterize(const std::vector<ScreenTriangle>& triangles, SampleBuffer& buffer, bool depthTest) {
    const int n = buffer.n;
    const double step = 1.0 / n;
    for (const ScreenTriangle& tri : triangles) {
        glm::dvec3 v0 = tri.p[0], v1 = tri.p[1], v2 = tri.p[2];
        auto edge = [](const glm::dvec3& a, const glm::dvec3& b, double x, double y) {
            return (b.x - a.x) * (y - a.y) - (b.y - a.y) * (x - a.x);
        };
        double area = edge(v0, v1, v2.x, v2.y);
        if (area == 0 || !std::isfinite(area)) continue;
        if (area < 0) { // one winding for the rest: swap two corners
            std::swap(v1, v2);
            area = -area;
        }
        // With y down and a positive area the corners run clockwise on the screen: a top edge
        // runs to the right (dy == 0, dx > 0) and a left edge runs up (dy < 0).
        auto topLeft = [](const glm::dvec3& a, const glm::dvec3& b) {
            const double dx = b.x - a.x, dy = b.y - a.y;
            return (dy == 0 && dx > 0) || dy < 0;
        };
        const bool tl0 = topLeft(v1, v2), tl1 = topLeft(v2, v0), tl2 = topLeft(v0, v1);
        const double lo_x = std::min({v0.x, v1.x, v2.x}), hi_x = std::max({v0.x, v1.x, v2.x});
        const double lo_y = std::min({v0.y, v1.y, v2.y}), hi_y = std::max({v0.y, v1.y, v2.y});
        // Sample columns s with (s + 1/2) / n inside [lo, hi], clamped to the buffer.
        const int sx0 = std::max(0, int(std::floor(lo_x * n - 0.5)));
        const int sx1 = std::min(buffer.width * n - 1, int(std::ceil(hi_x * n - 0.5)));
        const int sy0 = std::max(0, int(std::floor(lo_y * n - 0.5)));
        const int sy1 = std::min(buffer.height * n - 1, int(std::ceil(hi_y * n - 0.5)));
        for (int sy = sy0; sy <= sy1; ++sy)
            for (int sx = sx0; sx <= sx1; ++sx) {
                const double x = (sx + 0.5) * step, y = (sy + 0.5) * step;
                const double e0 = edge(v1, v2, x, y), e1 = edge(v2, v0, x, y),
                             e2 = edge(v0, v1, x, y);
                const bool in = (e0 > 0 || (e0 == 0 && tl0)) && (e1 > 0 || (e1 == 0 && tl1)) &&
                                (e2 > 0 || (e2 == 0 && tl2));
                if (!in) continue;
                const double d = (e0 * v0.z + e1 * v1.z + e2 * v2.z) / area;
                const double code = encodeDepth(buffer.encoding, d);
                const int px = sx / n, py = sy / n, i = sx % n, j = sy % n;
                const std::size_t k =
                    ((std::size_t(py) * std::size_t(buffer.width) + std::size_t(px)) * n + j) * n +
                    i;
                if (depthTest && !nearer(buffer.encoding, code, buffer.depth[k])) continue;
                buffer.depth[k] = code;
                buffer.colour[k] = tri.colour;
                buffer.id[k] = tri.id;
            }
    }
}

// Task 36.3 (§36.9.1): each pixel's n * n samples are consecutive; their mean.
std::vector<glm::vec3> resolve(const SampleBuffer& buffer) {
    const std::size_t per = std::size_t(buffer.n) * std::size_t(buffer.n);
    std::vector<glm::vec3> pixels(std::size_t(buffer.width) * std::size_t(buffer.height));
    for (std::size_t p = 0; p < pixels.size(); ++p) {
        glm::vec3 sum(0.0f);
        for (std::size_t s = 0; s < per; ++s)
            sum += buffer.colour[p * per + s];
        pixels[p] = sum / float(per);
    }
    return pixels;
}

// Task 36.4 (§36.5.1): for each of the six planes, all three corners strictly beyond it.
bool outsideFrustum(const std::array<glm::dvec4, 3>& clip) {
    for (int axis = 0; axis < 3; ++axis)
        for (double side : {1.0, -1.0}) {
            bool all = true;
            for (const glm::dvec4& q : clip)
                all = all && side * q[axis] > q.w;
            if (all) return true;
        }
    return false;
}

// Task 36.4 (§36.6): the normal (b - a) x (c - a) points out of the front; the eye sees the
// front only when (eye - a) . n > 0.
bool facesAway(const Triangle& t, glm::dvec3 eye) {
    const glm::dvec3 n = glm::cross(t.b - t.a, t.c - t.a);
    return glm::dot(eye - t.a, n) <= 0;
}

// Task 36.5 (§36.5.2, §36.5.3): Sutherland-Hodgman against each plane in turn; a corner q is
// inside the plane side * q[axis] <= w when w - side * q[axis] >= 0, and an edge crossing it
// is cut where that quantity is 0 (it is linear along the edge in clip space).
std::vector<glm::dvec4> clipToFrustum(const std::array<glm::dvec4, 3>& clip) {
    std::vector<glm::dvec4> poly(clip.begin(), clip.end()), next;
    for (int axis = 0; axis < 3; ++axis)
        for (double side : {1.0, -1.0}) {
            next.clear();
            for (std::size_t i = 0; i < poly.size(); ++i) {
                const glm::dvec4& a = poly[i];
                const glm::dvec4& b = poly[(i + 1) % poly.size()];
                const double da = a.w - side * a[axis], db = b.w - side * b[axis];
                if (da >= 0) next.push_back(a);
                if ((da >= 0) != (db >= 0)) next.push_back(a + (b - a) * (da / (da - db)));
            }
            poly.swap(next);
            if (poly.empty()) return poly;
        }
    return poly;
}

// Task 36.6 (§36.4.1): key = the largest (corner - eye) . forward; a stable sort, largest first.
Triangles painterOrder(const Triangles& scene, glm::dvec3 eye, glm::dvec3 forward) {
    auto farthest = [&](const Triangle& t) {
        return std::max({glm::dot(t.a - eye, forward), glm::dot(t.b - eye, forward),
                         glm::dot(t.c - eye, forward)});
    };
    Triangles order = scene;
    std::stable_sort(order.begin(), order.end(), [&](const Triangle& p, const Triangle& q) {
        return farthest(p) > farthest(q);
    });
    return order;
}

// Task 36.7 (§36.4.3): signed distances of the corners (within kOnPlane is 0); all >= 0 front,
// all <= 0 back; otherwise walk the edges, keeping corners on their side and cutting each edge
// whose ends have opposite signs, and fan each side's polygon.
void splitTriangle(const Triangle& t, const Plane& plane, Triangles& front, Triangles& back) {
    const glm::dvec3 p[3] = {t.a, t.b, t.c};
    double s[3];
    bool anyFront = false, anyBack = false;
    for (int i = 0; i < 3; ++i) {
        s[i] = glm::dot(plane.n, p[i]) - plane.offset;
        if (std::abs(s[i]) <= kOnPlane) s[i] = 0;
        anyFront = anyFront || s[i] > 0;
        anyBack = anyBack || s[i] < 0;
    }
    if (!anyBack) {
        front.push_back(t);
        return;
    }
    if (!anyFront) {
        back.push_back(t);
        return;
    }
    std::vector<glm::dvec3> f, b;
    for (int i = 0; i < 3; ++i) {
        const int j = (i + 1) % 3;
        if (s[i] >= 0) f.push_back(p[i]);
        if (s[i] <= 0) b.push_back(p[i]);
        if ((s[i] > 0 && s[j] < 0) || (s[i] < 0 && s[j] > 0)) {
            const glm::dvec3 cut = p[i] + (p[j] - p[i]) * (s[i] / (s[i] - s[j]));
            f.push_back(cut);
            b.push_back(cut);
        }
    }
    for (std::size_t k = 1; k + 1 < f.size(); ++k)
        front.push_back({f[0], f[k], f[k + 1], t.colour, t.id});
    for (std::size_t k = 1; k + 1 < b.size(); ++k)
        back.push_back({b[0], b[k], b[k + 1], t.colour, t.id});
}

// Task 36.7 (§36.4.3): drop degenerate triangles, then build recursively.
BspTree buildBsp(const Triangles& scene) {
    Triangles kept;
    for (const Triangle& t : scene)
        if (glm::length(glm::cross(t.b - t.a, t.c - t.a)) > 0) kept.push_back(t);
    BspTree tree;
    // One node: the first triangle's plane; the rest in it stay, the others split to a side.
    auto build = [&tree](auto& self, const Triangles& list) -> int {
        if (list.empty()) return -1;
        const Triangle& first = list.front();
        const glm::dvec3 n = glm::normalize(glm::cross(first.b - first.a, first.c - first.a));
        BspNode node;
        node.plane = {n, glm::dot(n, first.a)};
        auto onPlane = [&](glm::dvec3 q) {
            return std::abs(glm::dot(n, q) - node.plane.offset) <= kOnPlane;
        };
        node.here.push_back(first);
        Triangles front, back;
        for (std::size_t i = 1; i < list.size(); ++i) {
            const Triangle& t = list[i];
            if (onPlane(t.a) && onPlane(t.b) && onPlane(t.c))
                node.here.push_back(t);
            else
                splitTriangle(t, node.plane, front, back);
        }
        const int k = int(tree.nodes.size());
        tree.nodes.push_back(node);
        const int f = self(self, front);
        const int b = self(self, back);
        tree.nodes[std::size_t(k)].front = f;
        tree.nodes[std::size_t(k)].back = b;
        return k;
    };
    tree.root = build(build, kept);
    return tree;
}

// Task 36.7 (§36.4.3): in order: the far side, the node's own triangles, the near side.
Triangles bspBackToFront(const BspTree& tree, glm::dvec3 eye) {
    Triangles out;
    auto walk = [&](auto& self, int k) -> void {
        if (k < 0) return;
        const BspNode& node = tree.nodes[std::size_t(k)];
        const bool eyeInFront = glm::dot(node.plane.n, eye) - node.plane.offset > 0;
        self(self, eyeInFront ? node.back : node.front);
        out.insert(out.end(), node.here.begin(), node.here.end());
        self(self, eyeInFront ? node.front : node.back);
    };
    walk(walk, tree.root);
    return out;
}

} // namespace visibility
