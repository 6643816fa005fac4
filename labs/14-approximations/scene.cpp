// Lab 14-approximations: the given scene, its pictures and the study (scene.h says what each
// does). Nothing here answers a task: the pictures call your functions.
#include "scene.h"
#include "cg/error.h"
#include "cg/plot.h"
#include "cg/progress.h"
#include "cg/timing.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <glm/geometric.hpp>
#include <sstream>

namespace fs = std::filesystem;

namespace approx {

namespace {

const double kPi = 3.14159265358979323846;

// Reads the numbers of one line, after its kind, through cg::finiteNumber.
struct LineReader {
    const std::vector<std::string>& w;
    const std::string& name;
    int line;
    std::size_t next = 1;
    double number(const std::string& unit, const std::string& what) {
        return cg::finiteNumber(w[next++], name, line, unit, what);
    }
    glm::dvec3 triple(const std::string& unit, const std::string& what) {
        glm::dvec3 v;
        for (int k = 0; k < 3; ++k)
            v[k] = number(unit, what);
        return v;
    }
    [[noreturn]] void fail(const std::string& why) const { throw cg::InputError(name, line, why); }
    glm::dvec3 power(const std::string& unit, const std::string& what) {
        const glm::dvec3 p = triple(unit, what);
        if (p.x < 0 || p.y < 0 || p.z < 0) fail(what + " must not be negative");
        return p;
    }
    glm::dvec3 direction(const std::string& what) {
        const glm::dvec3 d = triple("", what);
        const double length = glm::length(d);
        if (!(length > 0) || !std::isfinite(length)) fail(what + " must not be (0, 0, 0)");
        return d / length;
    }
};

} // namespace

std::vector<PointLight> parseLights(const std::string& text, const std::string& name) {
    std::vector<PointLight> lights;
    std::istringstream in(text);
    int line = 0;
    for (std::string s; std::getline(in, s);) {
        ++line;
        const std::vector<std::string> w = cg::lineWords(s);
        if (w.empty()) continue;
        const std::string& kind = w[0];
        const std::size_t want = kind == "omni"          ? 6
                                 : kind == "spot"        ? 10
                                 : kind == "directional" ? 6
                                                         : 0;
        if (want == 0)
            throw cg::InputError(name, line,
                                 "unknown light '" + kind + "' (omni, spot or directional)");
        if (w.size() - 1 != want)
            throw cg::InputError(name, line,
                                 kind + " takes " + std::to_string(want) + " numbers, found " +
                                     std::to_string(w.size() - 1));
        if (int(lights.size()) == kMaxLights)
            throw cg::InputError(name, line, "more than " + std::to_string(kMaxLights) + " lights");
        LineReader r{w, name, line};
        PointLight light;
        if (kind == "directional") {
            light.position = glm::dvec4(r.direction("direction DX DY DZ"), 0.0);
            light.power = r.power("W/m^2", "irradiance R G B");
        } else {
            light.position = glm::dvec4(r.triple("m", "position X Y Z"), 1.0);
            if (kind == "spot") {
                light.axis = r.direction("axis AX AY AZ");
                const double degrees = r.number("degrees", "half-angle");
                if (!(degrees > 0 && degrees <= 180))
                    r.fail("the half-angle must be in (0, 180] degrees");
                light.halfAngleDegrees = degrees;
            }
            light.power = r.power("W", "power R G B");
        }
        lights.push_back(light);
    }
    if (lights.empty())
        throw cg::InputError(name + ": no lights (omni, spot or directional lines)");
    return lights;
}

std::vector<PointLight> readLightsFile(const std::string& path) {
    std::error_code ec;
    if (fs::is_directory(path, ec)) throw cg::InputError(path + ": is a folder, not a lights file");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw cg::InputError(path + ": cannot open the lights file");
    std::ostringstream all;
    all << in.rdbuf();
    return parseLights(all.str(), path);
}

LightKind kindOf(const PointLight& light) {
    if (light.position.w == 0) return LightKind::Directional;
    return light.halfAngleDegrees < 180 ? LightKind::Spot : LightKind::Omni;
}

const char* kindName(LightKind kind) {
    switch (kind) {
    case LightKind::Omni:
        return "omni";
    case LightKind::Spot:
        return "spot";
    case LightKind::Directional:
        return "directional";
    }
    return "?";
}

Scene lightScene(double smoothness) {
    Scene s;
    // The floor, two triangles facing +y.
    s.mesh.positions = {{-4, 0, -4}, {4, 0, -4}, {4, 0, 4}, {-4, 0, 4}};
    s.mesh.triangles = {{0, 2, 1}, {0, 3, 2}};
    s.floorTriangles = 2;
    // The sphere: 64 slices around y, 32 stacks from pole to pole.
    const int slices = 64, stacks = 32, first = 4;
    for (int j = 0; j <= stacks; ++j) {
        const double theta = kPi * j / stacks; // from the top pole
        for (int i = 0; i < slices; ++i) {
            const double phi = 2 * kPi * i / slices;
            s.mesh.positions.push_back(
                s.sphereCentre + s.sphereRadius * glm::dvec3(std::sin(theta) * std::cos(phi),
                                                             std::cos(theta),
                                                             std::sin(theta) * std::sin(phi)));
        }
    }
    auto at = [&](int i, int j) { return first + j * slices + (i % slices); };
    for (int j = 0; j < stacks; ++j)
        for (int i = 0; i < slices; ++i) {
            // Counter-clockwise seen from outside.
            if (j > 0) s.mesh.triangles.push_back({at(i, j), at(i + 1, j), at(i, j + 1)});
            if (j + 1 < stacks)
                s.mesh.triangles.push_back({at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)});
        }
    s.floor.lambertian = Colour(0.45);
    s.floor.glossy = Colour(0.04);
    s.floor.smoothness = 8;
    s.sphere.lambertian = Colour(0.55, 0.22, 0.12);
    s.sphere.glossy = Colour(0.35);
    s.sphere.smoothness = smoothness;
    s.camera.position = {0.0, 2.6, 6.5};
    s.camera.target = {0.0, 0.8, 0.0};
    s.camera.verticalFovDegrees = 40;
    s.camera.zNear = 0.1;
    s.camera.zFar = 50;
    return s;
}

