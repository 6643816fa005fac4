#include "cg/scene.h"

#include "cg/error.h"
#include "json_lines.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/mat3x3.hpp>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <tiny_obj_loader.h>

namespace cg {
namespace {

using nlohmann::json;

// A message on one line: the control characters that a JSON string may hold escaped ("\n" in
// a key, a material name or an OBJ path) are written as JSON writes them.
std::string oneLine(const std::string& message) {
    std::string out;
    for (const char c : message) {
        if (c == '\n')
            out += "\\n";
        else if (c == '\r')
            out += "\\r";
        else if (c == '\t')
            out += "\\t";
        else if ((unsigned char)c < 0x20 || c == 0x7f) {
            char code[8];
            std::snprintf(code, sizeof code, "\\u%04x", unsigned((unsigned char)c));
            out += code;
        } else {
            out += c;
        }
    }
    return out;
}

// Reads values out of the parsed scene, reporting each problem at its line.
class Reader {
public:
    Reader(std::string path, const std::string& text) : path_(std::move(path)), lines_(text) {}

    [[noreturn]] void fail(const std::string& pointer, const std::string& message) const {
        throw InputError(path_, lines_.line(pointer), oneLine(message));
    }

    void onlyKeys(const json& object, const std::string& at, const std::set<std::string>& known,
                  const char* what) const {
        if (!object.is_object())
            fail(at, std::string(what) + " must be an object { ... }");
        for (const auto& [key, value] : object.items()) {
            if (!known.count(key)) {
                std::string list;
                for (const std::string& k : known)
                    list += (list.empty() ? "" : ", ") + k;
                fail(at + "/" + key, "unknown key \"" + key + "\" in " + what +
                                         " (this lab understands: " + list + ")");
            }
        }
    }

    void require(const json& object, const std::string& at, const char* key,
                 const char* what) const {
        if (!object.contains(key))
            fail(at, std::string(what) + " needs \"" + key + "\"");
    }

    double number(const json& v, const std::string& at, double lo, double hi) const {
        if (!v.is_number())
            fail(at, "expected a number, found " + std::string(v.type_name()));
        const double x = v.get<double>();
        if (!std::isfinite(x) || x < lo || x > hi) {
            std::ostringstream s;
            s << "the value " << x << " is outside [" << lo << ", " << hi << "]";
            fail(at, s.str());
        }
        return x;
    }

    glm::dvec3 vec3(const json& v, const std::string& at, double lo = -1e300,
                    double hi = 1e300) const {
        if (!v.is_array() || v.size() != 3)
            fail(at, "expected 3 numbers [x, y, z]");
        return {number(v[0], at + "/0", lo, hi), number(v[1], at + "/1", lo, hi),
                number(v[2], at + "/2", lo, hi)};
    }

    std::string string(const json& v, const std::string& at) const {
        if (!v.is_string())
            fail(at, "expected a string");
        return v.get<std::string>();
    }

