// Mesh files (cg/mesh_io.h): OBJ through tinyobjloader after a line-by-line check of our own,
// ASCII PLY by a small reader (Debian 12 packages no PLY library: hapPLY and tinyply are not
// in it). Both name the file and line of what they refuse.
#include "cg/mesh_io.h"
#include "cg/error.h"

#include <tiny_obj_loader.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

namespace cg {

namespace {

std::string lower(std::string s) {
    for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

// A word shown in a message: at most 20 characters, control bytes as '?'.
std::string shown(const std::string& word) {
    std::string s;
    for (unsigned char c : word.substr(0, 20)) s += c >= 0x20 && c < 0x7f ? char(c) : '?';
    return s;
}

// Lines as tinyobjloader splits them: at "\n", "\r\n" or a lone "\r".
class LineReader {
public:
    explicit LineReader(std::istream& in) : in_(in) {}
    bool next(std::string& line) {
        line.clear();
        bool any = false;
        for (int c; (c = in_.get()) != EOF;) {
            any = true;
            if (c == '\n') break;
            if (c == '\r') {
                if (in_.peek() == '\n') in_.get();
                break;
            }
            line += char(c);
        }
        if (any) ++number_;
        return any;
    }
    int number() const { return number_; }

private:
    std::istream& in_;
    int number_ = 0;
};

// A whole word as an integer ("12", "-3"), or false.
bool integer(const std::string& word, long& value) {
    if (word.empty()) return false;
    std::size_t used = 0;
    try {
        value = std::stol(word, &used);
    } catch (const std::exception&) {
        return false;
    }
    return used == word.size();
}

// One OBJ index (1-based, or negative counting back from the last one read) checked against the
// count read so far.
void checkObjIndex(const std::string& part, const std::string& corner, std::size_t count,
                   const char* what, const std::string& path, int line) {
    long i = 0;
    if (!integer(part, i) || i == 0)
        throw InputError(path, line, "'" + shown(corner) + "' is not a face corner (i, i/t, i//n or i/t/n)");
    const long resolved = i < 0 ? long(count) + 1 + i : i;
    if (resolved < 1 || resolved > long(count))
        throw InputError(path, line,
                         std::string(what) + " " + part + " does not exist (" +
                             std::to_string(count) + " so far)");
}

// The check before tinyobjloader reads the file, which would read "nan" or "1.0x" as 0, skip a
// face naming a vertex that does not exist or read it out of bounds, and say no line.
// Returns the line of each face.
std::vector<int> checkObj(const std::string& path, MeshNeeds needs) {
    static const std::set<std::string> known{"v", "vt", "vn", "f", "l", "o", "g", "s",
                                             "usemtl", "mtllib"};
    std::ifstream in(path, std::ios::binary);
    LineReader lines(in);
    std::string text;
    std::size_t v = 0, vt = 0, vn = 0;
    std::vector<int> faceLines;
    while (lines.next(text)) {
        const int n = lines.number();
        const std::vector<std::string> w = lineWords(text);
        if (w.empty()) continue;
        const std::string& key = w[0];
        if (!known.count(key)) {
            std::string list;
            for (const std::string& k : known) list += (list.empty() ? "" : ", ") + k;
            throw InputError(path, n, "'" + shown(key) + "' is not an OBJ statement read here (" +
                                          list + ")");
        }
        const std::size_t args = w.size() - 1;
        if (key == "v" || key == "vt" || key == "vn") {
            const bool ok = key == "v" ? (args == 3 || args == 4 || args == 6)
                            : key == "vt" ? (args == 2 || args == 3)
                                          : args == 3;
            if (!ok)
                throw InputError(path, n,
                                 key == "v"    ? "a vertex is 3 numbers (x y z), found " + std::to_string(args)
                                 : key == "vt" ? "a texture coordinate is 2 numbers (u v), found " + std::to_string(args)
                                               : "a normal is 3 numbers (x y z), found " + std::to_string(args));
            for (std::size_t k = 1; k < w.size(); ++k) finiteNumber(w[k], path, n);
            (key == "v" ? v : key == "vt" ? vt : vn) += 1;
        } else if (key == "f" || key == "l") {
            if (key == "f") faceLines.push_back(n);
            const std::size_t least = key == "f" ? 3 : 2;
            if (args < least)
                throw InputError(path, n,
                                 std::string(key == "f" ? "a face" : "a line") + " needs " +
                                     std::to_string(least) + " or more vertices, found " +
                                     std::to_string(args));
            for (std::size_t k = 1; k < w.size(); ++k) {
                const std::string& c = w[k];
                const std::size_t s1 = c.find('/');
                checkObjIndex(c.substr(0, s1), c, v, "vertex", path, n);
                const std::size_t s2 = s1 == std::string::npos ? s1 : c.find('/', s1 + 1);
                const std::string t = s1 == std::string::npos
                                          ? std::string()
                                          : c.substr(s1 + 1, s2 == std::string::npos ? s2 : s2 - s1 - 1);
                if (key == "f" && needs.textureCoordinates && t.empty())
                    throw InputError(path, n,
                                     "face corner " + std::to_string(k) + " ('" + shown(c) +
                                         "') has no texture coordinate (i/t or i/t/n)");
                if (s1 == std::string::npos) continue;
                if (!t.empty()) checkObjIndex(t, c, vt, "texture coordinate", path, n);
                if (s2 != std::string::npos) {
                    const std::string nn = c.substr(s2 + 1);
                    if (nn.empty() || nn.find('/') != std::string::npos)
                        throw InputError(path, n, "'" + shown(c) + "' is not a face corner (i, i/t, i//n or i/t/n)");
                    checkObjIndex(nn, c, vn, "normal", path, n);
                }
            }
        }
    }
    return faceLines;
}

MeshFile readObj(const std::string& path, MeshNeeds needs) {
    const std::vector<int> faceLines = checkObj(path, needs);
    tinyobj::attrib_t attrib;
    std::vector<tinyobj::shape_t> shapes;
    std::vector<tinyobj::material_t> ignored;
    std::string warn, err;
    std::ifstream in(path);
    if (!in) throw InputError(path + ": cannot open the mesh file");
    // From a stream with no material reader: "mtllib" files are not opened. Not triangulated:
    // the faces are fanned below, which keeps their sides as drawn edges.
    if (!tinyobj::LoadObj(&attrib, &shapes, &ignored, &warn, &err, &in, nullptr, false)) {
        const std::string first = err.substr(0, err.find('\n'));
        throw InputError(path + ": " + (first.empty() ? "not a readable OBJ file" : first));
    }
    const auto& p = attrib.vertices;
    for (const tinyobj::real_t x : p)
        if (!std::isfinite(x)) // tinyobjloader's own parse of "0e803"
            throw InputError(path + ": tinyobjloader reads a vertex coordinate as not finite "
                                    "(an exponent out of range?)");
    std::vector<glm::dvec3> positions;
    for (std::size_t i = 0; i + 2 < p.size(); i += 3) positions.emplace_back(p[i], p[i + 1], p[i + 2]);

    std::vector<std::vector<int>> faces;
    std::vector<std::vector<tinyobj::index_t>> corners;
    MeshFile file;
    for (const tinyobj::shape_t& shape : shapes) {
        std::size_t at = 0;
        for (const unsigned char count : shape.mesh.num_face_vertices) {
            std::vector<int> face;
            std::vector<tinyobj::index_t> c;
            for (unsigned k = 0; k < count; ++k) {
                c.push_back(shape.mesh.indices[at + k]);
                face.push_back(c.back().vertex_index);
            }
            at += count;
            faces.push_back(face);
            corners.push_back(c);
        }
        std::size_t l = 0;
        for (const int count : shape.lines.num_line_vertices) {
            std::vector<int> line;
            for (int k = 0; k < count; ++k) line.push_back(shape.lines.indices[l + std::size_t(k)].vertex_index);
            l += std::size_t(count);
            file.polylines.push_back(line);
        }
    }
    // The line check above has checked every index as written; tinyobjloader may still read a
    // line its own way (a comment glued to the last index with no newline after it made an
    // index of its own once, in fuzzing), so what it returns is checked too.
    for (const auto& face : faces)
        for (int i : face)
            if (i < 0 || std::size_t(i) >= positions.size())
                throw InputError(path + ": a face names a vertex that does not exist");
    for (const auto& line : file.polylines)
        for (int i : line)
            if (i < 0 || std::size_t(i) >= positions.size())
                throw InputError(path + ": a line ('l') names a vertex that does not exist");
    for (const auto& face : corners)
        for (const tinyobj::index_t& c : face)
            if ((c.texcoord_index >= 0 &&
                 2 * std::size_t(c.texcoord_index) + 1 >= attrib.texcoords.size()) ||
                (c.normal_index >= 0 && 3 * std::size_t(c.normal_index) + 2 >= attrib.normals.size()))
                throw InputError(path + ": a face names a texture coordinate or normal that "
                                        "does not exist");
    file.mesh = triangulatePolygons(std::move(positions), faces);
    // The corners' own data, fanned as triangulatePolygons fans: (0, k, k + 1).
    bool allUV = true, allN = true;
    for (std::size_t f = 0; f < faces.size(); ++f)
        for (std::size_t k = 1; k + 1 < faces[f].size(); ++k) {
            file.faceOfTriangle.push_back(int(f));
            for (const std::size_t j : {std::size_t(0), k, k + 1}) {
                const tinyobj::index_t& c = corners[f][j];
                allUV = allUV && c.texcoord_index >= 0;
                allN = allN && c.normal_index >= 0;
                if (allUV) {
                    const std::size_t t = 2 * std::size_t(c.texcoord_index);
                    file.cornerUVs.emplace_back(attrib.texcoords[t], attrib.texcoords[t + 1]);
                }
                if (allN) {
                    const std::size_t q = 3 * std::size_t(c.normal_index);
                    file.cornerNormals.emplace_back(attrib.normals[q], attrib.normals[q + 1],
                                                    attrib.normals[q + 2]);
                }
            }
        }
    if (!allUV) file.cornerUVs.clear();
    if (!allN) file.cornerNormals.clear();
    if (faceLines.size() != faces.size())
        throw InputError(path + ": tinyobjloader read " + std::to_string(faces.size()) +
                         " faces from " + std::to_string(faceLines.size()) + " 'f' lines");
    file.faceLine = faceLines;
    return file;
}

// ---------------------------------------------------------------- PLY (ASCII)

struct PlyProperty {
    std::string name;
    bool list = false;
};

struct PlyElement {
    std::string name;
    long count = 0;
    std::vector<PlyProperty> properties;
    int line = 0;
};

std::vector<std::string> words(const std::string& line) {
    std::istringstream in(line);
    std::vector<std::string> w;
    for (std::string s; in >> s;) w.push_back(s);
    return w;
}

const std::set<std::string>& plyTypes() {
    static const std::set<std::string> t{"char",  "uchar", "short",   "ushort", "int",
                                         "uint",  "float", "double",  "int8",   "uint8",
                                         "int16", "uint16", "int32",  "uint32", "float32",
                                         "float64"};
    return t;
}

MeshFile readPly(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path + ": cannot open the mesh file");
    LineReader lines(in);
    std::string text;
    if (!lines.next(text) || words(text) != std::vector<std::string>{"ply"})
        throw InputError(path, 1, "a PLY file starts with the line 'ply'");
    std::vector<PlyElement> elements;
    bool format = false, ended = false;
    while (!ended && lines.next(text)) {
        const int n = lines.number();
        const std::vector<std::string> w = words(text);
        if (w.empty()) continue;
        if (w[0] == "comment" || w[0] == "obj_info") continue;
        if (w[0] == "format") {
            if (w.size() != 3 || w[2] != "1.0")
                throw InputError(path, n, "expected 'format ascii 1.0'");
            if (w[1] != "ascii")
                throw InputError(path, n, "only ASCII PLY is read here, not " + shown(w[1]));
            format = true;
        } else if (w[0] == "element") {
            long count = -1;
            if (w.size() != 3 || !integer(w[2], count) || count < 0)
                throw InputError(path, n, "expected 'element NAME COUNT' with a count of 0 or more");
            elements.push_back({w[1], count, {}, n});
        } else if (w[0] == "property") {
            if (elements.empty()) throw InputError(path, n, "a property before any element");
            const bool list = w.size() > 1 && w[1] == "list";
            if (list ? (w.size() != 5 || !plyTypes().count(w[2]) || !plyTypes().count(w[3]))
                     : (w.size() != 3 || !plyTypes().count(w[1])))
                throw InputError(path, n,
                                 "expected 'property TYPE NAME' or 'property list COUNT_TYPE "
                                 "TYPE NAME' with PLY's types (uchar, int, float, ...)");
            elements.back().properties.push_back({w.back(), list});
        } else if (w[0] == "end_header") {
            ended = true;
        } else {
            throw InputError(path, n, "'" + shown(w[0]) + "' is not a PLY header line");
        }
    }
    if (!ended) throw InputError(path, lines.number(), "the header has no 'end_header'");
    if (!format) throw InputError(path, lines.number(), "the header has no 'format ascii 1.0'");

    std::vector<glm::dvec3> positions;
    std::vector<std::vector<int>> faces;
    std::vector<int> faceLines;
    bool haveVertices = false, haveFaces = false;
    for (const PlyElement& e : elements) {
        int xyz[3] = {-1, -1, -1}, indices = -1;
        for (std::size_t k = 0; k < e.properties.size(); ++k) {
            const PlyProperty& p = e.properties[k];
            if (!p.list && (p.name == "x" || p.name == "y" || p.name == "z")) xyz[p.name[0] - 'x'] = int(k);
            if (p.list && (p.name == "vertex_indices" || p.name == "vertex_index")) indices = int(k);
        }
        const bool isVertex = e.name == "vertex", isFace = e.name == "face";
        if (isVertex && (xyz[0] < 0 || xyz[1] < 0 || xyz[2] < 0))
            throw InputError(path, e.line, "the vertex element needs properties x, y and z");
        if (isFace && indices < 0)
            throw InputError(path, e.line, "the face element needs a list property vertex_indices");
        if (isFace && !haveVertices)
            throw InputError(path, e.line, "the face element comes before the vertex element");
        haveVertices = haveVertices || isVertex;
        haveFaces = haveFaces || isFace;
        for (long i = 0; i < e.count; ++i) {
            do {
                if (!lines.next(text))
                    throw InputError(path, lines.number(),
                                     "the file ends after " + std::to_string(i) + " of " +
                                         std::to_string(e.count) + " " + e.name + " lines");
            } while (words(text).empty());
            const int n = lines.number();
            const std::vector<std::string> w = words(text);
            std::size_t at = 0;
            glm::dvec3 p(0.0);
            std::vector<int> face;
            for (std::size_t k = 0; k < e.properties.size(); ++k) {
                const PlyProperty& prop = e.properties[k];
                if (at >= w.size())
                    throw InputError(path, n, "this " + e.name + " line ends before its property " + prop.name);
                if (prop.list) {
                    long count = 0;
                    if (!integer(w[at], count) || count < 0)
                        throw InputError(path, n, "'" + shown(w[at]) + "' is not a list length");
                    ++at;
                    if (at + std::size_t(count) > w.size())
                        throw InputError(path, n,
                                         "the list " + prop.name + " has " + std::to_string(count) +
                                             " entries but the line ends after " +
                                             std::to_string(w.size() - at));
                    for (long j = 0; j < count; ++j, ++at) {
                        if (int(k) == indices && isFace) {
                            long v = 0;
                            if (!integer(w[at], v))
                                throw InputError(path, n, "'" + shown(w[at]) + "' is not a vertex index");
                            if (v < 0 || v >= long(positions.size()))
                                throw InputError(path, n,
                                                 "vertex " + w[at] + " does not exist (" +
                                                     std::to_string(positions.size()) + " vertices)");
                            face.push_back(int(v));
                        } else {
                            finiteNumber(w[at], path, n);
                        }
                    }
                } else {
                    const double value = finiteNumber(w[at], path, n);
                    for (int c = 0; c < 3; ++c)
                        if (isVertex && int(k) == xyz[c]) p[c] = value;
                    ++at;
                }
            }
            if (at != w.size())
                throw InputError(path, n,
                                 "this " + e.name + " line has " + std::to_string(w.size() - at) +
                                     " more words than the header's properties");
            if (isVertex) positions.push_back(p);
            if (isFace) {
                if (face.size() < 3)
                    throw InputError(path, n,
                                     "a face needs 3 or more vertices, found " + std::to_string(face.size()));
                faces.push_back(face);
                faceLines.push_back(n);
            }
        }
    }
    while (lines.next(text))
        if (!words(text).empty())
            throw InputError(path, lines.number(), "more lines than the header's elements count");
    if (!haveVertices) throw InputError(path + ": no vertex element");
    if (!haveFaces) throw InputError(path + ": no face element");
    MeshFile file;
    file.mesh = triangulatePolygons(std::move(positions), faces);
    file.faceLine = faceLines;
    for (std::size_t f = 0; f < faces.size(); ++f)
        for (std::size_t k = 1; k + 1 < faces[f].size(); ++k) file.faceOfTriangle.push_back(int(f));
    return file;
}

} // namespace

MeshFile readMeshFile(const std::string& path, MeshNeeds needs) {
    if (!std::filesystem::is_regular_file(path)) throw InputError(path + ": no such mesh file");
    const std::string ext = lower(std::filesystem::path(path).extension().string());
    MeshFile file;
    if (ext == ".obj")
        file = readObj(path, needs);
    else if (ext == ".ply" && needs.textureCoordinates)
        throw InputError(path + ": a PLY file carries no texture coordinates here; this needs "
                                "an OBJ file with a 'vt' at every face corner");
    else if (ext == ".ply")
        file = readPly(path);
    else
        throw InputError(path + ": not a mesh file this kit reads (.obj or .ply)");
    if ((needs.faces || needs.textureCoordinates) && file.mesh.triangles.empty())
        throw InputError(path + (ext == ".obj" ? ": no faces (an OBJ mesh needs 'f' lines)"
                                               : ": no faces (its face element has none)"));
    return file;
}

TriMesh loadMesh(const std::string& path) { return readMeshFile(path).mesh; }

void savePly(const TriMesh& mesh, const std::string& path) {
    std::ofstream out(path);
    if (!out) throw InputError(path + ": cannot be written");
    out.precision(17);
    out << "ply\nformat ascii 1.0\nelement vertex " << mesh.positions.size()
        << "\nproperty double x\nproperty double y\nproperty double z\nelement face "
        << mesh.triangles.size() << "\nproperty list uchar int vertex_indices\nend_header\n";
    for (const glm::dvec3& p : mesh.positions) out << p.x << ' ' << p.y << ' ' << p.z << '\n';
    for (const glm::ivec3& t : mesh.triangles) out << "3 " << t[0] << ' ' << t[1] << ' ' << t[2] << '\n';
    if (!out) throw InputError(path + ": cannot be written");
}

} // namespace cg
