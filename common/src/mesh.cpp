#include "cg/mesh.h"

#include "cg/error.h"
#include "cg/eye_ray.h"
#include "cg/parallel.h"
#include "cg/raytrace.h"
#include "cg/scene.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <memory>
#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>
#include <glm/trigonometric.hpp>
#include <utility>

namespace cg {

std::string meshProblem(const TriMesh& mesh) {
    for (size_t i = 0; i < mesh.positions.size(); ++i) {
        const glm::dvec3& p = mesh.positions[i];
        const bool finite = std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
        if (!finite)
            return "vertex " + std::to_string(i) + " is not a finite point";
    }
    if (!mesh.drawnEdges.empty() && mesh.drawnEdges.size() != mesh.triangles.size())
        return "drawnEdges has " + std::to_string(mesh.drawnEdges.size()) + " masks for " +
               std::to_string(mesh.triangles.size()) + " triangles";
    const long n = long(mesh.positions.size());
    for (size_t t = 0; t < mesh.triangles.size(); ++t)
        for (int k = 0; k < 3; ++k) {
            const int v = mesh.triangles[t][k];
            if (v < 0 || v >= n)
                return "triangle " + std::to_string(t) + " names vertex " + std::to_string(v) +
                       " of " + std::to_string(n);
        }
    return "";
}

TriMesh triangulatePolygons(std::vector<glm::dvec3> positions,
                            const std::vector<std::vector<int>>& faces) {
    TriMesh mesh;
    mesh.positions = std::move(positions);
    for (size_t f = 0; f < faces.size(); ++f) {
        const std::vector<int>& face = faces[f];
        if (face.size() < 3)
            throw InputError("triangulatePolygons: face " + std::to_string(f) + " has " +
                             std::to_string(face.size()) + " corners");
        // Triangle (0, i, i + 1): its edge i -> i + 1 (bit 1) is always a side of the face;
        // 0 -> i (bit 0) only for the first triangle, i + 1 -> 0 (bit 2) only for the last.
        for (size_t i = 1; i + 1 < face.size(); ++i) {
            mesh.triangles.emplace_back(face[0], face[i], face[i + 1]);
            std::uint8_t mask = 2;
            if (i == 1) mask |= 1;
            if (i + 2 == face.size()) mask |= 4;
            mesh.drawnEdges.push_back(mask);
        }
    }
    return mesh;
}

void meshBounds(const TriMesh& mesh, glm::dvec3& lo, glm::dvec3& hi) {
    lo = hi = glm::dvec3(0.0);
    if (mesh.positions.empty()) return;
    lo = hi = mesh.positions[0];
    for (const glm::dvec3& p : mesh.positions) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
}

Camera frameMesh(const TriMesh& mesh, const glm::dvec3& direction, double verticalFovDegrees,
                 double fill) {
    glm::dvec3 lo, hi;
    meshBounds(mesh, lo, hi);
    const glm::dvec3 centre = 0.5 * (lo + hi);
    const double radius = std::max(0.5 * glm::length(hi - lo), 1e-9);
    const double halfAngle = 0.5 * glm::radians(verticalFovDegrees);
    // The sphere's silhouette subtends asin(r / d); it should be `fill` of the half-angle.
    const double distance = radius / std::sin(std::max(fill, 1e-3) * halfAngle);
    Camera camera;
    camera.verticalFovDegrees = verticalFovDegrees;
    camera.target = centre;
    camera.position = centre + distance * glm::normalize(direction);
    const glm::dvec3 view = glm::normalize(centre - camera.position);
    camera.up = std::abs(view.y) > 0.99 ? glm::dvec3(0.0, 0.0, -1.0) : glm::dvec3(0.0, 1.0, 0.0);
    camera.zNear = std::max(distance - radius, 1e-6) * 0.5;
    camera.zFar = (distance + radius) * 2.0;
    return camera;
}

namespace {

// The mesh as the ray tracer's scene, and the ray through each pixel's centre: what renderMesh
// and meshHits share, so that both see exactly the same triangle at every pixel.
struct MeshRays {
    Scene scene;
    std::unique_ptr<RayScene> rays;
    Camera camera;
    int w, h;
    glm::dvec3 forward; // the view direction
    bool ortho;
    double window;

