// Lab 21-manipulators: the interactor (given; interactor.h says what it does).
#include "interactor.h"
#include "cg/error.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <glm/geometric.hpp>
#include <set>
#include <sstream>

namespace manip {

const char* toolName(Tool tool) {
    switch (tool) {
    case Tool::Trackball: return "trackball";
    case Tool::Arcball: return "arcball";
    case Tool::Constrained: return "constrained";
    case Tool::Unicam: return "unicam";
    case Tool::Touch: return "touch";
    }
    return "?";
}

cg::Camera defaultCamera() {
    cg::Camera c;
    c.position = {0, 0, 6};
    c.target = {0, 0, 0};
    c.up = {0, 1, 0};
    c.verticalFovDegrees = 30;
    return c;
}

Script emptyScript(Tool tool, int width, int height) {
    Script s;
    s.tool = tool;
    s.view.camera = defaultCamera();
    s.view.width = width;
    s.view.height = height;
    s.ball.centre = {width / 2.0, height / 2.0};
    s.ball.radius = 0.375 * std::min(width, height);
    return s;
}

// ---------------------------------------------------------------- reading

namespace {

constexpr int kMaxWindow = 4096;     // pixels a side
constexpr double kMaxCoordinate = 1e6; // pixels or mm: far outside any window, still exact
constexpr std::size_t kMaxEvents = 1000000;

struct LineReader {
    const std::string& name;
    int line;
    [[noreturn]] void fail(const std::string& why) const { throw cg::InputError(name, line, why); }
    double number(const std::string& word) const {
        const double v = cg::finiteNumber(word, name, line);
        if (std::fabs(v) > kMaxCoordinate) fail("'" + word + "' is beyond 1e6 in size (pixels or mm)");
        return v;
    }
    void count(const std::vector<std::string>& w, std::size_t n, const char* form) const {
        if (w.size() != n + 1)
            fail(std::string("expected '") + form + "', found " + std::to_string(w.size() - 1) +
                 " number" + (w.size() == 2 ? "" : "s") + " after '" + w[0] + "'");
    }
};

} // namespace

Script parseScript(const std::string& text, const std::string& name) {
    Script s;
    bool haveTool = false, haveBall = false, haveEvents = false, pressed = false;
    std::set<int> down;
    std::istringstream in(text);
    int lineNumber = 0;
    for (std::string line; std::getline(in, line);) {
        ++lineNumber;
        const std::vector<std::string> w = cg::lineWords(line);
        if (w.empty()) continue;
        const LineReader r{name, lineNumber};
        const std::string& verb = w[0];
        if (!haveTool && verb != "tool") r.fail("the first line must be 'tool NAME'");
        if (verb == "tool") {
            if (haveTool) r.fail("a second 'tool' line");
            if (w.size() != 2) r.fail("expected 'tool NAME'");
            bool known = false;
            for (Tool t : {Tool::Trackball, Tool::Arcball, Tool::Constrained, Tool::Unicam,
                           Tool::Touch})
                if (w[1] == toolName(t)) {
                    s = emptyScript(t);
                    known = true;
                }
            if (!known)
                r.fail("unknown tool '" + w[1] +
                       "' (trackball, arcball, constrained, unicam or touch)");
            s.file = name;
            haveTool = true;
            continue;
        }
        const bool mouseTool = s.tool != Tool::Touch;
        if (verb == "window" || verb == "ball" || verb == "axis" || verb == "focus") {
            if (haveEvents) r.fail("'" + verb + "' after the first event");
            if (!mouseTool) r.fail("'" + verb + "' is for the mouse tools, not 'touch'");
        }
        if (verb == "window") {
            r.count(w, 2, "window WIDTH HEIGHT");
            const double wd = r.number(w[1]), ht = r.number(w[2]);
            if (wd != std::floor(wd) || ht != std::floor(ht) || wd < 16 || ht < 16 ||
                wd > kMaxWindow || ht > kMaxWindow)
                r.fail("the window must be 16 to 4096 whole pixels a side");
            const Ball ball = s.ball;
            const Script fresh = emptyScript(s.tool, int(wd), int(ht));
            s.view = fresh.view;
            s.ball = haveBall ? ball : fresh.ball;
        } else if (verb == "ball") {
            r.count(w, 3, "ball X Y RADIUS");
            s.ball.centre = {r.number(w[1]), r.number(w[2])};
            s.ball.radius = r.number(w[3]);
            if (!(s.ball.radius >= 1)) r.fail("the ball's radius must be at least 1 pixel");
            haveBall = true;
        } else if (verb == "axis") {
            if (s.tool != Tool::Constrained) r.fail("'axis' is for 'tool constrained'");
            r.count(w, 3, "axis X Y Z");
            const Vec3 a(r.number(w[1]), r.number(w[2]), r.number(w[3]));
            if (!(glm::length(a) > 1e-9)) r.fail("an axis needs a direction, not (0, 0, 0)");
            s.axes.push_back(glm::normalize(a));
        } else if (verb == "focus") {
            if (s.tool != Tool::Unicam) r.fail("'focus' is for 'tool unicam'");
            r.count(w, 3, "focus X Y Z");
            s.focus = {r.number(w[1]), r.number(w[2]), r.number(w[3])};
        } else if (verb == "press" || verb == "drag" || verb == "release") {
            if (!mouseTool) r.fail("'" + verb + "' is a mouse event; a touch script has touch and lift");
            Event e;
            e.line = lineNumber;
            if (verb == "release") {
                if (w.size() != 1) r.fail("expected 'release' alone");
                if (!pressed) r.fail("release without a press");
                e.kind = Event::Kind::Release;
                pressed = false;
            } else {
                r.count(w, 2, verb == "press" ? "press X Y" : "drag X Y");
                e.at = {r.number(w[1]), r.number(w[2])};
                if (verb == "press") {
                    if (pressed) r.fail("press while the button is down (release first)");
                    e.kind = Event::Kind::Press;
                    pressed = true;
                } else {
                    if (!pressed) r.fail("drag without a press");
                    e.kind = Event::Kind::Drag;
                }
            }
            s.events.push_back(e);
            haveEvents = true;
        } else if (verb == "touch" || verb == "lift") {
            if (mouseTool) r.fail("'" + verb + "' is a touch event; it needs 'tool touch'");
            Event e;
            e.line = lineNumber;
            const char* form = verb == "touch" ? "touch FINGER X Y" : "lift FINGER";
            if (w.size() < 2) r.fail(std::string("expected '") + form + "'");
            const double f = r.number(w[1]);
            if (f != std::floor(f) || f < 0 || f > 99) r.fail("a finger is a number 0 to 99");
            e.finger = int(f);
            if (verb == "touch") {
                r.count(w, 3, form);
                e.kind = Event::Kind::Touch;
                e.at = {r.number(w[2]), r.number(w[3])};
                down.insert(e.finger);
            } else {
                r.count(w, 1, form);
                if (!down.count(e.finger))
                    r.fail("lift " + w[1] + ": that finger is not down");
                e.kind = Event::Kind::Lift;
                down.erase(e.finger);
            }
            s.events.push_back(e);
            haveEvents = true;
        } else {
            r.fail("unknown line '" + verb +
                   "' (tool, window, ball, axis, focus, press, drag, release, touch, lift)");
        }
        if (s.events.size() > kMaxEvents) r.fail("more than a million events");
    }
    if (!haveTool) throw cg::InputError(name + ": an empty script: it needs a 'tool' line");
    return s;
}

Script readScript(const std::string& path) {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec))
        throw cg::InputError(path + ": is a folder, not a script");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw cg::InputError(path + ": cannot open the script");
    std::ostringstream all;
    all << in.rdbuf();
    return parseScript(all.str(), path);
}

