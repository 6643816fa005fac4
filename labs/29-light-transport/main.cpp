// Lab 29-light-transport driver (given): renders the sphere bounce by bounce and sorted into
// Heckbert's classes of paths, prints the closed-form radiance beside the series and the Monte
// Carlo estimate, and with --study measures how fast the series and the path tracer converge.
//
//   tools/labs run 29-light-transport                      out/29-light-transport/series.png,
//                                                          classes.png (and their .exr)
//   tools/labs run 29-light-transport -- --albedo 0.9      a brighter wall (rho_d)
//   tools/labs run 29-light-transport -- --mirror 0        no mirror: every number has a closed form
//   tools/labs run 29-light-transport -- --classes my.txt  other path classes (one pattern a line)
//   tools/labs run 29-light-transport -- --study           also study.csv, study.png, bounces.png
//   tools/labs run 29-light-transport -- --window          watch series.png come in, tile by tile
#include "cg/cli.h"
#include "cg/error.h"
#include "cg/image.h"
#include "cg/paths.h"
#include "cg/plot.h"
#include "cg/task_survey.h"
#include "cg/timing.h"
#include "cg/viewer.h"
#include "light_transport.h"
#include "pictures.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace lt;

namespace {

// Calls each task once on a trivial input, so a run lists every unwritten task.
cg::TaskSurvey surveyTasks() {
    const SphereScene s;
    const glm::dvec3 pole(0, 0, 1);
    // clang-format off
    return cg::TaskSurvey("29-light-transport", {
        {"29.1", "the transport kernel", [&] { transportKernel(-pole, pole, pole, -pole, 0.5); }},
        {"29.2", "the exact radiance", [&] { exactRadiance(s, pole); }},
        {"29.2", "the exact partial sums", [&] { exactPartialSum(s, pole, 1); }},
        {"29.3", "the zones' emission", [&] { zoneEmission(s, 1); }},
        {"29.3", "the transport matrix", [&] { transportMatrix(s, 1); }},
        {"29.3", "the Neumann series", [] { neumannSeries({0.5}, {1.0}, 1); }},
        {"29.4", "scattering", [&] { scatter(s, pole, pole, {0.5, 0.5, 0.5}, true); }},
        {"29.4", "tracing a path", [&] {
             cg::Rng rng(1);
             Path p;
             tracePath(s, {0, 0, 0}, pole, rng, {}, p);
         }},
        {"29.4", "a path's radiance", [] { pathRadiance(Path{}); }},
        {"29.5", "Heckbert's strings", [] { heckbertString(Path{{}, {PathVertex{}}}, 0); }},
        {"29.5", "compiling a pattern", [] { compileHeckbert("LE"); }},
        {"29.5", "a class's radiance", [] { radianceOfClass(Path{}, [](const std::string&) { return true; }); }},
    });
    // clang-format on
}

// ---------------------------------------------------------------- the classes file

// One Heckbert pattern a line, '#' to the end of a line a comment, at most 8 patterns. Only the
// letters and operators of Task 29.5 and balanced parentheses are checked here, so a typo is
// reported at its line before anything renders; compileHeckbert checks the rest.
std::vector<std::string> readClasses(const std::string& file) {
    std::ifstream in(file);
    if (!in) throw cg::InputError(file + ": cannot open the classes file");
    std::vector<std::string> patterns;
    std::string line;
    for (int number = 1; std::getline(in, line); ++number) {
        const std::vector<std::string> words = cg::lineWords(line);
        if (words.empty()) continue;
        if (words.size() > 1)
            throw cg::InputError(file, number,
                                 "one pattern a line, without blanks; found " +
                                     std::to_string(words.size()) + " words");
        const std::string& p = words[0];
        int depth = 0;
        for (size_t i = 0; i < p.size(); ++i) {
            if (std::string("LDSE|*+?()").find(p[i]) == std::string::npos)
                throw cg::InputError(file, number,
                                     "'" + std::string(1, p[i]) + "' at character " +
                                         std::to_string(i + 1) + " of '" + p +
                                         "' is not one of L, D, S, E, |, *, +, ?, (, )");
            depth += p[i] == '(' ? 1 : p[i] == ')' ? -1 : 0;
            if (depth < 0)
                throw cg::InputError(file, number,
                                     "')' at character " + std::to_string(i + 1) + " of '" + p +
                                         "' closes nothing");
        }
        if (depth > 0)
            throw cg::InputError(file, number, "'" + p + "' leaves a '(' unclosed");
        if (patterns.size() == 8) throw cg::InputError(file, number, "at most 8 patterns");
        patterns.push_back(p);
    }
    if (patterns.empty()) throw cg::InputError(file + ": no pattern in the classes file");
    return patterns;
}

// ---------------------------------------------------------------- the numbers

// The wall points the table reports: the north pole (on the cap unless capZ = 1) and the
// south pole (off it unless the cap is the whole sphere).
struct Probe {
    const char* name;
    glm::dvec3 direction; // from the centre
};
const Probe kProbes[] = {{"north pole", {0, 0, 1}}, {"south pole", {0, 0, -1}}};

// The Monte Carlo estimate of the radiance at the wall point the centre's ray along d meets:
// a Lambertian wall sends it the same way towards every eye, so from the centre is as good as
// from anywhere.
cg::RunningStats estimateAt(const SphereScene& s, const glm::dvec3& d, const TraceOptions& o,
                            int paths, uint64_t seed) {
    cg::RunningStats stats;
    cg::Rng rng(seed, 29);
    Path path;
    for (int i = 0; i < paths; ++i) {
        tracePath(s, {0, 0, 0}, d, rng, o, path);
        stats.add(pathRadiance(path));
    }
    return stats;
}

// The first K whose partial sum is within `tolerance` of the limit, relative, at every zone;
// -1 if none up to maxBounces.
int bouncesFor(const std::vector<std::vector<double>>& sums, double tolerance) {
    const std::vector<double>& limit = sums.back();
    for (size_t k = 0; k < sums.size(); ++k) {
        bool close = true;
        for (size_t i = 0; i < limit.size(); ++i)
            close = close && std::abs(sums[k][i] - limit[i]) <= tolerance * std::abs(limit[i]);
        if (close) return int(k);
    }
    return -1;
}

void printNumbers(const SphereScene& given, int paths, uint64_t seed, cg::TaskSurvey& tasks) {
    // The closed form needs a Lambertian wall or a wall that glows everywhere; otherwise the
    // table is for the same sphere with the mirror's albedo made diffuse.
    SphereScene s = given;
    if (s.specularAlbedo > 0 && s.capZ > -1) {
        s.diffuseAlbedo += s.specularAlbedo;
        s.specularAlbedo = 0;
        std::printf("the mirror's light has no closed form under a cap: the table is for a "
                    "Lambertian wall of albedo %g\n",
                    s.diffuseAlbedo);
    }
    std::printf("sphere of radius %g m, cap z >= %g R (%.4g of the wall) of radiance %g, rho_d "
                "%g, rho_s %g\n",
                s.radiusM, s.capZ, capFraction(s), s.emittedRadiance, s.diffuseAlbedo,
                s.specularAlbedo);
    tasks.attempt("the closed form", [&] {
        for (const Probe& p : kProbes)
            std::printf("  %s: exact L = %.10g; partial sums S_0, S_1, S_2, S_8 = %.6g, %.6g, "
                        "%.6g, %.6g\n",
                        p.name, exactRadiance(s, s.radiusM * p.direction),
                        exactPartialSum(s, s.radiusM * p.direction, 0),
                        exactPartialSum(s, s.radiusM * p.direction, 1),
                        exactPartialSum(s, s.radiusM * p.direction, 2),
                        exactPartialSum(s, s.radiusM * p.direction, 8));
    });
    tasks.attempt("the series", [&] {
        const int zones = 16;
        SphereScene lambertian = s;
        lambertian.diffuseAlbedo = s.albedo();
        lambertian.specularAlbedo = 0;
        const std::vector<std::vector<double>> sums = neumannSeries(
            transportMatrix(lambertian, zones), zoneEmission(lambertian, zones), 20000);
        std::printf("  the Neumann series on %d zones, 20000 bounces: north zone %.10g, south "
                    "zone %.10g\n",
                    zones, sums.back()[zones - 1], sums.back()[0]);
        const double rho = s.albedo();
        // The relative error of S_K is rho^K off the cap, rho^(K+1) where the whole wall glows.
        if (rho > 0)
            std::printf("  bounces for a relative error below 1e-3 in every zone: %d measured, "
                        "%.0f predicted (rho^%s < 1e-3)\n",
                        bouncesFor(sums, 1e-3),
                        std::ceil(std::log(1e-3) / std::log(rho)) - (s.capZ <= -1 ? 1 : 0),
                        s.capZ <= -1 ? "(K+1)" : "K");
    });
    tasks.attempt("the Monte Carlo estimates", [&] {
        for (const Probe& p : kProbes) {
            const cg::RunningStats mc = estimateAt(s, p.direction, {}, paths, seed);
            std::printf("  %s, %d paths with roulette: %.6g +- %.2g", p.name, paths, mc.mean(),
                        mc.standardError());
            if (tasks.written({"29.2"})) {
                const double exact = exactRadiance(s, s.radiusM * p.direction);
                std::printf(" (z %+.2f against %.6g)", cg::zScore(mc, exact), exact);
            }
            std::printf("\n");
        }
    });
}

// ---------------------------------------------------------------- the study

// The furnace (the whole wall glows, L = Le / (1 - rho)) at four albedos: the series' error
// after K bounces, rho^(K+1), and the path tracer's RMSE over seeds, each against the time
// it took.
void runStudy(const fs::path& out, uint64_t seed) {
    const double albedos[] = {0.5, 0.9, 0.99, 0.999};
    cg::CsvTable csv({"method", "albedo", "bounces", "paths", "relative_error", "predicted",
                      "median_seconds"});
    cg::LogLogPlot timePlot("The furnace: error against time", "seconds",
                            "relative error (series) or RMSE (paths)");
    cg::LogLogPlot bouncePlot("The furnace: the series' error after K bounces", "bounces K",
                              "relative error");
    std::printf("\nthe furnace (L = Le / (1 - rho)), series on 8 zones and path tracing with "
                "roulette:\n");
    for (const double rho : albedos) {
        SphereScene s;
        s.capZ = -1;
        s.diffuseAlbedo = rho;
        const double exact = 1.0 / (1.0 - rho);
        const std::vector<double> T = transportMatrix(s, 8), Le = zoneEmission(s, 8);
        std::vector<double> ks, errors, seconds, predicted;
        int needed = -1;
        for (int K = 1; K <= 16384; K *= 2) {
            const std::vector<std::vector<double>> sums = neumannSeries(T, Le, K);
            const double error = std::abs(sums.back()[0] - exact) / exact;
            const double t = cg::medianSeconds(3, [&] { neumannSeries(T, Le, K); });
            ks.push_back(K);
            errors.push_back(error);
            seconds.push_back(t);
            predicted.push_back(std::pow(rho, K + 1));
            csv.addRow({"series", cg::CsvTable::number(rho), cg::CsvTable::number(K), "",
                        cg::CsvTable::number(error), cg::CsvTable::number(predicted.back()),
                        cg::CsvTable::number(t)});
            if (error < 1e-13) break;
        }
        {
            const std::vector<std::vector<double>> sums = neumannSeries(T, Le, 20000);
            for (size_t k = 0; k < sums.size(); ++k)
                if (std::abs(sums[k][0] - exact) < 1e-3 * exact) {
                    needed = int(k);
                    break;
                }
        }
        char name[64];
        std::snprintf(name, sizeof name, "series, rho = %g", rho);
        timePlot.add(name, seconds, errors);
        const glm::vec3 colour = bouncePlot.add(name, ks, errors).colour;
        // The prediction in the same colour, dashed, down to where rounding (1e-16) sets the floor.
        std::vector<double> shownK, shownPrediction;
        for (size_t i = 0; i < ks.size(); ++i)
            if (predicted[i] >= 1e-16) shownK.push_back(ks[i]), shownPrediction.push_back(predicted[i]);
        std::snprintf(name, sizeof name, "rho^(K+1), rho = %g", rho);
        bouncePlot.add(name, shownK, shownPrediction, true).colour = colour;
        // The path tracer: relative RMSE over 12 seeds, at N = 16 .. 4096 paths (1024 at 0.999,
        // whose paths are a thousand bounces long).
        std::vector<double> mcErrors, mcSeconds;
        const int most = rho > 0.995 ? 1024 : 4096;
        for (int n = 16; n <= most; n *= 4) {
            double squared = 0;
            for (int k = 0; k < 12; ++k) {
                const double e = estimateAt(s, {0, 0, -1}, {}, n, seed + 1000 * uint64_t(k)).mean();
                squared += (e - exact) * (e - exact);
            }
            const double rmse = std::sqrt(squared / 12) / exact;
            const double t = cg::medianSeconds(3, [&] { estimateAt(s, {0, 0, -1}, {}, n, seed); });
            // Predicted from the variance of Le N, N geometric: rho / (1 - rho)^2, over n paths.
            const double want = std::sqrt(rho / n);
            csv.addRow({"paths", cg::CsvTable::number(rho), "", cg::CsvTable::number(n),
                        cg::CsvTable::number(rmse), cg::CsvTable::number(want),
                        cg::CsvTable::number(t)});
            mcErrors.push_back(rmse);
            mcSeconds.push_back(t);
        }
        std::snprintf(name, sizeof name, "paths, rho = %g", rho);
        timePlot.add(name, mcSeconds, mcErrors, false);
        std::printf("  rho = %-6g bounces for 1e-3: %5d measured, %5.0f predicted "
                    "(ceil(ln 1e-3 / ln rho) - 1); paths: RMSE %.3g at %d paths\n",
                    rho, needed, std::ceil(std::log(1e-3) / std::log(rho)) - 1, mcErrors.back(),
                    most);
    }
    timePlot.setLegendCorner(cg::Corner::BottomLeft);
    bouncePlot.setLegendCorner(cg::Corner::BottomLeft);
    bouncePlot.setYDecades({-16, 0});
    cg::saveStudy(out, csv, {{"study.png", timePlot}, {"bounces.png", bouncePlot}});
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app("Light transport: the rendering equation on a sphere (book chapter 29)",
                 "29-light-transport");
    cg::CommonFlags flags;
    flags.width = 128;
    flags.spp = 64;
    cg::addCommonFlags(app, flags, cg::kOut | cg::kWidth | cg::kSpp | cg::kSeed | cg::kThreads |
                                       cg::kWindow | cg::kStudy | cg::kQuiet);
    SphereScene scene = seriesScene();
    const auto fraction = [](double lo, double hi, bool openHi) {
        return CLI::Validator(
            [=](std::string& text) -> std::string {
                double v = 0;
                const std::string why = cg::numberProblem(text, v);
                if (!why.empty()) return why;
                const bool ok = v >= lo && (openHi ? v < hi : v <= hi);
                return ok ? "" : "a number in [" + cg::CsvTable::number(lo) + ", " +
                                     cg::CsvTable::number(hi) + (openHi ? ")" : "]") +
                                     ", not " + text;
            },
            "");
    };
    app.add_option("--albedo", scene.diffuseAlbedo, "The wall's Lambertian albedo rho_d")
        ->check(fraction(0, 1, true))
        ->capture_default_str();
    app.add_option("--mirror", scene.specularAlbedo, "The wall's mirror albedo rho_s")
        ->check(fraction(0, 1, true))
        ->capture_default_str();
    app.add_option("--cap", scene.capZ, "The glowing cap: z >= cap R (-1: the whole wall)")
        ->check(fraction(-1, 1, false))
        ->capture_default_str();
    std::string classesFile = std::string(CG_LAB_DATA_DIR) + "/classes.txt";
    app.add_option("--classes", classesFile, "Heckbert patterns for classes.png, one a line")
        ->capture_default_str();
    int paths = 100000;
    app.add_option("--paths", paths, "Paths per printed Monte Carlo estimate")
        ->check(CLI::Range(1, 100000000))
        ->capture_default_str();

    return cg::runMain(app, argc, argv, [&] {
        if (scene.albedo() >= 1)
            throw cg::InputError("--albedo " + cg::CsvTable::number(scene.diffuseAlbedo) +
                                 " and --mirror " + cg::CsvTable::number(scene.specularAlbedo) +
                                 " add up to 1 or more: the light would never die out");
        const std::vector<std::string> patterns = readClasses(classesFile);
        const cg::ThreadLimit limit(flags.threads);
        cg::TaskSurvey tasks = surveyTasks();
        // Make every picture before writing any.
        std::optional<cg::ImageEstimate> series, classes;
        tasks.attempt("series.png", [&] {
            if (!flags.window) {
                series = seriesPicture(scene, flags.width, flags.spp, flags.seed, flags.quiet);
                return;
            }
            cg::showWhileRendering(
                "29-light-transport: series.png", int(kSeriesBounces.size()) * flags.width,
                flags.width,
                [&](cg::ViewerSink& sink) {
                    sink.setTileCount(seriesTiles(flags.width));
                    series = seriesPicture(scene, flags.width, flags.spp, flags.seed, flags.quiet,
                                           [&](const cg::Image& strip, const cg::Tile& t) {
                                               sink.tileDone(strip, t);
                                           });
                });
        });
        tasks.attempt("classes.png", [&] {
            SphereScene mirrored = scene;
            if (mirrored.specularAlbedo == 0) mirrored = classesScene();
            classes =
                classesPicture(mirrored, patterns, flags.width, flags.spp, flags.seed, flags.quiet);
        });
        const fs::path out(flags.out);
        fs::create_directories(out);
        for (auto [image, name] :
             {std::pair{&series, "series"}, std::pair{&classes, "classes"}}) {
            if (!*image) continue;
            cg::saveImage((*image)->mean, (out / (std::string(name) + ".png")).string());
            cg::saveEstimate(**image, (out / name).string());
            std::printf("wrote %s (and %s.exr, %s.var.exr)\n",
                        (out / (std::string(name) + ".png")).c_str(), name, name);
        }
        if (classes)
            std::printf("classes.png, left to right: %s\n", [&] {
                std::string all;
                for (const std::string& p : patterns)
                    all += (all.empty() ? "" : ", ") + p;
                return all;
            }().c_str());
        printNumbers(scene, paths, flags.seed, tasks);
        if (flags.study)
            tasks.attempt("study.csv, study.png and bounces.png", [&] { runStudy(out, flags.seed); });
        tasks.finish();
    });
}