    MeshRays(const TriMesh& mesh, const Camera& cam, int width, int height, const char* who)
        : camera(cam), w(width), h(height) {
        const std::string problem = meshProblem(mesh);
        if (!problem.empty()) throw InputError(std::string(who) + ": " + problem);
        if (width < 1 || height < 1)
            throw InputError(std::string(who) + ": the picture must be at least 1 x 1 pixels");
        if (const char* why = cameraProblem(cam); why && *why)
            throw InputError(std::string(who) + ": " + why);
        scene.camera = cam;
        scene.triangles.reserve(mesh.triangles.size());
        for (const glm::ivec3& t : mesh.triangles) {
            Triangle tri;
            for (int k = 0; k < 3; ++k) tri.p[k] = mesh.positions[size_t(t[k])];
            const glm::dvec3 n = glm::cross(tri.p[1] - tri.p[0], tri.p[2] - tri.p[0]);
            const double len = glm::length(n);
            for (int k = 0; k < 3; ++k) tri.n[k] = len > 0 ? n / len : glm::dvec3(0.0, 0.0, 1.0);
            scene.triangles.push_back(tri);
        }
        rays = std::make_unique<RayScene>(scene);
        forward = -glm::dvec3(cam.cameraToWorld()[2]);
        ortho = cam.projection == Camera::Projection::Orthographic;
        window = cam.viewWindowHeight();
    }

