// Lab 13-camera (given): the scene file and the wireframe drawn through your camera.
//
// A scene is a wireframe model in world coordinates and a list of named views:
//
//   # comments run from '#' to the end of the line
//   vertex X Y Z                 a vertex (world coordinates); numbered from 0 in file order
//   edge I J                     an edge between vertices I and J
//   view NAME                    a view specification, up to 'end':
//     projection perspective     or orthographic
//     eye X Y Z                  where the eye is
//     target X Y Z               a point it looks at
//     up X Y Z                   which way is up, roughly
//     fovy DEGREES               perspective: field of view across the height (or fovx: width)
//     height H                   orthographic: the view window's height
//     near N                     the clipping planes' distances along the view direction
//     far F
//   end
//
// Every key of a view is required once (fovy or fovx only for perspective, height only for
// orthographic). A view is checked by building its matrices with your Task 13.6 as soon as it
// ends, so a bad camera (a field of view of 180 degrees, up along the view direction) is
// reported at the line of its 'view'. Every error is a cg::InputError "file:line: what".
#pragma once
#include "camera_matrices.h"
#include "cg/canvas.h"
#include "cg/error.h"
#include <cmath>
#include <fstream>
#include <istream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace camera {

struct NamedView {
    std::string name;
    ViewSpec spec;
};

struct Scene {
    std::vector<Vec3> vertices;      // world coordinates
    std::vector<glm::ivec2> edges;   // pairs of indices into vertices
    std::vector<NamedView> views;    // in file order
};

// checkCameras = false reads every view without asking worldToClip whether it is a camera: the
// driver's way of reading a scene, and drawing what it can, while Task 13.6 is unwritten.
inline Scene parseScene(std::istream& in, const std::string& fileName, bool checkCameras = true) {
    Scene scene;
    int lineNo = 0;
    auto fail = [&](int at, const std::string& what) {
        throw cg::InputError(fileName, at, what);
    };
    // The numbers after a key: exactly n finite ones.
    auto numbers = [&](std::istringstream& words, const std::string& key, int n) {
        std::vector<double> v;
        std::string word;
        while (words >> word)
            v.push_back(cg::finiteNumber(word, fileName, lineNo));
        if (int(v.size()) != n)
            fail(lineNo, "'" + key + "' needs " + std::to_string(n) + " number(s), found " +
                             std::to_string(v.size()));
        return v;
    };
    std::vector<int> edgeLines;
    bool inView = false;
    int viewLine = 0;
    NamedView view;
    std::map<std::string, int> seen; // the keys of the current view, and their lines
    auto finishView = [&] {
        const bool ortho = view.spec.projection == Projection::Orthographic;
        std::vector<std::string> need = {"projection", "eye", "target", "up", "near", "far"};
        for (const std::string& key : need)
            if (!seen.count(key)) fail(lineNo, "view '" + view.name + "' has no '" + key + "'");
        if (ortho && !seen.count("height"))
            fail(lineNo, "orthographic view '" + view.name + "' has no 'height'");
        if (!ortho && !seen.count("fovy") && !seen.count("fovx"))
            fail(lineNo, "perspective view '" + view.name + "' has no 'fovy' or 'fovx'");
        if (ortho && (seen.count("fovy") || seen.count("fovx")))
            fail(seen.count("fovy") ? seen["fovy"] : seen["fovx"],
                 "an orthographic view has no field of view (use 'height')");
        if (!ortho && seen.count("height"))
            fail(seen["height"], "a perspective view has no 'height' (use 'fovy' or 'fovx')");
        try {
            if (checkCameras) worldToClip(view.spec, 1.0); // your Task 13.6: a camera at all?
        } catch (const cg::InputError& e) {
            fail(viewLine, "view '" + view.name + "': " + e.what());
        }
        scene.views.push_back(view);
        inView = false;
    };

    for (std::string raw; std::getline(in, raw);) {
        lineNo += 1;
        std::istringstream words(raw.substr(0, raw.find('#'))); // '#' starts a comment
        std::string key;
        if (!(words >> key)) continue;
        if (!inView) {
            if (key == "vertex") {
                const auto v = numbers(words, key, 3);
                scene.vertices.emplace_back(v[0], v[1], v[2]);
            } else if (key == "edge") {
                const auto e = numbers(words, key, 2);
                for (double i : e)
                    if (i != std::floor(i) || i < 0 || i > 1e9)
                        fail(lineNo, "vertex index " + std::to_string(i) +
                                         " is not a whole number >= 0");
                scene.edges.emplace_back(int(e[0]), int(e[1]));
                edgeLines.push_back(lineNo);
            } else if (key == "view") {
                std::string name, extra;
                if (!(words >> name)) fail(lineNo, "'view' needs a name");
                if (words >> extra) fail(lineNo, "unexpected '" + extra + "' after the view name");
                for (const NamedView& v : scene.views)
                    if (v.name == name) fail(lineNo, "a second view named '" + name + "'");
                view = NamedView{name, ViewSpec{}};
                seen.clear();
                inView = true;
                viewLine = lineNo;
            } else if (key == "end") {
                fail(lineNo, "'end' without a 'view'");
            } else {
                fail(lineNo, "unknown keyword '" + key + "' (vertex, edge or view)");
            }
            continue;
        }
        if (key == "end") {
            std::string extra;
            if (words >> extra) fail(lineNo, "unexpected '" + extra + "' after 'end'");
            finishView();
            continue;
        }
        if (seen.count(key))
            fail(lineNo, "'" + key + "' given twice in view '" + view.name + "' (first at line " +
                             std::to_string(seen[key]) + ")");
        seen[key] = lineNo;
        ViewSpec& s = view.spec;
        if (key == "projection") {
            std::string kind, extra;
            words >> kind;
            if (words >> extra) fail(lineNo, "unexpected '" + extra + "' after the projection");
            if (kind == "perspective") s.projection = Projection::Perspective;
            else if (kind == "orthographic") s.projection = Projection::Orthographic;
            else fail(lineNo, "projection must be 'perspective' or 'orthographic', not '" +
                                  kind + "'");
        } else if (key == "eye" || key == "target" || key == "up") {
            const auto v = numbers(words, key, 3);
            (key == "eye" ? s.eye : key == "target" ? s.target : s.up) = Vec3(v[0], v[1], v[2]);
        } else if (key == "fovy" || key == "fovx") {
            if (seen.count(key == "fovy" ? "fovx" : "fovy"))
                fail(lineNo, "give 'fovy' or 'fovx', not both");
            s.fovDegrees = numbers(words, key, 1)[0];
            s.fovIsHorizontal = key == "fovx";
        } else if (key == "height") {
            s.height = numbers(words, key, 1)[0];
        } else if (key == "near") {
            s.near = numbers(words, key, 1)[0];
        } else if (key == "far") {
            s.far = numbers(words, key, 1)[0];
        } else {
            fail(lineNo, "unknown key '" + key + "' in view '" + view.name +
                             "' (projection, eye, target, up, fovy, fovx, height, near, far)");
        }
    }
    if (inView) fail(std::max(lineNo, 1), "view '" + view.name + "' has no 'end'");
    for (size_t i = 0; i < scene.edges.size(); ++i)
        for (int k : {scene.edges[i].x, scene.edges[i].y})
            if (k >= int(scene.vertices.size()))
                fail(edgeLines[i], "vertex index " + std::to_string(k) + " out of range (" +
                                       std::to_string(scene.vertices.size()) + " vertices)");
    if (scene.views.empty()) fail(std::max(lineNo, 1), "no views in the scene");
    return scene;
}

