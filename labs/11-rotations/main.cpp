// Lab 11-rotations driver (given): draws a pose strip through your slerp and a rigid motion
// through your interpolate, reports a few numbers from your conversions, and with --study
// measures how a million compositions of a small rotation drift from being a rotation, in float
// and double, as matrices and as quaternions, renormalized never or every so many steps.
//
//   tools/labs run 11-rotations                  pose_strip.png, rigid_motion.png (and .svg)
//   tools/labs run 11-rotations -- --poses 9     a longer pose strip
//   tools/labs run 11-rotations -- --study       also study.csv, study.png, study_cost.png
#include "cg/cli.h"
#include "cg/plot.h"
#include "cg/task_survey.h"
#include "pictures.h"
#include "rotations.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace rotations;

namespace {

// ---------------------------------------------------------------- the pictures

// The keys of the pose strip (the same as the test Images.Task4_PoseStrip): a slight tilt about
// x, and a turn of 2.6 radians about (0.2, 1, 0.3) stored with w < 0, as a file might hold it.
Quat stripKeyA() {
    return quatFromAxisAngle({{1, 0, 0}, 0.25});
}
Quat stripKeyB() {
    const Quat q = quatFromAxisAngle({glm::normalize(Vec3(0.2, 1, 0.3)), 2.6});
    return {-q.w, -q.x, -q.y, -q.z};
}

// Each picture whose tasks are written: the pose strip through slerp, the rigid motion through
// interpolate.
void writePictures(const fs::path& out, int poses, float pixelsPerMm, bool grid,
                   cg::TaskSurvey& tasks) {
    std::vector<std::pair<cg::Canvas, std::string>> drawn;
    tasks.attempt("pose_strip.png", [&] {
        std::vector<Mat3> strip;
        for (int i = 0; i < poses; ++i)
            strip.push_back(
                matrixFromQuat(slerp(stripKeyA(), stripKeyB(), double(i) / (poses - 1))));
        drawn.emplace_back(pictures::poseStrip(strip), "pose_strip");
    });
    tasks.attempt("rigid_motion.png", [&] {
        // The rigid motion of Images.Task5_RigidMotionTrail: seven poses, the pivot on a line.
        const Vec3 pivot(2, 0, 0);
        const RigidTransform a{quatFromAxisAngle({{0, 0, 1}, 0.2}), {-8, -1.2, 0}};
        const RigidTransform b{quatFromAxisAngle({glm::normalize(Vec3(0, 1, 0.4)), 2.8}),
                               {6, 0.8, 0.5}};
        std::vector<Mat3> rotations;
        std::vector<Vec3> translations;
        for (int i = 0; i < 7; ++i) {
            const RigidTransform m = interpolate(a, b, i / 6.0, pivot);
            rotations.push_back(matrixFromQuat(m.rotation));
            translations.push_back(m.translation);
        }
        drawn.emplace_back(pictures::motionTrail(rotations, translations, pivot), "rigid_motion");
    });
    for (const auto& [canvas, stem] : drawn) {
        cg::Canvas paper(canvas.widthMm(), canvas.heightMm());
        if (grid) paper.grid(5.0f, 2);
        for (const cg::Segment2& s : canvas.segments())
            paper.segment(s.a, s.b, s.colour, s.widthMm);
        paper.savePng((out / (stem + ".png")).string(), pixelsPerMm);
        paper.saveSvg((out / (stem + ".svg")).string());
        std::printf("wrote %s\n", (out / (stem + ".png")).c_str());
    }
}

// A few numbers from your functions, to read beside the handout: each line whose tasks are
// written.
void report(cg::TaskSurvey& tasks) {
    tasks.attempt("the slerp angles", [&] {
        const Quat a = stripKeyA(), b = stripKeyB();
        std::string angles;
        for (double t : {0.25, 0.5, 0.75, 1.0}) {
            const Quat s = slerp(a, b, t);
            const Quat r = multiply(Quat{a.w, -a.x, -a.y, -a.z}, s); // a* s: from a to s
            char one[48];
            std::snprintf(
                one, sizeof one, " %.2f: %.4f", t,
                2 * std::atan2(std::sqrt(r.x * r.x + r.y * r.y + r.z * r.z), std::fabs(r.w)));
            angles += one;
        }
        std::printf("slerp between the pose strip's keys: angle turned from the first key at "
                    "t =%s rad\n",
                    angles.c_str());
    });
    tasks.attempt("the Euler angles", [&] {
        const EulerAngles e = eulerFromMatrix(matrixFromQuat(stripKeyB()));
        std::printf("the second key as Euler angles: roll %.4f, pitch %.4f, yaw %.4f rad\n", e.roll,
                    e.pitch, e.yaw);
    });
    tasks.attempt("the axis and angle", [&] {
        const AxisAngle k = axisAngleFromMatrix(matrixFromQuat(stripKeyB()));
        std::printf("and as an axis and an angle: (%.4f, %.4f, %.4f), %.4f rad\n", k.axis.x,
                    k.axis.y, k.axis.z, k.angle);
    });
    tasks.attempt("the arcball drag", [&] {
        const Ball ball{{400, 300}, 200};
        const Quat drag = arcballRotation({400, 300}, {500, 300}, ball);
        std::printf("arcball, a drag from the centre half a radius right: q = (%.4f, %.4f, "
                    "%.4f, %.4f)\n",
                    drag.w, drag.x, drag.y, drag.z);
    });
}

// ---------------------------------------------------------------- the study

// The rotation composed over and over: 1e-3 radians about (1, 2, 3).
const Vec3 kStepAxis = glm::normalize(Vec3(1, 2, 3));
constexpr double kStepAngle = 1e-3;

// How far from a rotation: max |m^T m - I| for a matrix, | |q| - 1 | for a quaternion, worked
// out in long double so that the measurement adds no rounding of its own.
template <typename T> double drift(const Mat3T<T>& m) {
    using LM = glm::mat<3, 3, long double, glm::defaultp>;
    const LM l(m);
    const LM e = glm::transpose(l) * l - LM(1);
    long double worst = 0;
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r)
            worst = std::max(worst, std::fabs(e[c][r]));
    return double(worst);
}
template <typename T> double drift(const QuatT<T>& q) {
    const long double n = std::sqrt((long double)q.w * q.w + (long double)q.x * q.x +
                                    (long double)q.y * q.y + (long double)q.z * q.z);
    return double(std::fabs(n - 1));
}

