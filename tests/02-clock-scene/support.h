// Helpers shared by lab 02-clock-scene's tests: pictures of the clock, finding a shape by its
// path, and refusals.
#pragma once
#include "cg/testing.h"
#include "clock.h"
#include <cmath>
#include <gtest/gtest.h>
#include <string>

namespace clocktest {

using clock2d::Vec2;

// The clock at hours:minutes on `layout`'s page (60 x 60 mm by default) at 2 pixels per mm.
inline cg::Image clockPicture(double hours, double minutes, const clock2d::ClockLayout& layout = {},
                              float widthMm = 60, float heightMm = 60) {
    clock2d::ClockScene c = clock2d::makeClock(layout);
    clock2d::setTime(c, hours, minutes);
    cg::Canvas canvas(widthMm, heightMm);
    clock2d::drawScene(*c.root, canvas);
    return canvas.render(2.0f);
}

// The world shape whose node path is `path`; fails the test when there is none.
inline clock2d::WorldShape shapeAt(const std::vector<clock2d::WorldShape>& shapes,
                                   const std::string& path) {
    for (const auto& s : shapes)
        if (s.path == path) return s;
    ADD_FAILURE() << "no shape at path '" << path
                  << "': paths join node names from the root "
                     "with '/', e.g. clock/minute/hand (Task 02.3)";
    return {};
}

// Where a hand's tip should be on the paper, worked out in paper coordinates (y up): the clock
// centre plus the hand's length in mm along (sin a, cos a), a measured clockwise from 12:00.
inline Vec2 expectedTip(Vec2 centreMm, double lengthMm, double clockwiseDegrees) {
    const double a = clockwiseDegrees * M_PI / 180;
    return centreMm + lengthMm * Vec2(std::sin(a), std::cos(a));
}

using cg::testing::expectRefused; // InputError with one line, or "not implemented"

constexpr const char* kClockHint =
    "Compare output.png with reference.png: an hour hand exactly on the hour at 1:45 ignores "
    "the minutes (Task 02.1); an upside-down clock (12:00 dot at the bottom) did not flip y "
    "(Task 02.4); thin or fat hands at 3:00 and 9:00 were turned before they were scaled "
    "(Task 02.5); shapes in the wrong place mean the traversal composes in the wrong order "
    "(Task 02.3, §2.4.5-2.4.6).";

} // namespace clocktest
