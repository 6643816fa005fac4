// Internal to cg: what canvas and plot share of Cairo: linear colour in, a linear image out.
#pragma once
#include "cg/image.h"
#include <cairo.h>
#include <glm/vec3.hpp>

namespace cg::detail {

// Cairo wants display-encoded colour; the kit speaks linear RGB (the sRGB curve is OIIO's,
// as saveImage's).
void setSourceLinear(cairo_t* cr, glm::vec3 linear);

// Flushes the surface, checks the context that drew on it, and decodes its sRGB bytes.
Image imageFromCairoRgb24(cairo_surface_t* surface, cairo_t* cr);

} // namespace cg::detail
