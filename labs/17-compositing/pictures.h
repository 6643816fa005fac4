// Lab 17-compositing: the pictures, made through your functions (given: read it, don't edit it).
// The driver writes them and the Images tests compare them with the references, so both make
// exactly these. Each is an opaque RGB image, linear (saved as sRGB PNG), small on purpose.
#pragma once
#include "compositing.h"
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace comp {

constexpr int kSubsamples = 4; // per axis: 16 coverage samples per pixel in every layer

// An opaque grey checkerboard of squares of `square` pixels (premultiplied RGBA, alpha 1): the
// usual backdrop, showing where a layer lets the light behind it through.
cg::Image checkerboard(int width, int height, int square = 8);

// A premultiplied layer as a picture: over the checkerboard (your over), as RGB.
cg::Image onCheckerboard(const cg::Image& layer);

// operators.png: a op b for the six operators of Task 17.4, in the order over, in, out (top
// row), atop, xor, plus (bottom row); a is a disc, b a square, each shown over the checkerboard.
struct OperatorScene {
    int size = 96;              // each panel's side, pixels
    glm::dvec2 centreA{38, 38}; // the disc a
    double radiusA = 27;
    glm::dvec2 minB{36, 36}, maxB{83, 83};  // the square b
    glm::vec3 colourA{0.90f, 0.30f, 0.03f}; // linear, straight
    glm::vec3 colourB{0.03f, 0.20f, 0.75f};
    float opacityA = 1.0f, opacityB = 1.0f;
};
cg::Image operatorsPicture(const OperatorScene& scene = {});

// layers.png: a stack of layers over a gradient, each composited by your over: shapes whose
// edges cover their pixels in part (Task 17.2) and filters that let light through.
cg::Image stackPicture();

// seam.png: coverage is not transparency (§17.4.1). Left: a disc cut in two halves painted as two
// layers, composited one over the other; where the cut crosses a pixel each half covers part
// of it, over takes the two parts as independent, and the white behind shows along the cut.
// Right: the same disc as one layer: no seam.
cg::Image seamPicture();

// linear_vs_encoded.png: the same four composites by overInLinearLight (top row) and by
// overOnEncodedValues (bottom row): a red disc on green, thin white rings on black, white whose
// alpha ramps from 0 to 1 over black, a half-opaque blue filter on yellow.
cg::Image linearVsEncodedPicture();

// The picture the MIP pyramid is made of (premultiplied RGBA, width x height, any size): a disc
// of fine rings, finer towards the rim, transparent around it. Made directly, without your code.
cg::Image mipBase(int width, int height);

// mip.png: mipPyramid(mipBase(width, height)), every level enlarged (each of its pixels a block)
// to the base's size and shown over the checkerboard, base on the left.
cg::Image mipPicture(int width = 97, int height = 61);

} // namespace comp
