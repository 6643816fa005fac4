#include "cg/estimate_check.h"
#include <algorithm>
#include <cmath>
#include <sstream>

namespace cg {

namespace {

double floorOf(const EstimateCheckParams& p) {
    return double(p.referenceSpp) / double(p.spp);
}

// The output's variance, each pixel at most kVarianceCap times the reference's at params.spp.
ImageEstimate capped(const ImageEstimate& output, const ImageEstimate& reference,
                     const EstimateCheckParams& p) {
    ImageEstimate out = output;
    const double floor = floorOf(p);
    if (out.variance.data.size() != reference.variance.data.size()) return out; // zTest says so
    for (size_t i = 0; i < out.variance.data.size(); ++i) {
        const double cap = kVarianceCap * floor * double(reference.variance.data[i]);
        if (double(out.variance.data[i]) > cap) out.variance.data[i] = float(cap);
    }
    return out;
}

// "too dark over the tile at (16, 8), green channel: the mean is 0.0178 below the reference's,
// z = -5.58 standard errors of 0.0032" (a failure; otherwise "darker"). The words say which
// way: z.png's red tiles are too bright, its blue ones too dark.
std::string describe(const ZScore& s, bool failed = false) {
    std::ostringstream o;
    o.precision(3);
    std::string where = s.region, channel;
    const size_t comma = where.rfind(", ");
    if (comma != std::string::npos) {
        channel = where.substr(comma + 2);
        where = where.substr(0, comma);
    }
    o << (failed ? (s.z > 0 ? "too bright" : "too dark") : (s.z > 0 ? "brighter" : "darker"))
      << " over " << where << (channel.empty() ? "" : ", " + channel + " channel")
      << ": the mean is " << std::abs(s.difference) << (s.difference > 0 ? " above" : " below")
      << " the reference's, z = " << s.z << " standard errors of " << s.sigma;
    return o.str();
}

} // namespace

EstimateVerdict checkEstimate(const ImageEstimate& output, const ImageEstimate& reference,
                              const EstimateCheckParams& p) {
    EstimateVerdict v;
    const ImageEstimate a = capped(output, reference, p);
    v.test = zTest(a, reference, p.tileSize, floorOf(p));
    v.passed = v.test.passes(p.zBound);
    v.whole = describe(v.test.whole);
    std::ostringstream tile;
    tile << describe(v.test.worstTile) << " (worst of " << v.test.tiles << " tiles)";
    v.worstTile = tile.str();
    if (!v.passed) {
        const ZScore& worst =
            std::abs(v.test.whole.z) >= p.zBound ? v.test.whole : v.test.worstTile;
        std::ostringstream f;
        f << describe(worst, true) << "; |z| must stay below " << p.zBound << " (" << p.spp
          << " samples per pixel; the whole image and " << v.test.tiles << " tiles of "
          << p.tileSize << " pixels)";
        v.failure = f.str();
    }
    return v;
}

Image zPicture(const ImageEstimate& output, const ImageEstimate& reference,
               const EstimateCheckParams& p) {
    const ImageEstimate a = capped(output, reference, p);
    const ImageEstimate& b = reference;
    const int tile = p.tileSize;
    const double floor = floorOf(p);
    const int tw = (a.mean.width + tile - 1) / tile, th = (a.mean.height + tile - 1) / tile;
    const int scale = std::max(1, 256 / std::max(tw, th));
    Image out(tw * scale, th * scale, 3, 0.0f);
    for (int ty = 0; ty < th; ++ty)
        for (int tx = 0; tx < tw; ++tx) {
            const int x0 = tx * tile, y0 = ty * tile;
            const int x1 = std::min(x0 + tile, a.mean.width),
                      y1 = std::min(y0 + tile, a.mean.height);
            double worst = 0.0;
            for (int c = 0; c < 3; ++c) {
                const double z = regionZ(a, b, x0, y0, x1, y1, c, floor).z;
                if (std::abs(z) > std::abs(worst)) worst = z;
            }
            const float v = float(std::min(1.0, std::abs(worst) / p.zBound));
            const glm::vec3 colour = worst > 0 ? glm::vec3(v, 0, 0) : glm::vec3(0, 0, v);
            for (int y = ty * scale; y < (ty + 1) * scale; ++y)
                for (int x = tx * scale; x < (tx + 1) * scale; ++x)
                    out.setRgb(x, y, colour);
        }
    return out;
}

} // namespace cg