    // The ray through the centre of pixel (x, y) (cg::eyeRayThrough); a perspective ray is
    // scaled to unit depth, so that its t is the depth along the view direction (and zNear
    // clips at the plane): dir is not unit.
    void eyeRay(int x, int y, glm::dvec3& origin, glm::dvec3& dir) const {
        const EyeRay ray = eyeRayThrough(camera, w, h, x + 0.5, y + 0.5);
        origin = ray.origin;
        dir = ortho ? ray.direction : ray.direction / glm::dot(ray.direction, forward);
    }
};

} // namespace

Image renderMesh(const TriMesh& mesh, const Camera& camera, const MeshPicture& style) {
    const MeshRays view(mesh, camera, style.width, style.height, "renderMesh");
    if (!style.markedEdges.empty() && style.markedEdges.size() != mesh.triangles.size())
        throw InputError("renderMesh: markedEdges has " + std::to_string(style.markedEdges.size()) +
                         " masks for " + std::to_string(mesh.triangles.size()) + " triangles");
    const Scene& scene = view.scene;
    const int w = style.width, h = style.height;
    const bool ortho = view.ortho;
    const double window = view.window;
    Image image(w, h, 3);
    parallelTiles(w, h, 16, [&](const Tile& tile) {
        for (int y = tile.y0; y < tile.y1; ++y)
            for (int x = tile.x0; x < tile.x1; ++x) {
                glm::dvec3 origin, dir;
                view.eyeRay(x, y, origin, dir);
                glm::vec3 colour = style.background;
                const auto hit = view.rays->closestHit(origin, dir, camera.zNear);
                if (hit) {
                    const glm::dvec3 n = hit->faceNormal;
                    const glm::dvec3 unitDir = glm::normalize(dir);
                    const double facing = glm::dot(n, -unitDir);
                    const glm::vec3 albedo = facing >= 0.0 ? style.front : style.back;
                    colour = albedo * float(0.15 + 0.85 * std::abs(facing));
                    const Triangle& marked = scene.triangles[size_t(hit->triangle)];
                    const unsigned marks = style.markedEdges.empty()
                                               ? 0u
                                               : style.markedEdges[size_t(hit->triangle)];
                    bool isMarked = false;
                    if (marks) {
                        // As the edges below, one pixel either side instead of half of one.
                        const double b[3] = {1.0 - hit->b1 - hit->b2, hit->b1, hit->b2};
                        const double area2 = glm::length(
                            glm::cross(marked.p[1] - marked.p[0], marked.p[2] - marked.p[0]));
                        const double pixel = (ortho ? window : hit->t * window) / h;
                        for (int i = 0; i < 3 && area2 > 0.0; ++i) {
                            const double edge =
                                glm::length(marked.p[(i + 2) % 3] - marked.p[(i + 1) % 3]);
                            if ((marks & (1u << ((i + 1) % 3))) && edge > 0.0 &&
                                b[i] * area2 / edge < pixel) {
                                colour = style.markColour;
                                isMarked = true;
                                break;
                            }
                        }
                    }
                    if (style.edges && !isMarked) {
                        // Distance from the hit to each edge, in world units, against the size
                        // of a pixel at that depth: the distance to the edge opposite vertex
                        // i is its barycentric weight times that vertex's altitude.
                        const Triangle& tri = scene.triangles[size_t(hit->triangle)];
                        const unsigned drawn = mesh.drawnEdges.empty()
                                                   ? 7u
                                                   : mesh.drawnEdges[size_t(hit->triangle)];
                        const double b[3] = {1.0 - hit->b1 - hit->b2, hit->b1, hit->b2};
                        const double area2 =
                            glm::length(glm::cross(tri.p[1] - tri.p[0], tri.p[2] - tri.p[0]));
                        const double pixel = (ortho ? window : hit->t * window) / h;
                        for (int i = 0; i < 3 && area2 > 0.0; ++i) {
                            const double edge = glm::length(tri.p[(i + 2) % 3] - tri.p[(i + 1) % 3]);
                            // The edge opposite corner i runs from corner i + 1 to i + 2: bit i + 1.
                            const bool shown = drawn & (1u << ((i + 1) % 3));
                            if (shown && edge > 0.0 && b[i] * area2 / edge < 0.5 * pixel) {
                                colour = style.edgeColour;
                                break;
                            }
                        }
                    }
                }
                image.setRgb(x, y, colour);
            }
    });
    return image;
}

std::vector<MeshHit> meshHits(const TriMesh& mesh, const Camera& camera, int width, int height) {
    const MeshRays view(mesh, camera, width, height, "meshHits");
    std::vector<MeshHit> hits(size_t(width) * size_t(height));
    parallelTiles(width, height, 16, [&](const Tile& tile) {
        for (int y = tile.y0; y < tile.y1; ++y)
            for (int x = tile.x0; x < tile.x1; ++x) {
                MeshHit& out = hits[size_t(y) * size_t(width) + size_t(x)];
                glm::dvec3 dir;
                view.eyeRay(x, y, out.origin, dir);
                const double length = glm::length(dir);
                out.direction = dir / length;
                if (const auto hit = view.rays->closestHit(out.origin, dir, camera.zNear)) {
                    out.triangle = hit->triangle;
                    out.b1 = hit->b1;
                    out.b2 = hit->b2;
                    out.t = hit->t * length; // along the unit direction
                }
            }
    });
    return hits;
}

void saveObj(const TriMesh& mesh, const std::string& path) {
    std::ofstream out(path);
    if (!out) throw InputError(path + ": cannot be written");
    out.precision(17);
    out << "# " << mesh.positions.size() << " vertices, " << mesh.triangles.size()
        << " triangles\n";
    for (const glm::dvec3& p : mesh.positions) out << "v " << p.x << ' ' << p.y << ' ' << p.z << '\n';
    for (const glm::ivec3& t : mesh.triangles)
        out << "f " << t[0] + 1 << ' ' << t[1] + 1 << ' ' << t[2] + 1 << '\n';
    if (!out) throw InputError(path + ": cannot be written");
}

TriMesh icosphere(int levels) {
    const double t = (1 + std::sqrt(5.0)) / 2;
    TriMesh m;
    m.positions = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                   {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
    m.triangles = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                   {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                   {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                   {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
    for (glm::dvec3& p : m.positions) p = glm::normalize(p);
    for (int l = 0; l < levels; ++l) {
        std::map<std::pair<int, int>, int> mid; // each edge's new vertex, made once
        auto middle = [&](int a, int b) {
            const auto key = std::minmax(a, b);
            const auto it = mid.find(key);
            if (it != mid.end()) return it->second;
            m.positions.push_back(
                glm::normalize(m.positions[std::size_t(a)] + m.positions[std::size_t(b)]));
            return mid[key] = int(m.positions.size()) - 1;
        };
        std::vector<glm::ivec3> finer;
        for (const glm::ivec3& f : m.triangles) {
            const int ab = middle(f.x, f.y), bc = middle(f.y, f.z), ca = middle(f.z, f.x);
            finer.insert(finer.end(), {{f.x, ab, ca}, {f.y, bc, ab}, {f.z, ca, bc}, {ab, bc, ca}});
        }
        m.triangles = finer;
    }
    return m;
}

Image sideBySide(const std::vector<Image>& panels, int gap, float fill) {
    int width = 0, height = 0;
    for (const Image& p : panels) {
        width += p.width + (width ? gap : 0);
        height = std::max(height, p.height);
    }
    Image out(width, height, 3, fill);
    int x0 = 0;
    for (const Image& p : panels) {
        for (int y = 0; y < p.height; ++y)
            for (int x = 0; x < p.width; ++x) out.setRgb(x0 + x, y, p.rgb(x, y));
        x0 += p.width + gap;
    }
    return out;
}

} // namespace cg