    const std::string& path() const { return path_; }

private:
    std::string path_;
    detail::JsonLines lines_;
};

Camera readCamera(const Reader& r, const json& j, const SceneFeatures& f) {
    const std::string at = "/camera";
    std::set<std::string> keys{"type", "position", "target", "up", "near", "far", "fov"};
    if (f.orthographic)
        keys.insert("height");
    r.onlyKeys(j, at, keys, "the camera");
    Camera c;
    if (j.contains("type")) {
        const std::string type = r.string(j["type"], at + "/type");
        if (type == "orthographic" && f.orthographic)
            c.projection = Camera::Projection::Orthographic;
        else if (type != "perspective")
            r.fail(at + "/type", "camera type \"" + type + "\": this lab knows " +
                                     (f.orthographic ? "perspective, orthographic" : "perspective"));
    }
    r.require(j, at, "position", "the camera");
    r.require(j, at, "target", "the camera");
    c.position = r.vec3(j["position"], at + "/position");
    c.target = r.vec3(j["target"], at + "/target");
    if (j.contains("up"))
        c.up = r.vec3(j["up"], at + "/up");
    if (j.contains("near"))
        c.zNear = r.number(j["near"], at + "/near", 1e-300, 1e300);
    if (j.contains("far"))
        c.zFar = r.number(j["far"], at + "/far", 1e-300, 1e300);
    if (j.contains("fov")) {
        if (c.projection == Camera::Projection::Orthographic)
            r.fail(at + "/fov", "an orthographic camera has a \"height\", not a \"fov\"");
        c.verticalFovDegrees = r.number(j["fov"], at + "/fov", 0, 180);
    }
    if (j.contains("height")) {
        if (c.projection != Camera::Projection::Orthographic)
            r.fail(at + "/height", "a perspective camera has a \"fov\", not a \"height\"");
        c.orthoHeight = r.number(j["height"], at + "/height", 0, 1e300);
    }
    if (*cameraProblem(c))
        r.fail(at, std::string("the camera: ") + cameraProblem(c));
    return c;
}

Material readMaterial(const Reader& r, const json& j, const std::string& at,
                      const SceneFeatures& f) {
    std::set<std::string> keys{"diffuse"};
    if (f.glossy)
        keys.insert({"glossy", "shininess"});
    if (f.emission)
        keys.insert("emission");
    r.onlyKeys(j, at, keys, "a material");
    Material m;
    if (j.contains("diffuse"))
        m.diffuse = glm::vec3(r.vec3(j["diffuse"], at + "/diffuse", 0.0, 1.0));
    if (j.contains("glossy"))
        m.glossy = glm::vec3(r.vec3(j["glossy"], at + "/glossy", 0.0, 1.0));
    if (j.contains("shininess"))
        m.shininess = float(r.number(j["shininess"], at + "/shininess", 1.0, 1e6));
    if (j.contains("emission"))
        m.emission = glm::vec3(r.vec3(j["emission"], at + "/emission", 0.0, 1e30));
    for (int c = 0; c < 3; ++c)
        if (m.diffuse[c] + m.glossy[c] > 1.0f)
            r.fail(at, "diffuse + glossy exceeds 1 in a channel: the surface would reflect more "
                       "light than it receives");
    return m;
}

// translate * rotate * scale, from a mesh entry's optional keys.
glm::dmat4 readTransform(const Reader& r, const json& j, const std::string& at) {
    glm::dmat4 m(1.0);
    if (j.contains("translate"))
        m = glm::translate(m, r.vec3(j["translate"], at + "/translate"));
    if (j.contains("rotate")) {
        const json& v = j["rotate"];
        if (!v.is_array() || v.size() != 4)
            r.fail(at + "/rotate", "expected [axis x, axis y, axis z, degrees]");
        const glm::dvec3 axis{r.number(v[0], at + "/rotate/0", -1e300, 1e300),
                              r.number(v[1], at + "/rotate/1", -1e300, 1e300),
                              r.number(v[2], at + "/rotate/2", -1e300, 1e300)};
        const double degrees = r.number(v[3], at + "/rotate/3", -1e300, 1e300);
        if (!(glm::length(axis) > 0.0))
            r.fail(at + "/rotate", "the rotation axis is zero");
        m = glm::rotate(m, glm::radians(degrees), glm::normalize(axis));
    }
    if (j.contains("scale")) {
        const json& v = j["scale"];
        const glm::dvec3 s = v.is_number()
                                 ? glm::dvec3(r.number(v, at + "/scale", 1e-300, 1e300))
                                 : r.vec3(v, at + "/scale", 1e-300, 1e300);
        m = glm::scale(m, s);
    }
    return m;
}

// tinyobjloader reads a malformed number ("nan", "1.0x") as 0 without a word, so the number
// lines are checked first: every field of "v" and "vn" must be a whole, finite number. Only the
// statements of the OBJ subset that tinyobjloader reads with checks are let through: the others
// (its extensions "vw", skin weights, and "t", tags) it reads with none, a joint id of 1e21 or a
// tag count of -1 undefined behaviour or an exception from deep inside it.
struct ObjNumberLines {
    std::vector<int> v, vn; // the line of each "v" and of each "vn", in order
};

ObjNumberLines checkObjLines(const std::string& path) {
    ObjNumberLines at;
    static const std::set<std::string> known{"v", "vn", "vt", "f", "l", "p", "o", "g", "s",
                                             "usemtl", "mtllib"};
    std::ifstream in(path, std::ios::binary);
    std::string line, word;
    // Lines end as tinyobjloader ends them: at "\n", "\r\n" or a lone "\r" (so a "vw" after a
    // '\r' in a comment is a line of its own here too).
    auto next = [&in, &line] {
        line.clear();
        for (int c; (c = in.get()) != EOF;) {
            if (c == '\n')
                return true;
            if (c == '\r') {
                if (in.peek() == '\n')
                    in.get();
                return true;
            }
            line += char(c);
        }
        return !line.empty();
    };
    for (int n = 1; next(); ++n) {
        std::istringstream s(line);
        if (!(s >> word) || word[0] == '#')
            continue;
        if (!known.count(word)) {
            std::string list;
            for (const std::string& k : known)
                list += (list.empty() ? "" : ", ") + k;
            std::string shown;
            for (unsigned char c : word.substr(0, 20))
                shown += c >= 0x20 && c < 0x7f ? char(c) : '?';
            throw InputError(path, n, "'" + shown + "' is not an OBJ statement this kit reads (" +
                                          list + ")");
        }
        if (word != "v" && word != "vn")
            continue;
        (word == "v" ? at.v : at.vn).push_back(n);
        int count = 0;
        while (s >> word) {
            finiteNumber(word, path, n);
            ++count;
        }
        if (count < 3)
            throw InputError(path, n, "expected 3 numbers (x y z), found " + std::to_string(count));
    }
    return at;
}

// tinyobjloader parses numbers its own way, and reads some that strtod finds finite as not
// finite ("0e803": 0 times 10^803, nan): the values it read are checked too, each "v" or "vn"
// named by its line where the counts agree.
void checkObjValues(const std::string& path, const std::vector<tinyobj::real_t>& values,
                    const std::vector<int>& lines, const char* what) {
    for (size_t i = 0; i < values.size(); ++i) {
        if (std::isfinite(values[i]))
            continue;
        const std::string m = std::string("tinyobjloader reads a number of this ") + what +
                              " as " + (std::isnan(values[i]) ? "nan" : "infinite") +
                              " (an exponent out of range?)";
        if (values.size() == 3 * lines.size())
            throw InputError(path, lines[i / 3], m);
        throw InputError(path + ": " + m);
    }
}

// v / |v|; when |v| overflows (1e200: its square does) or underflows (1e-200), v is scaled by
// its largest component first. Zero (or not finite) gives zero.
glm::dvec3 unitOrZero(glm::dvec3 v) {
    const double len = glm::length(v);
    if (std::isfinite(len) && len > 1e-150)
        return v / len;
    const double m = std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)});
    if (!(m > 0.0) || !std::isfinite(m))
        return glm::dvec3(0.0);
    v /= m;
    return v / glm::length(v);
}

