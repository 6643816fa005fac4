#include "cg/testing.h"
#include "cg/estimate_check.h"
#include "cg/paths.h"
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sstream>

namespace cg::testing {
namespace fs = std::filesystem;

std::string artifactDir() {
    // CTest sets CG_TEST_OUT; a test program run by hand writes beside the build's bin/
    // (build/test-output), never into the folder it was started from (the kit's source tree).
    const char* root = std::getenv("CG_TEST_OUT");
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    fs::path dir = root && *root ? fs::path(root)
                   : ec          ? fs::path("test-output")
                                 : exe.parent_path().parent_path() / "test-output";
    if (const auto* info = ::testing::UnitTest::GetInstance()->current_test_info())
        dir /= std::string(info->test_suite_name()) + "." + info->name();
    fs::create_directories(dir);
    return dir.string();
}

namespace {

const char* env(const char* name) {
    const char* v = std::getenv(name);
    return v && *v ? v : nullptr;
}

std::string currentTest() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    return info ? std::string(info->test_suite_name()) + "." + info->name() : "";
}

// A reference's path as the kit names it (tests/<lab>/ref/<name>.png), for the catalogue.
std::string kitRelative(const fs::path& p) {
    const fs::path root = fs::path(kitPath("")).lexically_normal();
    const std::string rel = p.lexically_normal().lexically_relative(root).generic_string();
    return rel.empty() || rel.rfind("..", 0) == 0 ? p.generic_string() : rel;
}

// The catalogue of image checks (CG_CHECKS_OUT, tools/labs checks): one JSON line per check,
// with what decides its verdict. The grader reads the committed catalogue (tests/<lab>/
// checks.json) and decides every image check itself from the picture a submission's test wrote,
// so neither a threshold nor a verdict is the submission's to state.
void catalogue(nlohmann::json entry) {
    entry["test"] = currentTest();
    std::ofstream(env("CG_CHECKS_OUT"), std::ios::app) << entry.dump() << "\n";
}

} // namespace

void expectMatchesReferenceIn(const std::string& refDir, const std::string& name,
                              const Image& output, const std::string& hint,
                              const CompareThresholds& t) {
    const fs::path ref = fs::path(refDir) / (name + ".png");
    if (env("CG_CHECKS_OUT"))
        catalogue({{"kind", "image"},
                   {"image", name},
                   {"ref", kitRelative(ref)},
                   {"fail_per_channel", t.failPerChannel},
                   {"max_fail_fraction", t.maxFailFraction},
                   {"hard_cap", t.hardCap}});
    if (const char* stage = env("CG_REFS_OUT")) {
        const bool hidden = fs::path(refDir).parent_path().filename() == "hidden";
        saveImage(output, (fs::path(stage) / (hidden ? "hidden" : "") / (name + ".png")).string());
        return;
    }
    if (env("CG_DEFER_IMAGES")) {
        // The grader's run: the picture and the hint only; the grader compares the picture
        // with a reference this process never sees.
        const fs::path dir = fs::path(artifactDir()) / name;
        fs::create_directories(dir);
        saveImage(output, (dir / "output.png").string());
        std::ofstream((dir / "hint.txt").string()) << hint;
        return;
    }
    if (!fs::exists(ref)) {
        ADD_FAILURE() << "missing reference image " << ref.string()
                      << " (the instructor makes it with: tools/labs refs <lab> --accept)";
        return;
    }
    const Image reference = loadImage(ref.string());
    const CompareResult r = compareImages(reference, output, t);
    // The grader asks for every image check's pictures (CG_ARTIFACTS_ALWAYS) for its report;
    // otherwise only a failing check leaves them.
    if (r.passed && !env("CG_ARTIFACTS_ALWAYS")) return;
    const fs::path dir = fs::path(artifactDir()) / name;
    fs::create_directories(dir);
    saveImage(output, (dir / "output.png").string());
    saveImage(reference, (dir / "reference.png").string());
    if (!r.sizeMismatch) writeDiffImage(reference, output, (dir / "diff.png").string());
    std::ofstream((dir / "compare.txt").string()) << (r.passed ? "pass" : "fail") << "\n"
                                                  << r.summary(t) << "\n"
                                                  << ref.string() << "\n";
    if (r.passed) return;
    ADD_FAILURE() << name << ": " << r.summary(t) << "; see "
                  << (dir / (r.sizeMismatch ? "output.png" : "diff.png")).string() << ". " << hint;
}

