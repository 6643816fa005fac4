// Lab 17-compositing: the study (given). How much of a stack of layers survives the buffer it
// is composited into? A renderer or a paint program keeps one accumulator and composites each
// layer into it, so the accumulator is rounded to its storage format after every layer: 8 bits
// per channel of linear values, 8 bits of sRGB-encoded values (a GPU's SRGB8_ALPHA8 target,
// which decodes before it blends and encodes after), half floats or floats. The rounding is
// OpenImageIO's own conversion, the one its files are written with.
#include "study.h"

#include "compositing.h"

#include <OpenImageIO/imageio.h>
#include <algorithm>
#include <cg/plot.h>
#include <cg/timing.h>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <vector>

namespace comp {
namespace {

enum class Storage { Unorm8, Srgb8, Half, Float };

struct Format {
    const char* name;
    Storage storage;
    int bytesPerPixel; // RGBA
};

const Format kFormats[] = {{"rgba8, linear values", Storage::Unorm8, 4},
                           {"rgba8, sRGB-encoded", Storage::Srgb8, 4},
                           {"rgba16f (half)", Storage::Half, 8},
                           {"rgba32f (float)", Storage::Float, 16}};

constexpr int kSize = 64; // the accumulator is kSize x kSize pixels
constexpr int kMaxLayers = 1024;

// Every value of `image` as a buffer of `type` holds it, through OpenImageIO's conversion
// (rounded to nearest, clamped to [0, 1] for 8 bits).
template <typename T> void roundTrip(std::vector<float>& values, OIIO::TypeDesc type) {
    std::vector<T> stored(values.size());
    OIIO::convert_pixel_values(OIIO::TypeDesc::FLOAT, values.data(), type, stored.data(),
                               int(values.size()));
    OIIO::convert_pixel_values(type, stored.data(), OIIO::TypeDesc::FLOAT, values.data(),
                               int(values.size()));
}

// The accumulator after it is written to and read back from a buffer of this format.
void store(cg::Image& image, Storage storage) {
    switch (storage) {
    case Storage::Float:
        return;
    case Storage::Half:
        return roundTrip<uint16_t>(image.data, OIIO::TypeDesc::HALF);
    case Storage::Unorm8:
        return roundTrip<uint8_t>(image.data, OIIO::TypeDesc::UINT8);
    case Storage::Srgb8: {
        cg::Image encoded = cg::encodeSrgb(image); // colour encoded, alpha linear
        roundTrip<uint8_t>(encoded.data, OIIO::TypeDesc::UINT8);
        image = cg::decodeSrgb(encoded);
        return;
    }
    }
}

// The layer: at pixel (x, y) alpha 2^(-1 - 7 x / 63), from 1/2 at the left to 1/256 at the
// right, and a straight colour that runs from orange at the top to blue at the bottom; every
// layer of the stack is the same. The background is an opaque dark blue.
struct Stack {
    cg::Image layer{kSize, kSize, 4}, background{kSize, kSize, 4};
    Stack() {
        for (int y = 0; y < kSize; ++y)
            for (int x = 0; x < kSize; ++x) {
                const float t = float(y) / (kSize - 1);
                const glm::vec3 c =
                    (1 - t) * glm::vec3(0.9f, 0.6f, 0.1f) + t * glm::vec3(0.1f, 0.5f, 0.9f);
                const float a = std::exp2(-1.0f - 7.0f * float(x) / (kSize - 1));
                setPixel(layer, x, y, Rgba(c * a, a));
                setPixel(background, x, y, Rgba(0.02f, 0.02f, 0.05f, 1.0f));
            }
    }
    // The exact stack of n layers, in double: n times C <- L + (1 - a) C from the background B
    // is the geometric series c (1 - (1 - a)^n) + (1 - a)^n B, for each colour channel.
    cg::Image exact(int n) const {
        cg::Image out(kSize, kSize, 4);
        for (size_t i = 0; i < out.data.size(); i += 4) {
            const double a = layer.data[i + 3], keep = std::pow(1.0 - a, n);
            for (size_t c = 0; c < 3; ++c)
                out.data[i + c] =
                    float(layer.data[i + c] / a * (1 - keep) + keep * background.data[i + c]);
            out.data[i + 3] = 1.0f;
        }
        return out;
    }
};

struct Errors {
    double rmse = 0;       // linear values, over the colour channels of every pixel
    double worstCodes = 0; // largest difference once encoded as an 8-bit sRGB PNG, in code values
};

Errors compare(const cg::Image& got, const cg::Image& exact) {
    Errors e;
    const cg::Image g = cg::encodeSrgb(got), x = cg::encodeSrgb(exact);
    for (size_t i = 0; i < got.data.size(); i += 4)
        for (size_t c = 0; c < 3; ++c) {
            const double d = double(got.data[i + c]) - exact.data[i + c];
            e.rmse += d * d;
            e.worstCodes =
                std::max(e.worstCodes, 255.0 * std::fabs(double(g.data[i + c]) - x.data[i + c]));
        }
    e.rmse = std::sqrt(e.rmse / (3.0 * kSize * kSize));
    return e;
}

} // namespace

void runStudy(const std::filesystem::path& out) {
    const Stack stack;
    cg::CsvTable csv({"format", "bytes_per_pixel", "layers", "rmse_linear",
                      "worst_error_srgb8_codes", "median_ns_per_pixel_layer"});
    cg::LogLogPlot plot("A stack of N identical layers composited into one buffer", "layers N",
                        "RMSE of the buffer (linear values)");
    std::printf("\nthe study: N identical layers composited by your over into a %dx%d buffer "
                "stored as each format (error against the exact stack; time: median of 5 runs "
                "of %d layers):\n",
                kSize, kSize, kMaxLayers);
    std::printf("  %-22s %8s %12s %12s %12s %14s\n", "format", "B/pixel", "1920x1080 MB",
                "RMSE N=1024", "worst codes", "ns/pixel/layer");
    for (const Format& f : kFormats) {
        const double seconds = cg::medianSeconds(5, [&] {
            cg::Image a = stack.background;
            for (int n = 0; n < kMaxLayers; ++n) {
                a = overImages(stack.layer, a);
                store(a, f.storage);
            }
        });
        const double perPixelLayer = 1e9 * seconds / (double(kMaxLayers) * kSize * kSize);
        std::vector<double> ns, rmse;
        cg::Image acc = stack.background;
        Errors last;
        for (int n = 1; n <= kMaxLayers; ++n) {
            acc = overImages(stack.layer, acc);
            store(acc, f.storage);
            if (n & (n - 1)) continue; // measured at powers of 2
            last = compare(acc, stack.exact(n));
            ns.push_back(n);
            rmse.push_back(last.rmse);
            csv.addRow({f.name, std::to_string(f.bytesPerPixel), std::to_string(n),
                        cg::CsvTable::number(last.rmse), cg::CsvTable::number(last.worstCodes),
                        cg::CsvTable::number(perPixelLayer)});
        }
        std::printf("  %-22s %8d %12.1f %12.3g %12.1f %14.1f\n", f.name, f.bytesPerPixel,
                    f.bytesPerPixel * 1920.0 * 1080.0 / 1e6, last.rmse, last.worstCodes,
                    perPixelLayer);
        plot.add(f.name, ns, rmse);
    }
    // Half an 8-bit step: what one rounding to 8 bits may cost.
    plot.add("half a step of 8 bits, 1/510", {1, double(kMaxLayers)}, {1 / 510.0, 1 / 510.0}, true)
        .colour = glm::vec3(0.5f);
    plot.setLegendCorner(cg::Corner::BottomRight);
    cg::saveStudy(out, csv, {{"study.png", plot}});
}

} // namespace comp
