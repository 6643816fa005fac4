// Test support shared by every lab's tests (library cg_test, GoogleTest).
#pragma once
#include "cg/compare.h"
#include "cg/error.h"
#include "cg/image.h"
#include "cg/stats.h"
#include "cg/todo.h"
#include <cstdint>
#include <exception>
#include <functional>
#include <gtest/gtest.h>
#include <string>

namespace cg::testing {

// Where a failing test leaves its pictures: $CG_TEST_OUT/<Suite.Test>/ (created on demand);
// without CG_TEST_OUT, build/test-output/<Suite.Test>/ beside the program's bin/.
std::string artifactDir();

// Compares `output` with <refDir>/<name>.png and fails the current test with the metric, the
// threshold, `hint` (the likely mistake and the section to reread) and the path of diff.png.
// A missing reference fails; it never passes by default. With CG_REFS_OUT set (the instructor's
// `tools/labs refs`), writes the image there as <name>.png instead and checks nothing (as
// hidden/<name>.png for the hidden variants' references in tests/<lab>/hidden/ref/).
void expectMatchesReferenceIn(const std::string& refDir, const std::string& name,
                              const Image& output, const std::string& hint,
                              const CompareThresholds& thresholds);

// A Monte Carlo image test (common/README.md, "Tests and grading"): never pixel for pixel, a z-test of the estimate's mean
// against a converged reference, over the whole image and over tiles.
struct StatisticalCheck {
    int spp = 16;             // samples per pixel of the image under test
    int referenceSpp = 4096;  // of the converged reference (tools/labs refs)
    uint64_t seed = 1;        // of the image under test; the reference uses another
    int tileSize = 8;         // pixels
    double zBound = 5.0;      // |z| must stay below this everywhere
};
using EstimateRenderer = std::function<ImageEstimate(int spp, uint64_t seed)>;

// Renders render(check.spp, check.seed) and z-tests it against <refDir>/<name>.exr (the mean)
// and <name>.var.exr (its variance), each pixel's variance at least the reference's scaled to
// check.spp (so the reference must have been made at check.referenceSpp). On failure the message gives the worst z, where it is,
// and how far off the mean is, and the artifacts are output.png, reference.png and z.png (each
// tile red where the image is too bright, blue where too dark, full colour at |z| = bound).
// A missing reference fails. With CG_REFS_OUT set (tools/labs refs), renders the converged
// reference at check.referenceSpp instead, with a seed of its own, and writes <name>.exr,
// <name>.var.exr and a preview <name>.png there; with CG_REFS_QUICK also set (the suite's
// check that every reference has its test), at check.spp.
void expectConvergesToIn(const std::string& refDir, const std::string& name,
                         const EstimateRenderer& render, const StatisticalCheck& check,
                         const std::string& hint);

// The path of the lab's driver built from the same flavour as this test binary (the build
// generates it per test binary; mutants use the solution's driver).
std::string labDriverPath();

// Runs the lab's driver with `args` (after --quiet), its standard output discarded; returns
// its exit code (128 + the signal if it was killed) and puts what it wrote on stderr in `err`.
// For the checks that a driver refuses bad input with one line and exit code 1.
int runLabDriver(const std::string& args, std::string& err);

// Expects f() to refuse its input: to throw cg::InputError with a one-line message that
// mentions `words` (any message, if empty). cg::NotImplemented passes through, so a starter's
// test says "not implemented" rather than "accepted". `why` names the input in the failure.
template <typename F>
void expectRefused(F f, const std::string& words, const std::string& why) {
    try {
        f();
        ADD_FAILURE() << "accepted: " << why;
    } catch (const cg::NotImplemented&) {
        throw;
    } catch (const cg::InputError& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find(words), std::string::npos)
            << "the message should mention '" << words << "'; got: " << m;
        EXPECT_EQ(m.find('\n'), std::string::npos) << "one line, please: " << m;
    } catch (const std::exception& e) {
        ADD_FAILURE() << "threw something other than cg::InputError (" << e.what() << "): " << why;
    }
}
template <typename F> void expectRefused(F f, const std::string& why) {
    expectRefused(f, "", why);
}

} // namespace cg::testing

#ifdef CG_LAB_REF_DIR
namespace cg::testing {
// The lab's thresholds, from "image_thresholds" in tests/<lab>/rubric.json (the build passes
// them in); the framework's defaults where the rubric gives none.
inline CompareThresholds labThresholds() {
    CompareThresholds t;
#ifdef CG_LAB_FAIL_PER_CHANNEL
    t.failPerChannel = CG_LAB_FAIL_PER_CHANNEL;
#endif
#ifdef CG_LAB_MAX_FAIL_FRACTION
    t.maxFailFraction = CG_LAB_MAX_FAIL_FRACTION;
#endif
#ifdef CG_LAB_HARD_CAP
    t.hardCap = CG_LAB_HARD_CAP;
#endif
    return t;
}

inline void expectConvergesTo(const std::string& name, const EstimateRenderer& render,
                              const StatisticalCheck& check, const std::string& hint) {
    expectConvergesToIn(CG_LAB_REF_DIR, name, render, check, hint);
}

// The current lab's references live in tests/<lab>/ref/.
inline void expectMatchesReference(const std::string& name, const Image& output,
                                   const std::string& hint,
                                   const CompareThresholds& thresholds = labThresholds()) {
    expectMatchesReferenceIn(CG_LAB_REF_DIR, name, output, hint, thresholds);
}
} // namespace cg::testing
#endif