// One representation in one precision: the step, one composition, one renormalization.
template <typename T> struct MatrixWay {
    using Value = Mat3T<T>;
    static Value identity() { return Value(T(1)); }
    static Value step() { return Value(matrixFromAxisAngle({kStepAxis, kStepAngle})); }
    static Value compose(const Value& s, const Value& m) { return s * m; }
    static Value renormalize(const Value& m) { return orthonormalize(m); }
    static Mat3 asMatrix(const Value& m) { return Mat3(m); }
    static constexpr const char* name = "matrix";
};
template <typename T> struct QuatWay {
    using Value = QuatT<T>;
    static Value identity() { return {}; }
    static Value step() {
        const Quat q = quatFromAxisAngle({kStepAxis, kStepAngle});
        return {T(q.w), T(q.x), T(q.y), T(q.z)};
    }
    static Value compose(const Value& s, const Value& q) { return multiply(s, q); }
    static Value renormalize(const Value& q) { return normalize(q); }
    static Mat3 asMatrix(const Value& q) {
        return matrixFromQuat(normalize(Quat{double(q.w), double(q.x), double(q.y), double(q.z)}));
    }
    static constexpr const char* name = "quaternion";
};

struct Measured {
    std::vector<double> worstSoFar; // at each checkpoint
    double worst = 0;               // over the whole run
    double last = 0;                // after the last composition
    double phase = 0;               // max entry of |R - exact|, the rotation's own error
    double ns = 0;                  // per composition, median of the timed runs
};

// Compositions 1, 2, 5, 10, 20, 50, ... up to `steps`.
std::vector<long> checkpoints(long steps) {
    std::vector<long> at;
    for (long d = 1; d <= steps; d *= 10)
        for (long k : {1L, 2L, 5L})
            if (k * d <= steps) at.push_back(k * d);
    if (at.back() != steps) at.push_back(steps);
    return at;
}

