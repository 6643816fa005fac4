// Lab 20-texturing: texture lookup (nearest, bilinear, trilinear through a MIP pyramid, the level
// chosen from screen-space derivatives), wrap modes, tangent frames and bump mapping,
// environment mapping and Perlin noise (book chapter 20, §20.1-20.8, with §17.6 and §9.6).
//
// You write, in texture.cpp: the texel a texture coordinate falls in (nearest) and the four it
// lies between (bilinear), the MIP pyramid, the MIP level from the derivatives and trilinear
// filtering, the tangent frame from a triangle's parameterization and the normal a bump map
// gives, the reflected direction and its latitude-longitude coordinates, and Perlin's noise.
// The given driver casts rays at a checkerboard plane receding to the horizon, looks the board
// up through your filters, shades a sphere with your noise, bump and environment maps, and
// measures aliasing on a zone-plate texture (cg/signal.h).
//
// Conventions (the tests depend on them, and they are OpenImageIO's TextureSystem's):
//   - a texture is a cg::Grid (one channel) of w x h texels, row 0 at the top; (u, v) = (0, 0)
//     is the top left corner of the image and (1, 1) the bottom right; texel (i, j) covers
//     [i / w, (i + 1) / w) x [j / h, (j + 1) / h) and its centre is ((i + 1/2) / w, (j + 1/2) / h);
//   - the border mode (cg/signal.h; cg::borderIndex in cg/border.h does the indexing) says what
//     lies outside: Zero is black, Clamp the edge texel, Wrap the texture repeated (period 1 in
//     u and v), Mirror the texture reflected with its edge texel repeated;
//   - derivatives are pixel to pixel: dudx is how far u moves from one pixel to the next one
//     to the right, in units of the whole texture (a 256-texel texture seen one texel a pixel
//     has dudx = 1/256).
//
// This header is given: read it, don't edit it.
#pragma once
#include "cg/border.h"
#include "cg/error.h"
#include "cg/signal.h"
#include "cg/todo.h" // CG_TODO, in the starter
#include <array>
#include <glm/glm.hpp>
#include <vector>

