// Lab 32-path-tracer driver (given): renders the scene with your path tracer and writes the
// picture, its linear mean and variance (EXR), and how noisy it is.
//
//   tools/labs run 32-path-tracer                       cornell.png, cornell.exr, cornell.var.exr
//   tools/labs run 32-path-tracer -- --spp 256          less noise, four times the time of 64
//   tools/labs run 32-path-tracer -- --strategy cosine  without light sampling (also: uniform, nee)
//   tools/labs run 32-path-tracer -- --study            paths and strategies against error and time
//   tools/labs run 32-path-tracer -- --window           watch the tiles come in
//   tools/labs run 32-path-tracer -- --photons 200000   also photons.png, with a photon map
#include "path_tracer.h"
#include "study.h"

#include <cg/cli.h>
#include <cg/error.h>
#include <cg/task_survey.h>
#include <cg/viewer.h>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>

namespace fs = std::filesystem;
using namespace lab32;

namespace {

// Which tasks are written: the driver renders each picture whose tasks are written (a render
// that reaches an unwritten one is left out, never half-made) and names the rest.
cg::TaskSurvey surveyTasks(const Tracer& tracer) {
    const glm::dvec3 n(0, 0, 1);
    cg::Rng rng(1);
    const Lights& lights = tracer.lights();
    // clang-format off
    return cg::TaskSurvey("32-path-tracer", {
        {"32.1", "uniform hemisphere sampling", [&] { sampleUniformHemisphere(n, 0.5, 0.5); }},
        {"32.1", "cosine hemisphere sampling", [&] { sampleCosineHemisphere(n, 0.5, 0.5); }},
        {"32.1", "hemisphere densities", [&] { hemispherePdf(Sampler::Cosine, n, n); }},
        {"32.2", "the BSDF", [&] { bsdf({}, n, n, n); }},
        {"32.3", "light sampling", [&] { if (!lights.triangles.empty()) sampleLight(lights, 0.5, 0.5, 0.5); }},
        {"32.3", "area to solid angle", [&] { lightPdfSolidAngle(1, 1, 1); }},
        {"32.4", "the power heuristic", [&] { powerHeuristic(1, 1); }},
        {"32.5", "ray origins off the surface", [&] { offsetOrigin(n, n, 1); }},
        {"32.6", "the path tracer", [&] { pathRadiance(tracer, {{0, 0, 0}, n}, rng, {}); }},
        {"32.7", "photon tracing", [&] { tracePhotons(tracer, 0, rng); }},
        {"32.8", "the density estimate", [&] { photonRadiance(PhotonMap({}, 1), {n, n, true, 1, &tracer.scene().materials[0]}, n); }},
    });
    // clang-format on
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app("A path tracer: next-event estimation, MIS, Russian roulette (book chapter 32)",
                 "32-path-tracer");
    cg::CommonFlags flags;
    flags.width = 128;
    flags.height = 128;
    flags.spp = 64;
    flags.scene = std::string(CG_LAB_DATA_DIR) + "/scene.json";
    cg::addCommonFlags(app, flags,
                       cg::kOut | cg::kScene | cg::kWidth | cg::kHeight | cg::kSpp | cg::kSeed |
                           cg::kThreads | cg::kWindow | cg::kStudy | cg::kQuiet);
    const std::map<std::string, Strategy> strategies = {
        {"mis", {Sampler::Cosine, true, true}},
        {"nee", {Sampler::Cosine, true, false}},
        {"cosine", {Sampler::Cosine, false, false}},
        {"uniform", {Sampler::Uniform, false, false}}};
    int photons = 0;
    double radius = 0.05;
    app.add_option("--photons", photons,
                   "Also render with a photon map of this many photons "
                   "(photons.png)")
        ->check(CLI::Range(0, 100000000));
    app.add_option("--radius", radius, "The photon map's search radius, metres")
        ->check(CLI::Range(1e-9, 1e9));
    std::string strategyName = "mis";
    app.add_option("--strategy", strategyName,
                   "mis (light and bounce samples, weighted), nee (light samples only), cosine "
                   "or uniform (bounces only)")
        ->check(CLI::IsMember({"mis", "nee", "cosine", "uniform"}));
    return cg::runMain(app, argc, argv, [&] {
        const cg::Scene scene = cg::loadScene(flags.scene, labSceneFeatures());
        const Tracer tracer(scene);
        cg::TaskSurvey tasks = surveyTasks(tracer);
        if (tracer.lights().triangles.empty())
            std::fprintf(stderr,
                         "note: %s has no emissive material, so the picture is the "
                         "background alone\n",
                         flags.scene.c_str());
        const cg::ThreadLimit limit(flags.threads);
        RenderOptions o;
        o.width = flags.width;
        o.height = flags.height;
        o.spp = flags.spp;
        o.seed = flags.seed;
        o.strategy = strategies.at(strategyName);
        o.quiet = flags.quiet;
        cg::ImageEstimate e;
        const bool rendered = tasks.attempt("cornell.png", [&] {
            if (flags.window) {
                cg::showWhileRendering(
                    "32-path-tracer", o.width, o.height, [&](cg::ViewerSink& sink) {
                        sink.setTileCount(((o.width + 15) / 16) * ((o.height + 15) / 16));
                        RenderOptions shown = o;
                        shown.tileDone = [&](const cg::Image& image, const cg::Tile& tile) {
                            sink.tileDone(image, tile);
                        };
                        e = render(tracer, shown);
                    });
            } else {
                e = render(tracer, o);
            }
        });
        const fs::path out(flags.out);
        fs::create_directories(out);
        if (rendered) {
            cg::saveImage(e.mean, (out / "cornell.png").string());
            cg::saveEstimate(e, (out / "cornell").string());
            double mean = 0, var = 0;
            for (size_t i = 0; i < e.mean.data.size(); ++i) {
                mean += e.mean.data[i];
                var += e.variance.data[i];
            }
            const double n = double(e.mean.data.size());
            std::printf("wrote %s (and cornell.exr, cornell.var.exr: the mean and its variance)\n",
                        (out / "cornell.png").c_str());
            if (o.spp > 1)
                std::printf("%dx%d at %d paths per pixel (%s): mean radiance %.4f, standard "
                            "error %.2g (%.2f%%)\n",
                            o.width, o.height, o.spp, strategyName.c_str(), mean / n,
                            std::sqrt(var) / n, 100.0 * std::sqrt(var) / mean);
            else
                std::printf("%dx%d at 1 path per pixel (%s): mean radiance %.4f (one path per "
                            "pixel measures no variance: use --spp 2 or more)\n",
                            o.width, o.height, strategyName.c_str(), mean / n);
        }
        if (photons > 0)
            tasks.attempt("photons.png", [&] {
                cg::Rng photonRng(flags.seed, 32);
                const PhotonMap map(tracePhotons(tracer, photons, photonRng), radius);
                const cg::ImageEstimate p = renderPhotons(tracer, map, o);
                cg::saveImage(p.mean, (out / "photons.png").string());
                std::printf("wrote %s: %zu photons stored from %d traced, radius %g m\n",
                            (out / "photons.png").c_str(), map.size(), photons, radius);
            });
        tasks.finish(); // exit code 2 naming what is left, once the pictures are written
        if (flags.study) runStudy(scene, out, flags.quiet);
    });
}
