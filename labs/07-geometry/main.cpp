// Lab 07-geometry driver (given): draws the lab's pictures through your functions, shows how
// your ray-sphere intersection does on the two extreme spheres, and with --study measures
// float against double and the textbook quadratic formula against a stable formulation.
//
//   tools/labs run 07-geometry                   pictures in out/07-geometry/
//   tools/labs run 07-geometry -- --size 400     bigger pictures
//   tools/labs run 07-geometry -- --study        also study.csv and study.png (a few seconds)
#include "cg/cli.h"
#include "cg/image.h"
#include "cg/plot.h"
#include "cg/rng.h"
#include "cg/task_survey.h"
#include "geometry.h"
#include "pictures.h"
#include "reference.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace geometry;

namespace {

// ---------------------------------------------------------------- what the study compares

// The textbook quadratic formula (§7.8.2), kept here to be measured, not used: for a sphere of
// radius r at distance D the discriminant b^2 - 4ac is the difference of two numbers near
// 4 D^2 whose true value is near 4 r^2, so about 2 log10(D / r) of its digits cancel.
template <typename T>
[[gnu::always_inline]] inline SphereHits<T> textbookInline(const RayT<T>& ray,
                                                           const SphereT<T>& sphere) {
    const Vec3<T> l = ray.origin - sphere.centre;
    const T a = glm::dot(ray.direction, ray.direction);
    const T b = 2 * glm::dot(ray.direction, l);
    const T c = glm::dot(l, l) - sphere.radius * sphere.radius;
    const T disc = b * b - 4 * a * c;
    if (disc < 0) return {};
    const T root = std::sqrt(disc);
    return {true, (-b - root) / (2 * a), (-b + root) / (2 * a)};
}

// The same, called like yours: a function in its own right, never inlined into the caller.
template <typename T>
[[gnu::noinline]] SphereHits<T> textbookRaySphere(const RayT<T>& ray, const SphereT<T>& sphere) {
    return textbookInline(ray, sphere);
}

// The reference answers come from labs/07-geometry/reference.h: bisection in long double,
// with no closed formula, from the very same rounded inputs (the Extremes tests use it too).

// ---------------------------------------------------------------- test rays

template <typename T> struct Sample {
    RayT<T> ray;
    SphereT<T> sphere;
    ReferenceHits ref;
};

// Unit rays from near the origin at a sphere of the given radius at distance `distance`, each
// aimed at a random point of the disc of 0.9 radii about its centre, seen face-on. The inputs
// are rounded to T, and only rays whose rounded line still passes within 0.9 radii of the
// centre are kept: a float cannot aim at a unit sphere 1e8 away any better than that.
template <typename T>
std::vector<Sample<T>> makeSamples(double radius, double distance, int count, uint64_t seed) {
    const glm::dvec3 u(0.48, -0.36, 0.8); // the sphere's direction, a unit vector
    const glm::dvec3 e1 = glm::normalize(glm::cross(u, glm::dvec3(0, 0, 1)));
    const glm::dvec3 e2 = glm::cross(u, e1);
    const glm::dvec3 origin = radius * glm::dvec3(0.3, -0.2, 0.1);
    const glm::dvec3 centre = distance * u;
    cg::Rng rng(seed, uint64_t(std::llround(std::log10(distance / radius) * 1000)));
    std::vector<Sample<T>> samples;
    for (long tries = 0; int(samples.size()) < count && tries < 2000L * count; ++tries) {
        const double rho = 0.9 * std::sqrt(rng.uniformDouble()),
                     phi = 2 * M_PI * rng.uniformDouble();
        const glm::dvec3 target = centre + radius * rho * (std::cos(phi) * e1 + std::sin(phi) * e2);
        Sample<T> s;
        s.ray = {Vec3<T>(origin), Vec3<T>(glm::normalize(target - origin))};
        s.sphere = {Vec3<T>(centre), T(radius)};
        s.ref = referenceRaySphere(s.ray, s.sphere);
        if (s.ref.hit && s.ref.impact <= 0.9L) samples.push_back(s);
    }
    return samples;
}

// The error of one answer in radii: how far the computed crossings are from the reference's.
// A miss (or a NaN) counts as 1: the whole sphere is lost.
template <typename T> double errorInRadii(const SphereHits<T>& h, const Sample<T>& s) {
    if (!h.hit || !std::isfinite(double(h.tNear)) || !std::isfinite(double(h.tFar))) return 1.0;
    const long double e =
        std::max(std::fabs(h.tNear - s.ref.tNear), std::fabs(h.tFar - s.ref.tFar));
    return double(e / s.sphere.radius);
}

struct ErrorSummary {
    double rms = 0, median = 0, max = 0;
    int missed = 0, rays = 0;
};

template <typename T, typename F>
ErrorSummary measureErrors(const std::vector<Sample<T>>& samples, F intersect) {
    ErrorSummary sum;
    std::vector<double> errors;
    for (const Sample<T>& s : samples) {
        const SphereHits<T> h = intersect(s.ray, s.sphere);
        if (!h.hit) ++sum.missed;
        errors.push_back(errorInRadii(h, s));
    }
    sum.rays = int(errors.size());
    if (errors.empty()) { // no ray could be aimed at the sphere at all
        sum.rms = sum.median = sum.max = NAN;
        return sum;
    }
    for (double e : errors)
        sum.rms += e * e;
    sum.rms = std::sqrt(sum.rms / errors.size());
    std::sort(errors.begin(), errors.end());
    sum.median = errors[errors.size() / 2];
    sum.max = errors.back();
    return sum;
}

// Nanoseconds per intersection: the median of `runs` timed passes over all the samples, each
// pass repeated until it takes about 20 ms.
template <typename T, typename F>
double nanosecondsPerRay(const std::vector<Sample<T>>& samples, F intersect, int runs = 7) {
    using Clock = std::chrono::steady_clock;
    volatile double sink = 0;
    auto pass = [&](int repeats) {
        const auto start = Clock::now();
        double acc = 0;
        for (int k = 0; k < repeats; ++k)
            for (const Sample<T>& s : samples)
                acc += double(intersect(s.ray, s.sphere).tNear);
        sink = sink + acc;
        return std::chrono::duration<double, std::nano>(Clock::now() - start).count();
    };
    int repeats = 1;
    while (pass(repeats) < 2e7 && repeats < (1 << 20))
        repeats *= 2;
    std::vector<double> perRay;
    for (int i = 0; i < runs; ++i)
        perRay.push_back(pass(repeats) / (double(repeats) * samples.size()));
    std::sort(perRay.begin(), perRay.end());
    return perRay[perRay.size() / 2];
}

auto yours = [](const auto& ray, const auto& sphere) { return intersectRaySphere(ray, sphere); };
auto textbook = [](const auto& ray, const auto& sphere) { return textbookRaySphere(ray, sphere); };
auto textbookInlined = [](const auto& ray, const auto& sphere) {
    return textbookInline(ray, sphere);
};

std::string sci(double v) {
    char s[32];
    std::snprintf(s, sizeof s, v == 0 ? "0" : "%.2g", v);
    return s;
}

// ---------------------------------------------------------------- the default run

// The two spheres of the extremes (handout table): how your ray-sphere does on each.
void reportExtremeSpheres() {
    std::string rows; // measured first, printed whole
    for (auto [radius, distance] : {std::pair{1e-3, 1e3}, std::pair{1.0, 1e4}}) {
        const auto f = makeSamples<float>(radius, distance, 64, 7);
        const auto d = makeSamples<double>(radius, distance, 64, 7);
        const ErrorSummary yf = measureErrors(f, yours), tf = measureErrors(f, textbook);
        const ErrorSummary yd = measureErrors(d, yours), td = measureErrors(d, textbook);
        char row[256];
        std::snprintf(row, sizeof row,
                      "  radius %-5g at %-5g  float: yours %-8s textbook %-8s (%2d missed)  "
                      "double: yours %-8s textbook %s\n",
                      radius, distance, sci(yf.max).c_str(), sci(tf.max).c_str(), tf.missed,
                      sci(yd.max).c_str(), sci(td.max).c_str());
        rows += row;
    }
    std::printf("ray-sphere on the extreme spheres (worst error of 64 rays in radii; a miss "
                "counts as 1):\n%s",
                rows.c_str());
}

// Each picture whose tasks are written; the overview once all four are.
void writePictures(const fs::path& out, int size, cg::TaskSurvey& tasks) {
    const Polygon star = pentagram();
    const char* names[] = {"pentagram_evenodd.png", "pentagram_nonzero.png",
                           "pentagram_winding.png", "barycentric.png"};
    const std::function<cg::Image()> draw[] = {
        [&] { return insideMap(star, FillRule::EvenOdd, size); },
        [&] { return insideMap(star, FillRule::Nonzero, size); },
        [&] { return windingMap(star, size); },
        [&] { return barycentricPicture(PictureTriangle{}, size); }};
    cg::Image pictures[4];
    bool all = true;
    for (int i = 0; i < 4; ++i)
        all &= tasks.attempt(names[i], [&] { pictures[i] = draw[i](); });
    for (int i = 0; i < 4; ++i) {
        if (pictures[i].width == 0) continue;
        cg::saveImage(pictures[i], (out / names[i]).string());
        std::printf("wrote %s\n", (out / names[i]).c_str());
    }
    if (!all) {
        tasks.skip("overview.png", {"07.4", "07.5"});
        return;
    }
    // All four side by side, for the gallery.
    const int gap = std::max(4, size / 25);
    cg::Image overview(4 * size + 3 * gap, size, 3, 1.0f);
    for (int i = 0; i < 4; ++i)
        for (int y = 0; y < size; ++y)
            for (int x = 0; x < size; ++x)
                overview.setRgb(i * (size + gap) + x, y, pictures[i].rgb(x, y));
    cg::saveImage(overview, (out / "overview.png").string());
    std::printf("wrote %s\n", (out / "overview.png").c_str());
}

// ---------------------------------------------------------------- the study

void runStudy(const fs::path& out, bool quiet) {
    const int raysPerDistance = 256;
    std::vector<double> ratios; // D / r from 10 to 1e8, three steps a decade
    for (int k = 3; k <= 24; ++k)
        ratios.push_back(std::pow(10.0, k / 3.0));

    struct Variant {
        const char* precision;
        const char* formulation;
        std::vector<double> rms;
        std::vector<ErrorSummary> rows;
        double ns = 0;
    };
    Variant v[4] = {{"float", "textbook", {}, {}, 0},
                    {"float", "stable (yours)", {}, {}, 0},
                    {"double", "textbook", {}, {}, 0},
                    {"double", "stable (yours)", {}, {}, 0}};
    std::vector<Sample<float>> allFloat;
    std::vector<Sample<double>> allDouble;
    for (double ratio : ratios) {
        const auto f = makeSamples<float>(1.0, ratio, raysPerDistance, 2024);
        const auto d = makeSamples<double>(1.0, ratio, raysPerDistance, 2024);
        const ErrorSummary e[4] = {measureErrors(f, textbook), measureErrors(f, yours),
                                   measureErrors(d, textbook), measureErrors(d, yours)};
        for (int i = 0; i < 4; ++i) {
            v[i].rows.push_back(e[i]);
            v[i].rms.push_back(e[i].rms);
        }
        allFloat.insert(allFloat.end(), f.begin(), f.end());
        allDouble.insert(allDouble.end(), d.begin(), d.end());
    }
    if (!quiet) std::printf("timing the variants (median of 7 runs each)...\n");
    v[0].ns = nanosecondsPerRay(allFloat, textbook);
    v[1].ns = nanosecondsPerRay(allFloat, yours);
    v[2].ns = nanosecondsPerRay(allDouble, textbook);
    v[3].ns = nanosecondsPerRay(allDouble, yours);
    // The textbook formula once more, compiled into the timing loop: no call, no result to
    // return through memory. The difference from the called version is the cost of the call.
    const double inlinedFloat = nanosecondsPerRay(allFloat, textbookInlined);
    const double inlinedDouble = nanosecondsPerRay(allDouble, textbookInlined);

    std::printf("\nray-sphere, radius 1 at distance D: RMS error in radii over %d rays (a miss "
                "counts as 1)\n%10s",
                raysPerDistance, "D/r");
    for (const Variant& x : v)
        std::printf(" %22s", (std::string(x.precision) + " " + x.formulation).c_str());
    std::printf("\n");
    for (size_t j = 0; j < ratios.size(); ++j) {
        std::printf("%10.3g", ratios[j]);
        for (const Variant& x : v)
            if (x.rows[j].rays == 0)
                std::printf(" %22s", "(no ray aimable)");
            else
                std::printf(" %14s (%3d miss)", sci(x.rows[j].rms).c_str(), x.rows[j].missed);
        std::printf("\n");
    }
    std::printf("%10s", "ns/ray");
    for (const Variant& x : v)
        std::printf(" %22.2f", x.ns);
    std::printf("\n%10s %22.2f %22s %22.2f   (textbook, inlined into the timing loop)\n\n", "",
                inlinedFloat, "", inlinedDouble);

    cg::CsvTable csv({"precision", "formulation", "distance_over_radius", "rays", "missed",
                      "rms_error_radii", "median_error_radii", "max_error_radii", "ns_per_ray"});
    for (const Variant& x : v)
        for (size_t j = 0; j < ratios.size(); ++j) {
            const ErrorSummary& e = x.rows[j];
            csv.addRow({x.precision, x.formulation, cg::CsvTable::number(ratios[j]),
                        std::to_string(e.rays), std::to_string(e.missed),
                        cg::CsvTable::number(e.rms), cg::CsvTable::number(e.median),
                        cg::CsvTable::number(e.max), cg::CsvTable::number(x.ns)});
        }
    // The inlined textbook formula computes exactly what the called one does: timing only.
    for (const Variant* x : {&v[0], &v[2]})
        for (size_t j = 0; j < ratios.size(); ++j) {
            const ErrorSummary& e = x->rows[j];
            csv.addRow({x->precision, "textbook, inlined", cg::CsvTable::number(ratios[j]),
                        std::to_string(e.rays), std::to_string(e.missed),
                        cg::CsvTable::number(e.rms), cg::CsvTable::number(e.median),
                        cg::CsvTable::number(e.max),
                        cg::CsvTable::number(x == &v[0] ? inlinedFloat : inlinedDouble)});
        }

    cg::LogLogPlot plot("Ray-sphere: error against distance", "distance / radius (D/r)",
                        "RMS error of t, in radii");
    for (const Variant& x : v) {
        char name[96];
        std::snprintf(name, sizeof name, "%s, %s (%.1f ns)", x.precision, x.formulation, x.ns);
        plot.add(name, ratios, x.rms);
    }
    // Rounding t itself to the precision costs up to half a unit in the last place of D.
    std::vector<double> floatUlp, doubleUlp;
    for (double ratio : ratios) {
        floatUlp.push_back(0.5 * std::numeric_limits<float>::epsilon() * ratio);
        doubleUlp.push_back(0.5 * std::numeric_limits<double>::epsilon() * ratio);
    }
    plot.add("half an ulp of D, float", ratios, floatUlp, true);
    plot.add("half an ulp of D, double", ratios, doubleUlp, true);
    plot.setYDecades({-18, 4}); // room below the curves, at the lower right, for the legend
    plot.setLegendCorner(cg::Corner::BottomRight);

    // Everything is computed before anything is written.
    csv.save((out / "study.csv").string());
    plot.savePng((out / "study.png").string(), 900, 600);
    std::printf("wrote %s\nwrote %s\n", (out / "study.csv").c_str(), (out / "study.png").c_str());
}

// Calls each task once on a trivial input, so a run lists every unwritten task; the driver then
// draws what the written tasks allow and names the rest.
cg::TaskSurvey surveyGeometryTasks() {
    static const Polygon square{{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    // clang-format off
    return cg::TaskSurvey("07-geometry", {
        {"07.1", "implicit form of a line", [] { implicitForm(Line2{}); }},
        {"07.1", "parametric lines meet", [] { intersectLines(Line2{}, Line2{{0, 0}, {0, 1}}); }},
        {"07.1", "implicit lines meet", [] { intersectLines(ImplicitLine2{}, {{1, 0}, 0}); }},
        {"07.2", "ray meets plane", [] { intersectRayPlane(Ray{}, {{0, 0, 1}, {0, 0, 1}}); }},
        {"07.3", "ray meets sphere", [] { intersectRaySphere(Ray{}, Sphere{{0, 0, 5}, 1}); }},
        {"07.4", "barycentric coordinates", [] { barycentric({.2, .2}, {0, 0}, {1, 0}, {0, 1}); }},
        {"07.5", "winding number", [] { windingNumber({0.5, 0.5}, square); }},
        {"07.5", "inside by a rule", [] { insidePolygon({.5, .5}, square, FillRule::EvenOdd); }},
        {"07.6", "signed area", [] { signedArea(square); }},
        {"07.7", "Newell's normal", [] { newellNormal({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}); }},
    });
    // clang-format on
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app("Essential geometry of 2-space and 3-space (book chapter 7)", "07-geometry");
    cg::CommonFlags flags;
    cg::addCommonFlags(app, flags, cg::kOut | cg::kStudy | cg::kQuiet);
    int size = 200;
    app.add_option("--size", size, "Width and height of the pictures in pixels")
        ->check(CLI::Range(16, 4096))
        ->capture_default_str();

    return cg::runMain(app, argc, argv, [&] {
        cg::TaskSurvey tasks = surveyGeometryTasks();
        const fs::path out(flags.out);
        tasks.attempt("the extreme spheres", reportExtremeSpheres);
        writePictures(out, size, tasks);
        if (flags.study)
            tasks.attempt("study.csv and study.png", [&] { runStudy(out, flags.quiet); });
        tasks.finish(); // exit code 2 naming what is left, once the pictures are written
    });
}