inline Scene readSceneFile(const std::string& path, bool checkCameras = true) {
    std::ifstream in(path);
    if (!in) throw cg::InputError(path + ": cannot open scene file");
    return parseScene(in, path, checkCameras);
}

// Draws the model's edges as the view sees them on paper widthMm x heightMm (the picture's
// aspect ratio is widthMm / heightMm). Each edge goes to clip coordinates through your
// worldToClip, is cut to the part between the near and the far plane (-w <= z <= w, before the
// division, where nothing can be divided by zero), divided by w, and mapped from [-1, 1]^2 to
// the paper (x = -1 at the left edge, y = -1 at the bottom). The canvas clips to the page.
inline void drawView(const Scene& scene, const ViewSpec& view, cg::Canvas& canvas,
                     glm::vec3 colour = glm::vec3(0.0f)) {
    const double w = canvas.widthMm(), h = canvas.heightMm();
    const Mat4 m = worldToClip(view, w / h);
    for (const glm::ivec2& e : scene.edges) {
        glm::dvec4 a = m * glm::dvec4(scene.vertices[e.x], 1);
        glm::dvec4 b = m * glm::dvec4(scene.vertices[e.y], 1);
        bool visible = true;
        for (double side : {1.0, -1.0}) { // near: z + w >= 0; far: w - z >= 0
            const double da = a.w + side * a.z, db = b.w + side * b.z;
            if (da < 0 && db < 0) visible = false;
            if (!visible) break;
            if (da < 0) a = a + (b - a) * (da / (da - db));
            else if (db < 0) b = b + (a - b) * (db / (db - da));
        }
        if (!visible || !(a.w > 0) || !(b.w > 0)) continue;
        auto toPaper = [&](const glm::dvec4& c) {
            return glm::vec2(float((c.x / c.w + 1) / 2 * w), float((c.y / c.w + 1) / 2 * h));
        };
        const glm::vec2 pa = toPaper(a), pb = toPaper(b);
        if (std::isfinite(pa.x) && std::isfinite(pa.y) && std::isfinite(pb.x) &&
            std::isfinite(pb.y))
            canvas.segment(pa, pb, colour);
    }
}

} // namespace camera
