// Lab 02-clock-scene: a retained-mode 2D scene graph and the clock (book chapter 2, §2.3-2.5).
//
// The scene is kept as a tree (retained mode): each node has a transform (its own coordinates
// to its parent's), some filled polygons, and children. A template, such as the clock hand, is
// one node shared by several parents, so it is drawn once per instance, each time under its
// own transform. Changing the time changes two transforms, nothing else.
//
// Conventions (every test depends on them):
//   - points are column vectors in homogeneous form (x, y, 1); p' = M p; GLM stores columns,
//     so m[c][r] is row r of column c, and the translation sits in m[2];
//   - the clock is designed in design units, as the book's WPF test bed does: origin at the
//     top left of the page, x to the right, y DOWN. In those coordinates rotation(+degrees)
//     turns clockwise as seen on the page. The paper (cg::Canvas) is in millimetres with y up:
//     designToPaper (Task 02.4) converts;
//   - a hand's angle is measured clockwise from 12:00, in degrees, in [0, 360).
//
// This header is given: read it, don't edit it. You write the functions in clock.cpp.
#pragma once
#include "cg/canvas.h"
#include "cg/error.h"
#include "cg/todo.h" // CG_TODO, in the starter
#include <cmath>
#include <glm/glm.hpp>
#include <memory>
#include <string>
#include <vector>

namespace clock2d {

using Vec2 = glm::dvec2;
using Mat3 = glm::dmat3;

// ---------------------------------------------------------------- given: elementary transforms

// Each matrix is written as its three columns: where (1, 0), (0, 1) and the origin go.
inline Mat3 translation(Vec2 t) { // p + t
    return Mat3(glm::dvec3(1, 0, 0), glm::dvec3(0, 1, 0), glm::dvec3(t, 1));
}
inline Mat3 scaling(Vec2 s) { // (s.x x, s.y y)
    return Mat3(glm::dvec3(s.x, 0, 0), glm::dvec3(0, s.y, 0), glm::dvec3(0, 0, 1));
}
// x towards y by `degrees`: clockwise on the page in design coordinates (y down).
inline Mat3 rotation(double degrees) {
    const double a = glm::radians(degrees), c = std::cos(a), s = std::sin(a);
    return Mat3(glm::dvec3(c, s, 0), glm::dvec3(-s, c, 0), glm::dvec3(0, 0, 1));
}
inline Vec2 applyToPoint(const Mat3& m, Vec2 p) {
    return Vec2(m * glm::dvec3(p, 1.0));
}

// ---------------------------------------------------------------- given: the scene graph

// A filled polygon in its node's coordinates (circles are many-sided polygons, see unitDisc).
struct Shape {
    std::vector<Vec2> points;
    glm::vec3 colour{0.0f}; // linear RGB
};

// A node of the scene graph. Children are shared pointers: a template instanced twice is one
// node with two parents, and the traversal reaches it once through each.
struct Node {
    std::string name;
    Mat3 transform{1.0}; // this node's coordinates to its parent's
    std::vector<Shape> shapes;
    std::vector<std::shared_ptr<const Node>> children;
};

// What the traversal produces for one shape: where it is in world coordinates (the root's
// parent's, i.e. the paper's for a clock), and the path of names from the root to its node.
struct WorldShape {
    std::string path;         // "clock/hour/hand": node names from the root, joined by '/'
    Mat3 toWorld{1.0};        // the shape's node coordinates to world coordinates
    std::vector<Vec2> points; // the shape's points in world coordinates
    glm::vec3 colour{0.0f};
};

// ---------------------------------------------------------------- your tasks (clock.cpp)

struct HandAngles {
    double hourDegrees = 0;   // clockwise from 12:00, in [0, 360)
    double minuteDegrees = 0; // clockwise from 12:00, in [0, 360)
};

// Task 02.1 (§2.5): the angles of the hands at `hours`:`minutes`. The minute hand turns once an
// hour, the hour hand once in twelve hours, and both move continuously (at 1:45 the hour hand
// is three quarters of the way from 1 to 2). 0 <= hours <= 24, 0 <= minutes <= 60 (fractions
// allowed); anything else, or a value that is not finite, throws cg::InputError.
HandAngles handAngles(double hours, double minutes);

// Task 02.2 (§2.4.5): the two orders of a scale and a translation, as one matrix each.
// scaleThenTranslate: first scale by s (about the origin), then translate by t.
// translateThenScale: first translate by t, then scale by s (the translation is scaled too).
Mat3 scaleThenTranslate(Vec2 s, Vec2 t);
Mat3 translateThenScale(Vec2 s, Vec2 t);

// Task 02.3 (§2.4-2.5): the traversal. Visits the tree depth first from `root`, composing the
// transforms on the way down (a node's toWorld is its parent's toWorld times its own transform;
// the root's parent is the world), and returns every shape with its points in world
// coordinates. Order: a node's own shapes, in order, then its children's, in order (later
// shapes are drawn on top).
std::vector<WorldShape> flatten(const Node& root);

// Task 02.4 (§2.4.4-2.4.5): design units (y down, origin at the top left of the page) to paper
// millimetres (y up, origin at the bottom left), for a page `paperHeightMm` tall on which one
// design unit is `mmPerUnit` millimetres.
Mat3 designToPaper(double mmPerUnit, double paperHeightMm);

// Task 02.5 (§2.4.6): the transform of a hand instance. The hand template points from the
// origin to (0, -1) (to 12:00, y is down) and is 1 unit wide; the instance must be `width`
// wide and `length` long, turned `clockwiseDegrees` about the clock's centre.
Mat3 handTransform(double clockwiseDegrees, double width, double length);

// ---------------------------------------------------------------- given: the clock (scene.cpp)

// The clock's layout in design units, and the page it sits on.
struct ClockLayout {
    Vec2 centre{60, 60};       // design units
    double radius = 50;        // of the face, design units
    double mmPerUnit = 0.5;    // paper millimetres per design unit
    double paperHeightMm = 60; // the page's height, for the y flip
};

// The clock as a tree: clock (designToPaper, then the move to the centre and the face's scale)
// with children face, marker (the 12:00 dot), hour and minute (instances of one hand template,
// through handTransform) and hub. The hand nodes are kept so the time can be set later.
struct ClockScene {
    std::shared_ptr<Node> root;
    std::shared_ptr<Node> hour, minute; // the instances whose transforms setTime changes
    ClockLayout layout;
};
std::shared_ptr<const Node> unitDisc(glm::vec3 colour, int sides = 72); // template: radius 1
std::shared_ptr<const Node> handTemplate(glm::vec3 colour);             // template: see 02.5
ClockScene makeClock(const ClockLayout& layout = {});
void setTime(ClockScene& clock, double hours, double minutes); // only the hands' transforms

// Order-of-transform demonstration: one house template drawn as it is (grey), under
// scaleThenTranslate(s, t) (blue) and under translateThenScale(s, t) (red), on a 60 x 60 mm
// page with 1 design unit = 1 mm.
std::shared_ptr<Node> makeOrdersScene(Vec2 s, Vec2 t);

// Draws every shape of the tree (through flatten) as a filled polygon on the canvas.
void drawScene(const Node& root, cg::Canvas& canvas);

} // namespace clock2d
