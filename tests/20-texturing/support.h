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
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/texture.h>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <gtest/gtest.h>
#include <string>
#include <unistd.h>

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

// A texture file made by OpenImageIO, and its MIP levels as it made them.
struct OiioTexture {
    std::string path;
    Pyramid levels;
};

inline OiioTexture makeOiioTexture(const cg::Grid& g, const std::string& name) {
    namespace fs = std::filesystem;
    const fs::path dir = fs::temp_directory_path() / ("cg-lab20-" + std::to_string(getpid()));
    fs::create_directories(dir);
    OiioTexture t{(dir / (name + ".tx")).string(), {}};
    OIIO::ImageBuf src(OIIO::ImageSpec(g.width, g.height, 1, OIIO::TypeDesc::FLOAT));
    for (int y = 0; y < g.height; ++y)
        for (int x = 0; x < g.width; ++x) {
            const float v = float(g.at(x, y));
            src.setpixel(x, y, &v, 1);
        }
    OIIO::ImageSpec config;
    config.tile_width = config.tile_height = 64;
    config.format = OIIO::TypeDesc::FLOAT;
    config.attribute("maketx:filtername", "box");
    if (!OIIO::ImageBufAlgo::make_texture(OIIO::ImageBufAlgo::MakeTxTexture, src, t.path, config))
        throw std::runtime_error("make_texture: " + OIIO::geterror());
    for (int level = 0;; ++level) {
        OIIO::ImageBuf buf(t.path, 0, level);
        if (!buf.read(0, level, true, OIIO::TypeDesc::FLOAT)) break;
        const OIIO::ImageSpec& s = buf.spec();
        if (buf.miplevel() != level) break;
        cg::Grid lv(s.width, s.height);
        for (int y = 0; y < s.height; ++y)
            for (int x = 0; x < s.width; ++x) {
                float v = 0;
                buf.getpixel(x, y, &v, 1);
                lv.at(x, y) = v;
            }
        t.levels.push_back(lv);
        if (s.width == 1 && s.height == 1) break;
    }
    return t;
}

inline OIIO::TextureOpt::Wrap oiioWrap(Border b) {
    switch (b) {
    case Border::Zero:
        return OIIO::TextureOpt::WrapBlack;
    case Border::Clamp:
        return OIIO::TextureOpt::WrapClamp;
    case Border::Wrap:
        return OIIO::TextureOpt::WrapPeriodic;
    case Border::Mirror:
        break;
    }
    return OIIO::TextureOpt::WrapMirror;
}

enum class OiioMode { Closest, Bilinear, Trilinear };

inline double oiioLookup(const OiioTexture& t, OiioMode mode, glm::vec2 uv, const Derivatives& d,
                         Border border) {
    // One texture system for the process (2.2 and 2.4 hand out a raw pointer), never destroyed:
    // 2.4.7's TextureSystem::destroy deletes it through the wrong type (AddressSanitizer:
    // new-delete-type-mismatch). The pointer stays reachable, so the leak checker is quiet.
    static OIIO::TextureSystem* const system = [] {
        OIIO::TextureSystem* ts = OIIO::TextureSystem::create(false);
        ts->attribute("gray_to_rgb", 0);
        return ts;
    }();
    OIIO::TextureOpt opt;
    opt.swrap = opt.twrap = oiioWrap(border);
    opt.interpmode = mode == OiioMode::Closest ? OIIO::TextureOpt::InterpClosest
                                               : OIIO::TextureOpt::InterpBilinear;
    opt.mipmode = mode == OiioMode::Trilinear ? OIIO::TextureOpt::MipModeTrilinear
                                              : OIIO::TextureOpt::MipModeNoMIP;
    float result = 0;
    if (!system->texture(OIIO::ustring(t.path), opt, uv.x, uv.y, d.dudx, d.dvdx, d.dudy, d.dvdy, 1,
                         &result))
        throw std::runtime_error("TextureSystem::texture: " + system->geterror());
    return result;
}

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
