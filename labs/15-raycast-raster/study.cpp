// The lab's trade studies (given), run by --study; the handout reads their plots.
//   study_resolution:  time and aliasing error against resolution, both renderers
//   study_precision:   float against double as the scene moves away from the origin
//   study_loops:       bounding-box loops against full-screen loops (§15.6.2)
//   study_triangles:   ray casting against rasterization as triangles grow (§15.5, §15.8)
//   study_watertight:  rays aimed at a closed mesh's vertices and edges: how many escape
//   fill_rule_*.png:   how often each pixel of a jittered mesh is covered, by three rules
#include "study.h"

#include "renderer.h"

#include <cg/parallel.h>
#include <cg/plot.h>
#include <cg/rng.h>
#include <cg/timing.h>
#include <cmath>
#include <cstdio>
#include <glm/geometric.hpp>
#include <map>

namespace lab15 {
namespace {

using cg::CsvTable;

std::string num(double x) { return CsvTable::number(x); }

// The mean of each k x k block: a k-times supersampled image brought to the target size.
cg::Image boxDown(const cg::Image& big, int k) {
    cg::Image out(big.width / k, big.height / k, 3, 0.0f);
    for (int y = 0; y < out.height; ++y)
        for (int x = 0; x < out.width; ++x) {
            glm::vec3 sum(0.0f);
            for (int j = 0; j < k; ++j)
                for (int i = 0; i < k; ++i) sum += big.rgb(x * k + i, y * k + j);
            out.setRgb(x, y, sum / float(k * k));
        }
    return out;
}

double rmse(const cg::Image& a, const cg::Image& b) {
    double sum = 0;
    for (size_t i = 0; i < a.data.size(); ++i) {
        const double d = std::min(1.0f, a.data[i]) - std::min(1.0f, b.data[i]);
        sum += d * d;
    }
    return std::sqrt(sum / double(a.data.size()));
}

RenderOptions options(int w, int h, bool shadows) {
    RenderOptions o;
    o.width = w;
    o.height = h;
    o.shadows = shadows;
    o.quiet = true;
    return o;
}

// 1. Resolution: one sample per pixel against the same picture supersampled 4 x 4.
void resolutionStudy(const cg::Scene& scene, const std::filesystem::path& out) {
    CsvTable csv({"renderer", "width", "height", "ms_median", "rmse_vs_4x4_supersampled"});
    std::vector<double> px, rasterMs, castMs, err;
    for (int w : {40, 80, 160, 320, 640}) {
        const int h = w * 3 / 4;
        const cg::Image image = renderRaster(scene, options(w, h, false));
        const cg::Image truth = boxDown(renderRaster(scene, options(4 * w, 4 * h, false)), 4);
        const double e = rmse(image, truth);
        const double tr = 1e3 * cg::medianSeconds(5, [&] { renderRaster(scene, options(w, h, false)); });
        const double tc = w > 320 ? NAN : 1e3 * cg::medianSeconds(3, [&] {
            renderRaycast(scene, options(w, h, false));
        });
        csv.addRow({"rasterizer", std::to_string(w), std::to_string(h), num(tr), num(e)});
        if (!std::isnan(tc))
            csv.addRow({"ray caster", std::to_string(w), std::to_string(h), num(tc), num(e)});
        px.push_back(double(w) * h);
        rasterMs.push_back(tr);
        castMs.push_back(tc);
        err.push_back(e);
        std::printf("  resolution %dx%d: rasterizer %.2f ms, ray caster %.1f ms, RMSE %.4f\n", w,
                    h, tr, tc, e);
    }
    cg::LogLogPlot time("Time against resolution (no shadows, one thread per core)",
                        "pixels", "milliseconds per frame (median)");
    time.add("rasterizer", px, rasterMs);
    time.add("ray caster", px, castMs);
    cg::LogLogPlot error("Aliasing error against resolution (one sample per pixel)", "pixels",
                         "RMSE against 4x4 supersampling");
    error.add("either renderer (the same picture)", px, err);
    error.setLegendCorner(cg::Corner::TopRight);
    csv.save((out / "study_resolution.csv").string());
    time.savePng((out / "study_resolution_time.png").string());
    error.savePng((out / "study_resolution_error.png").string());
}

// Nearest-hit triangle per pixel of the primary rays, in precision Real, for the scene moved
// by `offset` (the camera moves with it).
template <typename Real>
std::vector<int> hitIds(const cg::Scene& scene, glm::dvec3 offset, int w, int h) {
    using V = glm::vec<3, Real>;
    std::vector<std::array<V, 3>> tris;
    for (const cg::Triangle& t : scene.triangles)
        tris.push_back({V(t.p[0] + offset), V(t.p[1] + offset), V(t.p[2] + offset)});
    cg::Camera cam = scene.camera;
    cam.position += offset;
    cam.target += offset;
    std::vector<int> ids(size_t(w * h), -1);
    cg::parallelFor(0, long(w) * h, [&](long i) {
        const Ray<double> r = eyeRay(cam, w, h, i % w + 0.5, double(i / w) + 0.5);
        const Ray<Real> ray{V(r.origin), V(r.direction)};
        Real best = std::numeric_limits<Real>::infinity();
        for (size_t k = 0; k < tris.size(); ++k)
            if (auto hit = intersectTriangle(ray, tris[k][0], tris[k][1], tris[k][2]))
                if (hit->t < best) {
                    best = hit->t;
                    ids[size_t(i)] = int(k);
                }
    });
    return ids;
}

// 2. Float against double, far from the origin: the share of pixels whose visible triangle
// differs from the double-precision answer at the origin.
void precisionStudy(const cg::Scene& scene, const std::filesystem::path& out) {
    const int w = 160, h = 120;
    const std::vector<int> truth = hitIds<double>(scene, {0, 0, 0}, w, h);
    CsvTable csv({"precision", "offset", "wrong_pixel_fraction", "ms_median"});
    std::map<std::string, std::pair<std::vector<double>, std::vector<double>>> series;
    for (double d : {0.0, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7}) {
        const glm::dvec3 offset = d * glm::normalize(glm::dvec3(1, 0.5, -0.7));
        for (const char* precision : {"float", "double"}) {
            const bool single = precision[0] == 'f';
            std::vector<int> ids;
            const double ms = 1e3 * cg::medianSeconds(3, [&] {
                ids = single ? hitIds<float>(scene, offset, w, h) : hitIds<double>(scene, offset, w, h);
            });
            long wrong = 0;
            for (size_t i = 0; i < ids.size(); ++i) wrong += ids[i] != truth[i];
            const double fraction = double(wrong) / double(ids.size());
            csv.addRow({precision, num(d), num(fraction), num(ms)});
            if (d > 0) {
                series[precision].first.push_back(d);
                series[precision].second.push_back(fraction);
            }
            std::printf("  %s at %g from the origin: %.4f%% of pixels wrong, %.1f ms\n",
                        precision, d, 100 * fraction, ms);
        }
    }
    cg::LogLogPlot plot("Visible triangle wrong, the scene moved from the origin", "distance "
                        "from the origin", "fraction of pixels (0 not shown)");
    for (auto& [name, xy] : series) plot.add(name, xy.first, xy.second);
    csv.save((out / "study_precision.csv").string());
    plot.savePng((out / "study_precision.png").string());
}

// 3. Bounding box against full-screen loops: the same buffers, different work.
void loopsStudy(const cg::Scene& scene, const std::filesystem::path& out) {
    CsvTable csv({"loops", "width", "height", "ms_median", "same_buffers"});
    std::vector<double> px, box, full;
    for (int w : {40, 80, 160, 320}) {
        const int h = w * 3 / 4;
        const auto tris = projectToScreen(scene, w, h);
        FrameBuffers a(w, h), b(w, h);
        const double tb = 1e3 * cg::medianSeconds(5, [&] {
            a.clear();
            rasterizeAll(tris, a, PixelLoop::BoundingBox);
        });
        const double tf = 1e3 * cg::medianSeconds(3, [&] {
            b.clear();
            rasterizeAll(tris, b, PixelLoop::EveryPixel);
        });
        const bool same = a.triangle == b.triangle;
        csv.addRow({"bounding box", std::to_string(w), std::to_string(h), num(tb), same ? "yes" : "no"});
        csv.addRow({"full screen", std::to_string(w), std::to_string(h), num(tf), same ? "yes" : "no"});
        px.push_back(double(w) * h);
        box.push_back(tb);
        full.push_back(tf);
        std::printf("  loops at %dx%d: bounding box %.3f ms, full screen %.1f ms (%s buffers)\n",
                    w, h, tb, tf, same ? "the same" : "DIFFERENT");
    }
    cg::LogLogPlot plot("Rasterizer loops: bounding box against the whole screen (one thread)",
                        "pixels", "milliseconds (median)");
    plot.add("full-screen loops", px, full);
    plot.add("bounding-box loops", px, box);
    csv.save((out / "study_loops.csv").string());
    plot.savePng((out / "study_loops.png").string());
}

// 4. Triangles: a sphere ever more finely tessellated, the same pixels.
void trianglesStudy(const std::filesystem::path& out) {
    CsvTable csv({"renderer", "triangles", "ms_median"});
    std::vector<double> n, cast, raster;
    cg::Scene s;
    s.camera.position = {0, 0, 3};
    s.camera.target = {0, 0, 0};
    s.materials.push_back(cg::Material{});
    s.lights.push_back({{2, 3, 4}, glm::vec3(500.0f)});
    // The icosahedron, subdivided: each level has four times the triangles of the last.
    const double t = (1.0 + std::sqrt(5.0)) / 2.0;
    std::vector<glm::dvec3> v = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                                 {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
    std::vector<std::array<glm::dvec3, 3>> f;
    const int faces[20][3] = {{0, 11, 5}, {0, 5, 1}, {0, 1, 7}, {0, 7, 10}, {0, 10, 11},
                              {1, 5, 9}, {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                              {3, 9, 4}, {3, 4, 2}, {3, 2, 6}, {3, 6, 8}, {3, 8, 9},
                              {4, 9, 5}, {2, 4, 11}, {6, 2, 10}, {8, 6, 7}, {9, 8, 1}};
    for (auto& face : faces)
        f.push_back({glm::normalize(v[size_t(face[0])]), glm::normalize(v[size_t(face[1])]),
                     glm::normalize(v[size_t(face[2])])});
    const int w = 80, h = 60;
    for (int level = 0; level <= 5; ++level) {
        if (level > 0) {
            std::vector<std::array<glm::dvec3, 3>> next;
            for (auto [a, b, c] : f) {
                const glm::dvec3 ab = glm::normalize(a + b), bc = glm::normalize(b + c),
                                 ca = glm::normalize(c + a);
                next.push_back({a, ab, ca});
                next.push_back({b, bc, ab});
                next.push_back({c, ca, bc});
                next.push_back({ab, bc, ca});
            }
            f = next;
        }
        s.triangles.clear();
        for (auto [a, b, c] : f) {
            cg::Triangle tri;
            tri.p[0] = a, tri.p[1] = b, tri.p[2] = c;
            tri.n[0] = a, tri.n[1] = b, tri.n[2] = c;
            s.triangles.push_back(tri);
        }
        const double tc = 1e3 * cg::medianSeconds(3, [&] { renderRaycast(s, options(w, h, false)); });
        const double tr = 1e3 * cg::medianSeconds(3, [&] { renderRaster(s, options(w, h, false)); });
        csv.addRow({"ray caster", std::to_string(f.size()), num(tc)});
        csv.addRow({"rasterizer", std::to_string(f.size()), num(tr)});
        n.push_back(double(f.size()));
        cast.push_back(tc);
        raster.push_back(tr);
        std::printf("  %zu triangles at %dx%d: ray caster %.1f ms, rasterizer %.2f ms\n",
                    f.size(), w, h, tc, tr);
    }
    cg::LogLogPlot plot("Ray casting against rasterization as the triangles grow (80x60, no "
                        "shadows)", "triangles", "milliseconds per frame (median)");
    plot.add("ray caster (every pixel tests every triangle)", n, cast);
    plot.add("rasterizer", n, raster);
    csv.save((out / "study_triangles.csv").string());
    plot.savePng((out / "study_triangles.png").string());
}

// The textbook ray-triangle test (Moller and Trumbore 1997), for comparison only: weights from
// each triangle's own determinant, so two triangles round a shared edge differently.
template <typename Real>
bool mollerTrumboreHits(const Ray<Real>& r, const glm::vec<3, Real>& p0,
                        const glm::vec<3, Real>& p1, const glm::vec<3, Real>& p2) {
    const auto e1 = p1 - p0, e2 = p2 - p0;
    const auto pv = glm::cross(r.direction, e2);
    const Real det = glm::dot(e1, pv);
    if (det == Real(0)) return false;
    const Real inv = Real(1) / det;
    const auto tv = r.origin - p0;
    const Real u = glm::dot(tv, pv) * inv;
    if (u < 0 || u > 1) return false;
    const auto qv = glm::cross(tv, e1);
    const Real v = glm::dot(r.direction, qv) * inv;
    if (v < 0 || u + v > 1) return false;
    return glm::dot(e2, qv) * inv > 0;
}

// An icosphere (2 subdivisions) and the points rays are aimed at: its vertices and, for each
// triangle, its edges' midpoints.
void icosphere(std::vector<std::array<glm::dvec3, 3>>& faces, std::vector<glm::dvec3>& aims) {
    const double t = (1.0 + std::sqrt(5.0)) / 2.0;
    std::vector<glm::dvec3> v = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                                 {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
    for (auto& p : v) p = glm::normalize(p);
    std::vector<std::array<int, 3>> f = {{0, 11, 5}, {0, 5, 1}, {0, 1, 7}, {0, 7, 10}, {0, 10, 11},
                                         {1, 5, 9}, {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                         {3, 9, 4}, {3, 4, 2}, {3, 2, 6}, {3, 6, 8}, {3, 8, 9},
                                         {4, 9, 5}, {2, 4, 11}, {6, 2, 10}, {8, 6, 7}, {9, 8, 1}};
    for (int level = 0; level < 2; ++level) {
        std::map<std::pair<int, int>, int> mid;
        auto midpoint = [&](int a, int b) {
            const auto key = std::minmax(a, b);
            if (auto it = mid.find(key); it != mid.end()) return it->second;
            v.push_back(glm::normalize(v[size_t(a)] + v[size_t(b)]));
            return mid[key] = int(v.size()) - 1;
        };
        std::vector<std::array<int, 3>> next;
        for (auto [a, b, c] : f) {
            const int ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
            next.insert(next.end(), {{a, ab, ca}, {b, bc, ab}, {c, ca, bc}, {ab, bc, ca}});
        }
        f = next;
    }
    aims = v;
    for (auto [a, b, c] : f) {
        faces.push_back({v[size_t(a)], v[size_t(b)], v[size_t(c)]});
        for (auto [i, j] : {std::pair{a, b}, std::pair{b, c}, std::pair{c, a}})
            aims.push_back(0.5 * (v[size_t(i)] + v[size_t(j)]));
    }
}

// 5. Watertightness: rays from just off the centre of a closed mesh, each aimed at a vertex or
// an edge midpoint, must all hit something. The textbook test lets some escape.
void watertightStudy(const std::filesystem::path& out) {
    std::vector<std::array<glm::dvec3, 3>> faces;
    std::vector<glm::dvec3> aims;
    icosphere(faces, aims);
    CsvTable csv({"test", "precision", "offset", "rays", "escaped"});
    const glm::dvec3 from{0.1, -0.2, 0.05};
    // Not farther: a float's rounding of the rays grows with the distance until, near 1e7, the
    // sphere's vertices merge (the precision study shows what that does to a picture).
    for (double d : {0.0, 10.0, 1e3}) {
        const glm::dvec3 offset = d * glm::normalize(glm::dvec3(1, -0.5, 0.25));
        for (int variant = 0; variant < 4; ++variant) {
            const bool textbook = variant < 2, single = variant % 2 == 1;
            long escaped = 0;
            for (const glm::dvec3& aim : aims) {
                bool hit = false;
                for (const auto& f : faces) {
                    if (single) {
                        const Ray<float> r{glm::vec3(from + offset), glm::vec3(aim + offset) - glm::vec3(from + offset)};
                        const glm::vec3 a(f[0] + offset), b(f[1] + offset), c(f[2] + offset);
                        hit = textbook ? mollerTrumboreHits(r, a, b, c) : bool(intersectTriangle(r, a, b, c));
                    } else {
                        const Ray<double> r{from + offset, aim - from};
                        const glm::dvec3 a = f[0] + offset, b = f[1] + offset, c = f[2] + offset;
                        hit = textbook ? mollerTrumboreHits(r, a, b, c) : bool(intersectTriangle(r, a, b, c));
                    }
                    if (hit) break;
                }
                escaped += !hit;
            }
            const char* test = textbook ? "textbook (Moller-Trumbore)" : "yours (watertight)";
            const char* precision = single ? "float" : "double";
            csv.addRow({test, precision, num(d), std::to_string(aims.size()), std::to_string(escaped)});
            std::printf("  %s, %s, %g from the origin: %ld of %zu rays escaped\n", test, precision,
                        d, escaped, aims.size());
        }
    }
    csv.save((out / "study_watertight.csv").string());
}

// 6. The fill rule: a jittered mesh over the whole image, each pixel coloured by how many
// triangles cover its centre: grey once (right), red never (a hole), blue twice or more.
void fillRuleStudy(const std::filesystem::path& out) {
    const int w = 96, h = 72, n = 12;
    cg::Rng rng(7);
    std::vector<glm::dvec2> v;
    for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i) {
            glm::dvec2 p{-4 + (w + 8.0) * i / n, -4 + (h + 8.0) * j / n};
            p = glm::floor(p) + 0.5; // vertices on pixel centres: edges pass through many
            if (i > 0 && j > 0 && i < n && j < n && (i + j) % 3 == 0)
                p += glm::dvec2(std::floor(6 * rng.uniformDouble()) - 3, std::floor(6 * rng.uniformDouble()) - 3);
            v.push_back(p);
        }
    std::vector<std::array<FixedPoint, 3>> tris;
    auto at = [&](int i, int j) { return toFixedPoint(v[size_t(j * (n + 1) + i)]); };
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            tris.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
            tris.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
        }
    for (const char* rule : {"topleft", "geq", "gt"}) {
        std::vector<int> count(size_t(w * h), 0);
        for (auto t : tris) {
            if (edgeFunction(t[0], t[1], t[2]) < 0) std::swap(t[1], t[2]);
            for (int y = 0; y < h; ++y)
                for (int x = 0; x < w; ++x) {
                    const FixedPoint c{x * 256 + 128, y * 256 + 128};
                    bool in = true;
                    for (int k = 0; k < 3; ++k) {
                        const FixedPoint a = t[size_t((k + 1) % 3)], b = t[size_t((k + 2) % 3)];
                        const int64_t e = edgeFunction(a, b, c);
                        in = in && (rule[0] == 't' ? e > 0 || (e == 0 && isTopLeft(a, b))
                                    : rule[0] == 'g' && rule[1] == 'e' ? e >= 0 : e > 0);
                    }
                    count[size_t(y * w + x)] += in;
                }
        }
        const int zoom = 4; // each pixel drawn as a 4 x 4 block, to be seen in the handout
        cg::Image image(w * zoom, h * zoom, 3, 0.0f);
        long holes = 0, doubles = 0;
        for (int i = 0; i < w * h; ++i) {
            const int c = count[size_t(i)];
            holes += c == 0;
            doubles += c > 1;
            const glm::vec3 colour = c == 1 ? glm::vec3(0.35f)
                                     : c == 0 ? glm::vec3(0.9f, 0.05f, 0.02f)
                                              : glm::vec3(0.05f, 0.2f, 0.9f);
            for (int dy = 0; dy < zoom; ++dy)
                for (int dx = 0; dx < zoom; ++dx)
                    image.setRgb((i % w) * zoom + dx, (i / w) * zoom + dy, colour);
        }
        cg::saveImage(image, (out / ("fill_rule_" + std::string(rule) + ".png")).string());
        std::printf("  fill rule %s: %ld holes, %ld pixels covered twice or more (of %d)\n", rule,
                    holes, doubles, w * h);
    }
}

} // namespace

void runStudies(const cg::Scene& scene, const std::filesystem::path& out, bool quiet) {
    if (!quiet) std::printf("study: resolution\n");
    resolutionStudy(scene, out);
    if (!quiet) std::printf("study: float against double\n");
    precisionStudy(scene, out);
    if (!quiet) std::printf("study: bounding box against full-screen loops\n");
    loopsStudy(scene, out);
    if (!quiet) std::printf("study: ray casting against rasterization\n");
    trianglesStudy(out);
    if (!quiet) std::printf("study: rays aimed at shared edges and vertices\n");
    watertightStudy(out);
    if (!quiet) std::printf("study: fill rules on a jittered mesh\n");
    fillRuleStudy(out);
    std::printf("wrote %s/study_*.csv and study_*.png\n", out.c_str());
}

} // namespace lab15