SceneView viewScene(const Scene& scene, int width, int height) {
    return {width, height, cg::meshHits(scene.mesh, scene.camera, width, height)};
}

namespace {

// The radiance of every pixel in double, row by row; 0 where the ray misses.
std::vector<Colour> radiance(const Scene& scene, const SceneView& view,
                             const std::vector<PointLight>& lights, bool quiet = true) {
    std::vector<Colour> L(view.hits.size(), Colour(0.0));
    cg::Progress progress("shading", long(view.hits.size()), quiet);
    for (std::size_t k = 0; k < view.hits.size(); ++k) {
        if (view.width > 0 && k % std::size_t(view.width) == 0 && k > 0)
            progress.advance(view.width);
        const cg::MeshHit& hit = view.hits[k];
        if (hit.triangle < 0) continue;
        const glm::dvec3 X = hit.origin + hit.t * hit.direction;
        const bool onFloor = hit.triangle < scene.floorTriangles;
        const glm::dvec3 n = onFloor ? glm::dvec3(0, 1, 0) : glm::normalize(X - scene.sphereCentre);
        L[k] = shade(onFloor ? scene.floor : scene.sphere, lights, X, n, -hit.direction);
    }
    return L;
}

} // namespace

cg::Image renderLights(const Scene& scene, const SceneView& view,
                       const std::vector<PointLight>& lights, double exposure, bool quiet) {
    const std::vector<Colour> L = radiance(scene, view, lights, quiet);
    cg::Image image(view.width, view.height);
    for (int y = 0; y < view.height; ++y)
        for (int x = 0; x < view.width; ++x)
            image.setRgb(x, y, glm::vec3(exposure * L[std::size_t(y) * view.width + x]));
    return image;
}

cg::Image bandingPicture(int width, int height) {
    cg::Image image(width, height);
    const int band = height / 3;
    for (int x = 0; x < width; ++x) {
        const float v = (float(x) + 0.5f) / float(width) / 32; // 0 ... 1/32
        const float stored[3] = {decodeUnorm8(encodeUnorm8(v)), decodeHalf(encodeHalf(v)), v};
        for (int y = 0; y < height; ++y) {
            const int row = std::min(y / band, 2);
            const bool divider = y % band == band - 1 && row < 2;
            image.setRgb(x, y, glm::vec3(divider ? 0.0f : 32 * stored[row]));
        }
    }
    return image;
}

// ---------------------------------------------------------------- the study

namespace {

struct Format {
    const char* name;
    int bytes; // per value
    float (*roundTrip)(float);
};
float throughUnorm8(float v) {
    return decodeUnorm8(encodeUnorm8(v));
}
float throughHalf(float v) {
    return decodeHalf(encodeHalf(v));
}
float throughFloat(float v) {
    return v;
}
const Format kFormats[] = {
    {"8-bit unorm", 1, throughUnorm8}, {"half", 2, throughHalf}, {"float", 4, throughFloat}};

// The mean over the values that are not 0 of min(1, |stored - exact| / exact): 1 for a value
// lost to clipping, underflow or overflow.
double meanRelativeError(const std::vector<double>& exact, const Format& f) {
    double sum = 0;
    std::size_t count = 0;
    for (double r : exact) {
        if (!(r > 0)) continue;
        const double q = f.roundTrip(float(r));
        const double e = std::fabs(q - r) / r;
        sum += std::isfinite(e) ? std::min(1.0, e) : 1.0;
        ++count;
    }
    return count ? sum / double(count) : 0;
}

} // namespace

