// Lab 21-manipulators driver (given): replays a script of mouse or touch events through your
// manipulators and draws what they did; draws the trackball's drift against the arcball's on a
// closed drag, and Unicam's pan, dolly and orbit. With --window the same interactor takes the
// live mouse; with --study it measures the drift against the number of steps in the drag.
//
// clang-format off
//   tools/labs run 21-manipulators                  out/21-manipulators/*.png
//   tools/labs run 21-manipulators -- --window      turn the object with the mouse
//   tools/labs run 21-manipulators -- --script labs/21-manipulators/data/pinch.txt --window
//   tools/labs run 21-manipulators -- --steps 16    the drift picture's drag in 16 moves
//   tools/labs run 21-manipulators -- --study       also study.csv, study.png
// clang-format on
//
// Scripts: interactor.h gives the format; labs/21-manipulators/data/ has one per tool.
#include "cg/cli.h"
#include "cg/error.h"
#include "cg/gl_live.h"
#include "cg/plot.h"
#include "cg/task_survey.h"
#include "cg/timing.h"
#include "interactor.h"
#include "pictures.h"

#include <glm/geometric.hpp>
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace manip;

namespace {

constexpr double kDriftShare = 0.6; // the drift picture's circle: 0.6 of the ball's radius

// Calls each task once on a trivial input, so a run lists every unwritten task; the driver then
// draws what the written tasks allow and names the rest.
cg::TaskSurvey surveyTasks() {
    const Ball ball{{100, 100}, 50};
    const View view = emptyScript(Tool::Unicam).view;
    // clang-format off
    return cg::TaskSurvey("21-manipulators", {
        {"21.1", "two fingers", [] { touchSimilarity({0, 0}, {1, 0}, {0, 0}, {0, 1}); }},
        {"21.2", "the ball's point", [&] { ballPoint({110, 90}, ball); }},
        {"21.2", "the trackball", [&] { trackballRotation({100, 100}, {110, 90}, ball); }},
        {"21.3", "the arcball", [&] { arcballRotation({100, 100}, {110, 90}, ball); }},
        {"21.4", "the constraint to an axis", [] { constrainToAxis({0, 0, 1}, {0, 1, 0}); }},
        {"21.4", "the nearest axis", [] { nearestAxis({0, 0, 1}, {{0, 1, 0}}); }},
        {"21.4", "the constrained arcball",
         [&] { constrainedArcballRotation({100, 100}, {110, 90}, ball, {0, 1, 0}); }},
        {"21.5", "Unicam's pan", [&] { unicamPan(view, {0, 0, 0}, {10, 10}, {20, 10}); }},
        {"21.5", "Unicam's dolly", [&] { unicamDolly(view, {0, 0, 0}, {10, 10}, {10, 0}); }},
        {"21.6", "Unicam's orbit", [&] { unicamOrbit(view, {0, 0, 0}, {10, 10}, {20, 10}); }},
    });
    // clang-format on
}

// The tasks a script's tool replays through (for the window, when it cannot open).
std::vector<std::string> tasksOf(Tool tool) {
    switch (tool) {
    case Tool::Touch: return {"21.1"};
    case Tool::Trackball: return {"21.2"};
    case Tool::Arcball: return {"21.2", "21.3"};
    case Tool::Constrained: return {"21.2", "21.4"};
    case Tool::Unicam: return {"21.5", "21.6"};
    }
    return {};
}

// The rotation's angle in degrees, the way drift is reported: 2 acos |w| of the unit quaternion,
// by atan2 so that angles near 0 keep their digits.
double degrees(const Quat& q) {
    const double s = std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z);
    return 2 * std::atan2(s, std::fabs(q.w)) * 180 / M_PI;
}

// The net rotation of the closed drag around `share` of the ball's radius in `steps` moves.
Quat afterClosedDrag(Tool tool, double share, int steps) {
    Interactor state(emptyScript(tool));
    state.replay(circleDrag(state.script().ball, share, steps));
    return state.orientation();
}

