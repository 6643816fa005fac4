// Lab 17-compositing: RGBA pixels of a cg::Image, one at a time (given: read it, don't edit it).
//
// A layer is a cg::Image with 4 channels: red, green, blue and alpha, as floats, row 0 at the
// top. Your functions work on one pixel, an Rgba; mapPixels and combinePixels run one of them
// over every pixel of an image, so that no task has to write the loop.
#pragma once
#include "cg/error.h"
#include "cg/image.h"
#include <functional>
#include <glm/vec4.hpp>
#include <string>

namespace comp {

// One pixel: (r, g, b, a). Premultiplied unless a name says "straight" (compositing.h).
using Rgba = glm::vec4;

inline Rgba pixelAt(const cg::Image& image, int x, int y) {
    const float* p = image.pixel(x, y);
    return {p[0], p[1], p[2], p[3]};
}

inline void setPixel(cg::Image& image, int x, int y, Rgba v) {
    float* p = image.pixel(x, y);
    p[0] = v.r, p[1] = v.g, p[2] = v.b, p[3] = v.a;
}

// An RGBA image, or cg::InputError naming `what` and the channel count.
inline void requireRgba(const cg::Image& image, const std::string& what) {
    if (image.channels != 4)
        throw cg::InputError(what + ": an RGBA image has 4 channels, this one " +
                             std::to_string(image.channels));
}

// f applied to every pixel of `image` (RGBA).
inline cg::Image mapPixels(const cg::Image& image, const std::function<Rgba(Rgba)>& f) {
    requireRgba(image, "mapPixels");
    cg::Image out(image.width, image.height, 4);
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x)
            setPixel(out, x, y, f(pixelAt(image, x, y)));
    return out;
}

// f(a's pixel, b's pixel) at every pixel of two RGBA images of one size.
inline cg::Image combinePixels(const cg::Image& a, const cg::Image& b,
                               const std::function<Rgba(Rgba, Rgba)>& f) {
    requireRgba(a, "combinePixels");
    requireRgba(b, "combinePixels");
    if (a.width != b.width || a.height != b.height)
        throw cg::InputError("combinePixels: images of " + std::to_string(a.width) + "x" +
                             std::to_string(a.height) + " and " + std::to_string(b.width) + "x" +
                             std::to_string(b.height) + " pixels");
    cg::Image out(a.width, a.height, 4);
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x)
            setPixel(out, x, y, f(pixelAt(a, x, y), pixelAt(b, x, y)));
    return out;
}

} // namespace comp