void runStudy(const Scene& scene, const std::vector<PointLight>& lights, int width, int height,
              const std::string& outDir, bool quiet) {
    const fs::path out(outDir);
    const SceneView view = viewScene(scene, width, height);
    const std::vector<Colour> L = radiance(scene, view, lights);
    std::vector<double> values;
    for (const Colour& c : L)
        for (int k = 0; k < 3; ++k)
            values.push_back(c[k]);
    double brightest = 0;
    for (double v : values)
        brightest = std::max(brightest, v);

    cg::CsvTable csv(
        {"format", "bytes_per_value", "exposure", "mean_relative_error", "ns_per_value"});
    std::vector<double> exposures;
    for (int k = -24; k <= 24; k += 2)
        exposures.push_back(std::ldexp(1.0, k));
    // Encoding and decoding time, at exposure 1: the median of 7 runs over every value.
    std::vector<float> floats(values.begin(), values.end());
    double ns[3];
    for (int f = 0; f < 3; ++f) {
        volatile float sink = 0;
        const double seconds = cg::medianSeconds(7, [&] {
            float sum = 0;
            for (float v : floats)
                sum += kFormats[f].roundTrip(v);
            sink = sink + sum;
        });
        ns[f] = seconds / double(floats.size()) * 1e9;
    }
    cg::LogLogPlot plot("A stored HDR picture: error against exposure, by buffer format",
                        "exposure (the picture's radiance times this)",
                        "mean relative error (1: the value is lost)");
    cg::LogLogPlot memory("Error against memory, by exposure", "bytes per value",
                          "mean relative error (1: the value is lost)");
    cg::LogLogPlot time("Time against error at exposure 1",
                        "nanoseconds per value (encode + decode, "
                        "median of 7 runs)",
                        "mean relative error");
    std::vector<std::vector<double>> errors(3);
    if (!quiet)
        std::printf("\nbrightest value %.3g W/(m^2 sr); %zu values\n%12s %12s %12s %12s\n",
                    brightest, values.size(), "exposure", "8-bit", "half", "float");
    for (double e : exposures) {
        std::vector<double> scaled(values);
        for (double& v : scaled)
            v *= e;
        double row[3];
        for (int f = 0; f < 3; ++f) {
            row[f] = meanRelativeError(scaled, kFormats[f]);
            errors[std::size_t(f)].push_back(row[f]);
            csv.addRow({kFormats[f].name, std::to_string(kFormats[f].bytes),
                        cg::CsvTable::number(e), cg::CsvTable::number(row[f]),
                        cg::CsvTable::number(ns[f])});
        }
        if (!quiet) std::printf("%12.3g %12.3g %12.3g %12.3g\n", e, row[0], row[1], row[2]);
    }
    for (int f = 0; f < 3; ++f) {
        plot.add(kFormats[f].name, exposures, errors[std::size_t(f)]);
        time.add(kFormats[f].name, {ns[f]}, {meanRelativeError(values, kFormats[f])});
    }
    for (int k : {-12, 0, 16}) {
        std::vector<double> x, y;
        for (int f = 0; f < 3; ++f) {
            std::vector<double> scaled(values);
            for (double& v : scaled)
                v *= std::ldexp(1.0, k);
            x.push_back(kFormats[f].bytes);
            y.push_back(meanRelativeError(scaled, kFormats[f]));
        }
        memory.add("exposure 2^" + std::to_string(k), x, y);
    }
    plot.setLegendCorner(cg::Corner::BottomLeft);
    memory.setLegendCorner(cg::Corner::BottomLeft);
    time.setLegendCorner(cg::Corner::TopRight);
    csv.save((out / "study.csv").string());
    plot.savePng((out / "study.png").string(), 800, 560);
    memory.savePng((out / "study_memory.png").string(), 800, 560);
    time.savePng((out / "study_time.png").string(), 800, 560);
    if (!quiet) {
        std::printf("at exposure 1: mean relative error 8-bit %.3g, half %.3g, float %.3g; "
                    "%.3g, %.3g, %.3g ns per value\n",
                    errors[0][12], errors[1][12], errors[2][12], ns[0], ns[1], ns[2]);
        std::printf("a 1920 x 1080 RGB buffer: %.1f MB in 8-bit, %.1f MB in half, %.1f MB in "
                    "float\n",
                    1920 * 1080 * 3 * 1e-6, 1920 * 1080 * 3 * 2e-6, 1920 * 1080 * 3 * 4e-6);
    }
    std::printf("wrote %s\nwrote %s\nwrote %s\nwrote %s\n", (out / "study.csv").c_str(),
                (out / "study.png").c_str(), (out / "study_memory.png").c_str(),
                (out / "study_time.png").c_str());
}

} // namespace approx
