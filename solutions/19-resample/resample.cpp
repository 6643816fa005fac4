// Lab 19-resample: your file. Book chapter 19, "Enlarging and Shrinking Images" (§19.2-19.6).
//
// Tasks, in order (handouts/19-resample.md has the details and the pictures):
//   19.1 sourcePosition   where an output pixel's centre falls among the input's samples
//   19.2 kernelScale      the kernel's width: 1 enlarging, the shrink factor shrinking
//   19.3 weightsFor       the normalized weights of one output sample
//   19.4 resample1D       a 1D signal resampled to a new length
//   19.5 resize           an image resized separably: rows, then columns
//
// Each CG_TODO throws "not implemented" until you replace it with your code.
#include "resample.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace resample {

// Task 19.1 (§19.2): both grids cover [0, size); a sample stands for its pixel's centre.
double sourcePosition(int i, int inSize, int outSize) {
    if (inSize < 1 || outSize < 1)
        throw cg::InputError("sizes must be at least 1, got " + std::to_string(inSize) + " -> " +
                             std::to_string(outSize));
    if (i < 0 || i >= outSize)
        throw cg::InputError("output sample " + std::to_string(i) + " is outside 0 ... " +
                             std::to_string(outSize - 1));
    // Output pixel i spans [i, i + 1) of its grid, [i, i + 1) inSize / outSize of the input's;
    // its centre, less the half sample by which input sample j's centre is offset from j.
    return (i + 0.5) * double(inSize) / double(outSize) - 0.5;
}

// Task 19.2 (§19.3, §19.5.1): never narrower than one input sample.
double kernelScale(int inSize, int outSize) {
    if (inSize < 1 || outSize < 1)
        throw cg::InputError("sizes must be at least 1, got " + std::to_string(inSize) + " -> " +
                             std::to_string(outSize));
    return std::max(1.0, double(inSize) / double(outSize));
}

// Task 19.3 (§19.4-19.5): kernel((j - u) / s) for the j within radius s of u, then normalized.
Weights weightsFor(const cg::Kernel& kernel, int i, int inSize, int outSize) {
    const double u = sourcePosition(i, inSize, outSize);
    const double s = kernelScale(inSize, outSize);
    const double reach = kernel.radius() * s;
    Weights w;
    w.first = long(std::ceil(u - reach));
    const long last = long(std::floor(u + reach));
    double total = 0;
    for (long j = w.first; j <= last; ++j) {
        const double k = kernel((double(j) - u) / s);
        w.weights.push_back(k);
        total += k;
    }
    for (double& k : w.weights)
        k /= total;
    return w;
}

// Task 19.4 (§19.2-19.3): each output sample, its weights times the samples through the border.
Signal resample1D(const Signal& in, int outSize, const cg::Kernel& kernel, cg::Border border) {
    if (in.empty()) throw cg::InputError("resample1D: the signal has no samples");
    if (outSize < 1)
        throw cg::InputError("resample1D: outSize must be at least 1, got " +
                             std::to_string(outSize));
    Signal out(size_t(outSize), 0.0);
    for (int i = 0; i < outSize; ++i) {
        const Weights w = weightsFor(kernel, i, int(in.size()), outSize);
        double acc = 0;
        for (size_t k = 0; k < w.weights.size(); ++k)
            acc += w.weights[k] * cg::sampleAt(in, w.first + long(k), border);
        out[size_t(i)] = acc;
    }
    return out;
}

// Task 19.5 (§19.4, §19.6): rows to the new width, then columns to the new height.
cg::Grid resize(const cg::Grid& image, int width, int height, const cg::Kernel& kernel,
                cg::Border border) {
    if (image.width < 1 || image.height < 1)
        throw cg::InputError("resize: the image is empty (" + std::to_string(image.width) + " x " +
                             std::to_string(image.height) + ")");
    if (width < 1 || height < 1)
        throw cg::InputError("resize: the new size must be at least 1 x 1, got " +
                             std::to_string(width) + " x " + std::to_string(height));
    // One axis's weights, each tap's input index already through the border (-1: zero).
    struct Axis {
        std::vector<std::vector<long>> index;
        std::vector<std::vector<double>> weight;
    };
    const auto axis = [&](int inSize, int outSize) {
        Axis a;
        for (int i = 0; i < outSize; ++i) {
            const Weights w = weightsFor(kernel, i, inSize, outSize);
            std::vector<long> idx;
            for (size_t k = 0; k < w.weights.size(); ++k)
                idx.push_back(cg::borderIndex(w.first + long(k), inSize, border));
            a.index.push_back(std::move(idx));
            a.weight.push_back(w.weights);
        }
        return a;
    };
    const Axis xs = axis(image.width, width), ys = axis(image.height, height);
    cg::Grid rows(width, image.height); // every row at the new width, in full precision
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < width; ++x) {
            double acc = 0;
            for (size_t k = 0; k < xs.weight[size_t(x)].size(); ++k) {
                const long j = xs.index[size_t(x)][k];
                if (j >= 0) acc += xs.weight[size_t(x)][k] * image.at(int(j), y);
            }
            rows.at(x, y) = acc;
        }
    cg::Grid out(width, height);
    for (int y = 0; y < height; ++y)
        for (size_t k = 0; k < ys.weight[size_t(y)].size(); ++k) {
            const long j = ys.index[size_t(y)][k];
            if (j < 0) continue;
            const double w = ys.weight[size_t(y)][k];
            for (int x = 0; x < width; ++x)
                out.at(x, y) += w * rows.at(x, int(j));
        }
    return out;
}

} // namespace resample
