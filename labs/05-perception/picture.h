// Lab 05-perception: the given pictures and ramps built from your functions (given code: read
// it, don't edit it).
#pragma once
#include "cg/image.h"
#include "perception.h"
#include <vector>

namespace perception {

// ramps.png: `steps` bands of grey across, twice: the top half even in luminance, the bottom
// half even in L* (Task 05.2), each band's grey its luminance over the white's.
cg::Image rampsPicture(int width, int height, int steps, double whiteCdM2);

// How a frame buffer's codes become light.
//   Linear: code k of n = 2^bits - 1 gives the white's luminance times k / n;
//   Srgb:   code k gives the white's luminance times sRGB's decoding of k / n (cg::decodeSrgb).
enum class Encoding { Linear, Srgb };
const char* encodingName(Encoding e);
// The luminances in cd/m^2 of every code of a ramp from black to white at that bit depth
// (1 to 16 bits), in code order: the finest ramp a frame buffer can show.
std::vector<double> quantizedRamp(int bits, Encoding encoding, double whiteCdM2);

} // namespace perception
