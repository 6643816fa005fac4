// Lab 17-compositing: your file. Book chapter 17, "Image Representation and Manipulation"
// (§17.2-17.6).
//
// Tasks, in order (handouts/17-compositing.md has the details and the pictures):
//   17.1 premultiply, unpremultiply      straight colour to premultiplied and back
//   17.2 coverage, paintLayer            alpha as the fraction of a pixel a shape covers
//   17.3 over                            a in front of b
//   17.4 composite                       in, out, atop, xor and plus (and over)
//   17.5 overInLinearLight,              compositing PNG-style images in linear light, and on
//        overOnEncodedValues             their encoded values, to see the difference
//   17.6 downsample, mipPyramid          a MIP pyramid through a box filter, any size to 1 x 1
//
// pixels.h gives mapPixels and combinePixels, which run a function of one pixel over a whole
// image. Each CG_TODO throws "not implemented" until you replace it.
#include "compositing.h"

#include <algorithm>
#include <cmath>

namespace comp {

// Task 17.1 (§17.4.1, §17.4.3): the colour times the alpha; the alpha as it is.
Rgba premultiply(Rgba straight) {
    const float a = straight.a;
    return {straight.r * a, straight.g * a, straight.b * a, a};
}

// Task 17.1 (§17.4.3): divide the colour by the alpha, unless the alpha is 0.
Rgba unpremultiply(Rgba premultiplied) {
    const float a = premultiplied.a;
    if (a == 0.0f) return premultiplied; // no coverage: nothing to divide by
    return {premultiplied.r / a, premultiplied.g / a, premultiplied.b / a, a};
}

// Task 17.2 (§17.4.1): count the subsamples inside; divide once, at the end, so that a pixel
// covered by every subsample is exactly 1 (adding 1/n^2 n^2 times is not 1 for most n).
float coverage(const Region& inside, int x, int y, int n) {
    long count = 0;
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i)
            if (inside({x + (i + 0.5) / n, y + (j + 0.5) / n})) ++count;
    return float(double(count) / (double(n) * n));
}

// Task 17.2 (§17.4.1): alpha = coverage x opacity at every pixel; the colour premultiplied.
cg::Image paintLayer(const Region& inside, glm::vec3 colour, float opacity, int width, int height,
                     int n) {
    cg::Image layer(width, height, 4);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
            setPixel(layer, x, y, premultiply(Rgba(colour, coverage(inside, x, y, n) * opacity)));
    return layer;
}

// Task 17.3 (§17.4.2-17.4.3): premultiplied, so the same formula for colour and alpha.
Rgba over(Rgba a, Rgba b) {
    return a + (1.0f - a.a) * b;
}

// Task 17.4 (§17.4.4): the two factors of the table in compositing.h, then a Fa + b Fb.
Rgba composite(Op op, Rgba a, Rgba b) {
    float fa = 1.0f, fb = 0.0f;
    switch (op) {
    case Op::Over:
        return over(a, b);
    case Op::In:
        fa = b.a;
        break;
    case Op::Out:
        fa = 1.0f - b.a;
        break;
    case Op::Atop:
        fa = b.a, fb = 1.0f - a.a;
        break;
    case Op::Xor:
        fa = 1.0f - b.a, fb = 1.0f - a.a;
        break;
    case Op::Plus: {
        Rgba sum = a + b;
        sum.a = std::min(1.0f, sum.a); // a fraction of the pixel; the light may exceed 1
        return sum;
    }
    }
    return fa * a + fb * b;
}

// Task 17.5 (§17.4.5): cg::decodeSrgb and cg::encodeSrgb convert the colour of a whole image
// and leave its alpha alone; combinePixels does the rest, pixel by pixel.
cg::Image overInLinearLight(const cg::Image& aEncoded, const cg::Image& bEncoded) {
    const cg::Image linear =
        combinePixels(cg::decodeSrgb(aEncoded), cg::decodeSrgb(bEncoded), [](Rgba a, Rgba b) {
            return unpremultiply(over(premultiply(a), premultiply(b)));
        });
    return cg::encodeSrgb(linear);
}

cg::Image overOnEncodedValues(const cg::Image& aEncoded, const cg::Image& bEncoded) {
    return combinePixels(aEncoded, bEncoded, [](Rgba a, Rgba b) {
        return unpremultiply(over(premultiply(a), premultiply(b)));
    });
}

// Task 17.6 (§17.6): one axis at a time is enough (the box is separable). Along an axis of n
// pixels going to m, pixel i covers [i n / m, (i + 1) n / m); a source pixel j counts with
// the length of [j, j + 1) inside that interval, over n / m. For n = 2m that is 1/2 and 1/2;
// for n = 2m + 1, three pixels, 2i, 2i + 1 and 2i + 2. Which weights? (They sum to 1.)
cg::Image downsample(const cg::Image& level) {
    requireRgba(level, "downsample");
    // Along an axis of n pixels to m: in units of 1/m of a source pixel, output pixel i is
    // [i n, (i + 1) n) and source pixel j is [j m, (j + 1) m); the overlap over n is the weight.
    struct Tap {
        int source;
        float weight;
    };
    const auto taps = [](long n) {
        const long m = std::max(1L, n / 2);
        std::vector<std::vector<Tap>> out(static_cast<size_t>(m));
        for (long i = 0; i < m; ++i)
            for (long j = i * n / m; j * m < (i + 1) * n; ++j) {
                const long overlap = std::min((i + 1) * n, (j + 1) * m) - std::max(i * n, j * m);
                out[size_t(i)].push_back({int(j), float(double(overlap) / double(n))});
            }
        return out;
    };
    const auto tx = taps(level.width), ty = taps(level.height);
    cg::Image across(int(tx.size()), level.height, 4); // the rows first, then the columns
    for (int y = 0; y < across.height; ++y)
        for (int x = 0; x < across.width; ++x) {
            Rgba sum(0.0f);
            for (const Tap& t : tx[size_t(x)])
                sum += t.weight * pixelAt(level, t.source, y);
            setPixel(across, x, y, sum);
        }
    cg::Image next(across.width, int(ty.size()), 4);
    for (int y = 0; y < next.height; ++y)
        for (int x = 0; x < next.width; ++x) {
            Rgba sum(0.0f);
            for (const Tap& t : ty[size_t(y)])
                sum += t.weight * pixelAt(across, x, t.source);
            setPixel(next, x, y, sum);
        }
    return next;
}

// Task 17.6 (§17.6): until a level is 1 x 1.
std::vector<cg::Image> mipPyramid(const cg::Image& base) {
    std::vector<cg::Image> levels{base};
    while (levels.back().width > 1 || levels.back().height > 1)
        levels.push_back(downsample(levels.back()));
    return levels;
}

} // namespace comp