namespace texturing {

using cg::Border;
using Pyramid = std::vector<cg::Grid>; // level 0 the texture itself, each next one coarser

// Where a texture coordinate falls among texel centres along one axis of n texels: the
// continuous texel coordinate x = u n - 1/2 (texel i's centre is at x = i) split into its floor
// and the fraction past it, x = first + frac, 0 <= frac < 1. `first` is not wrapped yet.
struct TexelSpan {
    long first = 0;  // the texel centre at or left of x (any integer: wrap it afterwards)
    double frac = 0; // how far x is past it, toward first + 1
};

// Task 20.1 (§9.6.2, §20.1): the span of u on an axis of n texels. A float u of 1e6 has only
// 1/16 of a unit to spare: u n formed in float is off by whole texels when n is not a power of
// two (OpenImageIO forms it in float and reads the wrong texel there). Form it in double, where
// a float times an int below 2^29 is exact. Throws cg::InputError unless n >= 1 and |u| < 2^31
// (past 2^24 a float holds no fraction at all).
TexelSpan texelSpan(float u, int n);

// Task 20.1 (§9.6.2, §20.1): the texel the point (u, v) lies in, floor(u w) and floor(v h),
// each index through the border mode; 0 where it is Zero and the point is outside. (At an exact
// texel edge this takes the texel to the right; OpenImageIO takes the one to the left. The
// tests compare with it away from edges.) Throws cg::InputError for an empty level.
double nearest(const cg::Grid& level, glm::vec2 uv, Border border);

// Task 20.2 (§20.7, §18.6): bilinear interpolation among the four texel centres around (u, v):
// the spans of u and v (Task 20.1), the texels first and first + 1 on each axis through the
// border mode (0 for Zero outside), weighted (1 - frac) and frac. A texel centre gives its own
// value. Throws cg::InputError for an empty level.
double bilinear(const cg::Grid& level, glm::vec2 uv, Border border);

// Task 20.3 (§17.6, §20.7): the MIP pyramid: level 0 the texture, each next level
// max(1, floor(w / 2)) x max(1, floor(h / 2)), down to 1 x 1. Each texel of a level is the
// mean of the previous level over the area it covers (a box filter): for even sizes the mean
// of a 2 x 2 block; for an odd size, an axis of 2k + 1 texels becomes k, each new texel
// covering (2k + 1) / k old ones, partial texels at its ends weighted by the part covered (an
// axis of 1 stays 1). Throws cg::InputError for an empty texture.
Pyramid mipPyramid(const cg::Grid& texture);

// The texture coordinates' derivatives across the screen, pixel to pixel (see the top).
struct Derivatives {
    float dudx = 0, dvdx = 0; // one pixel to the right
    float dudy = 0, dvdy = 0; // one pixel down
};

// Which two levels a lookup blends: (1 - coarseWeight) of `fine` and coarseWeight of
// `coarse` (fine <= coarse; equal when one level is enough).
struct LevelBlend {
    int fine = 0, coarse = 0;
    double coarseWeight = 0; // in [0, 1]
};

// Task 20.4 (§20.7, §17.6): the levels for a footprint, as OpenImageIO's trilinear mode picks
// them. The filter width f is the largest of |dudx|, |dudy|, |dvdx|, |dvdy| (the larger
// derivative: a smaller one leaves the long side of the footprint aliased); at level m it
// spans r_m = f min(w_m, h_m) texels, w_m x h_m that level's own size (not w / 2^m: a
// non-power-of-two pyramid's levels are not exact halves). The coarse level is the finest m
// with r_m <= 1 (the footprint fits in one texel), the fine one m - 1, and coarseWeight =
// 2 r_m - 1, clamped to [0, 1]. When r_0 <= 1 (magnified), level 0 alone; when no level has
// r_m <= 1 (a footprint wider than the texture), the coarsest alone. f below 1e-8 (a
// derivative of 0) counts as 1e-8. Throws cg::InputError for an empty pyramid or a derivative
// that is not finite.
LevelBlend mipLevels(const Pyramid& pyramid, const Derivatives& d);

// Task 20.4 (§20.7): trilinear filtering: bilinear (Task 20.2) at (u, v) on both levels of
// mipLevels, blended by its weight.
double trilinear(const Pyramid& pyramid, glm::vec2 uv, const Derivatives& d, Border border);

// An orthonormal frame at a surface point: the tangent along increasing u, the bitangent along
// increasing v, the normal.
struct TangentFrame {
    glm::dvec3 tangent{1, 0, 0}, bitangent{0, 1, 0}, normal{0, 0, 1};
};

// Task 20.5 (§20.3): the frame of a triangle from its parameterization. Solve
// p1 - p0 = (u1 - u0) T + (v1 - v0) B and p2 - p0 = (u2 - u0) T + (v2 - v0) B for T = dp/du and
// B = dp/dv; then make T orthogonal to the unit `normal` (remove its normal part) and unit,
// and B = +-(normal x T), the sign that of B . (normal x T) (a mirrored parameterization keeps
// its handedness). Throws cg::InputError when the texture coordinates are collinear (no
// parameterization) or T is parallel to the normal.
TangentFrame tangentFrame(const std::array<glm::dvec3, 3>& p, const std::array<glm::dvec2, 3>& uv,
                          glm::dvec3 normal);

// Task 20.5 (§20.2.2): the normal a bump map gives: the height h's slopes dh/du and dh/dv per
// unit of distance along the tangent and bitangent tilt the normal against them,
// normalize(normal - dhdu tangent - dhdv bitangent). Slopes of 0 give the normal itself.
glm::dvec3 bumpedNormal(const TangentFrame& frame, double dhdu, double dhdv);

// Task 20.6 (§20.2.1): the mirror direction of an incident direction (toward the surface) about
// the unit normal n: incident - 2 (n . incident) n.
glm::dvec3 reflectDirection(glm::dvec3 incident, glm::dvec3 n);

// Task 20.6 (§20.2.1, §20.5): the latitude-longitude coordinates of a direction (y up, looking
// down -z): u = 1/2 + atan2(x, -z) / (2 pi), so that -z is the middle of the map and u grows
// toward +x; v = acos(y / |d|) / pi, 0 straight up, 1 straight down. Throws cg::InputError for a
// zero or non-finite direction.
glm::dvec2 latLong(glm::dvec3 direction);

// Perlin's permutation of 0 ... 255 (his published table, "Improving noise", SIGGRAPH 2002),
// and the 16 gradients his hash's low four bits pick (the 12 edge directions of a cube, four
// repeated).
extern const std::array<int, 256> kPerlinPermutation;
extern const std::array<glm::dvec3, 16> kPerlinGradients;

// Task 20.7 (§20.8.2): Perlin's improved noise at p. The lattice cell's corner (X, Y, Z) =
// floor(p) & 255; each corner's hash is P[P[P[X + i] + Y + j] + Z + k], P the permutation
// indexed mod 256; its gradient kPerlinGradients[hash & 15] dotted with the offset of p from
// that corner; the eight blended trilinearly with weights from the fade curve
// 6t^5 - 15t^4 + 10t^3 of each fractional coordinate (its first and second derivatives vanish
// at 0 and 1, so the noise is smooth across cells). 0 at every lattice point.
double perlinNoise(glm::dvec3 p);

} // namespace texturing
