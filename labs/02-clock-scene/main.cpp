// Lab 02-clock-scene driver (given): builds the clock once (retained mode), sets its time,
// draws it through your traversal, draws the order-of-transform picture, and with --frames
// writes an animation as numbered frames.
//
//   tools/labs run 02-clock-scene                          out/02-clock-scene/clock.png at 1:45,
//                                                          orders.png
//   tools/labs run 02-clock-scene -- --time 10:08          another time
//   tools/labs run 02-clock-scene -- --frames 8 --step 7.5 frame_000.png ... frame_007.png
#include "cg/cli.h"
#include "cg/task_survey.h"
#include "clock.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace clock2d;

namespace {

constexpr float kPixelsPerMm = 4.0f;

// Calls each task once on a trivial input, so a run lists every unwritten task; the driver then
// draws each picture whose tasks are written and names the rest.
cg::TaskSurvey surveyClockTasks() {
    // clang-format off
    return cg::TaskSurvey("02-clock-scene", {
        {"02.1", "hand angles from the time", [] { handAngles(1, 45); }},
        {"02.2", "scale then translate", [] { scaleThenTranslate({1, 1}, {0, 0}); }},
        {"02.2", "translate then scale", [] { translateThenScale({1, 1}, {0, 0}); }},
        {"02.3", "scene-graph traversal", [] { flatten(Node{}); }},
        {"02.4", "design units to paper", [] { designToPaper(1, 1); }},
        {"02.5", "hand transform", [] { handTransform(0, 1, 1); }},
    });
    // clang-format on
}

// "H:MM" (minutes may have a fraction) to hours and minutes; 0:00 to 24:00.
void parseTime(const std::string& text, double& hours, double& minutes) {
    const std::string why = "--time: expected H:MM between 0:00 and 24:00, got '" + text + "'";
    const size_t colon = text.find(':');
    if (colon == std::string::npos || colon == 0 || colon + 1 >= text.size())
        throw cg::InputError(why);
    try {
        size_t used = 0;
        const int h = std::stoi(text.substr(0, colon), &used);
        if (used != colon) throw cg::InputError(why);
        const std::string m = text.substr(colon + 1);
        minutes = std::stod(m, &used);
        if (used != m.size()) throw cg::InputError(why);
        hours = h;
    } catch (const std::logic_error&) { // stoi/stod: not a number, or out of range
        throw cg::InputError(why);
    }
    if (!(hours >= 0 && minutes >= 0 && minutes < 60 && hours * 60 + minutes <= 24 * 60))
        throw cg::InputError(why);
}

cg::Canvas drawClockAt(ClockScene& clock, double hours, double minutes) {
    setTime(clock, hours, minutes);
    cg::Canvas c(60, 60);
    drawScene(*clock.root, c);
    return c;
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app("A retained-mode 2D scene graph and a clock (book chapter 2)", "02-clock-scene");
    cg::CommonFlags flags;
    cg::addCommonFlags(app, flags, cg::kOut | cg::kQuiet);
    std::string time = "1:45";
    int frames = 0;
    double stepMinutes = 15;
    app.add_option("--time", time, "The time on the clock, H:MM (default 1:45)");
    app.add_option("--frames", frames, "Also write this many animation frames from --time")
        ->check(CLI::Range(0, 1000));
    app.add_option("--step", stepMinutes, "Minutes of clock time between frames")
        ->check(CLI::Range(0.0, 720.0));

    return cg::runMain(app, argc, argv, [&] {
        double hours = 0, minutes = 0;
        parseTime(time, hours, minutes); // bad input exits 1 before any task runs
        cg::TaskSurvey tasks = surveyClockTasks();
        // Draw everything before writing anything: nothing is written half-way. A picture
        // whose tasks are not all written is left out and named at the end.
        std::vector<std::pair<std::string, cg::Canvas>> pictures;
        tasks.attempt("clock.png", [&] {
            ClockScene clock = makeClock();
            pictures.emplace_back("clock", drawClockAt(clock, hours, minutes));
        });
        if (frames > 0)
            tasks.attempt("the animation frames", [&] {
                ClockScene clock = makeClock();
                std::vector<std::pair<std::string, cg::Canvas>> drawn;
                for (int i = 0; i < frames; ++i) {
                    // Clock time runs on from --time, wrapping at midnight.
                    const double t = std::fmod(hours * 60 + minutes + i * stepMinutes, 24 * 60);
                    char name[32];
                    std::snprintf(name, sizeof name, "frame_%03d", i);
                    drawn.emplace_back(name,
                                       drawClockAt(clock, std::floor(t / 60), std::fmod(t, 60)));
                }
                pictures.insert(pictures.end(), drawn.begin(), drawn.end());
            });
        tasks.attempt("orders.png", [&] {
            cg::Canvas orders(60, 60);
            drawScene(*makeOrdersScene({2, 1.5}, {8, 14}), orders);
            pictures.emplace_back("orders", orders);
        });
        const fs::path out(flags.out);
        for (const auto& [name, canvas] : pictures) {
            canvas.savePng((out / (name + ".png")).string(), kPixelsPerMm);
            if (!flags.quiet) std::printf("wrote %s\n", (out / (name + ".png")).c_str());
        }
        tasks.attempt("the hand angles", [&] {
            const HandAngles a = handAngles(hours, minutes);
            std::printf("at %s the hour hand is at %.2f degrees and the minute hand at %.2f "
                        "degrees (clockwise from 12:00)\n",
                        time.c_str(), a.hourDegrees, a.minuteDegrees);
        });
        tasks.finish(); // exit code 2 naming what is left, once the pictures are written
    });
}
