// Lab 28-color (given): the reflectance file reader (spectrum_file.h).
#include "spectrum_file.h"
#include "cg/error.h"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

namespace color {

namespace {

constexpr std::size_t kMaxSamples = 100000; // 0.01 nm over the visible range is 47 000

bool readNumber(const std::string& word, double& value, std::string& why) {
    why = cg::numberProblem(word, value);
    return why.empty();
}

std::string show(double v) {
    std::ostringstream s;
    s << v;
    return s.str();
}

} // namespace

cg::Spectrum parseReflectance(const std::string& text, const std::string& name) {
    std::istringstream in(text);
    std::vector<double> nms, values;
    int lineNumber = 0, firstLine = 0;
    for (std::string line; std::getline(in, line);) {
        ++lineNumber;
        std::istringstream words(line.substr(0, line.find('#')));
        std::vector<std::string> w;
        for (std::string s; words >> s;)
            w.push_back(s);
        if (w.empty()) continue;
        if (w.size() != 2)
            throw cg::InputError(name, lineNumber,
                                 "expected two numbers (nm, reflectance), found " +
                                     std::to_string(w.size()) + " word" +
                                     (w.size() == 1 ? "" : "s"));
        double nm, value;
        std::string why;
        if (!readNumber(w[0], nm, why) || !readNumber(w[1], value, why))
            throw cg::InputError(name, lineNumber,
                                 "expected two numbers (nm, reflectance): " + why);
        if (!(nm > 0)) throw cg::InputError(name, lineNumber, "a wavelength must be > 0 nm");
        if (value < 0 || value > 1)
            throw cg::InputError(name, lineNumber,
                                 "reflectance " + show(value) +
                                     " is outside [0, 1]: a surface cannot reflect less than "
                                     "nothing, or more light than it receives");
        if (!nms.empty() && !(nm > nms.back()))
            throw cg::InputError(name, lineNumber,
                                 "wavelengths out of order: " + show(nm) + " nm after " +
                                     show(nms.back()) + " nm (they must increase)");
        if (nms.size() >= 2) {
            const double step = nms[1] - nms[0];
            if (std::fabs((nm - nms.back()) - step) > 1e-6 * step)
                throw cg::InputError(name, lineNumber,
                                     "wavelengths not evenly spaced: " + show(nm - nms.back()) +
                                         " nm after steps of " + show(step) + " nm");
        }
        if (nms.size() == kMaxSamples)
            throw cg::InputError(name, lineNumber,
                                 "more than " + std::to_string(kMaxSamples) + " samples");
        if (nms.empty()) firstLine = lineNumber;
        nms.push_back(nm);
        values.push_back(value);
    }
    if (nms.size() < 2)
        throw cg::InputError(name, nms.empty() ? lineNumber : firstLine,
                             "a spectrum needs at least two samples, found " +
                                 std::to_string(nms.size()));
    const double step = nms[1] - nms[0];
    cg::WavelengthGrid grid{nms[0], step, nms.size()};
    return cg::Spectrum(grid, std::move(values));
}

cg::Spectrum readReflectanceFile(const std::string& path) {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec))
        throw cg::InputError(path + ": is a folder, not a spectrum file");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw cg::InputError(path + ": cannot open the spectrum file");
    std::ostringstream all;
    all << in.rdbuf();
    return parseReflectance(all.str(), path);
}

} // namespace color
