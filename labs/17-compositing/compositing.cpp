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
    CG_TODO("Task 17.1: (r a, g a, b a, a)");
}

// Task 17.1 (§17.4.3): divide the colour by the alpha, unless the alpha is 0.
Rgba unpremultiply(Rgba premultiplied) {
    CG_TODO("Task 17.1: (r / a, g / a, b / a, a), the pixel as it is where a = 0");
}

// Task 17.2 (§17.4.1): count the subsamples inside; divide once, at the end, so that a pixel
// covered by every subsample is exactly 1 (adding 1/n^2 n^2 times is not 1 for most n).
float coverage(const Region& inside, int x, int y, int n) {
    CG_TODO("Task 17.2: the fraction of n x n subsamples inside the region");
}

// Task 17.2 (§17.4.1): alpha = coverage x opacity at every pixel; the colour premultiplied.
cg::Image paintLayer(const Region& inside, glm::vec3 colour, float opacity, int width, int height,
                     int n) {
    CG_TODO("Task 17.2: a premultiplied layer of the region in colour, through opacity");
}

// Task 17.3 (§17.4.2-17.4.3): premultiplied, so the same formula for colour and alpha.
Rgba over(Rgba a, Rgba b) {
    CG_TODO("Task 17.3: a + (1 - a.alpha) b");
}

// Task 17.4 (§17.4.4): the two factors of the table in compositing.h, then a Fa + b Fb.
Rgba composite(Op op, Rgba a, Rgba b) {
    CG_TODO("Task 17.4: a Fa + b Fb for each operator");
}

// Task 17.5 (§17.4.5): cg::decodeSrgb and cg::encodeSrgb convert the colour of a whole image
// and leave its alpha alone; combinePixels does the rest, pixel by pixel.
cg::Image overInLinearLight(const cg::Image& aEncoded, const cg::Image& bEncoded) {
    CG_TODO("Task 17.5: decode, premultiply, over, unpremultiply, encode");
}

cg::Image overOnEncodedValues(const cg::Image& aEncoded, const cg::Image& bEncoded) {
    CG_TODO("Task 17.5: premultiply, over, unpremultiply, on the encoded values");
}

// Task 17.6 (§17.6): one axis at a time is enough (the box is separable). Along an axis of n
// pixels going to m, pixel i covers [i n / m, (i + 1) n / m); a source pixel j counts with
// the length of [j, j + 1) inside that interval, over n / m. For n = 2m that is 1/2 and 1/2;
// for n = 2m + 1, three pixels, 2i, 2i + 1 and 2i + 2. Which weights? (They sum to 1.)
cg::Image downsample(const cg::Image& level) {
    CG_TODO("Task 17.6: the next MIP level, area-weighted box filter");
}

// Task 17.6 (§17.6): until a level is 1 x 1.
std::vector<cg::Image> mipPyramid(const cg::Image& base) {
    CG_TODO("Task 17.6: base, then each level from the one before, to 1 x 1");
}

} // namespace comp
