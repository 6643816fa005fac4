// cg-compare A B: the grader's own image comparison, for students and for tools/labs.
// Exit code 0: the images match within the thresholds; 1: they differ; 2: one is unreadable.
//
// cg-compare --estimate REF OUT: the z-test of a Monte Carlo estimate (OUT.exr and OUT.var.exr)
// against a converged reference (REF.exr, REF.var.exr), as the tests run it (cg/estimate_check.h);
// with --pictures DIR it leaves output.png, reference.png and z.png there.
//
// cg-compare --batch: one comparison per line of standard input (its arguments separated by
// tabs); for each, one line out: the exit code, a tab, the verdict. The grader's way to decide
// all of a submission's pictures in one process (loading OpenImageIO costs about 0.2 s).
#include "cg/compare.h"
#include "cg/cli.h"
#include "cg/error.h"
#include "cg/estimate_check.h"
#include <filesystem>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace {

int compareEstimates(const std::string& reference, const std::string& output,
                     const cg::EstimateCheckParams& params, const std::string& pictures) {
    cg::ImageEstimate ref, out;
    try {
        ref = cg::loadEstimate(reference);
        out = cg::loadEstimate(output);
    } catch (const std::exception& e) {
        std::cerr << "cg-compare: " << e.what() << "\n";
        return 2;
    }
    if (out.mean.width != ref.mean.width || out.mean.height != ref.mean.height ||
        out.variance.width != ref.mean.width || out.variance.height != ref.mean.height) {
        std::cout << output << ": the image is " << out.mean.width << " x " << out.mean.height
                  << ", the reference " << ref.mean.width << " x " << ref.mean.height << "\n";
        return 1;
    }
    const cg::EstimateVerdict v = cg::checkEstimate(out, ref, params);
    std::cout << output << ": " << (v.passed ? v.whole : v.failure) << "\n" << v.worstTile << "\n";
    if (!pictures.empty()) {
        std::filesystem::create_directories(pictures);
        cg::saveImage(out.mean, pictures + "/output.png");
        cg::saveImage(ref.mean, pictures + "/reference.png");
        cg::saveImage(cg::zPicture(out, ref, params), pictures + "/z.png");
    }
    return v.passed ? 0 : 1;
}

} // namespace

int compareOnce(int argc, char** argv) {
    CLI::App app("Compare two images as the grader does", "cg-compare");
    std::string reference, output, diff, pictures;
    cg::CompareThresholds t;
    bool estimate = false;
    cg::EstimateCheckParams params;
    app.add_option("reference", reference, "Reference image (with --estimate: its base name)")
        ->required();
    app.add_option("output", output, "Image to check (with --estimate: its base name)")->required();
    app.add_option("--fail", t.failPerChannel, "Per-channel error a pixel may have")
        ->capture_default_str();
    app.add_option("--fraction", t.maxFailFraction, "Fraction of pixels allowed to fail")
        ->capture_default_str();
    app.add_option("--cap", t.hardCap, "Largest error allowed anywhere")->capture_default_str();
    app.add_option("--diff", diff, "Write the difference picture here when they differ");
    app.add_flag("--estimate", estimate,
                 "Z-test a Monte Carlo estimate (BASE.exr, BASE.var.exr) against a converged one");
    app.add_option("--spp", params.spp, "With --estimate: samples per pixel of OUTPUT")
        ->check(CLI::PositiveNumber)
        ->capture_default_str();
    app.add_option("--reference-spp", params.referenceSpp, "With --estimate: of REFERENCE")
        ->check(CLI::PositiveNumber)
        ->capture_default_str();
    app.add_option("--tile", params.tileSize, "With --estimate: tile size in pixels")
        ->check(CLI::PositiveNumber)
        ->capture_default_str();
    app.add_option("--bound", params.zBound, "With --estimate: the bound on |z|")
        ->check(CLI::PositiveNumber)
        ->capture_default_str();
    bool batch = false;
    app.add_flag("--batch", batch, "Compare the pairs given one per line on standard input");
    app.add_option("--pictures", pictures,
                   "With --estimate: write output.png, reference.png and z.png here");
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e) == 0 ? 0 : 2;
    }
    if (batch) {
        std::cerr << "cg-compare: --batch takes no other arguments\n";
        return 2;
    }
    if (estimate) return compareEstimates(reference, output, params, pictures);
    cg::Image a, b;
    try {
        a = cg::loadImage(reference);
        b = cg::loadImage(output);
    } catch (const std::exception& e) {
        std::cerr << "cg-compare: " << e.what() << "\n";
        return 2;
    }
    const cg::CompareResult r = cg::compareImages(a, b, t);
    std::cout << output << ": " << r.summary(t) << "\n";
    if (!r.passed && !diff.empty() && !r.sizeMismatch) {
        cg::writeDiffImage(a, b, diff);
        std::cout << "difference written to " << diff << "\n";
    }
    return r.passed ? 0 : 1;
}

int main(int argc, char** argv) {
    if (!(argc == 2 && std::string(argv[1]) == "--batch")) return compareOnce(argc, argv);
    std::string line;
    while (std::getline(std::cin, line)) {
        std::vector<std::string> args{"cg-compare"};
        std::stringstream fields(line);
        for (std::string f; std::getline(fields, f, '\t');)
            args.push_back(f);
        std::vector<char*> ptrs;
        for (std::string& a : args)
            ptrs.push_back(a.data());
        std::ostringstream out, err;
        std::streambuf* oldOut = std::cout.rdbuf(out.rdbuf());
        std::streambuf* oldErr = std::cerr.rdbuf(err.rdbuf());
        int rc = 2;
        try {
            rc = compareOnce(int(ptrs.size()), ptrs.data());
        } catch (const std::exception& e) {
            err << "cg-compare: " << e.what();
        }
        std::cout.rdbuf(oldOut);
        std::cerr.rdbuf(oldErr);
        std::string verdict = rc == 2 ? err.str() : out.str();
        verdict = verdict.substr(0, verdict.find('\n'));
        std::cout << rc << "\t" << verdict << std::endl;
    }
    return 0;
}
