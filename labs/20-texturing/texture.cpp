// Lab 20-texturing: your file. Book chapter 20, "Textures and Texture Mapping" (§20.1-20.8),
// with the MIP map of §17.6 and texture coordinates of §9.6.
//
// Tasks, in order (handouts/20-texturing.md has the details and the pictures):
//   20.1 texelSpan, nearest     where (u, v) falls among the texels; nearest-texel lookup
//   20.2 bilinear               interpolation among the four nearest texel centres
//   20.3 mipPyramid             the MIP pyramid by box filtering, any size
//   20.4 mipLevels, trilinear   the level from the derivatives; blending two levels
//   20.5 tangentFrame, bumpedNormal   tangents from the parameterization; bump mapping
//   20.6 reflectDirection, latLong    environment mapping
//   20.7 perlinNoise            Perlin's improved noise
//
// Each CG_TODO throws "not implemented" until you replace it with your code.
#include "texture.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

namespace texturing {

// Task 20.1 (§9.6.2): x = u n - 1/2 in double, split at its floor.
TexelSpan texelSpan(float u, int n) {
    CG_TODO("Task 20.1: x = u n - 1/2 in double, its floor and the fraction past it");
}

// Task 20.1 (§9.6.2, §20.1): floor(u w), floor(v h), each through the border mode.
double nearest(const cg::Grid& level, glm::vec2 uv, Border border) {
    CG_TODO("Task 20.1: floor(u w), floor(v h), each through cg::borderIndex; 0 outside for Zero");
}

// Task 20.2 (§20.7): the four texels around (u, v), weighted by the fractions.
double bilinear(const cg::Grid& level, glm::vec2 uv, Border border) {
    CG_TODO("Task 20.2: the four texels around (u, v) by their spans, weighted by the fractions");
}

// Task 20.3 (§17.6): each new texel the area-weighted mean of the old texels it covers.
Pyramid mipPyramid(const cg::Grid& texture) {
    CG_TODO("Task 20.3: halve each axis (floor, at least 1) by area-weighted means, down to 1 x 1");
}

// Task 20.4 (§20.7, §17.6): the finest level whose texels hold the whole footprint.
LevelBlend mipLevels(const Pyramid& pyramid, const Derivatives& d) {
    CG_TODO(
        "Task 20.4: the finest level m with f min(w_m, h_m) <= 1, blended 2 r_m - 1 with m - 1");
}

// Task 20.4 (§20.7): bilinear on the two levels, blended.
double trilinear(const Pyramid& pyramid, glm::vec2 uv, const Derivatives& d, Border border) {
    CG_TODO("Task 20.4: bilinear on both levels of mipLevels, blended by its weight");
}

// Task 20.5 (§20.3): solve for dp/du and dp/dv, then Gram-Schmidt against the normal.
TangentFrame tangentFrame(const std::array<glm::dvec3, 3>& p, const std::array<glm::dvec2, 3>& uv,
                          glm::dvec3 normal) {
    CG_TODO("Task 20.5: solve for dp/du and dp/dv, then orthonormalize against the normal");
}

// Task 20.5 (§20.2.2): tilt the normal against the slopes.
glm::dvec3 bumpedNormal(const TangentFrame& frame, double dhdu, double dhdv) {
    CG_TODO("Task 20.5: normalize(normal - dhdu tangent - dhdv bitangent)");
}

// Task 20.6 (§20.2.1): the mirror direction.
glm::dvec3 reflectDirection(glm::dvec3 incident, glm::dvec3 n) {
    CG_TODO("Task 20.6: incident - 2 (n . incident) n");
}

// Task 20.6 (§20.2.1, §20.5): longitude from atan2, latitude from acos.
glm::dvec2 latLong(glm::dvec3 direction) {
    CG_TODO("Task 20.6: u from atan2(x, -z), v from acos(y / |d|)");
}

// Task 20.7 (§20.8.2): hash the cell's corners, dot their gradients, blend by the fade curve.
double perlinNoise(glm::dvec3 p) {
    CG_TODO("Task 20.7: hash the cell corners, dot their gradients, blend by the fade curve");
}

} // namespace texturing