// The unit normal of a face (zero if it is degenerate). A triangle at 1e308 has edges that
// overflow and one at 1e155 a cross product that does: its vertices are then scaled to at most
// 1 first.
glm::dvec3 faceNormal(const glm::dvec3 (&p)[3]) {
    const glm::dvec3 n = glm::cross(p[1] - p[0], p[2] - p[0]);
    if (std::isfinite(n.x) && std::isfinite(n.y) && std::isfinite(n.z))
        return unitOrZero(n);
    double m = 0.0;
    for (const glm::dvec3& q : p)
        m = std::max({m, std::abs(q.x), std::abs(q.y), std::abs(q.z)});
    return unitOrZero(glm::cross(p[1] / m - p[0] / m, p[2] / m - p[0] / m));
}

// A matrix that takes normals to normals under m: its inverse transpose, or, where that
// overflows (a scale of 1e300 has a determinant of 1e900), the same up to a positive factor:
// the cofactor matrix of m scaled to at most 1.
glm::dmat3 normalMatrix(const glm::dmat3& m) {
    const glm::dmat3 it = glm::transpose(glm::inverse(m));
    bool finite = true;
    double s = 0.0;
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r) {
            finite = finite && std::isfinite(it[c][r]);
            s = std::max(s, std::abs(m[c][r]));
        }
    if (finite)
        return it;
    const glm::dmat3 a = m / s;
    const glm::dmat3 cof(glm::cross(a[1], a[2]), glm::cross(a[2], a[0]), glm::cross(a[0], a[1]));
    return glm::dot(a[0], cof[0]) < 0.0 ? -cof : cof; // the determinant's sign
}

} // namespace

