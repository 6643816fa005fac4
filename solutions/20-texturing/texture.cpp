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
    if (n < 1) throw cg::InputError("texelSpan: an axis of " + std::to_string(n) + " texels");
    if (!(std::fabs(u) < 2147483648.0f))
        throw cg::InputError("texelSpan: texture coordinate " + std::to_string(u) +
                             " is not finite or not below 2^31");
    const double x = double(u) * double(n) - 0.5;
    const double first = std::floor(x);
    return TexelSpan{long(first), x - first};
}

// Task 20.1 (§9.6.2, §20.1): floor(u w), floor(v h), each through the border mode.
double nearest(const cg::Grid& level, glm::vec2 uv, Border border) {
    if (level.width < 1 || level.height < 1) throw cg::InputError("nearest: an empty texture");
    const long i =
        cg::borderIndex(long(std::floor(double(uv.x) * level.width)), level.width, border);
    const long j =
        cg::borderIndex(long(std::floor(double(uv.y) * level.height)), level.height, border);
    if (i < 0 || j < 0) return 0.0; // black outside
    return level.at(int(i), int(j));
}

// Task 20.2 (§20.7): the four texels around (u, v), weighted by the fractions.
double bilinear(const cg::Grid& level, glm::vec2 uv, Border border) {
    if (level.width < 1 || level.height < 1) throw cg::InputError("bilinear: an empty texture");
    const TexelSpan s = texelSpan(uv.x, level.width), t = texelSpan(uv.y, level.height);
    const auto texel = [&](long i, long j) {
        const long x = cg::borderIndex(i, level.width, border);
        const long y = cg::borderIndex(j, level.height, border);
        return x < 0 || y < 0 ? 0.0 : level.at(int(x), int(y));
    };
    const double top =
        (1 - s.frac) * texel(s.first, t.first) + s.frac * texel(s.first + 1, t.first);
    const double bottom =
        (1 - s.frac) * texel(s.first, t.first + 1) + s.frac * texel(s.first + 1, t.first + 1);
    return (1 - t.frac) * top + t.frac * bottom;
}

// Task 20.3 (§17.6): each new texel the area-weighted mean of the old texels it covers.
Pyramid mipPyramid(const cg::Grid& texture) {
    if (texture.width < 1 || texture.height < 1)
        throw cg::InputError("mipPyramid: an empty texture");
    // The old texels a new texel k of m covers along an axis of n, and their weights.
    struct Tap {
        int index;
        double weight;
    };
    const auto axisWeights = [](int n, int m) {
        std::vector<std::vector<Tap>> taps(static_cast<size_t>(m));
        const double step = double(n) / m; // old texels per new texel
        for (int k = 0; k < m; ++k) {
            const double lo = k * step, hi = (k + 1) * step;
            for (int i = int(std::floor(lo)); i < n && i < hi; ++i) {
                const double cover = std::min(hi, i + 1.0) - std::max(lo, double(i));
                if (cover > 0) taps[size_t(k)].push_back({i, cover / step});
            }
        }
        return taps;
    };
    Pyramid levels = {texture};
    while (levels.back().width > 1 || levels.back().height > 1) {
        const cg::Grid& prev = levels.back();
        const int w = std::max(1, prev.width / 2), h = std::max(1, prev.height / 2);
        const auto xs = axisWeights(prev.width, w), ys = axisWeights(prev.height, h);
        cg::Grid next(w, h);
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                double sum = 0;
                for (const Tap& ty : ys[size_t(y)])
                    for (const Tap& tx : xs[size_t(x)])
                        sum += tx.weight * ty.weight * prev.at(tx.index, ty.index);
                next.at(x, y) = sum;
            }
        levels.push_back(std::move(next));
    }
    return levels;
}

// Task 20.4 (§20.7, §17.6): the finest level whose texels hold the whole footprint.
LevelBlend mipLevels(const Pyramid& pyramid, const Derivatives& d) {
    if (pyramid.empty()) throw cg::InputError("mipLevels: an empty pyramid");
    for (float v : {d.dudx, d.dvdx, d.dudy, d.dvdy})
        if (!std::isfinite(v)) throw cg::InputError("mipLevels: a derivative that is not finite");
    const double f = std::max({1e-8, std::fabs(double(d.dudx)), std::fabs(double(d.dudy)),
                               std::fabs(double(d.dvdx)), std::fabs(double(d.dvdy))});
    for (size_t m = 0; m < pyramid.size(); ++m) {
        const double r = f * std::min(pyramid[m].width, pyramid[m].height);
        if (r <= 1.0) {
            if (m == 0) return LevelBlend{0, 0, 0.0};
            return LevelBlend{int(m) - 1, int(m), std::clamp(2 * r - 1, 0.0, 1.0)};
        }
    }
    const int last = int(pyramid.size()) - 1;
    return LevelBlend{last, last, 0.0};
}

