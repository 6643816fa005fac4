// Lab 38's scene reader (given). See scene.h for the format.
#include "scene.h"

#include <cg/error.h>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace gpu {

FixedPoint toFixedPoint(double x, double y) {
    return {std::llround(x * double(kSubpixelOne)), std::llround(y * double(kSubpixelOne))};
}

Scene parseScene(const std::string& text, const std::string& name) {
    Scene scene;
    std::istringstream in(text);
    int lineNumber = 0;
    bool sized = false;
    for (std::string line; std::getline(in, line);) {
        ++lineNumber;
        const std::vector<std::string> w = cg::lineWords(line);
        if (w.empty()) continue;
        const std::string& key = w[0];
        auto expect = [&](size_t count, const std::string& form) {
            if (w.size() != count + 1)
                throw cg::InputError(name, lineNumber,
                                     "expected " + form + ", found " +
                                         std::to_string(w.size() - 1) + " number" +
                                         (w.size() == 2 ? "" : "s"));
        };
        auto num = [&](size_t i, const std::string& what) {
            return cg::finiteNumber(w[i], name, lineNumber, "", what);
        };
        if (key == "size") {
            if (sized) throw cg::InputError(name, lineNumber, "a second 'size' line");
            expect(2, "'size width height'");
            const double width = num(1, "width"), height = num(2, "height");
            for (double v : {width, height})
                if (v != std::floor(v) || v < 1 || v > kMaxScreen)
                    throw cg::InputError(name, lineNumber,
                                         "the screen's width and height must be whole numbers "
                                         "from 1 to " +
                                             std::to_string(kMaxScreen));
            scene.width = int(width), scene.height = int(height);
            sized = true;
        } else if (key == "triangle") {
            if (!sized) throw cg::InputError(name, lineNumber, "'triangle' before 'size'");
            expect(10, "'triangle x0 y0 x1 y1 x2 y2 depth r g b' (10 numbers)");
            ScreenTriangle t;
            for (size_t k = 0; k < 3; ++k) {
                const double x = num(1 + 2 * k, "corner x"), y = num(2 + 2 * k, "corner y");
                if (std::abs(x) > kMaxCoordinate || std::abs(y) > kMaxCoordinate)
                    throw cg::InputError(name, lineNumber,
                                         "a corner lies more than 1e5 pixels from the screen's "
                                         "origin");
                t.v[k] = toFixedPoint(x, y);
            }
            t.depth = float(num(7, "depth"));
            t.albedo = {float(num(8, "albedo r")), float(num(9, "albedo g")),
                        float(num(10, "albedo b"))};
            for (int c = 0; c < 3; ++c)
                if (t.albedo[c] < 0 || t.albedo[c] > 1)
                    throw cg::InputError(name, lineNumber, "an albedo outside [0, 1]");
            scene.triangles.push_back(t);
        } else if (key == "light") {
            expect(6, "'light x y height r g b' (6 numbers)");
            Light l{{float(num(1, "light x")), float(num(2, "light y")), float(num(3, "height"))},
                    {float(num(4, "intensity r")), float(num(5, "intensity g")),
                     float(num(6, "intensity b"))}};
            if (!(l.position.z > 0))
                throw cg::InputError(name, lineNumber, "a light's height must be above 0");
            if (l.intensity.r < 0 || l.intensity.g < 0 || l.intensity.b < 0)
                throw cg::InputError(name, lineNumber, "a light's intensity is negative");
            scene.lights.push_back(l);
        } else {
            throw cg::InputError(name, lineNumber,
                                 "unknown item '" + key + "' (size, triangle or light)");
        }
    }
    if (!sized) throw cg::InputError(name + ": no 'size width height' line");
    return scene;
}

Scene loadScene(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw cg::InputError(path + ": cannot open the scene file");
    std::ostringstream text;
    text << in.rdbuf();
    return parseScene(text.str(), std::filesystem::path(path).filename().string());
}

} // namespace gpu