std::vector<Triangle> loadObj(const std::string& path, int material) {
    tinyobj::attrib_t attrib;
    std::vector<tinyobj::shape_t> shapes;
    std::vector<tinyobj::material_t> ignored;
    std::string warn, err;
    if (!std::filesystem::is_regular_file(path))
        throw InputError(path + ": no such mesh file");
    const ObjNumberLines lines = checkObjLines(path);
    // From a stream with no material reader: the kit takes no materials from an OBJ, so its
    // "mtllib" files are not read at all.
    std::ifstream in(path);
    if (!in)
        throw InputError(path + ": cannot open the mesh file");
    if (!tinyobj::LoadObj(&attrib, &shapes, &ignored, &warn, &err, &in, nullptr, true)) {
        std::string first = err.substr(0, err.find('\n'));
        throw InputError(path + ": " + (first.empty() ? "not a readable OBJ file" : first));
    }
    checkObjValues(path, attrib.vertices, lines.v, "vertex");
    checkObjValues(path, attrib.normals, lines.vn, "normal");
    const auto& v = attrib.vertices;
    std::vector<Triangle> out;
    for (const auto& shape : shapes) {
        const auto& idx = shape.mesh.indices;
        for (size_t f = 0; f + 2 < idx.size(); f += 3) {
            Triangle t;
            t.material = material;
            bool haveNormals = true;
            for (int k = 0; k < 3; ++k) {
                const auto& ix = idx[f + k];
                if (ix.vertex_index < 0 || 3 * size_t(ix.vertex_index) + 2 >= v.size())
                    throw InputError(path + ": a face refers to a vertex that does not exist");
                t.p[k] = {v[3 * ix.vertex_index], v[3 * ix.vertex_index + 1],
                          v[3 * ix.vertex_index + 2]};
                const auto& vn = attrib.normals;
                if (ix.normal_index >= 0 && 3 * size_t(ix.normal_index) + 2 < vn.size()) {
                    t.n[k] = {vn[3 * ix.normal_index], vn[3 * ix.normal_index + 1],
                              vn[3 * ix.normal_index + 2]};
                    t.n[k] = unitOrZero(t.n[k]);
                    if (t.n[k] == glm::dvec3(0.0))
                        throw InputError(path + ": a face uses a zero normal (vn 0 0 0)");
                } else {
                    haveNormals = false;
                }
            }
            if (!haveNormals) {
                // Face normal; a degenerate triangle keeps a zero normal (it is never hit).
                const glm::dvec3 n = faceNormal(t.p);
                for (auto& nk : t.n)
                    nk = n;
            }
            out.push_back(t);
        }
    }
    if (out.empty())
        throw InputError(path + ": no faces (an OBJ mesh needs 'f' lines)");
    return out;
}