void expectConvergesToIn(const std::string& refDir, const std::string& name,
                         const EstimateRenderer& render, const StatisticalCheck& check,
                         const std::string& hint) {
    const fs::path ref = fs::path(refDir) / name;
    const EstimateCheckParams params{check.spp, check.referenceSpp, check.tileSize, check.zBound};
    if (env("CG_CHECKS_OUT"))
        catalogue({{"kind", "estimate"},
                   {"image", name},
                   {"ref", kitRelative(ref)},
                   {"spp", check.spp},
                   {"reference_spp", check.referenceSpp},
                   {"tile", check.tileSize},
                   {"z_bound", check.zBound}});
    if (const char* stage = env("CG_REFS_OUT")) {
        const bool quick = env("CG_REFS_QUICK") != nullptr;
        const bool hidden = fs::path(refDir).parent_path().filename() == "hidden";
        const fs::path base = fs::path(stage) / (hidden ? "hidden" : "") / name;
        if (fs::exists(base.string() + ".exr"))
            return; // a reference two checks share is rendered once, by the first
        fs::create_directories(base.parent_path());
        // The reference's seed differs from every test's, so the two are independent.
        const ImageEstimate refImage =
            render(quick ? check.spp : check.referenceSpp, check.seed + 0x5eed0000u);
        saveEstimate(refImage, base.string());
        saveImage(refImage.mean, base.string() + ".png");
        return;
    }
    if (env("CG_DEFER_IMAGES")) {
        // The grader's run: the estimate (mean and variance) and the hint only; the grader
        // z-tests it.
        const fs::path dir = fs::path(artifactDir()) / name;
        fs::create_directories(dir);
        saveEstimate(render(check.spp, check.seed), (dir / "output").string());
        std::ofstream((dir / "hint.txt").string()) << hint;
        return;
    }
    if (!fs::exists(ref.string() + ".exr") || !fs::exists(ref.string() + ".var.exr")) {
        ADD_FAILURE() << "missing converged reference " << ref.string() << ".exr (and .var.exr)"
                      << " (the instructor makes it with: tools/labs refs <lab> --accept)";
        return;
    }
    const ImageEstimate reference = loadEstimate(ref.string());
    const ImageEstimate output = render(check.spp, check.seed);
    if (output.mean.width != reference.mean.width || output.mean.height != reference.mean.height) {
        ADD_FAILURE() << name << ": the image is " << output.mean.width << " x "
                      << output.mean.height << ", the reference " << reference.mean.width << " x "
                      << reference.mean.height << ". " << hint;
        return;
    }
    const EstimateVerdict v = checkEstimate(output, reference, params);
    if (v.passed && !env("CG_ARTIFACTS_ALWAYS")) return;
    const fs::path dir = fs::path(artifactDir()) / name;
    fs::create_directories(dir);
    saveImage(output.mean, (dir / "output.png").string());
    saveImage(reference.mean, (dir / "reference.png").string());
    saveImage(zPicture(output, reference, params), (dir / "z.png").string());
    std::ofstream((dir / "compare.txt").string()) << (v.passed ? "pass" : "fail") << "\n"
                                                  << v.whole << "\n"
                                                  << v.worstTile << "\n";
    if (v.passed) return;
    ADD_FAILURE() << name << ": " << v.failure << "; see " << (dir / "z.png").string() << ". "
                  << hint;
}

} // namespace cg::testing
