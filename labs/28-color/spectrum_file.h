// Lab 28-color (given): reflectance spectra from text files. One sample a line, "nm value": the
// wavelength in nm and the reflectance there, in [0, 1]; '#' starts a comment. The wavelengths
// must increase in even steps (cg::Spectrum lives on an even grid), at least two of them.
#pragma once
#include "cg/spectrum.h"
#include <string>

namespace color {

// Throws cg::InputError naming the file and line: a line that is not two numbers, a wavelength
// out of order or off the even step, a reflectance below 0 or above 1, fewer than two samples.
cg::Spectrum parseReflectance(const std::string& text, const std::string& name);
cg::Spectrum readReflectanceFile(const std::string& path);

} // namespace color
