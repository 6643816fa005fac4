// Lab 36-visibility: what the tests share: the references (GLM's packing for the fixed
// encodings, float's own rounding, the tests' own ray-plane count of z-fighting, Embree through
// cg/mesh.h for which triangle each pixel sees), small scenes and the data files.
#pragma once
#include "cg/mesh.h"
#include "cg/testing.h"
#include "pipeline.h"
#include "visibility.h"

#include <glm/geometric.hpp>
#include <glm/gtc/packing.hpp>
#include <glm/trigonometric.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace vistest {

using namespace visibility;

inline const double kNaN = std::numeric_limits<double>::quiet_NaN();

inline std::string dataFile(const std::string& name) {
    return std::string(CG_LAB_DATA_DIR) + "/" + name;
}

// ---- the references for Task 36.1 -----------------------------------------------------------

// Window depth from its definition in 1/distance (the form that keeps its digits): d is
// (1/n - 1/distance) / (1/n - 1/f), in long double.
inline long double referenceDepth(long double distance, long double n, long double f) {
    return (1 / n - 1 / distance) / (1 / n - 1 / f);
}

// The code of each encoding, by GLM and by float: glm::packUnorm<uint16_t> is
// round(clamp(d, 0, 1) * 65535) in double; 24 bits have no GLM type, so the code k there is the
// integer with |d (2^24 - 1) - k| <= 1/2, found in long double.
inline double referenceCode(Encoding e, double d) {
    switch (e) {
    case Encoding::Fixed16:
        return double(glm::packUnorm<std::uint16_t>(glm::dvec1(d)).x);
    case Encoding::Fixed24: {
        const long double top = 16777215.0L, c = std::clamp<long double>(d, 0, 1) * top;
        return double(std::floor(c + 0.5L));
    }
    case Encoding::Float32: {
        const float stored = static_cast<float>(d); // float's own rounding to nearest
        return stored;
    }
    case Encoding::ReversedFloat: {
        const float stored = static_cast<float>(1.0 - d);
        return stored;
    }
    }
    return kNaN;
}

// Reversed depth stores 1 - d: there the larger code is the nearer.
inline bool referenceNearer(Encoding e, double a, double b) {
    if (e != Encoding::ReversedFloat) return a < b;
    return b < a;
}

// The z-fighting of zFightScene counted without the lab's code: at each pixel centre the eye
// ray meets the near trapezoid's plane at distance t and the far one at t (1 + gap); each
// distance gives its window depth and its code, and the farther wins unless the near code is
// strictly nearer (the far surface is drawn first).
inline double referenceZFighting(Encoding e, double ratio, int size) {
    const ZFightScene s = zFightScene(ratio);
    const glm::dvec3 p0 = s.triangles[2].a, p1 = s.triangles[2].b, p2 = s.triangles[2].c;
    const glm::dvec3 normal = glm::cross(p1 - p0, p2 - p0);
    const double tanHalf = std::tan(glm::radians(s.camera.verticalFovDegrees) / 2);
    const double a = p0.x / p0.z; // the rectangle's half-width in x / distance
    std::size_t covered = 0, far = 0;
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            const double sx = (2 * (x + 0.5) / size - 1) * tanHalf,
                         sy = (1 - 2 * (y + 0.5) / size) * tanHalf;
            if (std::abs(sx) >= a || std::abs(sy) >= a) continue;
            const glm::dvec3 dir(sx, sy, -1.0);
            const double t = glm::dot(normal, p0) / glm::dot(normal, dir); // distance = t
            const double dNear = double(referenceDepth(t, 1.0L, ratio));
            const double dFar = double(referenceDepth(t * (1 + kZFightGap), 1.0L, ratio));
            ++covered;
            far += !referenceNearer(e, referenceCode(e, dNear), referenceCode(e, dFar));
        }
    return covered ? double(far) / double(covered) : 0.0;
}

// ---- scenes ---------------------------------------------------------------------------------

// A scene as a cg::TriMesh for Embree (cg/mesh.h), triangle k of the mesh is triangle k of the
// scene.
inline cg::TriMesh asMesh(const Triangles& scene) {
    cg::TriMesh m;
    for (const Triangle& t : scene) {
        const int k = int(m.positions.size());
        m.positions.insert(m.positions.end(), {t.a, t.b, t.c});
        m.triangles.push_back({k, k + 1, k + 2});
    }
    return m;
}

// The three sticks of scene.txt (two triangles each), each over the next: no order of whole
// triangles is right.
inline Triangles cyclicSticks() {
    Triangles all = readScene(dataFile("scene.txt"));
    return Triangles(all.begin() + 4, all.begin() + 10);
}

// The share of pixels whose id differs between two buffers of the same size, at n = 1.
inline double idDifference(const SampleBuffer& a, const SampleBuffer& b) {
    std::size_t differ = 0;
    for (std::size_t k = 0; k < a.id.size(); ++k)
        differ += a.id[k] != b.id[k];
    return a.id.empty() ? 0.0 : double(differ) / double(a.id.size());
}

inline ScreenTriangle screenTriangle(glm::dvec3 a, glm::dvec3 b, glm::dvec3 c, int id = 0,
                                     glm::vec3 colour = glm::vec3(0.0f)) {
    return ScreenTriangle{{a, b, c}, colour, id};
}

} // namespace vistest
