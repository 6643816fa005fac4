// Lab 30-monte-carlo driver (given): estimates a few integrals with your estimators and prints
// each estimate with its standard error and z-score against the exact value, draws your
// hemisphere samplers and your inverted CDFs, and with --study measures how the error of each
// estimator falls with the number of samples.
//
//   tools/labs run 30-monte-carlo                     out/30-monte-carlo/hemispheres.png,
//                                                     histograms.png
//   tools/labs run 30-monte-carlo -- --samples 1000   estimates from fewer samples
//   tools/labs run 30-monte-carlo -- --study          also study.csv and study.png
#include "cg/cli.h"
#include "cg/plot.h"
#include "cg/task_survey.h"
#include "cg/timing.h"
#include "monte_carlo.h"
#include "pictures.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace mc;

namespace {

// Calls each task once on a trivial input, so a run lists every unwritten task; the driver then
// draws and estimates what the written tasks allow and names the rest.
cg::TaskSurvey surveyMonteCarloTasks() {
    cg::Rng rng(1);
    const Integrand one = [](double) { return 1.0; };
    const Sampler1D uniform{[](double u) { return u; }, [](double) { return 1.0; }};
    // clang-format off
    return cg::TaskSurvey("30-monte-carlo", {
        {"30.1", "the uniform estimator", [&] { estimateUniform(one, 0, 1, 1, rng); }},
        {"30.2", "the power density", [] { powerPdf(1, 0.5); }},
        {"30.2", "sampling the power density", [] { samplePower(1, 0.5); }},
        {"30.2", "the exponential density", [] { exponentialPdf(1, 0.5); }},
        {"30.2", "sampling the exponential density", [] { sampleExponential(1, 0.5); }},
        {"30.2", "the importance-sampled estimator",
         [&] { estimateImportance(one, uniform, 1, rng); }},
        {"30.3", "a uniform point on the disk", [] { sampleUniformDisk({0.5, 0.5}); }},
        {"30.3", "a uniform direction", [] { sampleUniformHemisphere({0.5, 0.5}); }},
        {"30.3", "the uniform density", [] { uniformHemispherePdf({0, 0, 1}); }},
        {"30.3", "a cosine-weighted direction", [] { sampleCosineHemisphere({0.5, 0.5}); }},
        {"30.3", "the cosine density", [] { cosineHemispherePdf({0, 0, 1}); }},
        {"30.4", "the balance heuristic", [] { balanceWeight(0.5, 1, 0.5, 1); }},
        {"30.4", "the mixture estimator",
         [&] { estimateMixture(one, uniform, uniform, 0.5, 1, rng); }},
        {"30.5", "compensated summation", [] { sumSamples(1, [](long) { return 1.0f; }); }},
    });
    // clang-format on
}

void report(const char* what, const cg::RunningStats& s, double exact) {
    std::printf("  %-46s %12.6f +- %-10.3g variance %-10.4g", what, s.mean(), s.standardError(),
                s.variance());
    // A zero-variance estimator's error bar is rounding noise: its z means nothing.
    if (s.standardError() > 1e-12 * std::abs(exact))
        std::printf(" z %+6.2f\n", cg::zScore(s, exact));
    else
        std::printf(" (zero variance: every sample is the integral)\n");
}

// The lab's running example: the integral of x^2 over [0, 1], which is 1/3, three ways.
const Integrand kSquare = [](double x) { return x * x; };
Sampler1D power(double k) {
    return {[k](double u) { return samplePower(k, u); }, [k](double x) { return powerPdf(k, x); }};
}

// Each estimate whose tasks are written; the rest are named at the end.
void printEstimates(int n, uint64_t seed, cg::TaskSurvey& tasks) {
    std::printf("estimates from %d samples each (exact value, then mean +- standard error):\n", n);
    cg::Rng rng(seed);
    const auto row = [&](const char* what, const std::function<cg::RunningStats()>& estimate,
                         double exact) {
        tasks.attempt(std::string("the estimate by ") + what,
                      [&] { report(what, estimate(), exact); });
    };
    std::printf(" integral of x^2 over [0, 1] = 1/3\n");
    row(
        "uniform samples", [&] { return estimateUniform(kSquare, 0, 1, n, rng); }, 1.0 / 3);
    row(
        "importance sampling with p = 2x",
        [&] { return estimateImportance(kSquare, power(1), n, rng); }, 1.0 / 3);
    row(
        "0.2 uniform + 0.8 p = 2x (balance heuristic)",
        [&] { return estimateMixture(kSquare, power(0), power(1), 0.2, n, rng); }, 1.0 / 3);
    row(
        "importance sampling with p = 3x^2 (exact fit)",
        [&] { return estimateImportance(kSquare, power(2), n, rng); }, 1.0 / 3);
    std::printf(" integral of x^(-3/4) over (0, 1] = 4: a heavy tail\n");
    const Integrand spike = [](double x) { return std::pow(x, -0.75); };
    row(
        "uniform samples (infinite variance)", [&] { return estimateUniform(spike, 0, 1, n, rng); },
        4);
    row(
        "importance sampling with p ~ x^(-0.7)",
        [&] { return estimateImportance(spike, power(-0.7), n, rng); }, 4);
    std::printf(" integral of cos(theta) over the hemisphere = pi\n");
    // Both samplers see the same uniform numbers.
    const auto directions = [&](glm::dvec3 (*sample)(glm::dvec2),
                                double (*pdf)(const glm::dvec3&)) {
        cg::Rng same = rng;
        cg::RunningStats stats;
        for (int i = 0; i < n; ++i) {
            const glm::dvec2 u(same.uniformDouble(), same.uniformDouble());
            const glm::dvec3 d = sample(u);
            stats.add(d.z / pdf(d));
        }
        return stats;
    };
    row(
        "uniform directions",
        [&] { return directions(sampleUniformHemisphere, uniformHemispherePdf); }, M_PI);
    row(
        "cosine-weighted directions",
        [&] { return directions(sampleCosineHemisphere, cosineHemispherePdf); }, M_PI);
    tasks.attempt("the sum of 1e8 samples", [] {
        const long many = 100000000;
        const double sum = sumSamples(many, [](long) { return 0.1f; });
        std::printf(" 1e8 samples of 0.1f summed: %.10g (exact %.10g)\n", sum, many * double(0.1f));
    });
}

// ---------------------------------------------------------------- the study

// Least-squares slope of log(y) against log(x).
double logLogSlope(const std::vector<double>& x, const std::vector<double>& y) {
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    const double n = double(x.size());
    for (size_t i = 0; i < x.size(); ++i) {
        const double lx = std::log(x[i]), ly = std::log(y[i]);
        sx += lx;
        sy += ly;
        sxx += lx * lx;
        sxy += lx * ly;
    }
    return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

void runStudy(const fs::path& out, uint64_t seed) {
    const int seeds = 40;
    struct Estimator {
        const char* name;
        std::function<cg::RunningStats(int n, cg::Rng& rng)> run;
    };
    const std::vector<Estimator> estimators = {
        {"uniform", [](int n, cg::Rng& r) { return estimateUniform(kSquare, 0, 1, n, r); }},
        {"importance p = 2x",
         [](int n, cg::Rng& r) { return estimateImportance(kSquare, power(1), n, r); }},
        {"mixture 0.2 uniform + 0.8 (2x)",
         [](int n, cg::Rng& r) { return estimateMixture(kSquare, power(0), power(1), 0.2, n, r); }},
    };
    cg::CsvTable csv({"estimator", "samples", "rmse", "predicted_rmse", "median_seconds"});
    cg::LogLogPlot plot("Error of three estimators of the integral of x^2 over [0, 1]", "samples N",
                        "RMSE over 40 seeds");
    std::printf("\nRMSE against the number of samples (40 seeds each):\n");
    std::vector<double> ns;
    for (int e = 4; e <= 16; ++e)
        ns.push_back(std::ldexp(1.0, e));
    for (const Estimator& est : estimators) {
        std::vector<double> rmse, predicted;
        for (double n : ns) {
            double squared = 0, variance = 0;
            for (int s = 0; s < seeds; ++s) {
                cg::Rng rng(seed + 1000 * uint64_t(s), 30);
                const cg::RunningStats st = est.run(int(n), rng);
                squared += (st.mean() - 1.0 / 3) * (st.mean() - 1.0 / 3);
                variance += st.varianceOfMean();
            }
            rmse.push_back(std::sqrt(squared / seeds));
            predicted.push_back(std::sqrt(variance / seeds)); // the estimators' own error bars
            cg::Rng rng(seed);
            const double t = cg::medianSeconds(5, [&] { est.run(int(n), rng); });
            csv.addRow({est.name, cg::CsvTable::number(n), cg::CsvTable::number(rmse.back()),
                        cg::CsvTable::number(predicted.back()), cg::CsvTable::number(t)});
        }
        std::printf("  %-32s fitted slope %+.3f (theory -0.5); RMSE at N = %g: %.3g\n", est.name,
                    logLogSlope(ns, rmse), ns.back(), rmse.back());
        plot.add(est.name, ns, rmse);
    }
    std::vector<double> guide;
    for (double n : ns)
        guide.push_back(0.5 / std::sqrt(n));
    plot.add("slope -1/2", ns, guide, true).colour = glm::vec3(0.5f);
    plot.setLegendCorner(cg::Corner::BottomLeft);
    cg::saveStudy(out, csv, {{"study.png", plot}});
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app("Probability and Monte Carlo integration (book chapter 30)", "30-monte-carlo");
    cg::CommonFlags flags;
    cg::addCommonFlags(app, flags, cg::kOut | cg::kSeed | cg::kStudy | cg::kQuiet);
    int samples = 100000;
    app.add_option("--samples", samples, "Samples per estimate")
        ->check(CLI::Range(1, 100000000))
        ->capture_default_str();

    return cg::runMain(app, argc, argv, [&] {
        cg::TaskSurvey tasks = surveyMonteCarloTasks();
        // Draw everything before writing anything.
        std::optional<cg::Canvas> hemispheres, histograms;
        tasks.attempt("hemispheres.png", [&] { hemispheres = hemispherePicture(); });
        tasks.attempt("histograms.png", [&] { histograms = histogramPicture(); });
        const fs::path out(flags.out);
        for (auto [canvas, name] : {std::pair{&hemispheres, "hemispheres.png"},
                                    std::pair{&histograms, "histograms.png"}}) {
            if (!*canvas) continue;
            (*canvas)->savePng((out / name).string(), kPicturePixelsPerMm);
            std::printf("wrote %s\n", (out / name).c_str());
        }
        printEstimates(samples, flags.seed, tasks);
        if (flags.study)
            tasks.attempt("study.csv and study.png", [&] { runStudy(out, flags.seed); });
        tasks.finish(); // exit code 2 naming what is left, once the pictures are written
    });
}
