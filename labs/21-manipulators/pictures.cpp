// Lab 21-manipulators: the pictures (given; pictures.h says what each is).
#include "pictures.h"

#include "cg/canvas.h"

#include <algorithm>
#include <cmath>

namespace manip {

namespace {

// The six faces of the box [lo, hi], counter-clockwise seen from outside.
void addBox(std::vector<glm::dvec3>& positions, std::vector<std::vector<int>>& faces,
            const Vec3& lo, const Vec3& hi) {
    const int b = int(positions.size());
    for (int k = 0; k < 8; ++k)
        positions.push_back({k & 1 ? hi.x : lo.x, k & 2 ? hi.y : lo.y, k & 4 ? hi.z : lo.z});
    const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                             {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    for (const auto& q : quads)
        faces.push_back({b + q[0], b + q[1], b + q[2], b + q[3]});
}

constexpr int kPanel = 160; // pixels a side of each panel of the strips
const glm::vec3 kTrail(0.85f, 0.1f, 0.1f), kBallColour(0.2f, 0.45f, 0.9f);

void setPixel(cg::Image& picture, int x, int y, const glm::vec3& colour) {
    if (x >= 0 && y >= 0 && x < picture.width && y < picture.height) picture.setRgb(x, y, colour);
}

} // namespace

cg::TriMesh objectMesh() {
    std::vector<glm::dvec3> positions;
    std::vector<std::vector<int>> faces;
    addBox(positions, faces, Vec3(-0.3), Vec3(0.3));
    addBox(positions, faces, {0.3, -0.09, -0.09}, {1.25, 0.09, 0.09});
    addBox(positions, faces, {-0.09, 0.3, -0.09}, {0.09, 0.95, 0.09});
    addBox(positions, faces, {-0.09, -0.09, 0.3}, {0.09, 0.09, 0.7});
    return cg::triangulatePolygons(std::move(positions), faces);
}

cg::Image objectPicture(const Quat& orientation, const cg::Camera& camera, int width,
                        int height) {
    cg::TriMesh mesh = objectMesh();
    for (glm::dvec3& p : mesh.positions)
        p = orientation * p;
    cg::MeshPicture style;
    style.width = width;
    style.height = height;
    return cg::renderMesh(mesh, camera, style);
}

// Pixels whose centre is within half a pixel of the circle.
void drawBall(cg::Image& picture, const Ball& ball) {
    for (int y = 0; y < picture.height; ++y)
        for (int x = 0; x < picture.width; ++x) {
            const double r = glm::length(Vec2(x + 0.5, y + 0.5) - ball.centre);
            if (std::fabs(r - ball.radius) < 0.5) setPixel(picture, x, y, kBallColour);
        }
}

// Each step of the trail as dots a third of a pixel apart.
void drawTrail(cg::Image& picture, const std::vector<Vec2>& trail, const glm::vec3& colour) {
    for (std::size_t i = 0; i < trail.size(); ++i) {
        const Vec2 a = trail[i], b = trail[i + 1 < trail.size() ? i + 1 : i];
        const int n = 1 + int(3 * glm::length(b - a));
        for (int k = 0; k <= n && n < 100000; ++k) {
            const Vec2 p = a + (b - a) * (double(k) / n);
            setPixel(picture, int(std::floor(p.x)), int(std::floor(p.y)), colour);
        }
    }
}

cg::Image strip(const std::vector<cg::Image>& panels) {
    int width = 0, height = 0;
    for (const cg::Image& p : panels) {
        width += p.width + (width ? 4 : 0);
        height = std::max(height, p.height);
    }
    cg::Image out(width, height, 3, 1.0f);
    int x0 = 0;
    for (const cg::Image& p : panels) {
        for (int y = 0; y < p.height; ++y)
            for (int x = 0; x < p.width; ++x)
                out.setRgb(x0 + x, y, p.rgb(x, y));
        x0 += p.width + 4;
    }
    return out;
}

Vec2 paperPoint(const Vec2& pixel) {
    return {pixel.x / kPaperPixelsPerMm, kPaperHeightMm - pixel.y / kPaperPixelsPerMm};
}

std::vector<Vec2> cardOutline(const Similarity2& card) {
    const std::vector<Vec2> shape = {{40, 33}, {80, 33}, {80, 57}, {66, 57},
                                     {60, 66}, {54, 57}, {40, 57}};
    std::vector<Vec2> out;
    for (const Vec2& p : shape)
        out.push_back(apply(card, p));
    return out;
}

namespace {
std::vector<glm::vec2> floats(const std::vector<Vec2>& points) {
    std::vector<glm::vec2> out;
    for (const Vec2& p : points)
        out.push_back(glm::vec2(p));
    return out;
}

// The paper with the card (filled where it is, outlined where it started when `start` is
// given) and every finger's trail.
cg::Image paperPicture(const Interactor& state, const Similarity2* start) {
    cg::Canvas c{float(kPaperWidthMm), float(kPaperHeightMm)};
    c.grid(5.0f, 2);
    if (start) c.polygon(floats(cardOutline(*start)), true, false, glm::vec3(0.5f));
    c.polygon(floats(cardOutline(state.card())), true, true, glm::vec3(0.80f, 0.62f, 0.42f));
    c.polygon(floats(cardOutline(state.card())), true, false, glm::vec3(0.1f));
    for (const auto& [finger, trail] : state.fingerTrails()) {
        for (std::size_t i = 0; i + 1 < trail.size(); ++i)
            c.segment(glm::vec2(trail[i]), glm::vec2(trail[i + 1]), kTrail, 0.5f);
        if (!trail.empty()) c.dot(glm::vec2(trail.back()), 1.5f, kTrail);
    }
    return c.render(float(kPaperPixelsPerMm));
}
} // namespace

cg::Image livePicture(const Interactor& state) {
    const Script& s = state.script();
    if (s.tool == Tool::Touch) return paperPicture(state, nullptr);
    cg::Image p = objectPicture(state.orientation(), state.camera(), s.view.width, s.view.height);
    if (s.tool != Tool::Unicam) drawBall(p, s.ball);
    drawTrail(p, state.mouseTrail(), kTrail);
    return p;
}

cg::Image replayPicture(const Script& script) {
    Interactor state(script);
    const cg::Image start = livePicture(state);
    state.replay(script.events);
    if (script.tool == Tool::Touch) {
        const Similarity2 identity;
        return paperPicture(state, &identity);
    }
    return strip({start, livePicture(state)});
}

cg::Image driftPicture(double share, int steps) {
    std::vector<cg::Image> panels;
    for (Tool tool : {Tool::Trackball, Tool::Trackball, Tool::Arcball}) {
        Interactor state(emptyScript(tool, kPanel, kPanel));
        if (!panels.empty()) state.replay(circleDrag(state.script().ball, share, steps));
        cg::Image p = objectPicture(state.orientation(), state.camera(), kPanel, kPanel);
        drawBall(p, state.script().ball);
        if (panels.empty()) {
            std::vector<Vec2> loop;
            for (const Event& e : circleDrag(state.script().ball, share, steps))
                if (e.kind != Event::Kind::Release) loop.push_back(e.at);
            drawTrail(p, loop, kTrail);
        }
        panels.push_back(p);
    }
    return strip(panels);
}

std::vector<std::vector<Event>> unicamDrags() {
    auto drag = [](Vec2 a, Vec2 b) {
        std::vector<Event> events;
        Event e;
        e.kind = Event::Kind::Press;
        e.at = a;
        events.push_back(e);
        for (int k = 1; k <= 8; ++k) {
            e.kind = Event::Kind::Drag;
            e.at = a + (b - a) * (k / 8.0);
            events.push_back(e);
        }
        e.kind = Event::Kind::Release;
        events.push_back(e);
        return events;
    };
    const double p = kPanel;
    return {drag({0.5 * p, 0.5 * p}, {0.62 * p, 0.56 * p}),   // inside, sideways: pan
            drag({0.6 * p, 0.58 * p}, {0.61 * p, 0.4 * p}),   // inside, upwards: dolly
            drag({0.05 * p, 0.5 * p}, {0.35 * p, 0.6 * p})};  // the border: orbit
}

cg::Image unicamPicture() {
    Script s = emptyScript(Tool::Unicam, kPanel, kPanel);
    s.view.camera.position = {2.5, 2.0, 5.0};
    s.focus = {0, 0, 0};
    Interactor state(s);
    std::vector<cg::Image> panels = {livePicture(state)};
    for (const std::vector<Event>& drag : unicamDrags()) {
        state.replay(drag);
        panels.push_back(livePicture(state));
    }
    return strip(panels);
}

} // namespace manip