Scene loadScene(const std::string& path, const SceneFeatures& features) {
    std::ifstream in(path, std::ios::binary);
    if (!in)
        throw InputError(path + ": cannot open the scene file");
    std::stringstream buffer;
    buffer << in.rdbuf();
    const std::string text = buffer.str();
    json root;
    try {
        root = json::parse(text, nullptr, true, /*ignore_comments=*/true);
    } catch (const json::parse_error& e) {
        int line = 1;
        for (size_t i = 0; i < std::min(e.byte, text.size()); ++i)
            line += text[i] == '\n';
        std::string what = e.what();
        const size_t colon = what.find(": ", what.find("parse error"));
        throw InputError(path, line, "JSON " + (colon == std::string::npos
                                                    ? what
                                                    : what.substr(colon + 2)));
    } catch (const json::exception& e) {
        // The reader's other refusal, a number too large for a double ("1e999"), is an
        // out_of_range that names the number but not its place: the line it first appears on.
        std::string what = e.what();
        const size_t bracket = what.find("] ");
        if (bracket != std::string::npos)
            what = what.substr(bracket + 2);
        const size_t open = what.find('\''), close = what.rfind('\'');
        const size_t at = open < close ? text.find(what.substr(open + 1, close - open - 1))
                                       : std::string::npos;
        const int line = at == std::string::npos
                             ? 1
                             : 1 + int(std::count(text.begin(), text.begin() + long(at), '\n'));
        throw InputError(path, line, "JSON " + what);
    }
    const Reader r(path, text);
    std::set<std::string> keys{"camera", "background", "materials", "meshes"};
    if (features.pointLights)
        keys.insert("lights");
    r.onlyKeys(root, "", keys, "the scene");
    Scene scene;
    scene.path = path;
    r.require(root, "", "camera", "a scene");
    r.require(root, "", "meshes", "a scene");
    scene.camera = readCamera(r, root["camera"], features);
    if (root.contains("background"))
        scene.background = glm::vec3(r.vec3(root["background"], "/background", 0.0, 1e30));

    std::map<std::string, int> materialIndex;
    scene.materials.push_back(Material{"default", glm::vec3(0.8f), glm::vec3(0.0f), 1.0f});
    if (root.contains("materials")) {
        const json& ms = root["materials"];
        if (!ms.is_object())
            r.fail("/materials", "\"materials\" must be an object of named materials");
        for (const auto& [name, m] : ms.items()) {
            Material mat = readMaterial(r, m, "/materials/" + name, features);
            mat.name = name;
            materialIndex[name] = int(scene.materials.size());
            scene.materials.push_back(mat);
        }
    }

    const json& meshes = root["meshes"];
    if (!meshes.is_array() || meshes.empty())
        r.fail("/meshes", "\"meshes\" must be a non-empty list");
    const std::filesystem::path dir = std::filesystem::path(path).parent_path();
    for (size_t i = 0; i < meshes.size(); ++i) {
        const std::string at = "/meshes/" + std::to_string(i);
        const json& m = meshes[i];
        r.onlyKeys(m, at, {"obj", "material", "translate", "rotate", "scale"}, "a mesh");
        r.require(m, at, "obj", "a mesh");
        int material = 0;
        if (m.contains("material")) {
            const std::string name = r.string(m["material"], at + "/material");
            auto it = materialIndex.find(name);
            if (it == materialIndex.end())
                r.fail(at + "/material", "no material named \"" + name + "\" in \"materials\"");
            material = it->second;
        }
        const glm::dmat4 xf = readTransform(r, m, at);
        const glm::dmat3 normalXf = normalMatrix(glm::dmat3(xf));
        const std::string objPath = (dir / r.string(m["obj"], at + "/obj")).string();
        std::vector<Triangle> tris;
        try {
            tris = loadObj(objPath, material);
        } catch (const InputError& e) {
            r.fail(at + "/obj", e.what());
        }
        for (Triangle& t : tris) {
            for (int k = 0; k < 3; ++k) {
                t.p[k] = glm::dvec3(xf * glm::dvec4(t.p[k], 1.0));
                t.n[k] = unitOrZero(normalXf * t.n[k]);
            }
            scene.triangles.push_back(t);
        }
    }

    if (root.contains("lights")) {
        const json& ls = root["lights"];
        if (!ls.is_array())
            r.fail("/lights", "\"lights\" must be a list");
        for (size_t i = 0; i < ls.size(); ++i) {
            const std::string at = "/lights/" + std::to_string(i);
            r.onlyKeys(ls[i], at, {"type", "position", "power"}, "a light");
            r.require(ls[i], at, "position", "a light");
            r.require(ls[i], at, "power", "a light");
            if (ls[i].contains("type") && r.string(ls[i]["type"], at + "/type") != "point")
                r.fail(at + "/type", "this lab knows only \"point\" lights");
            PointLight l;
            l.position = r.vec3(ls[i]["position"], at + "/position");
            l.powerWatts = glm::vec3(r.vec3(ls[i]["power"], at + "/power", 0.0, 1e30));
            scene.lights.push_back(l);
        }
    }
    return scene;
}

} // namespace cg
