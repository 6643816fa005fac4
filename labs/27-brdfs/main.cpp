// Lab 27-brdfs driver (given): renders the sphere gallery (one sphere per model, lit by a sun
// and a sky, sampled with your importance sampling), prints each model's white-furnace albedo
// (the fraction of light it reflects) at a few incident angles, and with --study measures how
// the error of the albedo's estimate falls with time when the directions come from the model's
// own importance sampling, from the cosine density or uniformly.
//
//   tools/labs run 27-brdfs                        out/27-brdfs/gallery.png (gallery-written.png
//                                                  with the written models' spheres, before)
//   tools/labs run 27-brdfs -- --roughness 0.1     shinier (every model at once)
//   tools/labs run 27-brdfs -- --study             also study.csv and study.png
#include "cg/cli.h"
#include "cg/error.h"
#include "cg/image.h"
#include "cg/plot.h"
#include "cg/rng.h"
#include "cg/stats.h"
#include "cg/task_survey.h"
#include "cg/timing.h"
#include "gallery.h"
#include "material.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace brdf;

namespace {

// Calls each task once on a trivial input, so a run lists every unwritten task.
cg::TaskSurvey surveyBrdfTasks() {
    const glm::dvec3 n(0, 0, 1);
    // clang-format off
    return cg::TaskSurvey("27-brdfs", {
        {"27.1", "the Lambertian BRDF", [&] { lambertian(1, n, n); }},
        {"27.1", "uniform directions", [] { sampleUniform({0.5, 0.5}); }},
        {"27.1", "the uniform density", [&] { uniformPdf(n); }},
        {"27.1", "cosine-weighted directions", [] { sampleCosine({0.5, 0.5}); }},
        {"27.1", "the cosine density", [&] { cosinePdf(n); }},
        {"27.2", "normalized Phong", [&] { phong(10, n, n); }},
        {"27.2", "sampling the Phong lobe", [&] { samplePhong(10, n, {0.5, 0.5}); }},
        {"27.2", "the Phong density", [&] { phongPdf(10, n, n); }},
        {"27.2", "normalized Blinn-Phong", [&] { blinnPhong(10, n, n); }},
        {"27.2", "sampling Blinn-Phong", [&] { sampleBlinnPhong(10, n, {0.5, 0.5}); }},
        {"27.2", "the Blinn-Phong density", [&] { blinnPhongPdf(10, n, n); }},
        {"27.3", "the GGX distribution", [&] { ggxD(0.5, n); }},
        {"27.3", "Smith's masking", [&] { smithG1(0.5, n); }},
        {"27.3", "the Cook-Torrance BRDF", [&] { cookTorrance(0.5, 1, n, n); }},
        {"27.3", "sampling GGX", [&] { sampleGgx(0.5, n, {0.5, 0.5}); }},
        {"27.3", "the GGX density", [&] { ggxPdf(0.5, n, n); }},
        {"27.4", "the Oren-Nayar BRDF", [&] { orenNayar(1, 0.5, n, n); }},
    });
    // clang-format on
}

// The white furnace: the albedo of m seen from the incident angle thetaO, the integral of
// f cos over the hemisphere, estimated from n directions drawn by `sample` with density `pdf`.
using Sampler = std::function<glm::dvec3(const Material&, const glm::dvec3& wo, glm::dvec2 u)>;
using Density = std::function<double(const Material&, const glm::dvec3& wo, const glm::dvec3&)>;
cg::RunningStats furnace(const Material& m, double thetaO, int n, cg::Rng& rng, const Sampler& draw,
                         const Density& density) {
    const glm::dvec3 wo(std::sin(thetaO), 0.0, std::cos(thetaO));
    cg::RunningStats s;
    for (int i = 0; i < n; ++i) {
        const glm::dvec2 u(rng.uniformDouble(), rng.uniformDouble());
        const glm::dvec3 wi = draw(m, wo, u);
        const double p = density(m, wo, wi);
        s.add(p > 0 ? evaluate(m, wi, wo) * wi.z / p : 0.0);
    }
    return s;
}

struct Strategy {
    const char* name;
    Sampler draw;
    Density density;
};
const std::vector<Strategy>& strategies() {
    static const std::vector<Strategy> all = {
        {"importance", sample, pdf},
        {"cosine", [](const Material&, const glm::dvec3&, glm::dvec2 u) { return sampleCosine(u); },
         [](const Material&, const glm::dvec3&, const glm::dvec3& wi) { return cosinePdf(wi); }},
        {"uniform",
         [](const Material&, const glm::dvec3&, glm::dvec2 u) { return sampleUniform(u); },
         [](const Material&, const glm::dvec3&, const glm::dvec3& wi) { return uniformPdf(wi); }},
    };
    return all;
}

// The tasks a model's sphere needs: its BRDF and its sampling (Oren-Nayar samples Task 27.1's
// cosine density).
std::vector<std::string> modelTasks(Model model) {
    switch (model) {
    case Model::Lambertian:
        return {"27.1"};
    case Model::Phong:
    case Model::BlinnPhong:
        return {"27.2"};
    case Model::CookTorrance:
        return {"27.3"};
    case Model::OrenNayar:
        return {"27.4", "27.1"};
    }
    return {};
}

Material white(Model model, double roughness) {
    return Material{model, 1.0, roughness, 1.0};
}

void printAlbedos(double roughness, uint64_t seed, cg::TaskSurvey& tasks) {
    std::printf("white-furnace albedo (albedo 1, f0 1, roughness %g; 100000 importance samples "
                "each, mean +- standard error):\n",
                roughness);
    std::printf("  %-14s %18s %18s %18s %18s\n", "model", "0 deg", "45 deg", "80 deg", "89 deg");
    for (Model model : allModels())
        tasks.attempt(std::string("the albedo of ") + modelName(model), [&] {
            std::string line;
            char cell[64];
            for (double degrees : {0.0, 45.0, 80.0, 89.0}) {
                cg::Rng rng(seed, 27);
                const cg::RunningStats s = furnace(white(model, roughness), degrees * M_PI / 180,
                                                   100000, rng, sample, pdf);
                std::snprintf(cell, sizeof cell, " %10.5f +- %-6.1g", s.mean(), s.standardError());
                line += cell;
            }
            std::printf("  %-14s%s\n", modelName(model), line.c_str());
        });
}

// ---------------------------------------------------------------- the study

// For each model, the albedo at 45 degrees estimated three ways: RMSE over seeds against a
// converged importance-sampled value, and the median time of one estimate, as N grows.
void runStudy(const fs::path& out, double roughness, uint64_t seed) {
    const int seeds = 16;
    const double thetaO = M_PI / 4;
    cg::CsvTable csv(
        {"model", "strategy", "samples", "rmse", "variance_per_sample", "median_seconds"});
    cg::LogLogPlot plot("White-furnace albedo at 45 degrees: error against time", "seconds",
                        "RMSE over 16 seeds");
    std::printf("\nvariance per sample of the albedo at 45 degrees (roughness %g):\n", roughness);
    std::printf("  %-14s %14s %14s %14s\n", "model", "importance", "cosine", "uniform");
    // One colour per model, darker for the cosine density and paler for uniform directions.
    const glm::vec3 palette[] = {{0.85f, 0.3f, 0.1f},
                                 {0.1f, 0.35f, 0.85f},
                                 {0.1f, 0.6f, 0.2f},
                                 {0.75f, 0.55f, 0.0f},
                                 {0.55f, 0.2f, 0.75f}};
    const float shade[] = {1.0f, 0.55f, 0.3f};
    for (Model model : allModels()) {
        const Material m = white(model, roughness);
        cg::Rng converged(seed + 99, 27);
        const double exact = furnace(m, thetaO, 1 << 21, converged, sample, pdf).mean();
        std::string row;
        for (size_t k = 0; k < strategies().size(); ++k) {
            const Strategy& s = strategies()[k];
            std::vector<double> times, rmse;
            double perSample = 0;
            for (int e = 6; e <= 14; e += 2) {
                const int n = 1 << e;
                double squared = 0;
                for (int j = 0; j < seeds; ++j) {
                    cg::Rng rng(seed + 1000 * uint64_t(j), 27);
                    const cg::RunningStats st = furnace(m, thetaO, n, rng, s.draw, s.density);
                    squared += (st.mean() - exact) * (st.mean() - exact);
                    perSample = st.variance();
                }
                cg::Rng rng(seed);
                const double t =
                    cg::medianSeconds(5, [&] { furnace(m, thetaO, n, rng, s.draw, s.density); });
                times.push_back(t);
                // 0 for a zero-variance estimator (Lambertian by its cosine): left off the log
                // axes.
                rmse.push_back(std::sqrt(squared / seeds));
                csv.addRow({modelName(model), s.name, cg::CsvTable::number(n),
                            cg::CsvTable::number(rmse.back()), cg::CsvTable::number(perSample),
                            cg::CsvTable::number(t)});
            }
            char cell[32];
            std::snprintf(cell, sizeof cell, " %14.4g", perSample);
            row += cell;
            const glm::vec3 base = palette[int(model) % 5];
            plot.add(std::string(modelName(model)) + ", " + s.name, times, rmse).colour =
                base * shade[k] + glm::vec3(1.0f - shade[k]) * (k == 2 ? 0.7f : 0.0f);
        }
        std::printf("  %-14s%s\n", modelName(model), row.c_str());
    }
    plot.setXDecades({-6, 0}); // room right of the lines for the legend
    plot.setYDecades({-4, 0});
    plot.setLegendCorner(cg::Corner::TopRight);
    csv.save((out / "study.csv").string());
    plot.savePng((out / "study.png").string(), 900, 640);
    std::printf("wrote %s\nwrote %s\n", (out / "study.csv").c_str(), (out / "study.png").c_str());
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app("Materials and scattering: BRDFs and their sampling (book chapter 27)",
                 "27-brdfs");
    cg::CommonFlags flags;
    flags.width = 320;
    flags.spp = 64;
    cg::addCommonFlags(app, flags,
                       cg::kOut | cg::kWidth | cg::kSpp | cg::kSeed | cg::kStudy | cg::kQuiet);
    // CLI::Range would print its bounds as 0.000000: say them as they are.
    const CLI::Validator roughnessRange(
        [](std::string& text) -> std::string {
            double value = 0;
            const std::string why = cg::numberProblem(text, value);
            if (!why.empty()) return why;
            return value >= 1e-4 && value <= 1 ? "" : "a roughness from 1e-4 to 1, not " + text;
        },
        "1e-4..1");
    double roughness = 0.3;
    app.add_option("--roughness", roughness, "Every model's roughness, 1e-4 (a mirror) to 1")
        ->check(roughnessRange)
        ->capture_default_str();

    return cg::runMain(app, argc, argv, [&] {
        if (flags.width < 8)
            throw cg::InputError(
                "--width: at least 8 pixels (the gallery is width / 4 high), not " +
                std::to_string(flags.width));
        cg::TaskSurvey tasks = surveyBrdfTasks();
        // The spheres whose models are written: all five in gallery.png, or those there are in
        // gallery-written.png while some task is left.
        std::vector<Material> written;
        std::vector<std::string> missing;
        for (const Material& m : galleryMaterials(roughness)) {
            const std::vector<std::string> needs = modelTasks(m.model);
            if (tasks.written(needs))
                written.push_back(m);
            else
                missing.insert(missing.end(), needs.begin(), needs.end());
        }
        const std::string name = missing.empty() ? "gallery.png" : "gallery-written.png";
        if (!missing.empty()) tasks.skip("gallery.png", missing);
        std::optional<cg::Image> gallery;
        if (!written.empty())
            tasks.attempt(name, [&] {
                gallery = renderGallery(written, flags.width, flags.width / 4, flags.spp,
                                        flags.seed, flags.quiet)
                              .mean;
            });
        const fs::path out(flags.out);
        if (gallery) {
            cg::saveImage(*gallery, (out / name).string());
            std::printf("wrote %s\n", (out / name).c_str());
        }
        printAlbedos(roughness, flags.seed, tasks);
        if (flags.study)
            tasks.attempt("study.csv and study.png", [&] { runStudy(out, roughness, flags.seed); });
        tasks.finish();
    });
}
