// Lab 06-scene-graph-3d: your file. Book chapter 6, "Introduction to Fixed-Function 3D
// Graphics and Hierarchical Modeling" (§6.2-6.6).
//
// Tasks, in order (handouts/06-scene-graph-3d.md has the details and the pictures):
//   06.1 localMatrix        a part's transform as one matrix: translate * rotate * scale
//   06.2 flatten            the scene graph walked from its root: every mesh and its world matrix
//   06.3 normalMatrix       the cofactor matrix that carries normals; transformNormal
//   06.4 vertexNormals      face normals, and smooth vertex normals weighted by area
//   06.5 reflectance        WPF's model: ambient, diffuse and specular from every light
//   06.6 shade              flat, Gouraud and Phong shading of one pixel of a triangle
//   06.7 texel              a texture stretched once over a face, or tiled
//
// Each CG_TODO throws "not implemented" until you replace it with your code.
#include "scene_graph.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

namespace scene3d {

// Task 06.1 (§6.6.3): scale first, then rotate about the axis, then translate; glm::scale,
// glm::rotate and glm::translate build each (the angle in radians).
glm::dmat4 localMatrix(const Transform& transform) {
    const glm::dmat4 t = glm::translate(glm::dmat4(1.0), transform.translate);
    const glm::dmat4 r =
        transform.angleDegrees == 0.0
            ? glm::dmat4(1.0)
            : glm::rotate(glm::dmat4(1.0), glm::radians(transform.angleDegrees), transform.axis);
    const glm::dmat4 s = glm::scale(glm::dmat4(1.0), transform.scale);
    return t * r * s;
}

// Task 06.2 (§6.6.2-6.6.4): walk the parts of the root depth first; a part's world matrix is
// its parent's world matrix times its own local matrix. A component met again is walked again.
std::vector<Instance> flatten(const SceneGraph& graph, const glm::dmat4& rootWorld) {
    std::vector<Instance> out;
    const auto walk = [&](const auto& self, int component, const glm::dmat4& parent) -> void {
        for (const Part& part : graph.components[size_t(component)].parts) {
            const glm::dmat4 world = parent * localMatrix(part.transform);
            if (part.component >= 0)
                self(self, part.component, world);
            else
                out.push_back({part.mesh, part.material, world});
        }
    };
    if (graph.root >= 0) walk(walk, graph.root, rootWorld);
    return out;
}

// Task 06.3 (§10.12): the columns of the cofactor matrix are m1 x m2, m2 x m0, m0 x m1 for
// the columns m0, m1, m2 of the upper-left 3 x 3 block.
glm::dmat3 normalMatrix(const glm::dmat4& world) {
    const glm::dvec3 m0(world[0]), m1(world[1]), m2(world[2]);
    return glm::dmat3(glm::cross(m1, m2), glm::cross(m2, m0), glm::cross(m0, m1));
}

// Task 06.3: multiply, then normalize unless nothing is left.
glm::dvec3 transformNormal(const glm::dmat3& normals, const glm::dvec3& normal) {
    const glm::dvec3 n = normals * normal;
    const double length = glm::length(n);
    return length > 0.0 ? n / length : glm::dvec3(0.0);
}

// Task 06.4 (§6.3.2): the cross product of two edges, made unit.
glm::dvec3 faceNormal(const glm::dvec3& p0, const glm::dvec3& p1, const glm::dvec3& p2) {
    const glm::dvec3 n = glm::cross(p1 - p0, p2 - p0);
    const double length = glm::length(n);
    return length > 0.0 ? n / length : glm::dvec3(0.0);
}

// Task 06.4 (§6.3.2): add each triangle's unnormalized normal to its three vertices, then
// normalize each sum.
std::vector<glm::dvec3> vertexNormals(const std::vector<glm::dvec3>& positions,
                                      const std::vector<glm::ivec3>& triangles) {
    std::vector<glm::dvec3> sum(positions.size(), glm::dvec3(0.0));
    for (const glm::ivec3& t : triangles) {
        const glm::dvec3 p0 = positions[size_t(t[0])], p1 = positions[size_t(t[1])],
                         p2 = positions[size_t(t[2])];
        const glm::dvec3 n = glm::cross(p1 - p0, p2 - p0); // its length is twice the area
        for (int k = 0; k < 3; ++k)
            sum[size_t(t[k])] += n;
    }
    for (glm::dvec3& n : sum) {
        const double length = glm::length(n);
        n = length > 0.0 ? n / length : glm::dvec3(0.0);
    }
    return sum;
}

// Task 06.5 (§6.5.2-6.5.3): the ambient term, then for each light its direction l and colour
// at the point, the diffuse term and (facing the light only) the specular one.
Colour reflectance(const Material& material, const Lighting& lighting, const glm::dvec3& point,
                   const glm::dvec3& normal, const glm::dvec3& eye) {
    const auto lightTerm = [&](const Colour& light, const glm::dvec3& l, const glm::dvec3& n,
                               const glm::dvec3& v) {
        const double nl = glm::dot(n, l);
        if (nl <= 0.0) return Colour(0.0);
        const glm::dvec3 r = 2.0 * nl * n - l; // l mirrored about n
        const double rv = std::max(0.0, glm::dot(r, v));
        return light *
               (material.diffuse * nl + material.specular * std::pow(rv, material.specularPower));
    };
    Colour c = lighting.ambient * material.diffuse;
    const glm::dvec3 toEye = eye - point;
    const double eyeDistance = glm::length(toEye);
    const glm::dvec3 v = eyeDistance > 0.0 ? toEye / eyeDistance : normal;
    for (const DirectionalLight& d : lighting.directional)
        c += lightTerm(d.colour, -glm::normalize(d.direction), normal, v);
    for (const PointLight& p : lighting.point) {
        const glm::dvec3 toLight = p.position - point;
        const double d = glm::length(toLight);
        if (d == 0.0) continue; // a light at the point lights it from no direction
        const double attenuation = p.constant + p.linear * d + p.quadratic * d * d;
        c += lightTerm(p.colour / attenuation, toLight / d, normal, v);
    }
    return c;
}

// Task 06.6 (§6.3.1, §33.5): Flat: the model once, at the centroid with faceNormal. Gouraud:
// at each corner with its normal, then the weights blend the three colours. Phong: blend the
// normals (and the positions), make the normal unit again, then the model at that point.
Colour shade(Shading shading, const SurfaceSample& sample, const Lighting& lighting) {
    const auto& c = sample.corners;
    const auto& w = sample.weights;
    switch (shading) {
    case Shading::Flat: {
        const glm::dvec3 centroid = (c[0].position + c[1].position + c[2].position) / 3.0;
        const glm::dvec3 n = faceNormal(c[0].position, c[1].position, c[2].position);
        return reflectance(sample.material, lighting, centroid, n, sample.eye);
    }
    case Shading::Gouraud: {
        Colour sum(0.0);
        for (size_t k = 0; k < 3; ++k)
            sum += w[k] *
                   reflectance(sample.material, lighting, c[k].position, c[k].normal, sample.eye);
        return sum;
    }
    case Shading::Phong: {
        glm::dvec3 p(0.0), n(0.0);
        for (size_t k = 0; k < 3; ++k) {
            p += w[k] * c[k].position;
            n += w[k] * c[k].normal;
        }
        const double length = glm::length(n);
        n = length > 0.0 ? n / length : glm::dvec3(0.0);
        return reflectance(sample.material, lighting, p, n, sample.eye);
    }
    }
    return Colour(0.0);
}

// Task 06.7 (§6.4.1-6.4.2): Tile: scale (u, v) by the tiles and keep the fraction (floor, so
// negative coordinates repeat too); Stretch: clamp to [0, 1]. Then the texel the point lands
// in: column floor(u * width), row floor((1 - v) * height) (row 0 is the top), clamped.
Colour texel(const Texture& texture, const glm::dvec2& uv) {
    glm::dvec2 st = uv;
    if (texture.mode == TextureMode::Tile) {
        st = uv * texture.tiles;
        st -= glm::floor(st);
    } else {
        st = glm::clamp(uv, 0.0, 1.0);
    }
    const int i = std::clamp(int(std::floor(st.x * texture.width)), 0, texture.width - 1);
    const int j = std::clamp(int(std::floor((1.0 - st.y) * texture.height)), 0, texture.height - 1);
    return texture.texels[size_t(j) * size_t(texture.width) + size_t(i)];
}

} // namespace scene3d