void printResult(const Interactor& state) {
    const Script& s = state.script();
    if (s.tool == Tool::Touch) {
        const Similarity2& c = state.card();
        std::printf("%s: the card is scaled by %.6g, turned by %.6g degrees and moved by "
                    "(%.6g, %.6g) mm\n",
                    s.file.c_str(), c.scale, c.angle * 180 / M_PI, c.translation.x,
                    c.translation.y);
    } else if (s.tool == Tool::Unicam) {
        const cg::Camera& c = state.camera();
        std::printf("%s: the camera is at (%.6g, %.6g, %.6g), looking at (%.6g, %.6g, %.6g)\n",
                    s.file.c_str(), c.position.x, c.position.y, c.position.z, c.target.x,
                    c.target.y, c.target.z);
    } else {
        const Quat& q = state.orientation();
        const Vec3 axis = glm::length(glm::axis(q)) > 0 ? glm::axis(q) : Vec3(0, 0, 1);
        std::printf("%s: the %s turned the object by %.6g degrees about (%.6f, %.6f, %.6f)\n",
                    s.file.c_str(), toolName(s.tool), degrees(q), axis.x, axis.y, axis.z);
    }
}

// ---------------------------------------------------------------- the study

void runStudy(const fs::path& out, bool quiet) {
    const std::vector<int> steps = {4, 8, 16, 32, 64, 128, 256, 512, 1024, 4096};
    const std::vector<double> shares = {0.3, 0.6, 0.9};
    cg::CsvTable csv({"steps", "share_of_radius", "trackball_degrees", "arcball_degrees",
                      "trackball_ns_per_move", "arcball_ns_per_move"});
    cg::LogLogPlot plot("Drift after a closed circular drag", "moves in the drag",
                        "net rotation (degrees)");
    if (!quiet)
        std::printf("\n%6s %6s | %14s %14s | %10s %10s\n", "moves", "share", "trackball deg",
                    "arcball deg", "tb ns/move", "ab ns/move");
    std::map<double, std::vector<double>> trackball, arcball;
    std::vector<double> xs(steps.begin(), steps.end());
    for (double share : shares)
        for (int n : steps) {
            const double tb = degrees(afterClosedDrag(Tool::Trackball, share, n));
            const double ab = degrees(afterClosedDrag(Tool::Arcball, share, n));
            double ns[2];
            for (int k = 0; k < 2; ++k) {
                const Tool tool = k == 0 ? Tool::Trackball : Tool::Arcball;
                volatile double sink = 0;
                const double seconds = cg::medianSeconds(5, [&] {
                    sink = sink + afterClosedDrag(tool, share, n).w;
                });
                ns[k] = seconds / n * 1e9;
            }
            trackball[share].push_back(tb);
            // An exact return is 0 degrees, which a log axis cannot show: 1e-16 stands for it.
            arcball[share].push_back(std::max(ab, 1e-16));
            csv.addRow({std::to_string(n), cg::CsvTable::number(share), cg::CsvTable::number(tb),
                        cg::CsvTable::number(ab), cg::CsvTable::number(ns[0]),
                        cg::CsvTable::number(ns[1])});
            if (!quiet)
                std::printf("%6d %6.2f | %14.6g %14.3g | %10.3g %10.3g\n", n, share, tb, ab,
                            ns[0], ns[1]);
        }
    for (double share : shares)
        plot.add("trackball, circle of " + cg::CsvTable::number(share) + " r", xs,
                 trackball[share]);
    for (double share : shares)
        plot.add("arcball, circle of " + cg::CsvTable::number(share) + " r (0 drawn as 1e-16)",
                 xs, arcball[share], true);
    plot.setYDecades({-16, 12}); // room above the trackball's lines for the legend
    plot.setLegendCorner(cg::Corner::TopRight);
    cg::saveStudy(out, csv, {{"study.png", plot}});
}

// ---------------------------------------------------------------- the window

// Feeds the window's mouse to the interactor: the left button drags (the touch tool: it is
// finger 1; a right click puts finger 2 down where it is, or lifts it).
struct LiveFeed {
    bool wasDown = false;
    Vec2 last{-1e9};
    bool secondFinger = false;

    bool feed(Interactor& state, const cg::gl::LiveInput& in) {
        const bool touch = state.script().tool == Tool::Touch;
        bool changed = false;
        Event e;
        if (touch && in.rightClick) {
            e.finger = 2;
            e.kind = secondFinger ? Event::Kind::Lift : Event::Kind::Touch;
            e.at = paperPoint(Vec2(*in.rightClick) + 0.5);
            state.handle(e);
            secondFinger = !secondFinger;
            changed = true;
        }
        if (!in.pointer) return changed;
        const Vec2 at = touch ? paperPoint(*in.pointer) : *in.pointer;
        if (in.leftDown && (!wasDown || at != last)) {
            e.kind = touch ? Event::Kind::Touch : wasDown ? Event::Kind::Drag : Event::Kind::Press;
            e.finger = 1;
            e.at = at;
            state.handle(e);
            changed = true;
        } else if (!in.leftDown && wasDown) {
            e.kind = touch ? Event::Kind::Lift : Event::Kind::Release;
            e.finger = 1;
            state.handle(e);
            changed = true;
        }
        wasDown = in.leftDown;
        last = at;
        return changed;
    }
};

