// Lab 19-resample (given): the pictures the driver writes and the image tests compare, made
// through your functions, and the test pictures they start from (made directly, without your
// code). Linear grey values in [0, 1], saved as sRGB PNG; small on purpose.
#pragma once
#include "cg/image.h"
#include "resample.h"
#include <algorithm>
#include <cmath>
#include <vector>

namespace resample {

constexpr int kCardSize = 20; // the test card, pixels
constexpr int kEnlarge = 4;   // enlarged.png: the card at 4 times its size
constexpr int kPlateOut = 64; // shrunk.png: a zone plate shrunk to 64 x 64 ...
constexpr int kShrink = 4;    // ... from 4 times that

// The kernels in the order the pictures show them.
inline const std::vector<cg::Filter>& pictureFilters() {
    static const std::vector<cg::Filter> f = {cg::Filter::Box, cg::Filter::Tent,
                                              cg::Filter::Gaussian, cg::Filter::Mitchell,
                                              cg::Filter::Lanczos3};
    return f;
}

// The test card: a dark ground, a white square touching the top and left edges (where the
// border mode matters), a one-pixel vertical line, a one-pixel checkerboard patch (the highest
// frequency a grid holds) and a light disc.
inline cg::Grid testCard(int size = kCardSize) {
    cg::Grid g(size, size, 0.15);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            const double cx = x + 0.5 - 0.65 * size, cy = y + 0.5 - 0.65 * size;
            if (x < size / 4 && y < size / 4) g.at(x, y) = 1.0;
            if (cx * cx + cy * cy < 0.04 * size * size) g.at(x, y) = 0.75;
            if (x == size / 2 && y < size / 2) g.at(x, y) = 0.9;
            if (x >= size / 8 && x < size / 3 && y >= size / 2 && y < 3 * size / 4)
                g.at(x, y) = (x + y) % 2 ? 0.9 : 0.15;
        }
    return g;
}

// A zone plate sampled at its pixel centres: with edgeFrequency <= 1/(2 sqrt 2) nothing in it
// lies above its own Nyquist frequency, so the samples are a faithful input.
inline cg::Grid sampledPlate(const cg::ZonePlate& plate) {
    cg::Grid g(plate.size, plate.size);
    for (int y = 0; y < plate.size; ++y)
        for (int x = 0; x < plate.size; ++x)
            g.at(x, y) = plate(x + 0.5, y + 0.5);
    return g;
}

// The zone plate a shrink by `factor` to `outSize` should look like: outSize x outSize, one
// cycle per output pixel at its edges (twice the output's Nyquist frequency). Its input is
// sampledPlate(inputPlate(...)).
inline cg::ZonePlate outputPlate(int outSize) {
    return cg::ZonePlate{outSize, 1.0};
}
inline cg::ZonePlate inputPlate(int outSize, int factor) {
    return cg::ZonePlate{outSize * factor, 1.0 / factor};
}

// weights.png: the resize as a matrix (§19.4): row i holds output sample i's weights over the
// input samples (Task 19.3), lanczos3, for a shrink of 40 samples to 15 (left: a band that is
// 40/15 samples wide, sliding by 40/15 a row) and an enlargement of 15 to 40 (right: 6 taps a
// row, sliding by 15/40). Grey 1/4 is a weight of 0, white 1, darker than the ground negative;
// each weight is drawn as a 4 x 4 block. Taps past the ends are folded in by the clamp border.
inline cg::Grid weightsPicture() {
    constexpr int block = 4;
    std::vector<cg::Grid> panels;
    for (auto [in, out] : {std::pair{40, 15}, std::pair{15, 40}}) {
        cg::Grid m(in * block, out * block, 0.25);
        for (int i = 0; i < out; ++i) {
            const Weights w = weightsFor(cg::Kernel{cg::Filter::Lanczos3}, i, in, out);
            std::vector<double> row(size_t(in), 0.0);
            long j = w.first; // the input index of each weight in turn
            for (double weight : w.weights)
                row[size_t(cg::borderIndex(j++, in, cg::Border::Clamp))] += weight;
            for (int j = 0; j < in; ++j)
                for (int y = 0; y < block; ++y)
                    for (int x = 0; x < block; ++x)
                        m.at(j * block + x, i * block + y) =
                            std::clamp(0.25 + 0.75 * row[size_t(j)], 0.0, 1.0);
        }
        panels.push_back(m);
    }
    return cg::sideBySide(panels);
}

// enlarged.png: the test card, then the card enlarged 4 times by each kernel, the border
// clamped (Task 19.5). The card is shown at its own size in the first panel.
inline cg::Grid enlargedPicture() {
    const cg::Grid card = testCard();
    std::vector<cg::Grid> panels = {card};
    for (cg::Filter f : pictureFilters())
        panels.push_back(resize(card, kEnlarge * kCardSize, kEnlarge * kCardSize, cg::Kernel{f},
                                cg::Border::Clamp));
    return cg::sideBySide(panels);
}

// shrunk.png: a 256 x 256 zone plate (1/4 cycle per pixel at its edges) shrunk to 64 x 64 by
// each kernel, the border clamped (Task 19.5): what is left beyond the Nyquist radius is alias.
inline cg::Grid shrunkPicture() {
    const cg::Grid input = sampledPlate(inputPlate(kPlateOut, kShrink));
    std::vector<cg::Grid> panels;
    for (cg::Filter f : pictureFilters())
        panels.push_back(resize(input, kPlateOut, kPlateOut, cg::Kernel{f}, cg::Border::Clamp));
    return cg::sideBySide(panels);
}

// A colour picture resized channel by channel (alpha too, if it has one), through your resize.
inline cg::Image resizeImage(const cg::Image& image, int width, int height,
                             const cg::Kernel& kernel, cg::Border border) {
    cg::Image out(width, height, image.channels);
    for (int c = 0; c < image.channels; ++c) {
        cg::Grid channel(image.width, image.height);
        for (int y = 0; y < image.height; ++y)
            for (int x = 0; x < image.width; ++x)
                channel.at(x, y) = image.pixel(x, y)[c];
        const cg::Grid resized = resize(channel, width, height, kernel, border);
        for (int y = 0; y < height; ++y)
            for (int x = 0; x < width; ++x)
                out.pixel(x, y)[c] = float(resized.at(x, y));
    }
    return out;
}

} // namespace resample
