// The scene file and the meshes (given): scene_file.h says the format.
#include "scene_file.h"

#include "cg/error.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <map>
#include <numbers>
#include <sstream>

namespace scene3d {

// ---------------------------------------------------------------- meshes

namespace {

// Every triangle its own three vertices: the faces share no normal, so they look faceted.
Mesh facet(const Mesh& shared) {
    Mesh m;
    m.name = shared.name;
    for (const glm::ivec3& t : shared.triangles) {
        const int first = int(m.positions.size());
        for (int k = 0; k < 3; ++k) {
            m.positions.push_back(shared.positions[size_t(t[k])]);
            m.uvs.push_back(shared.uvs[size_t(t[k])]);
        }
        m.triangles.emplace_back(first, first + 1, first + 2);
    }
    return m;
}

// A quad a b c d (counter-clockwise from the front) as two triangles.
void quad(Mesh& m, int a, int b, int c, int d) {
    m.triangles.emplace_back(a, b, c);
    m.triangles.emplace_back(a, c, d);
}

// A disc cap of the cylinder at height y, facing up (+1) or down (-1): its own vertices.
void cap(Mesh& m, int slices, double y, double facing) {
    const int centre = int(m.positions.size());
    m.positions.emplace_back(0.0, y, 0.0);
    m.uvs.emplace_back(0.5, 0.5);
    for (int i = 0; i < slices; ++i) {
        const double a = 2 * std::numbers::pi * i / slices;
        m.positions.emplace_back(std::cos(a), y, -std::sin(a));
        m.uvs.emplace_back(0.5 + 0.5 * std::cos(a), 0.5 + 0.5 * std::sin(a));
    }
    for (int i = 0; i < slices; ++i) {
        const int a = centre + 1 + i, b = centre + 1 + (i + 1) % slices;
        if (facing > 0)
            m.triangles.emplace_back(centre, a, b);
        else
            m.triangles.emplace_back(centre, b, a);
    }
}

} // namespace

Mesh sphereMesh(int slices, int stacks, bool smooth) {
    Mesh m;
    m.name = "sphere";
    // The poles once each; between them stacks - 1 rings of `slices` vertices (no seam: the
    // last slice joins the first, so every vertex has all its faces around it).
    m.positions.emplace_back(0.0, 1.0, 0.0);
    m.uvs.emplace_back(0.5, 1.0);
    for (int j = 1; j < stacks; ++j) {
        const double polar = std::numbers::pi * j / stacks;
        for (int i = 0; i < slices; ++i) {
            const double a = 2 * std::numbers::pi * i / slices;
            m.positions.emplace_back(std::sin(polar) * std::cos(a), std::cos(polar),
                                     -std::sin(polar) * std::sin(a));
            m.uvs.emplace_back(double(i) / slices, 1.0 - double(j) / stacks);
        }
    }
    const int south = int(m.positions.size());
    m.positions.emplace_back(0.0, -1.0, 0.0);
    m.uvs.emplace_back(0.5, 0.0);
    auto ring = [&](int j, int i) { return 1 + (j - 1) * slices + (i % slices); };
    for (int i = 0; i < slices; ++i) {
        m.triangles.emplace_back(0, ring(1, i), ring(1, i + 1));
        for (int j = 1; j + 1 < stacks; ++j)
            quad(m, ring(j, i), ring(j + 1, i), ring(j + 1, i + 1), ring(j, i + 1));
        m.triangles.emplace_back(south, ring(stacks - 1, i + 1), ring(stacks - 1, i));
    }
    return smooth ? m : facet(m);
}

Mesh cylinderMesh(int slices, bool smooth) {
    Mesh side;
    for (int i = 0; i < slices; ++i) {
        const double a = 2 * std::numbers::pi * i / slices;
        for (double y : {-1.0, 1.0}) {
            side.positions.emplace_back(std::cos(a), y, -std::sin(a));
            side.uvs.emplace_back(double(i) / slices, 0.5 * (y + 1));
        }
    }
    for (int i = 0; i < slices; ++i) {
        const int j = (i + 1) % slices;
        quad(side, 2 * i, 2 * j, 2 * j + 1, 2 * i + 1);
    }
    Mesh m = smooth ? side : facet(side);
    m.name = "cylinder";
    cap(m, slices, 1.0, 1.0);
    cap(m, slices, -1.0, -1.0);
    return m;
}

Mesh boxMesh(bool smooth) {
    Mesh m;
    m.name = "box";
    if (smooth) {
        // The 8 corners shared by the faces around them: the cube looks rounded (§6.3.2).
        for (int k = 0; k < 8; ++k) {
            const glm::dvec3 p(k & 1 ? 1 : -1, k & 2 ? 1 : -1, k & 4 ? 1 : -1);
            m.positions.push_back(p);
            m.uvs.emplace_back(0.5 * (p.x + 1), 0.5 * (p.y + 1));
        }
        for (const auto& f : std::vector<glm::ivec4>{{0, 4, 6, 2},  // -x
                                                     {1, 3, 7, 5},  // +x
                                                     {0, 1, 5, 4},  // -y
                                                     {2, 6, 7, 3},  // +y
                                                     {0, 2, 3, 1},  // -z
                                                     {4, 5, 7, 6}}) // +z
            quad(m, f[0], f[1], f[2], f[3]);
        return m;
    }
    // Each face its own four corners, (0, 0) to (1, 1) across it.
    for (int axis = 0; axis < 3; ++axis)
        for (double side : {-1.0, 1.0}) {
            glm::dvec3 n(0.0), u(0.0), v(0.0);
            n[axis] = side;
            u[(axis + 1) % 3] = 1;
            v[(axis + 2) % 3] = 1;
            if (side < 0) std::swap(u, v); // keep u x v = n: counter-clockwise from outside
            const int first = int(m.positions.size());
            for (const glm::dvec2 c :
                 {glm::dvec2(0, 0), glm::dvec2(1, 0), glm::dvec2(1, 1), glm::dvec2(0, 1)}) {
                m.positions.push_back(n + (2 * c.x - 1) * u + (2 * c.y - 1) * v);
                m.uvs.push_back(c);
            }
            quad(m, first, first + 1, first + 2, first + 3);
        }
    return m;
}

Mesh planeMesh() {
    Mesh m;
    m.name = "plane";
    m.positions = {{-1, 0, 1}, {1, 0, 1}, {1, 0, -1}, {-1, 0, -1}};
    m.uvs = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    quad(m, 0, 1, 2, 3);
    return m;
}

long instanceCount(const SceneGraph& graph, int component) {
    long n = 0;
    for (const Part& p : graph.components[size_t(component)].parts) {
        n += p.component >= 0 ? instanceCount(graph, p.component) : 1;
        if (n > kMaxInstances) return kMaxInstances + 1;
    }
    return n;
}

// ---------------------------------------------------------------- the scene file

namespace {

// One statement's words and where it is, with the checks every statement shares.
class Line {
public:
    Line(const std::string& path, int number, std::vector<std::string> words)
        : path_(path), number_(number), words_(std::move(words)) {}

