// Lab 35-dynamics driver (given): runs the lab's scenes through your functions and draws them:
// key poses along a path, each integrator's orbit and spring, a rope dropped over a ball, and a
// ball bouncing to rest beside a thin wall. It prints each integrator's energy drift after 1e5
// steps; with --window it shows the rope falling; with --study it measures time step against
// error against time for the four integrators.
//
// clang-format off
//   tools/labs run 35-dynamics                          out/35-dynamics/*.png: seven pictures
//   tools/labs run 35-dynamics -- --window              the rope, live
//   tools/labs run 35-dynamics -- --integrator rk4      the rope and the bounce with RK4
//   tools/labs run 35-dynamics -- --steps-per-second 200 --restitution 0.8
//   tools/labs run 35-dynamics -- --keys labs/35-dynamics/data/glider.txt
//   tools/labs run 35-dynamics -- --study               also study.csv and three plots
// clang-format on
//
// Key-poses files: one key a line, "time x y z angle axis_x axis_y axis_z" (s, m, degrees),
// '#' starts a comment (scenes.h, readKeyPoses).
#include "cg/cli.h"
#include "cg/error.h"
#include "cg/image.h"
#include "cg/parallel.h"
#include "cg/plot.h"
#include "cg/task_survey.h"
#include "cg/timing.h"
#include "cg/viewer.h"
#include "dynamics.h"
#include "picture.h"
#include "scenes.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace dynamics;

