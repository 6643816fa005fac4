// Lab 06-scene-graph-3d: what the tests share. The references are GLM's own matrices in double
// (glm::translate, glm::rotate, glm::scale, glm::inverseTranspose), closed forms (an ellipsoid's
// normal, a 1000-deep chain's end point), and the tests' own reading of the reflectance formula
// of scene_graph.h, written out term by term below; which triangle a pixel sees is Embree's
// (cg::meshHits).
#pragma once
#include "cg/testing.h"
#include "renderer.h"
#include "scene_file.h"
#include "scene_graph.h"

#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

namespace s3test {

using namespace scene3d;

// The published tolerance of matrices and normals: 1e-12, relative to the matrices' size.
constexpr double kTolerance = 1e-12;

// The pictures the image tests compare: small, so the suite stays quick.
constexpr int kPictureWidth = 128, kPictureHeight = 96;

inline Scene dataScene(const std::string& name) {
    return readScene(std::string(CG_LAB_DATA_DIR) + "/" + name);
}

inline cg::Image picture(const Scene& scene, Shading shading, int width = kPictureWidth,
                         int height = kPictureHeight) {
    RenderOptions o;
    o.width = width;
    o.height = height;
    o.shading = shading;
    return render(scene, o);
}

// The largest difference between two matrices' entries.
inline double maxDifference(const glm::dmat4& a, const glm::dmat4& b) {
    double worst = 0;
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            worst = std::max(worst, std::abs(a[c][r] - b[c][r]));
    return worst;
}

inline std::string str(const glm::dvec3& v) {
    std::ostringstream s;
    s.precision(6);
    s << "(" << v.x << ", " << v.y << ", " << v.z << ")";
    return s.str();
}

// A part's matrix as GLM builds it: the reference for Task 06.1.
inline glm::dmat4 glmLocal(const Transform& t) {
    glm::dmat4 m = glm::translate(glm::dmat4(1.0), t.translate);
    if (t.angleDegrees != 0.0) m = glm::rotate(m, glm::radians(t.angleDegrees), t.axis);
    return glm::scale(m, t.scale);
}

inline Transform place(glm::dvec3 scale, glm::dvec3 axis, double degrees, glm::dvec3 move) {
    Transform t;
    t.scale = scale;
    t.axis = axis;
    t.angleDegrees = degrees;
    t.translate = move;
    return t;
}

inline Part meshPart(int mesh, const Transform& t = {}) {
    Part p;
    p.mesh = mesh;
    p.material = 0;
    p.transform = t;
    return p;
}

inline Part usePart(int component, const Transform& t = {}) {
    Part p;
    p.component = component;
    p.transform = t;
    return p;
}

// The reflectance formula of scene_graph.h, term by term, for the tests' expected values.
inline Colour expectedReflectance(const Material& m, const Lighting& lights, glm::dvec3 p,
                                  glm::dvec3 n, glm::dvec3 eye) {
    Colour total = m.diffuse * lights.ambient;
    const glm::dvec3 v = glm::normalize(eye - p);
    auto one = [&](glm::dvec3 l, Colour c) {
        const double cosine = glm::dot(l, n);
        if (!(cosine > 0)) return;
        const glm::dvec3 mirror = cosine * n * 2.0 - l;
        total += c * m.diffuse * cosine;
        total += c * m.specular * std::pow(std::max(glm::dot(v, mirror), 0.0), m.specularPower);
    };
    for (const DirectionalLight& d : lights.directional)
        one(glm::normalize(-d.direction), d.colour);
    for (const PointLight& q : lights.point) {
        const double r = glm::distance(q.position, p);
        one((q.position - p) / r, q.colour / (q.constant + r * (q.linear + r * q.quadratic)));
    }
    return total;
}

inline bool near(const glm::dvec3& a, const glm::dvec3& b, double tol = 1e-12) {
    return glm::length(a - b) <= tol;
}

} // namespace s3test