// ---------------------------------------------------------------- replaying

Interactor::Interactor(const Script& script)
    : script_(script), camera_(script.view.camera) {}

const char* Interactor::unicamMode() const {
    switch (mode_) {
    case Mode::Orbit: return "orbit";
    case Mode::Pan: return "pan";
    case Mode::Dolly: return "dolly";
    case Mode::Undecided: break;
    }
    return "";
}

namespace {
// The camera's rotation, from view coordinates to world coordinates.
Quat viewToWorld(const cg::Camera& camera) {
    Vec3 right, up, forward;
    cameraFrame(camera, right, up, forward);
    return glm::quat_cast(glm::dmat3(right, up, -forward));
}
} // namespace

void Interactor::handle(const Event& e) {
    View view = script_.view;
    view.camera = camera_;
    const Quat toWorld = viewToWorld(camera_);
    switch (e.kind) {
    case Event::Kind::Press:
        pressed_ = true;
        press_ = last_ = e.at;
        mouseTrail_ = {e.at};
        held_ = false;
        mode_ = Mode::Undecided;
        if (script_.tool == Tool::Constrained) {
            // Shoemake: the drag is held to the axis whose circle passes nearest the press.
            std::vector<Vec3> axes = script_.axes;
            if (axes.empty())
                for (const Vec3& a : {Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1)})
                    axes.push_back(glm::inverse(toWorld) * (orientation_ * a));
            axis_ = axes[nearestAxis(ballPoint(e.at, script_.ball), axes)];
            held_ = true;
        } else if (script_.tool == Tool::Unicam) {
            const double band = kBorderShare * std::min(view.width, view.height);
            const bool border = e.at.x < band || e.at.y < band || e.at.x > view.width - band ||
                                e.at.y > view.height - band;
            mode_ = border ? Mode::Orbit : Mode::Undecided;
            // Unicam grabs the point under the cursor; here the point at the focus's depth.
            double depth = 0;
            project(view, script_.focus, &depth);
            grabbed_ = unproject(view, e.at, depth > 0 ? depth : 1.0);
        }
        return;
    case Event::Kind::Drag: {
        if (!pressed_) return;
        mouseTrail_.push_back(e.at);
        switch (script_.tool) {
        case Tool::Trackball:
            orientation_ = toWorld * trackballRotation(last_, e.at, script_.ball) *
                           glm::inverse(toWorld) * orientation_;
            break;
        case Tool::Arcball:
            orientation_ = toWorld * arcballRotation(last_, e.at, script_.ball) *
                           glm::inverse(toWorld) * orientation_;
            break;
        case Tool::Constrained:
            orientation_ = toWorld *
                           constrainedArcballRotation(last_, e.at, script_.ball, axis_) *
                           glm::inverse(toWorld) * orientation_;
            break;
        case Tool::Unicam:
            if (mode_ == Mode::Undecided) {
                const Vec2 d = e.at - press_;
                if (std::max(std::fabs(d.x), std::fabs(d.y)) < kModePixels) return; // not yet
                mode_ = std::fabs(d.x) >= std::fabs(d.y) ? Mode::Pan : Mode::Dolly;
                last_ = press_; // the motion that decided counts
            }
            if (mode_ == Mode::Orbit) camera_ = unicamOrbit(view, script_.focus, last_, e.at);
            if (mode_ == Mode::Pan) camera_ = unicamPan(view, grabbed_, last_, e.at);
            if (mode_ == Mode::Dolly) camera_ = unicamDolly(view, grabbed_, last_, e.at);
            break;
        case Tool::Touch:
            break;
        }
        // Keep the orientation a unit quaternion: products of many rotations drift off it.
        orientation_ = glm::normalize(orientation_);
        last_ = e.at;
        return;
    }
    case Event::Kind::Release:
        pressed_ = held_ = false;
        return;
    case Event::Kind::Touch: {
        const bool isNew = !fingers_.count(e.finger);
        fingers_[e.finger] = e.at;
        if (isNew) fingerTrails_[e.finger].clear();
        fingerTrails_[e.finger].push_back(e.at);
        if (isNew) { // the fingers that count changed: start again from here
            base_ = card_;
            starts_.clear();
            for (const auto& [id, at] : fingers_)
                if (starts_.size() < 2) starts_.push_back(at);
        } else {
            touchMoved();
        }
        return;
    }
    case Event::Kind::Lift:
        fingers_.erase(e.finger);
        base_ = card_;
        starts_.clear();
        for (const auto& [id, at] : fingers_)
            if (starts_.size() < 2) starts_.push_back(at);
        return;
    }
}

// The card follows the first two fingers (by number); one finger alone is two coincident
// ones, which only move it.
void Interactor::touchMoved() {
    std::vector<Vec2> now;
    for (const auto& [id, at] : fingers_)
        if (now.size() < 2) now.push_back(at);
    if (now.empty()) return;
    const Similarity2 s = now.size() == 1
                              ? touchSimilarity(starts_[0], starts_[0], now[0], now[0])
                              : touchSimilarity(starts_[0], starts_[1], now[0], now[1]);
    card_ = compose(s, base_);
}

std::vector<Event> circleDrag(const Ball& ball, double share, int steps) {
    std::vector<Event> events;
    const double r = share * ball.radius;
    for (int k = 0; k <= steps; ++k) {
        Event e;
        e.kind = k == 0 ? Event::Kind::Press : Event::Kind::Drag;
        // The last point is exactly the first, so the drag is closed to the last bit.
        const double t = 2 * M_PI * (k == steps ? 0 : k) / steps;
        e.at = ball.centre + r * Vec2(std::cos(t), -std::sin(t));
        events.push_back(e);
    }
    Event up;
    up.kind = Event::Kind::Release;
    events.push_back(up);
    return events;
}

} // namespace manip
