// Lab 24-implicits (given): the field file's reader and the scene's field.
#include "scene.h"
#include "cg/error.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <glm/geometric.hpp>
#include <map>
#include <sstream>

namespace implicits {

double sphereField(Vec3 p, Vec3 centre, double radius) {
    return glm::distance(p, centre) - radius;
}

double torusField(Vec3 p, Vec3 centre, double major, double minor) {
    const Vec3 q = p - centre;
    return std::hypot(std::hypot(q.x, q.y) - major, q.z) - minor;
}

double ellipsoidField(Vec3 p, Vec3 centre, Vec3 axes) {
    const double smallest = std::min({axes.x, axes.y, axes.z});
    return (glm::length((p - centre) / axes) - 1) * smallest;
}

double Scene::operator()(Vec3 p) const {
    bool any = false;
    double f = 0;
    auto join = [&](double g) {
        f = any ? smoothUnion(f, g, smooth) : g;
        any = true;
    };
    if (!blobs.empty()) join(blobbyField(blobs, threshold, p));
    for (const Primitive& s : primitives)
        switch (s.kind) {
        case Primitive::Kind::Sphere:
            join(sphereField(p, s.centre, s.size.x));
            break;
        case Primitive::Kind::Torus:
            join(torusField(p, s.centre, s.size.x, s.size.y));
            break;
        case Primitive::Kind::Ellipsoid:
            join(ellipsoidField(p, s.centre, s.size));
            break;
        }
    return f;
}

double Scene::lipschitz() const {
    double blob = 0;
    for (const Blob& b : blobs)
        blob += std::fabs(b.weight) * kFalloffSlope / b.radius;
    return primitives.empty() ? blob : std::max(blob, 1.0);
}

Grid3 Scene::grid(int cells) const {
    const Vec3 size = hi - lo;
    const double spacing = std::max({size.x, size.y, size.z}) / cells;
    auto count = [&](double side) { return std::max(1, int(std::ceil(side / spacing - 1e-9))); };
    const Scene& self = *this;
    return sampleGrid([&](Vec3 p) { return self(p); }, lo, spacing, count(size.x), count(size.y),
                      count(size.z));
}

namespace {

// One number of a line, finite.
double number(const std::string& word, const std::string& file, int line) {
    return cg::finiteNumber(word, file, line);
}

} // namespace

Scene parseScene(const std::string& text, const std::string& file) {
    // How many numbers each keyword takes.
    const std::map<std::string, std::size_t> arity = {
        {"bounds", 6}, {"threshold", 1}, {"blob", 5},   {"sphere", 4},
        {"torus", 5},  {"ellipsoid", 6}, {"smooth", 1},
    };
    Scene scene;
    bool bounds = false, threshold = false, smooth = false;
    std::istringstream in(text);
    std::string raw;
    int line = 0;
    while (std::getline(in, raw)) {
        ++line;
        if (const auto hash = raw.find('#'); hash != std::string::npos) raw.erase(hash);
        std::istringstream words(raw);
        std::string key, w;
        if (!(words >> key)) continue;
        const auto it = arity.find(key);
        if (it == arity.end())
            throw cg::InputError(
                file, line,
                "unknown shape '" + key +
                    "' (bounds, threshold, blob, sphere, torus, ellipsoid, smooth)");
        std::vector<double> v;
        while (words >> w)
            v.push_back(number(w, file, line));
        if (v.size() != it->second)
            throw cg::InputError(file, line,
                                 key + " takes " + std::to_string(it->second) + " numbers, found " +
                                     std::to_string(v.size()));
        auto positive = [&](double x, const std::string& what) {
            if (!(x > 0)) throw cg::InputError(file, line, key + ": " + what + " must be > 0");
        };
        const Vec3 c(v[0], v.size() > 1 ? v[1] : 0, v.size() > 2 ? v[2] : 0);
        if (key == "bounds") {
            if (bounds) throw cg::InputError(file, line, "bounds given twice");
            scene.lo = Vec3(v[0], v[1], v[2]);
            scene.hi = Vec3(v[3], v[4], v[5]);
            if (!(scene.lo.x < scene.hi.x && scene.lo.y < scene.hi.y && scene.lo.z < scene.hi.z))
                throw cg::InputError(file, line,
                                     "bounds: the low corner must be below the high "
                                     "one on every axis");
            bounds = true;
        } else if (key == "threshold") {
            if (threshold) throw cg::InputError(file, line, "threshold given twice");
            positive(v[0], "the threshold");
            scene.threshold = v[0];
            threshold = true;
        } else if (key == "smooth") {
            if (smooth) throw cg::InputError(file, line, "smooth given twice");
            if (!(v[0] >= 0)) throw cg::InputError(file, line, "smooth: K must be >= 0");
            scene.smooth = v[0];
            smooth = true;
        } else if (key == "blob") {
            positive(v[3], "the radius");
            if (v[4] == 0) throw cg::InputError(file, line, "blob: a weight of 0 adds nothing");
            scene.blobs.push_back({c, v[3], v[4]});
        } else if (key == "sphere") {
            positive(v[3], "the radius");
            scene.primitives.push_back({Primitive::Kind::Sphere, c, Vec3(v[3], 0, 0)});
        } else if (key == "torus") {
            positive(v[4], "the tube radius r");
            if (!(v[3] > v[4]))
                throw cg::InputError(file, line, "torus: the radius R must be larger than r");
            scene.primitives.push_back({Primitive::Kind::Torus, c, Vec3(v[3], v[4], 0)});
        } else {
            positive(std::min({v[3], v[4], v[5]}), "every semi-axis");
            scene.primitives.push_back({Primitive::Kind::Ellipsoid, c, Vec3(v[3], v[4], v[5])});
        }
    }
    if (!bounds) throw cg::InputError(file + ": no 'bounds' line: the box to grid is missing");
    if (scene.blobs.empty() && scene.primitives.empty())
        throw cg::InputError(file + ": no shape (blob, sphere, torus or ellipsoid)");
    return scene;
}

Scene readScene(const std::string& path) {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec))
        throw cg::InputError(path + ": is a folder, not a field file");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw cg::InputError(path + ": cannot open the field file");
    std::ostringstream all;
    all << in.rdbuf();
    return parseScene(all.str(), path);
}

} // namespace implicits