    [[noreturn]] void fail(const std::string& why) const {
        throw cg::InputError(path_, number_, why);
    }
    const std::string& keyword() const { return words_[0]; }
    bool more() const { return next_ < words_.size(); }
    std::string word(const char* what) {
        if (!more()) fail(keyword() + ": expected " + what);
        return words_[next_++];
    }
    double number(const char* what) {
        const std::string w = word(what);
        double x = 0;
        const std::string why = cg::numberProblem(w, x, "", what);
        if (!why.empty()) fail(why);
        return x;
    }
    int integer(const char* what, int lo, int hi) {
        const double x = number(what);
        if (x != std::floor(x) || x < lo || x > hi)
            fail(std::string(what) + " must be a whole number from " + std::to_string(lo) + " to " +
                 std::to_string(hi));
        return int(x);
    }
    glm::dvec3 vec3(const char* what) {
        const double x = number(what), y = number(what), z = number(what);
        return {x, y, z};
    }
    Colour colour(const char* what) {
        const Colour c = vec3(what);
        if (glm::any(glm::lessThan(c, Colour(0.0))) || glm::any(glm::greaterThan(c, Colour(1.0))))
            fail(std::string(what) + " must be three numbers from 0 to 1");
        return c;
    }
    void done() const {
        if (more()) fail(keyword() + ": unexpected '" + words_[next_] + "'");
    }

private:
    const std::string& path_;
    int number_;
    std::vector<std::string> words_;
    std::size_t next_ = 1;
};

// A name defined once, looked up by later lines.
struct Names {
    std::map<std::string, int> index;
    const char* kind;
    int define(Line& l, int next) {
        const std::string name = l.word("a name");
        if (!index.emplace(name, next).second)
            l.fail(std::string(kind) + " '" + name + "' is defined twice");
        return next;
    }
    int find(Line& l) {
        const std::string name = l.word((std::string("a ") + kind + " name").c_str());
        const auto it = index.find(name);
        if (it == index.end()) l.fail(std::string("no ") + kind + " named '" + name + "' (yet)");
        return it->second;
    }
};

Transform transformWords(Line& l) {
    Transform t;
    bool seen[3] = {false, false, false};
    while (l.more()) {
        const std::string w = l.word("scale, rotate or translate");
        const int which = w == "scale" ? 0 : w == "rotate" ? 1 : w == "translate" ? 2 : -1;
        if (which < 0) l.fail("expected scale, rotate or translate, found '" + w + "'");
        if (seen[which]) l.fail(w + " given twice");
        seen[which] = true;
        if (which == 0) t.scale = l.vec3("scale X Y Z");
        if (which == 1) {
            t.axis = l.vec3("rotate AX AY AZ DEGREES");
            t.angleDegrees = l.number("rotate AX AY AZ DEGREES");
            if (t.axis == glm::dvec3(0.0)) l.fail("rotate: the axis is the zero vector");
        }
        if (which == 2) t.translate = l.vec3("translate X Y Z");
    }
    return t;
}

// An N x N checker of two shades over a ramp, red growing with u and green with v: which way
// up and how many times it is laid on a face shows in the picture.
Texture checker(int n) {
    Texture t;
    t.width = t.height = n;
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            const double u = n > 1 ? double(i) / (n - 1) : 0.5;
            const double v = n > 1 ? 1.0 - double(j) / (n - 1) : 0.5; // row 0 is the top
            const double shade = (i + j) % 2 ? 1.0 : 0.6;
            t.texels.push_back(shade * Colour(0.5 + 0.5 * u, 0.5 + 0.5 * v, 0.7));
        }
    return t;
}

} // namespace