namespace {

// Calls each task once on a trivial input, so a run lists every unwritten task; the driver then
// draws what the written tasks allow and names the rest.
cg::TaskSurvey surveyDynamicsTasks() {
    const std::vector<KeyPose> two = {{0, Vec3(0.0), Quat(1, 0, 0, 0)},
                                      {1, Vec3(1.0), Quat(1, 0, 0, 0)}};
    const Accelerations none = [](const State& s, std::vector<Vec3>& a) {
        a.assign(s.x.size(), Vec3(0.0));
    };
    static State one{{Vec3(0.0)}, {Vec3(0.0)}};
    static System heavy;
    heavy.mass = {1.0};
    static Vec3 x(0.0), v(0.0);
    // clang-format off
    return cg::TaskSurvey("35-dynamics", {
        {"35.1", "locating a key", [=] { locateKey(two, 0.5); }},
        {"35.1", "the pose between keys", [=] { keyPose(two, 0.5); }},
        {"35.2", "the spring force", [] { springForce({0, 1, 1, 1, 0}, Vec3(0.0), Vec3(1.0), Vec3(0.0), Vec3(0.0)); }},
        {"35.2", "the drag force", [] { dragForce(1, Vec3(1.0)); }},
        {"35.2", "the accelerations", [] { std::vector<Vec3> a; accelerations(heavy, one, a); }},
        {"35.3", "explicit Euler", [=] { explicitEuler(none, one, 0.1); }},
        {"35.3", "symplectic Euler", [=] { symplecticEuler(none, one, 0.1); }},
        {"35.4", "velocity Verlet", [=] { velocityVerlet(none, one, 0.1); }},
        {"35.5", "RK4", [=] { rk4(none, one, 0.1); }},
        {"35.6", "collisions with planes", [] { collidePlane({Vec3(0, 1, 0), 0}, {}, Vec3(0.0), x, v); }},
        {"35.6", "collisions with spheres", [] { collideSphere({Vec3(0, 5, 0), 1}, {}, x, v); }},
    });
    // clang-format on
}

const IntegratorInfo& integratorNamed(const std::string& name) {
    for (const IntegratorInfo& i : kIntegrators)
        if (name == i.name) return i;
    throw cg::InputError("--integrator " + name + ": not one of euler, symplectic-euler, verlet, "
                                                  "rk4");
}

// The rope's highest angular frequency, bounded from above (Gershgorin's circles on the
// stiffness matrix over the masses): omega_max^2 <= max over beads of 2 sum k / m.
double ropeOmegaBound(const World& w) {
    std::vector<double> k(w.system.mass.size(), 0.0);
    for (const Spring& s : w.system.springs) {
        k[s.a] += s.stiffness;
        k[s.b] += s.stiffness;
    }
    double worst = 0;
    for (std::size_t i = 0; i < k.size(); ++i)
        worst = std::max(worst, 2 * k[i] / w.system.mass[i]); // 0 for a pinned bead
    return std::sqrt(worst);
}

// ---------------------------------------------------------------- the energy drift

struct Drift {
    double end, largest; // |E - E_0| / |E_0| after the last step, and the largest on the way
};

Drift energyDrift(const World& w, Integrator method, double dt, long steps) {
    State s = w.start;
    const double e0 = energy(w.system, s);
    double largest = 0, now = 0;
    const Accelerations accel = [&](const State& q, std::vector<Vec3>& a) {
        accelerations(w.system, q, a);
    };
    for (long k = 0; k < steps; ++k) {
        step(method, accel, s, dt);
        now = std::fabs(energy(w.system, s) - e0) / std::fabs(e0);
        largest = std::max(largest, now);
    }
    return {now, largest};
}

// The drift of every integrator on the spring (dt = 0.01 s, omega dt = 0.01) and on the orbit
// (1000 steps a period), each over 1e5 steps.
void printDrifts() {
    constexpr long kSteps = 100000;
    std::vector<std::pair<Drift, Drift>> drifts; // all measured first: nothing printed half-way
    for (const IntegratorInfo& i : kIntegrators)
        drifts.emplace_back(energyDrift(oscillatorWorld(), i.method, 0.01, kSteps),
                            energyDrift(keplerWorld(0.5), i.method, 2 * M_PI / 1000, kSteps));
    std::printf("energy drift |E - E0| / |E0| after %ld steps (the largest on the way in "
                "brackets):\n%-18s %-26s %-26s\n",
                kSteps, "", "spring, dt = 0.01 s", "orbit, 1000 steps a period");
    for (std::size_t k = 0; k < drifts.size(); ++k) {
        const auto& [spring, orbit] = drifts[k];
        std::printf("%-18s %9.3g (%9.3g)      %9.3g (%9.3g)\n", kIntegrators[k].name, spring.end,
                    spring.largest, orbit.end, orbit.largest);
    }
}

// ---------------------------------------------------------------- the study

// One period of keplerWorld(0.5) (2 pi s) in N steps: the planet must be back at its start. The
// error is that distance (m), and the energy error the largest |E - E0| / |E0| on the way.
void runStudy(const fs::path& out, bool quiet) {
    const std::vector<int> stepCounts = {32, 64, 128, 256, 512, 1024, 2048, 4096, 8192, 16384};
    cg::CsvTable csv({"integrator", "steps", "dt_s", "position_error_m", "energy_error",
                      "seconds"});
    cg::LogLogPlot energyPlot("One orbit (e = 0.5) in N steps: the energy error",
                              "time step dt (s)", "largest |E - E0| / |E0| over the period");
    cg::LogLogPlot time("The same runs: energy error against time",
                        "time for one period (s, median of 5 runs)",
                        "largest |E - E0| / |E0| over the period");
    cg::LogLogPlot position("The same runs: how far from its start the planet ends",
                            "time step dt (s)", "distance from the start after one period (m)");
    const World w = keplerWorld(0.5);
    const Accelerations accel = [&](const State& q, std::vector<Vec3>& a) {
        accelerations(w.system, q, a);
    };
    if (!quiet)
        std::printf("\n%-17s %6s %10s | %11s %11s %11s\n", "integrator", "steps", "dt s",
                    "position m", "energy", "seconds");
    for (const IntegratorInfo& info : kIntegrators) {
        std::vector<double> dts, errs, energies, secs;
        for (int n : stepCounts) {
            const double dt = 2 * M_PI / n;
            State s = w.start;
            const double e0 = energy(w.system, s);
            double energyError = 0;
            for (int k = 0; k < n; ++k) {
                step(info.method, accel, s, dt);
                energyError = std::max(energyError, std::fabs(energy(w.system, s) - e0) / std::fabs(e0));
            }
            const double err = glm::distance(s.x[0], w.start.x[0]);
            volatile double sink = 0;
            const double seconds = cg::medianSeconds(5, [&] {
                State q = w.start;
                for (int k = 0; k < n; ++k)
                    step(info.method, accel, q, dt);
                sink = sink + q.x[0].x;
            });
            csv.addRow({info.name, std::to_string(n), cg::CsvTable::number(dt),
                        cg::CsvTable::number(err), cg::CsvTable::number(energyError),
                        cg::CsvTable::number(seconds)});
            dts.push_back(dt);
            errs.push_back(err);
            energies.push_back(energyError);
            secs.push_back(seconds);
            if (!quiet)
                std::printf("%-17s %6d %10.3g | %11.3g %11.3g %11.3g\n", info.name, n, dt, err,
                            energyError, seconds);
        }
        energyPlot.add(info.name, dts, energies);
        time.add(info.name, secs, energies);
        position.add(info.name, dts, errs);
    }
    energyPlot.setLegendCorner(cg::Corner::BottomRight);
    time.setLegendCorner(cg::Corner::TopRight);
    position.setLegendCorner(cg::Corner::BottomRight);
    cg::saveStudy(out, csv,
                  {{"study.png", energyPlot},
                   {"study_time.png", time},
                   {"study_position.png", position}});
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app("Key poses, particles, springs, collisions and ODE integrators (book chapter 35)",
                 "35-dynamics");
    cg::CommonFlags flags;
    cg::addCommonFlags(app, flags, cg::kOut | cg::kWindow | cg::kStudy | cg::kQuiet);
    std::string keysFile = std::string(CG_LAB_DATA_DIR) + "/glider.txt";
    std::string integratorName = "verlet";
    int stepsPerSecond = kRopeStepsPerSecond;
    double restitution = 0.3;
    std::vector<std::string> names;
    for (const IntegratorInfo& i : kIntegrators)
        names.push_back(i.name);
    app.add_option("--keys", keysFile, "Key-poses file: \"time x y z angle ax ay az\" a line");
    app.add_option("--integrator", integratorName, "The rope's and the bounce's integrator")
        ->check(CLI::IsMember(names));
    app.add_option("--steps-per-second", stepsPerSecond, "The rope's time steps per second")
        ->check(CLI::Range(10, 100000));
    app.add_option("--restitution", restitution, "The rope's coefficient of restitution")
        ->check(CLI::Range(0.0, 1.0));

    return cg::runMain(app, argc, argv, [&] {
        cg::TaskSurvey tasks = surveyDynamicsTasks();
        const std::vector<KeyPose> keys = readKeyPoses(keysFile);
        const IntegratorInfo& method = integratorNamed(integratorName);
        const World rope = ropeScene(restitution, stepsPerSecond);
        const double omegaDt = ropeOmegaBound(rope) / stepsPerSecond;
        if (method.method != Integrator::ExplicitEuler && omegaDt >= stabilityLimit(method.method)) {
            std::ostringstream m;
            m << "--steps-per-second " << stepsPerSecond << ": the rope's stiffest mode has omega "
              << "dt up to " << omegaDt << ", past " << method.name << "'s stability limit "
              << stabilityLimit(method.method) << " (§35.7); use at least "
              << int(std::ceil(ropeOmegaBound(rope) / stabilityLimit(method.method)))
              << " steps a second";
            throw cg::InputError(m.str());
        }

        std::map<std::string, cg::Canvas> pictures;
        tasks.attempt("keyposes.png", [&] { pictures.emplace("keyposes.png", keyPosesPicture(keys)); });
        for (const IntegratorInfo& i : kIntegrators)
            tasks.attempt(i.picture,
                          [&] { pictures.emplace(i.picture, integratorPicture(i.method)); });
        std::vector<State> frames;
        const bool ropeDrawn = tasks.attempt("particles.png", [&] {
            if (flags.window) {
                const int w = int(kPaperWidthMm * kPixelsPerMm), h = int(kPaperHeightMm * kPixelsPerMm);
                cg::showWhileRendering(
                    "35-dynamics: the rope, " + std::string(method.name), w, h,
                    [&](cg::ViewerSink& sink) {
                        auto show = [&](const std::vector<State>& sofar, const State& now) {
                            std::vector<State> shown = sofar;
                            shown.push_back(now);
                            sink.tileDone(ropePicture(rope, shown).render(kPixelsPerMm),
                                          cg::Tile{0, 0, w, h});
                        };
                        frames = ropeFrames(rope, method.method, stepsPerSecond, show);
                        sink.tileDone(ropePicture(rope, frames).render(kPixelsPerMm),
                                      cg::Tile{0, 0, w, h});
                    });
            } else {
                frames = ropeFrames(rope, method.method, stepsPerSecond);
            }
            pictures.emplace("particles.png", ropePicture(rope, frames));
        });
        if (!ropeDrawn && flags.window) tasks.skip("the rope's window", {"35.2", "35.6"});
        tasks.attempt("collisions.png", [&] {
            pictures.emplace("collisions.png", bouncePicture(bounceWorld(), method.method));
        });

        const fs::path out(flags.out);
        fs::create_directories(out);
        for (const auto& [name, canvas] : pictures) {
            canvas.savePng((out / name).string(), kPixelsPerMm);
            if (!flags.quiet) std::printf("wrote %s\n", (out / name).c_str());
        }
        if (!flags.quiet) tasks.attempt("the energy drift after 1e5 steps", printDrifts);
        if (flags.study)
            tasks.attempt("study.csv, study.png, study_time.png and study_position.png",
                          [&] { runStudy(out, flags.quiet); });
        tasks.finish(); // exit code 2 naming what is left, once the pictures are written
    });
}
