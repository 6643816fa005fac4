#include "cg/stats.h"

#include "cg/error.h"

#include <algorithm>
#include <sstream>

namespace cg {

void saveEstimate(const ImageEstimate& e, const std::string& path) {
    saveImage(e.mean, path + ".exr");
    saveImage(e.variance, path + ".var.exr");
}

ImageEstimate loadEstimate(const std::string& path) {
    ImageEstimate e{loadImage(path + ".exr"), loadImage(path + ".var.exr")};
    if (e.mean.width != e.variance.width || e.mean.height != e.variance.height)
        throw InputError(path + ".var.exr: " + std::to_string(e.variance.width) + " x " +
                         std::to_string(e.variance.height) + ", but the mean " + path + ".exr is " +
                         std::to_string(e.mean.width) + " x " + std::to_string(e.mean.height));
    return e;
}

namespace {

const char* kChannel[3] = {"red", "green", "blue"};

void checkSize(const Image& i, const Image& ref, const char* what) {
    if (i.width != ref.width || i.height != ref.height || i.channels < 3)
        throw InputError(std::string("z-test: the ") + what + " is " + std::to_string(i.width) +
                         " x " + std::to_string(i.height) + " (" + std::to_string(i.channels) +
                         " channels), the reference " + std::to_string(ref.width) + " x " +
                         std::to_string(ref.height));
}

} // namespace

ZScore regionZ(const ImageEstimate& a, const ImageEstimate& b, int x0, int y0, int x1, int y1,
               int c, double floor) {
    double diff = 0.0, var = 0.0;
    for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x) {
            diff += double(a.mean.pixel(x, y)[c]) - double(b.mean.pixel(x, y)[c]);
            const double vb = b.variance.pixel(x, y)[c];
            var += std::max(double(a.variance.pixel(x, y)[c]), floor * vb) + vb;
        }
    const double n = double(x1 - x0) * double(y1 - y0);
    ZScore s;
    s.difference = diff / n;
    s.sigma = std::sqrt(std::max(var, 0.0)) / n;
    if (s.sigma > 0.0)
        s.z = s.difference / s.sigma;
    else
        s.z = s.difference == 0.0 ? 0.0 : (s.difference > 0 ? INFINITY : -INFINITY);
    return s;
}

ZTest zTest(const ImageEstimate& a, const ImageEstimate& b, int tileSize, double floor) {
    checkSize(a.mean, b.mean, "mean");
    checkSize(a.variance, b.mean, "variance");
    checkSize(b.variance, b.mean, "reference's variance");
    if (tileSize < 1) throw InputError("z-test: the tile size must be at least 1 pixel");
    ZTest t;
    for (int c = 0; c < 3; ++c) {
        ZScore s = regionZ(a, b, 0, 0, a.mean.width, a.mean.height, c, floor);
        if (c == 0 || std::abs(s.z) > std::abs(t.whole.z)) {
            s.region = std::string("the whole image, ") + kChannel[c];
            t.whole = s;
        }
    }
    bool first = true;
    for (int y0 = 0; y0 < a.mean.height; y0 += tileSize)
        for (int x0 = 0; x0 < a.mean.width; x0 += tileSize) {
            ++t.tiles;
            const int x1 = std::min(x0 + tileSize, a.mean.width);
            const int y1 = std::min(y0 + tileSize, a.mean.height);
            for (int c = 0; c < 3; ++c) {
                ZScore s = regionZ(a, b, x0, y0, x1, y1, c, floor);
                if (first || std::abs(s.z) > std::abs(t.worstTile.z)) {
                    std::ostringstream r;
                    r << "the tile at (" << x0 << ", " << y0 << "), " << kChannel[c];
                    s.region = r.str();
                    t.worstTile = s;
                    first = false;
                }
            }
        }
    return t;
}

} // namespace cg
