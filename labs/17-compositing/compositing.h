// Lab 17-compositing: image compositing (book chapter 17, §17.2-17.6).
//
// A pixel of a layer says two things: the light it shows and how much of the pixel it covers,
// its alpha (§17.4.1). Compositing stacks layers into one picture: "a over b" shows a where a
// covers the pixel and b through the rest (§17.4.2). Stored premultiplied, (r a, g a, b a, a),
// a pixel's colour is the light it adds, and over becomes one multiply-add per channel
// (§17.4.3); Porter and Duff's other operators (in, out, atop, xor, plus) are the same
// multiply-add with other factors (§17.4.4). Compositing adds and scales light, so it is right
// only on linear values, not on the sRGB-encoded ones that files store (§17.4.5). A MIP
// pyramid (§17.6) averages a picture down to one pixel, level by level, through a box filter.
//
// Conventions (every test depends on them):
//   - a layer is a cg::Image with 4 channels (RGBA) of floats, row 0 at the top (pixels.h);
//     pixel (x, y) is the unit square [x, x + 1) x [y, y + 1), y down (regions.h);
//   - colour is linear light and premultiplied by alpha, so a pixel that covers nothing is
//     (0, 0, 0, 0); the one exception is Task 17.5, whose images are stored as a PNG stores
//     them: sRGB-encoded colour (cg::encodeSrgb, cg/image.h), not premultiplied, linear alpha;
//   - alpha lies in [0, 1]; colour may exceed 1 (light brighter than the display's white).
//
// This header is given: read it, don't edit it. You write the functions in compositing.cpp.
#pragma once
#include "cg/image.h"
#include "cg/todo.h" // CG_TODO, in the starter
#include "pixels.h"
#include "regions.h"
#include <glm/glm.hpp>
#include <vector>

namespace comp {

// ---------------------------------------------------------------- 17.1 premultiplied alpha

// Task 17.1 (§17.4.1, §17.4.3): a straight (not premultiplied) colour to premultiplied,
// (r a, g a, b a, a).
Rgba premultiply(Rgba straight);

// Task 17.1 (§17.4.3): back again, (r / a, g / a, b / a, a). Where a is 0 there is nothing to
// divide by: the pixel is returned unchanged (as OpenImageIO's unpremult does), never NaN.
// Divide by a itself: 1 / a is infinite for every float a below 2^-128.
Rgba unpremultiply(Rgba premultiplied);

// ---------------------------------------------------------------- 17.2 coverage

// Task 17.2 (§17.4.1): the fraction of pixel (x, y) inside the region, from n x n subsamples,
// the centres (x + (i + 1/2) / n, y + (j + 1/2) / n) of an n x n grid of equal squares,
// i, j = 0 .. n - 1: the number inside over n^2. Exactly 0 when none is inside and exactly 1
// when all are. n >= 1.
float coverage(const Region& inside, int x, int y, int n);

// Task 17.2 (§17.4.1): a width x height layer, premultiplied: the region in `colour` (linear,
// straight) seen through a filter of `opacity` (the fraction of the light behind it that it
// stops). Two reasons for a pixel not to hide what is behind it: the shape leaves part of the
// pixel uncovered, and the filter lets some light through. Alpha = coverage x opacity.
cg::Image paintLayer(const Region& inside, glm::vec3 colour, float opacity, int width, int height,
                     int n);

// ---------------------------------------------------------------- 17.3 over

// Task 17.3 (§17.4.2-17.4.3): a over b, both premultiplied: a, plus b seen through what a
// leaves uncovered, a + (1 - a.alpha) b, every channel alike (alpha too). An opaque a
// (alpha 1) gives a exactly; a pixel of a that covers nothing, (0, 0, 0, 0), gives b exactly.
Rgba over(Rgba a, Rgba b);

// Given: a over b at every pixel of two premultiplied layers of one size.
inline cg::Image overImages(const cg::Image& a, const cg::Image& b) {
    return combinePixels(a, b, [](Rgba p, Rgba q) { return over(p, q); });
}

// ---------------------------------------------------------------- 17.4 Porter-Duff

// Porter and Duff's operators on premultiplied pixels a and b ("Compositing Digital Images",
// SIGGRAPH 1984). Each is a Fa + b Fb, every channel alike (alpha too), with the factors
//
//   op     Fa            Fb            what is left of the pixel
//   Over   1             1 - a.alpha   a, and b where a leaves the pixel uncovered
//   In     b.alpha       0             the part of a that lies inside b
//   Out    1 - b.alpha   0             the part of a outside b
//   Atop   b.alpha       1 - a.alpha   a in b, over b: b's outline, a painted on it
//   Xor    1 - b.alpha   1 - a.alpha   a outside b and b outside a
//   Plus   1             1             both lights added, alpha a.alpha + b.alpha at most 1
//
// (Plus clamps alpha, a fraction of the pixel, to 1, and never the colour, which is light.)
enum class Op { Over, In, Out, Atop, Xor, Plus };

// Task 17.4 (§17.4.4): a op b.
Rgba composite(Op op, Rgba a, Rgba b);

// Given: a op b at every pixel of two premultiplied layers of one size.
inline cg::Image compositeImages(Op op, const cg::Image& a, const cg::Image& b) {
    return combinePixels(a, b, [op](Rgba p, Rgba q) { return composite(op, p, q); });
}

// ---------------------------------------------------------------- 17.5 linear light

// Task 17.5 (§17.4.5): a over b for two images stored as a PNG stores them (sRGB-encoded colour,
// not premultiplied, linear alpha), composited in linear light: decode the colour
// (cg::decodeSrgb), premultiply, over, unpremultiply, encode (cg::encodeSrgb). The result is
// stored the same way.
cg::Image overInLinearLight(const cg::Image& aEncoded, const cg::Image& bEncoded);

// Task 17.5 (§17.4.5): the shortcut many programs take, to see what it costs: the same steps
// on the encoded values as they are, without decoding or encoding.
cg::Image overOnEncodedValues(const cg::Image& aEncoded, const cg::Image& bEncoded);

// ---------------------------------------------------------------- 17.6 MIP pyramid

// Task 17.6 (§17.6): the next level of a MIP pyramid, through a box filter. The level is
// max(1, w / 2) x max(1, h / 2) pixels (integer division); each of its pixels covers a
// rectangle of `level` (w / w' by h / h' pixels of it) and is the mean of what lies there, each
// pixel of `level` weighted by the area of it inside the rectangle. For an even size that is
// the mean of a 2 x 2 block; an odd size takes in a third row or column, in part. So every level
// keeps the mean of the one above. Premultiplied RGBA: every channel alike.
cg::Image downsample(const cg::Image& level);

// Task 17.6 (§17.6): the pyramid: base, downsample(base), downsample of that, ..., down to and
// including the 1 x 1 level (a 1 x 1 base is a pyramid of one level).
std::vector<cg::Image> mipPyramid(const cg::Image& base);

} // namespace comp