// Task 20.4 (§20.7): bilinear on the two levels, blended.
double trilinear(const Pyramid& pyramid, glm::vec2 uv, const Derivatives& d, Border border) {
    const LevelBlend b = mipLevels(pyramid, d);
    const double fine = bilinear(pyramid[size_t(b.fine)], uv, border);
    if (b.coarseWeight == 0) return fine;
    return (1 - b.coarseWeight) * fine +
           b.coarseWeight * bilinear(pyramid[size_t(b.coarse)], uv, border);
}

// Task 20.5 (§20.3): solve for dp/du and dp/dv, then Gram-Schmidt against the normal.
TangentFrame tangentFrame(const std::array<glm::dvec3, 3>& p, const std::array<glm::dvec2, 3>& uv,
                          glm::dvec3 normal) {
    const glm::dvec3 e1 = p[1] - p[0], e2 = p[2] - p[0];
    const glm::dvec2 d1 = uv[1] - uv[0], d2 = uv[2] - uv[0];
    const double det = d1.x * d2.y - d2.x * d1.y;
    if (!(std::fabs(det) > 1e-12 * (std::fabs(d1.x * d2.y) + std::fabs(d2.x * d1.y))))
        throw cg::InputError("tangentFrame: the triangle's texture coordinates are collinear");
    const glm::dvec3 T = (e1 * d2.y - e2 * d1.y) / det;
    const glm::dvec3 B = (e2 * d1.x - e1 * d2.x) / det;
    const glm::dvec3 n = glm::normalize(normal);
    const glm::dvec3 t = T - n * glm::dot(n, T);
    if (!(glm::length(t) > 1e-12 * glm::length(T)))
        throw cg::InputError("tangentFrame: the tangent is parallel to the normal");
    TangentFrame frame;
    frame.normal = n;
    frame.tangent = glm::normalize(t);
    frame.bitangent = glm::cross(n, frame.tangent);
    if (glm::dot(frame.bitangent, B) < 0) frame.bitangent = -frame.bitangent;
    return frame;
}

// Task 20.5 (§20.2.2): tilt the normal against the slopes.
glm::dvec3 bumpedNormal(const TangentFrame& frame, double dhdu, double dhdv) {
    return glm::normalize(frame.normal - dhdu * frame.tangent - dhdv * frame.bitangent);
}

// Task 20.6 (§20.2.1): the mirror direction.
glm::dvec3 reflectDirection(glm::dvec3 incident, glm::dvec3 n) {
    return incident - 2.0 * glm::dot(n, incident) * n;
}

// Task 20.6 (§20.2.1, §20.5): longitude from atan2, latitude from acos.
glm::dvec2 latLong(glm::dvec3 direction) {
    const double len = glm::length(direction);
    if (!(len > 0) || !std::isfinite(len))
        throw cg::InputError("latLong: a zero or non-finite direction");
    const double u = 0.5 + std::atan2(direction.x, -direction.z) / (2 * std::numbers::pi);
    const double v = std::acos(std::clamp(direction.y / len, -1.0, 1.0)) / std::numbers::pi;
    return {u, v};
}

// Task 20.7 (§20.8.2): hash the cell's corners, dot their gradients, blend by the fade curve.
double perlinNoise(glm::dvec3 p) {
    const auto P = [](long i) { return long(kPerlinPermutation[size_t(i & 255)]); };
    const auto fade = [](double t) { return t * t * t * (t * (t * 6 - 15) + 10); };
    const auto lerp = [](double t, double a, double b) { return a + t * (b - a); };
    const glm::dvec3 cell = glm::floor(p);
    const long X = long(cell.x) & 255, Y = long(cell.y) & 255, Z = long(cell.z) & 255;
    const glm::dvec3 f = p - cell;
    const auto corner = [&](int i, int j, int k) {
        const long hash = P(P(P(X + i) + Y + j) + Z + k);
        return glm::dot(kPerlinGradients[size_t(hash & 15)], f - glm::dvec3(i, j, k));
    };
    const double u = fade(f.x), v = fade(f.y), w = fade(f.z);
    return lerp(w,
                lerp(v, lerp(u, corner(0, 0, 0), corner(1, 0, 0)),
                     lerp(u, corner(0, 1, 0), corner(1, 1, 0))),
                lerp(v, lerp(u, corner(0, 0, 1), corner(1, 0, 1)),
                     lerp(u, corner(0, 1, 1), corner(1, 1, 1))));
}

} // namespace texturing