template <typename Way>
Measured measure(long steps, long period, int runs, const std::vector<long>& at) {
    using Value = typename Way::Value;
    const Value s = Way::step();
    Measured m;
    // The untimed run: drift after every composition (and renormalization, when one is due).
    Value v = Way::identity();
    size_t next = 0;
    for (long i = 1; i <= steps; ++i) {
        v = Way::compose(s, v);
        if (period > 0 && i % period == 0) v = Way::renormalize(v);
        m.worst = std::max(m.worst, drift(v));
        if (next < at.size() && at[next] == i) {
            m.worstSoFar.push_back(m.worst);
            ++next;
        }
    }
    m.last = drift(v);
    const Mat3 exact =
        matrixFromAxisAngle({kStepAxis, std::remainder(steps * kStepAngle, 2 * M_PI)});
    const Mat3 got = Way::asMatrix(v);
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r)
            m.phase = std::max(m.phase, std::fabs(got[c][r] - exact[c][r]));
    // The timed runs: the same loop with nothing measured inside it.
    std::vector<double> ns;
    volatile double sink = 0;
    for (int run = 0; run < runs; ++run) {
        const auto start = std::chrono::steady_clock::now();
        Value x = Way::identity();
        for (long i = 1; i <= steps; ++i) {
            x = Way::compose(s, x);
            if (period > 0 && i % period == 0) x = Way::renormalize(x);
        }
        const auto stop = std::chrono::steady_clock::now();
        sink = sink + drift(x);
        ns.push_back(std::chrono::duration<double, std::nano>(stop - start).count() / steps);
    }
    std::sort(ns.begin(), ns.end());
    m.ns = ns[ns.size() / 2];
    return m;
}

std::string periodName(long period) {
    return period == 0 ? "never" : std::to_string(period);
}

void runStudy(const fs::path& out, long steps, int runs, bool quiet) {
    const std::vector<long> periods = {0, 1000, 100, 10, 1};
    const std::vector<long> at = checkpoints(steps);
    struct Row {
        const char* precision;
        const char* representation;
        long period;
        Measured m;
    };
    std::vector<Row> rows;
    auto sweep = [&](auto way, const char* precision) {
        using Way = decltype(way);
        for (long p : periods) {
            if (!quiet)
                std::printf("  %s %s, renormalized %s...\n", precision, Way::name,
                            p == 0 ? "never" : ("every " + std::to_string(p)).c_str());
            rows.push_back({precision, Way::name, p, measure<Way>(steps, p, runs, at)});
        }
    };
    if (!quiet)
        std::printf("composing a rotation of %g rad %ld times (%d timed runs each):\n", kStepAngle,
                    steps, runs);
    sweep(MatrixWay<float>{}, "float");
    sweep(QuatWay<float>{}, "float");
    sweep(MatrixWay<double>{}, "double");
    sweep(QuatWay<double>{}, "double");

    std::printf("\n%-7s %-10s %-11s %12s %12s %14s %10s\n", "", "", "renormalize", "worst drift",
                "final drift", "|R - exact|", "ns/step");
    for (const Row& r : rows)
        std::printf("%-7s %-10s %-11s %12.3g %12.3g %14.3g %10.2f\n", r.precision, r.representation,
                    periodName(r.period).c_str(), r.m.worst, r.m.last, r.m.phase, r.m.ns);
    std::printf("(drift: max |R^T R - I| for matrices, | |q| - 1 | for quaternions)\n\n");

    cg::CsvTable csv({"precision", "representation", "renormalize_every", "steps", "worst_drift",
                      "final_drift", "final_error_vs_exact", "ns_per_step", "timed_runs"});
    for (const Row& r : rows)
        csv.addRow({r.precision, r.representation, periodName(r.period), std::to_string(steps),
                    cg::CsvTable::number(r.m.worst), cg::CsvTable::number(r.m.last),
                    cg::CsvTable::number(r.m.phase), cg::CsvTable::number(r.m.ns),
                    std::to_string(runs)});

    // Drift against the number of compositions: never renormalized (solid) and renormalized
    // every 100 steps (dashed), one colour per precision and representation.
    cg::LogLogPlot growth("Drift from a rotation while composing a 1e-3 rad turn", "compositions",
                          "worst drift so far");
    std::vector<double> x(at.begin(), at.end());
    int colour = 0;
    const glm::vec3 palette[4] = {{0.000f, 0.188f, 0.445f},
                                  {0.701f, 0.109f, 0.000f},
                                  {0.000f, 0.314f, 0.196f},
                                  {0.913f, 0.376f, 0.000f}};
    for (size_t i = 0; i < rows.size(); i += periods.size(), ++colour) {
        for (size_t j = 0; j < periods.size(); ++j) {
            const Row& r = rows[i + j];
            if (r.period != 0 && r.period != 100) continue;
            const std::string label =
                std::string(r.precision) + " " + r.representation +
                (r.period == 0 ? ", never renormalized" : ", renormalized every 100");
            cg::PlotSeries& s = growth.add(label, x, r.m.worstSoFar, r.period != 0);
            s.colour = palette[colour];
        }
    }
    growth.setYDecades({-17, 5}); // room above the curves, at the upper left, for the legend

    // The trade: time per composition against the worst drift, one point per period.
    cg::LogLogPlot cost("Cost against drift, renormalized never / 1000 / 100 / 10 / 1",
                        "ns per composition (median)", "worst drift over the run");
    colour = 0;
    for (size_t i = 0; i < rows.size(); i += periods.size(), ++colour) {
        std::vector<double> t, d;
        for (size_t j = 0; j < periods.size(); ++j) {
            t.push_back(rows[i + j].m.ns);
            d.push_back(rows[i + j].m.worst);
        }
        cg::PlotSeries& s =
            cost.add(std::string(rows[i].precision) + " " + rows[i].representation, t, d);
        s.colour = palette[colour];
    }
    cost.setYDecades({-17, 1});
    cost.setLegendCorner(cg::Corner::TopRight);

    // Everything is computed before anything is written.
    csv.save((out / "study.csv").string());
    growth.savePng((out / "study.png").string(), 900, 600);
    cost.savePng((out / "study_cost.png").string(), 900, 600);
    std::printf("wrote %s\nwrote %s\nwrote %s\n", (out / "study.csv").c_str(),
                (out / "study.png").c_str(), (out / "study_cost.png").c_str());
}