void runWindow(const Script& script, Interactor& replayed) {
    std::unique_ptr<Interactor> state = std::make_unique<Interactor>(replayed);
    cg::Image picture = livePicture(*state);
    LiveFeed feed;
    int tool = int(script.tool);
    const bool touch = script.tool == Tool::Touch;
    cg::gl::runLiveWindow("21-manipulators", picture.width, picture.height, [&] {
        cg::gl::LiveLab lab;
        lab.draw = [&](const cg::gl::RenderTarget& target, const cg::gl::LiveInput& in) {
            if (feed.feed(*state, in)) picture = livePicture(*state);
            cg::gl::showImage(picture, target);
        };
        lab.controls = [&] {
            bool reset = ImGui::Button("start again");
            if (!touch) // the mouse tools share the window and the object; touch has paper
                for (Tool t : {Tool::Trackball, Tool::Arcball, Tool::Constrained, Tool::Unicam})
                    if (ImGui::RadioButton(toolName(t), &tool, int(t))) reset = true;
            if (reset) {
                Script s = script;
                s.tool = Tool(tool);
                s.events.clear();
                state = std::make_unique<Interactor>(s);
                feed = LiveFeed();
                picture = livePicture(*state);
            }
        };
        lab.status = [&] {
            std::string line = std::string("tool: ") + toolName(state->script().tool);
            if (state->script().tool == Tool::Unicam)
                line += std::string(", drag: ") + state->unicamMode() +
                        " (near the edge: orbit; inside: sideways pans, up or down dollies)";
            if (touch) line += "; left drag: finger 1, right click: finger 2 down or up";
            if (const Vec3* a = state->heldAxis())
                line += "; held to (" + cg::CsvTable::number(a->x) + ", " +
                        cg::CsvTable::number(a->y) + ", " + cg::CsvTable::number(a->z) + ")";
            return line;
        };
        return lab;
    });
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app("Interaction techniques: two fingers, the trackball, the arcball, Unicam "
                 "(book chapter 21)",
                 "21-manipulators");
    cg::CommonFlags flags;
    cg::addCommonFlags(app, flags, cg::kOut | cg::kWindow | cg::kStudy | cg::kQuiet);
    std::string scriptFile = std::string(CG_LAB_DATA_DIR) + "/drag.txt";
    int steps = 64;
    app.add_option("--script", scriptFile, "Events to replay (interactor.h gives the format)");
    app.add_option("--steps", steps, "Moves in the drift picture's closed drag")
        ->check(CLI::Range(3, 100000));

    return cg::runMain(app, argc, argv, [&] {
        cg::TaskSurvey tasks = surveyTasks();
        const Script script = readScript(scriptFile);
        const fs::path out(flags.out);

        std::map<std::string, cg::Image> pictures;
        Interactor replayed(script);
        const bool replays = tasks.attempt("replay.png and live.png", [&] {
            Interactor state(script);
            state.replay(script.events);
            pictures["replay.png"] = replayPicture(script);
            pictures["live.png"] = livePicture(state);
            replayed = state;
        });
        tasks.attempt("drift.png", [&] { pictures["drift.png"] = driftPicture(kDriftShare, steps); });
        tasks.attempt("unicam.png", [&] { pictures["unicam.png"] = unicamPicture(); });

        if (flags.window && replays)
            runWindow(script, replayed);
        else if (flags.window)
            tasks.skip("the window", tasksOf(script.tool));

        fs::create_directories(out);
        for (const auto& [name, image] : pictures) {
            cg::saveImage(image, (out / name).string());
            if (!flags.quiet) std::printf("wrote %s\n", (out / name).c_str());
        }
        if (replays) printResult(replayed);
        tasks.attempt("the drift figures", [&] {
            std::printf("a closed drag of %d moves around %.2g of the ball's radius turns the "
                        "object by %.4g degrees with the trackball, %.3g with the arcball\n",
                        steps, kDriftShare, degrees(afterClosedDrag(Tool::Trackball, kDriftShare, steps)),
                        degrees(afterClosedDrag(Tool::Arcball, kDriftShare, steps)));
        });
        if (flags.study) tasks.attempt("study.csv and study.png", [&] { runStudy(out, flags.quiet); });
        tasks.finish(); // exit code 2 naming what is left, once the pictures are written
    });
}
