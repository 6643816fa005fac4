// Lab 21-manipulators: the interactor (given). It turns a stream of input events, read from a
// script or from the live window, into the state they manipulate: the object's orientation
// (trackball, arcball, constrained arcball), the camera (Unicam) or a card on the paper (two
// fingers). Both the window and the tests feed it, so what a test replays is what a person
// does (§21.2.2, event handling).
//
// Scripts are text, one event a line, '#' starts a comment:
//   tool arcball            trackball | arcball | constrained | unicam | touch (first line)
//   window 256 256          the window in pixels (mouse tools; default 256 x 256)
//   ball 128 128 96         the ball: centre x y and radius, pixels (default: centred, 3/8 of
//                           the smaller side)
//   axis 0 1 0              constrained: an axis to choose from, view coordinates (none: the
//                           object's own three axes)
//   focus 0 0 0             unicam: the point orbits turn about (default: the object's centre)
//   press 128 100           the left button goes down at x y (pixels, y down)
//   drag 150 110            the mouse moves to x y with the button held
//   release                 the button comes up
//   touch 1 40 50           finger 1 goes down at, or moves to, x y (mm on the paper, y up)
//   lift 1                  finger 1 comes up
// Every mistake is one line naming the file and line: "drag.txt:7: drag without a press".
#pragma once
#include "manipulators.h"

#include <map>
#include <string>
#include <vector>

namespace manip {

enum class Tool { Trackball, Arcball, Constrained, Unicam, Touch };
const char* toolName(Tool tool);

struct Event {
    enum class Kind { Press, Drag, Release, Touch, Lift };
    Kind kind = Kind::Press;
    Vec2 at{0};     // pixels (mouse) or mm (touch)
    int finger = 0; // touch and lift
    int line = 0;   // in the script, for messages
};

// The paper the touch tool's card lies on, in mm.
constexpr double kPaperWidthMm = 120, kPaperHeightMm = 90;

struct Script {
    std::string file = "script"; // its name, for messages
    Tool tool = Tool::Arcball;
    View view;              // the window and the camera looking at the object
    Ball ball;              // in the window
    std::vector<Vec3> axes; // constrained: the axes to choose from (empty: the object's own)
    Vec3 focus{0};          // unicam: what the orbit turns about
    std::vector<Event> events;
};

// The scene's camera: looking at the object's centre (the origin) from +z, y up.
cg::Camera defaultCamera();
// A script with no events: the tool, a window of width x height and its default ball.
Script emptyScript(Tool tool, int width = 256, int height = 256);

// Reads a script; throws cg::InputError "file:line: what is wrong" for any line that does not
// parse or does not fit (a drag without a press, a lift of a finger that is not down, a mouse
// event in a touch script), before any event is replayed.
Script readScript(const std::string& path);
Script parseScript(const std::string& text, const std::string& name);

// The state the events manipulate, and their trails (for the pictures).
class Interactor {
public:
    explicit Interactor(const Script& script);
    void handle(const Event& event); // calls the lab's functions (manipulators.h)
    void replay(const std::vector<Event>& events) {
        for (const Event& e : events)
            handle(e);
    }

    const Script& script() const { return script_; }
    const Quat& orientation() const { return orientation_; } // the object, world coordinates
    const cg::Camera& camera() const { return camera_; }
    const Similarity2& card() const { return card_; } // the card on the paper
    // The mouse's path since the last press, or every finger's path since it went down.
    const std::vector<Vec2>& mouseTrail() const { return mouseTrail_; }
    const std::map<int, std::vector<Vec2>>& fingerTrails() const { return fingerTrails_; }
    bool pressed() const { return pressed_; }
    // The axis the constrained arcball holds the drag to (view coordinates), while it does.
    const Vec3* heldAxis() const { return pressed_ && held_ ? &axis_ : nullptr; }
    // Unicam: what the current drag does ("orbit", "pan", "dolly", "" before it is decided).
    const char* unicamMode() const;

    // Unicam's bands: a press nearer the window's edge than this share of its smaller side
    // orbits; one inside pans or dollies, as the first kModePixels of motion say (mostly
    // sideways: pan, mostly up or down: dolly).
    static constexpr double kBorderShare = 0.1;
    static constexpr double kModePixels = 4;

private:
    void touchMoved();
    Script script_;
    Quat orientation_{1, 0, 0, 0};
    cg::Camera camera_;
    Similarity2 card_;
    bool pressed_ = false, held_ = false;
    Vec2 last_{0}, press_{0};
    Vec3 axis_{0};
    enum class Mode { Undecided, Orbit, Pan, Dolly } mode_ = Mode::Undecided;
    Vec3 grabbed_{0};
    std::vector<Vec2> mouseTrail_;
    std::map<int, std::vector<Vec2>> fingerTrails_;
    // Touch: where each finger is, and (since the last change of fingers) where the counted
    // ones started and the card was.
    std::map<int, Vec2> fingers_;
    std::vector<Vec2> starts_;
    Similarity2 base_;
};

// The closed drag of the drift study and picture: `steps` moves around a circle of
// `share` times the ball's radius about its centre, starting and ending at its rightmost point
// (press, steps drags, release).
std::vector<Event> circleDrag(const Ball& ball, double share, int steps);

} // namespace manip
