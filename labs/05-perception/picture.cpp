// Lab 05-perception: the given pictures and ramps (picture.h).
#include "picture.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace perception {

cg::Image rampsPicture(int width, int height, int steps, double whiteCdM2) {
    const std::vector<double> even = ramp(steps, Spacing::Luminance, whiteCdM2);
    const std::vector<double> perceptual = ramp(steps, Spacing::Lightness, whiteCdM2);
    cg::Image image(width, height);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const std::size_t band = std::size_t(std::min(steps - 1, x * steps / width));
            const double cdm2 = (y < height / 2 ? even : perceptual)[band];
            image.setRgb(x, y, glm::vec3(float(cdm2 / whiteCdM2))); // relative luminance
        }
    return image;
}

const char* encodingName(Encoding e) {
    return e == Encoding::Linear ? "linear" : "sRGB";
}

std::vector<double> quantizedRamp(int bits, Encoding encoding, double whiteCdM2) {
    if (bits < 1 || bits > 16)
        throw cg::InputError("a ramp's bit depth must be 1 to 16, not " + std::to_string(bits));
    const int codes = 1 << bits;
    const double top = double(codes - 1);
    cg::Image values(codes, 1); // one row: code k / top in each channel
    for (int k = 0; k < codes; ++k)
        values.setRgb(k, 0, glm::vec3(float(k / top)));
    if (encoding == Encoding::Srgb) values = cg::decodeSrgb(values); // OpenImageIO's curve
    std::vector<double> out(std::size_t(codes), 0.0);
    for (int k = 0; k < codes; ++k) {
        // Linear codes are exact in double; decoded ones carry float's 6e-8 relative rounding.
        const double relative = encoding == Encoding::Linear ? k / top : double(values.rgb(k, 0).x);
        out[std::size_t(k)] = whiteCdM2 * relative;
    }
    return out;
}

} // namespace perception
