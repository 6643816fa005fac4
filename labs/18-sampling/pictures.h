// Lab 18-sampling (given): the pictures the driver writes and the image tests compare, made
// through your functions. Each is a strip of grey panels, 2 white pixels apart, linear values in
// [0, 1] (saved as sRGB PNG), small on purpose.
#pragma once
#include "sampling.h"
#include <algorithm>
#include <cmath>
#include <vector>

namespace sampling {

constexpr int kCardSize = 64;   // the test card, pixels
constexpr int kPlateSize = 128; // the zone plate's default size, pixels
constexpr int kSupersamples = 5;

// The test card (made directly, without your code): a dark ground, a white square in the top
// left corner touching two edges (where the border modes differ), a light disc, a one-pixel
// line near the right edge and a ramp along the bottom.
inline cg::Grid testCard() {
    cg::Grid g(kCardSize, kCardSize, 0.1);
    for (int y = 0; y < kCardSize; ++y)
        for (int x = 0; x < kCardSize; ++x) {
            const double cx = x + 0.5 - 38, cy = y + 0.5 - 34;
            if (x < 12 && y < 12) g.at(x, y) = 1.0;
            if (cx * cx + cy * cy < 14.0 * 14.0) g.at(x, y) = 0.8;
            if (x == 57 && y >= 8 && y < 48) g.at(x, y) = 0.9;
            if (y >= 54) g.at(x, y) = (x + 0.5) / kCardSize;
        }
    return g;
}

// borders.png: the test card blurred by the gaussian at scale 4 with each border mode, in the
// order zero, clamp, wrap, mirror (Tasks 18.1-18.4).
inline cg::Grid bordersPicture() {
    const Taps taps = discreteKernel(cg::Kernel{cg::Filter::Gaussian}, 4.0);
    std::vector<cg::Grid> panels;
    for (cg::Border b : cg::kBorders)
        panels.push_back(filterSeparable(testCard(), taps, taps, b));
    return cg::sideBySide(panels);
}

// kernels.png: the test card, then the card filtered by each kernel at scale 3 (box, tent,
// gaussian, mitchell, lanczos3), the border clamped.
inline cg::Grid kernelsPicture() {
    std::vector<cg::Grid> panels = {testCard()};
    for (cg::Filter f : cg::kFilters) {
        const Taps taps = discreteKernel(cg::Kernel{f}, 3.0);
        panels.push_back(filterSeparable(testCard(), taps, taps, cg::Border::Clamp));
    }
    return cg::sideBySide(panels);
}

// The zone plate's panels: point sampling (one sample per pixel, no prefilter), then the box,
// the gaussian and lanczos3 at scale 1, each through 5 x 5 supersamples.
struct PlatePanel {
    const char* what;
    cg::Filter filter;
    double scale;
    int supersamples;
};
inline const std::vector<PlatePanel>& platePanels() {
    static const std::vector<PlatePanel> panels = {
        {"point sampling", cg::Filter::Box, 1.0, 1},
        {"box prefilter", cg::Filter::Box, 1.0, kSupersamples},
        {"gaussian prefilter", cg::Filter::Gaussian, 1.0, kSupersamples},
        {"lanczos3 prefilter", cg::Filter::Lanczos3, 1.0, kSupersamples},
    };
    return panels;
}

inline cg::Grid samplePlate(const cg::ZonePlate& plate, const PlatePanel& panel) {
    return prefilterAndSample(plate, plate.size, plate.size, cg::Kernel{panel.filter}, panel.scale,
                              panel.supersamples);
}

// zoneplate.png: the zone plate (its local frequency 1 cycle per pixel at the middle of each
// edge, twice Nyquist) through each of platePanels(), left to right (Task 18.7).
inline cg::Grid zonePlatePicture(const cg::ZonePlate& plate = {kPlateSize, 1.0}) {
    std::vector<cg::Grid> panels;
    for (const PlatePanel& p : platePanels())
        panels.push_back(samplePlate(plate, p));
    return cg::sideBySide(panels);
}

} // namespace sampling
