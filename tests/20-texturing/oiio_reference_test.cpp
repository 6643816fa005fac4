// Lab 20-texturing: OpenImageIO, the reference (support.h declares these): textures made by
// ImageBufAlgo::make_texture and looked up by TextureSystem::texture. No tests here; the one file
// of the lab's tests that includes OpenImageIO's headers.
#include "support.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/texture.h>
#include <filesystem>
#include <unistd.h>

namespace texturingtest {

OiioTexture makeOiioTexture(const cg::Grid& g, const std::string& name) {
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

static OIIO::TextureOpt::Wrap oiioWrap(Border b) {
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

double oiioLookup(const OiioTexture& t, OiioMode mode, glm::vec2 uv, const Derivatives& d,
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

} // namespace texturingtest