Scene readScene(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw cg::InputError(path + ": cannot open the scene file");
    Scene s;
    Names textures{{}, "texture"}, materials{{}, "material"}, meshes{{}, "mesh"},
        components{{}, "component"};
    bool camera = false, drawn = false;
    int open = -1, openLine = 0; // the component being read, and its line
    std::string text;
    for (int number = 1; std::getline(in, text); ++number) {
        if (const auto hash = text.find('#'); hash != std::string::npos) text.erase(hash);
        std::istringstream words(text);
        std::vector<std::string> w;
        for (std::string word; words >> word;)
            w.push_back(word);
        if (w.empty()) continue;
        Line l(path, number, w);
        const std::string& k = l.keyword();
        const bool inside = k == "part" || k == "use" || k == "end";
        if (inside && open < 0) l.fail(k + " outside a component");
        if (!inside && open >= 0)
            l.fail(k + " inside component '" + s.graph.components[size_t(open)].name +
                   "' (end it first)");
        if (k == "camera") {
            if (camera) l.fail("camera given twice");
            camera = true;
            s.camera.position = l.vec3("camera EX EY EZ");
            s.camera.target = l.vec3("camera TX TY TZ");
            s.camera.verticalFovDegrees = l.number("camera FOV");
            if (!(s.camera.verticalFovDegrees > 0 && s.camera.verticalFovDegrees < 180))
                l.fail("camera: the field of view must be between 0 and 180 degrees");
            const double d = glm::length(s.camera.target - s.camera.position);
            if (const char* why = cg::cameraProblem(s.camera); d == 0 || (why && *why))
                l.fail(std::string("camera: ") + (d == 0 ? "the eye is the point looked at" : why));
            s.camera.zNear = 1e-3 * d;
            s.camera.zFar = 1e4 * d;
        } else if (k == "ambient") {
            s.lighting.ambient = l.colour("ambient R G B");
        } else if (k == "directional") {
            DirectionalLight d;
            d.direction = l.vec3("directional DX DY DZ");
            if (d.direction == glm::dvec3(0.0))
                l.fail("directional: the direction is the zero vector");
            d.colour = l.colour("directional R G B");
            s.lighting.directional.push_back(d);
        } else if (k == "point") {
            PointLight p;
            p.position = l.vec3("point PX PY PZ");
            p.colour = l.colour("point R G B");
            if (l.more()) {
                p.constant = l.number("point C L Q");
                p.linear = l.number("point C L Q");
                p.quadratic = l.number("point C L Q");
                if (p.constant < 0 || p.linear < 0 || p.quadratic < 0 ||
                    p.constant + p.linear + p.quadratic <= 0)
                    l.fail("point: the attenuation C L Q must be at least 0, not all 0");
            }
            s.lighting.point.push_back(p);
        } else if (k == "texture") {
            textures.define(l, int(s.textures.size()));
            Texture t = checker(l.integer("texture N", 1, kMaxTextureSize));
            const std::string mode = l.word("stretch or tile T");
            if (mode == "tile") {
                t.mode = TextureMode::Tile;
                t.tiles = l.number("tile T");
                if (!(t.tiles > 0)) l.fail("tile: the number of tiles must be more than 0");
            } else if (mode != "stretch") {
                l.fail("texture: expected stretch or tile T, found '" + mode + "'");
            }
            s.textures.push_back(std::move(t));
        } else if (k == "material") {
            materials.define(l, int(s.materials.size()));
            Material m;
            m.diffuse = l.colour("material DR DG DB");
            m.specular = l.colour("material SR SG SB");
            m.specularPower = l.number("material POWER");
            if (!(m.specularPower > 0)) l.fail("material: the specular power must be more than 0");
            if (l.more()) {
                const std::string w = l.word("texture NAME");
                if (w != "texture") l.fail("material: expected texture NAME, found '" + w + "'");
                m.texture = textures.find(l);
            }
            s.materials.push_back(m);
        } else if (k == "mesh") {
            const std::string name = w.size() > 1 ? w[1] : "";
            meshes.define(l, int(s.meshes.size()));
            const std::string shape = l.word("sphere, cylinder, box or plane");
            auto smoothness = [&] {
                const std::string how = l.word("smooth or faceted");
                if (how != "smooth" && how != "faceted")
                    l.fail("mesh: expected smooth or faceted, found '" + how + "'");
                return how == "smooth";
            };
            Mesh m;
            if (shape == "sphere") {
                const int slices = l.integer("sphere SLICES", 3, kMaxSlices);
                const int stacks = l.integer("sphere STACKS", 2, kMaxStacks);
                m = sphereMesh(slices, stacks, smoothness());
            } else if (shape == "cylinder") {
                const int slices = l.integer("cylinder SLICES", 3, kMaxSlices);
                m = cylinderMesh(slices, smoothness());
            } else if (shape == "box") {
                m = boxMesh(smoothness());
            } else if (shape == "plane") {
                m = planeMesh();
            } else {
                l.fail("mesh: expected sphere, cylinder, box or plane, found '" + shape + "'");
            }
            m.name = name;
            s.meshes.push_back(std::move(m));
        } else if (k == "component") {
            open = components.define(l, int(s.graph.components.size()));
            openLine = number;
            s.graph.components.push_back({w.size() > 1 ? w[1] : "", {}});
        } else if (k == "part" || k == "use") {
            Part p;
            if (k == "part") {
                p.mesh = meshes.find(l);
                p.material = materials.find(l);
            } else {
                p.component = components.find(l);
                if (p.component == open) l.fail("use: a component cannot contain itself");
            }
            p.transform = transformWords(l);
            s.graph.components[size_t(open)].parts.push_back(p);
            if (instanceCount(s.graph, open) > kMaxInstances)
                l.fail("component '" + s.graph.components[size_t(open)].name +
                       "' draws more than " + std::to_string(kMaxInstances) + " meshes");
        } else if (k == "end") {
            if (s.graph.components[size_t(open)].parts.empty())
                l.fail("component '" + s.graph.components[size_t(open)].name + "' has no parts");
            open = -1;
        } else if (k == "draw") {
            if (drawn) l.fail("draw given twice");
            drawn = true;
            s.graph.root = components.find(l);
        } else {
            l.fail("unknown statement '" + k + "'");
        }
        l.done();
    }
    if (open >= 0)
        throw cg::InputError(
            path, openLine, "component '" + s.graph.components[size_t(open)].name + "' has no end");
    if (!camera) throw cg::InputError(path + ": no camera");
    if (!drawn) throw cg::InputError(path + ": nothing to draw (no draw statement)");
    return s;
}

} // namespace scene3d