// Calls each task once on a trivial input, so a run lists every unwritten task; the driver then
// draws what the written tasks allow and names the rest.
cg::TaskSurvey surveyRotationTasks() {
    // clang-format off
    return cg::TaskSurvey("11-rotations", {
        {"11.1", "Euler angles to a matrix", [] { matrixFromEuler({}); }},
        {"11.1", "a matrix to Euler angles", [] { eulerFromMatrix(Mat3(1.0)); }},
        {"11.2", "Rodrigues' formula", [] { matrixFromAxisAngle({}); }},
        {"11.2", "a matrix to its axis and angle", [] { axisAngleFromMatrix(Mat3(1.0)); }},
        {"11.3", "the quaternion of an axis and angle", [] { quatFromAxisAngle({}); }},
        {"11.3", "the matrix of a quaternion", [] { matrixFromQuat({}); }},
        {"11.3", "the quaternion of a matrix", [] { quatFromMatrix(Mat3(1.0)); }},
        {"11.3", "the quaternion product", [] { multiply(Quat{}, Quat{}); }},
        {"11.4", "slerp", [] { slerp({}, {}, 0.5); }},
        {"11.5", "interpolate a rigid motion", [] { interpolate({}, {}, 0.5, Vec3(0)); }},
        {"11.6", "the arcball's sphere point", [] { arcballPoint({0, 0}, Ball{}); }},
        {"11.6", "the arcball's rotation", [] { arcballRotation({0, 0}, {0, 0}, Ball{}); }},
        {"11.7", "normalize a quaternion", [] { normalize(Quat{}); }},
        {"11.7", "orthonormalize a matrix", [] { orthonormalize(Mat3(1.0)); }},
    });
    // clang-format on
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app("Rotations in three dimensions (book chapter 11)", "11-rotations");
    cg::CommonFlags flags;
    cg::addCommonFlags(app, flags, cg::kOut | cg::kStudy | cg::kQuiet);
    int poses = 5;
    float pixelsPerMm = 2.0f;
    bool noGrid = false;
    long steps = 1000000;
    int runs = 5;
    app.add_option("--poses", poses, "Poses in the pose strip")
        ->check(CLI::Range(2, 12))
        ->capture_default_str();
    app.add_option("--ppm", pixelsPerMm, "PNG resolution in pixels per millimetre")
        ->check(CLI::Range(0.5f, 40.0f))
        ->capture_default_str();
    app.add_flag("--no-grid", noGrid, "Plain paper instead of graph paper");
    app.add_option("--steps", steps, "Compositions per run in the study")
        ->check(CLI::Range(10L, 100000000L))
        ->capture_default_str();
    app.add_option("--runs", runs, "Timed runs per variant in the study (the median is kept)")
        ->check(CLI::Range(1, 101))
        ->capture_default_str();

    return cg::runMain(app, argc, argv, [&] {
        cg::TaskSurvey tasks = surveyRotationTasks();
        const fs::path out(flags.out);
        report(tasks);
        writePictures(out, poses, pixelsPerMm, !noGrid, tasks);
        if (flags.study)
            tasks.attempt("study.csv, study.png and study_cost.png",
                          [&] { runStudy(out, steps, runs, flags.quiet); });
        tasks.finish(); // exit code 2 naming what is left, once the pictures are written
    });
}
