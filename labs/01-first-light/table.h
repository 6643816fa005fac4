// Lab 01-first-light (given): the scene of §1.3, the lamp over the table, and its two pictures:
// the physical one, through your irradiance and radiance, and the "conventional" one, through
// your attenuation; the lamp's spectrum; the display's 8-bit codes.
#pragma once
#include "cg/camera.h"
#include "cg/image.h"
#include "cg/spectrum.h"
#include "first_light.h"

namespace light {

struct TableScene {
    double lampPowerW = 100;   // W, radiant, into the whole sphere
    double lampHeightM = 1.0;  // m above the table
    double albedo = 0.5;       // the grey table's Lambertian reflectance
    double tableHalfSizeM = 4; // m: the table is [-4, 4] x [-4, 4] in x and z, at y = 0
    Attenuation attenuation;   // the conventional picture's falloff

    glm::dvec3 lampM() const { return {0.0, lampHeightM, 0.0}; }
    // The camera, 2 m from the point under the lamp, looking down at it at about 37 degrees.
    cg::Camera camera() const;
};

// The display's white: the radiance, W/(m^2 sr), of a perfect white table straight under the
// lamp, Φ / (4π h^2) / π. The physical picture shows radiance / white (1 is white, 0 black).
double whiteRadiance(const TableScene& scene);

// The physical picture: each pixel the table's radiance there (Tasks 01.1, 01.2) over the
// white; black off the table. Linear values; cg::saveImage encodes them as sRGB.
cg::Image renderPhysical(const TableScene& scene, int width, int height);
// The conventional picture: each pixel conventionalShade (Task 01.4), scaled so that the point
// under the lamp has the same value as in the physical picture.
cg::Image renderConventional(const TableScene& scene, int width, int height);

// The lamp's spectrum, W/nm on 360-830 nm at 1 nm: CIE illuminant A's shape (an incandescent
// filament at 2848 K) scaled so that its integral (cg::integrate) is `powerW`.
cg::Spectrum lampSpectrum(double powerW);

// A stated camera for the photon count of §1.5.1: a 2 mm aperture (a phone's lens at f/2 with
// a 4 mm focal length) and a 2 µm pixel, which covers (2 µm / 4 mm)^2 sr.
constexpr double kApertureM2 = 3.141592653589793e-6; // π (1 mm)^2, m^2
constexpr double kPixelSr = 2.5e-7;                  // (2e-6 m / 4e-3 m)^2, sr

// 8-bit codes of display values in [0, 1] (clamped): stored linearly, round(255 v), or
// sRGB-encoded as a PNG stores them (cg::encodeSrgb, then round(255 v)).
int linearCode8(double value);
int srgbCode8(double value);
// The value each code stands for: code / 255, and sRGB-decoded (cg::decodeSrgb).
double linearDecode8(int code);
double srgbDecode8(int code);

} // namespace light
