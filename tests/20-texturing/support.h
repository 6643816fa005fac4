// Helpers shared by lab 20-texturing's tests: seeded random textures and coordinates, and
// OpenImageIO, the reference the lookups are held to: a texture made by
// ImageBufAlgo::make_texture (float texels, tiles of 64, the box filter "maketx:filtername"
// names), its MIP levels read back, and TextureSystem::texture on it with the same coordinates,
// derivatives and wrap mode (TextureOpt: WrapBlack / WrapClamp / WrapPeriodic / WrapMirror for
// Zero / Clamp / Wrap / Mirror; MipModeNoMIP with InterpClosest or InterpBilinear for Tasks
// 20.1-20.2; MipModeTrilinear with InterpBilinear for Task 20.4; conservative_filter left on).
#pragma once
#include "cg/rng.h"
#include "cg/testing.h"
#include "texture.h"
#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>
#include <string>

namespace texturingtest {

using namespace texturing;
using cg::Border;

inline cg::Grid randomTexture(int w, int h, uint64_t seed) {
    cg::Rng rng(seed, 20);
    cg::Grid g(w, h);
    for (double& v : g.values)
        v = float(rng.uniformDouble()); // float-exact, as the .tx file stores them
    return g;
}

// A texture file made by OpenImageIO (make_texture: float texels, tiles of 64, the box filter),
// and its MIP levels as it made them, read back. Defined in oiio_reference_test.cpp, the one
// file that includes OpenImageIO's headers (they cost about 10 s of compiling a file).
struct OiioTexture {
    std::string path;
    Pyramid levels;
};
OiioTexture makeOiioTexture(const cg::Grid& g, const std::string& name);

enum class OiioMode { Closest, Bilinear, Trilinear };

// TextureSystem::texture at (u, v) with these derivatives and border mode, by the mode's
// TextureOpt (see the top of this file).
double oiioLookup(const OiioTexture& t, OiioMode mode, glm::vec2 uv, const Derivatives& d,
                  Border border);

inline double largestDifference(const cg::Grid& a, const cg::Grid& b) {
    if (a.width != b.width || a.height != b.height) return INFINITY;
    double worst = 0;
    for (size_t i = 0; i < a.values.size(); ++i)
        if (!(std::fabs(a.values[i] - b.values[i]) <= worst))
            worst = std::isnan(a.values[i] - b.values[i]) ? INFINITY
                                                          : std::fabs(a.values[i] - b.values[i]);
    return worst;
}

// A random coordinate in [lo, hi) at least `margin` texels from any texel edge of an axis of n
// texels, so that nearest lookups do not hang on OpenImageIO's tie rule (texture.h, Task 20.1).
inline float awayFromEdges(cg::Rng& rng, float lo, float hi, int n, double margin = 1e-3) {
    for (;;) {
        const float u = float(lo + (hi - lo) * rng.uniformDouble());
        const double x = double(u) * n;
        if (std::fabs(x - std::round(x)) > margin) return u;
    }
}

} // namespace texturingtest
