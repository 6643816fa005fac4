// Lab 24-implicits (given): the pictures.
#include "pictures.h"

#include <cg/eye_ray.h>

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

namespace implicits {

cg::Camera sceneCamera(const Scene& scene) {
    cg::TriMesh box;
    for (int c = 0; c < 8; ++c)
        box.positions.push_back({c & 1 ? scene.hi.x : scene.lo.x, c & 2 ? scene.hi.y : scene.lo.y,
                                 c & 4 ? scene.hi.z : scene.lo.z});
    // The box's bounding sphere may overflow the picture: the shapes sit well inside the box.
    return cg::frameMesh(box, {1.0, 0.8, 1.6}, 30.0, 1.4);
}

Ray eyeRay(const cg::Camera& camera, int width, int height, int x, int y) {
    const cg::EyeRay ray = cg::eyeRayThrough(camera, width, height, x + 0.5, y + 0.5);
    return {ray.origin, ray.direction};
}

SliceFrame sliceFrame(const Scene& scene, int cells) {
    SliceFrame frame;
    const Vec2 size(scene.hi.x - scene.lo.x, scene.hi.y - scene.lo.y);
    frame.lo = Vec2(scene.lo.x, scene.lo.y);
    frame.spacing = std::max(size.x, size.y) / cells;
    frame.nx = std::max(1, int(std::ceil(size.x / frame.spacing - 1e-9)));
    frame.ny = std::max(1, int(std::ceil(size.y / frame.spacing - 1e-9)));
    frame.z = (scene.lo.z + scene.hi.z) / 2;
    frame.mmPerUnit = float(90.0 / (std::max(frame.nx, frame.ny) * frame.spacing));
    return frame;
}

void drawSlice(cg::Canvas& c, const Scene& scene, const SliceFrame& frame) {
    const int nx = frame.nx, ny = frame.ny;
    const Grid2 grid = sampleGrid([&](Vec2 p) { return scene(Vec3(p, frame.z)); }, frame.lo,
                                  frame.spacing, nx, ny);
    auto paper = [&](Vec2 p) { return frame.paper(p); };
    const glm::vec3 grey(0.8f), blue(0.25f, 0.35f, 0.8f);
    for (int i = 0; i <= nx; ++i)
        c.segment(paper(grid.point(i, 0)), paper(grid.point(i, ny)), grey, 0.15f);
    for (int j = 0; j <= ny; ++j)
        c.segment(paper(grid.point(0, j)), paper(grid.point(nx, j)), grey, 0.15f);
    for (int j = 0; j <= ny; ++j)
        for (int i = 0; i <= nx; ++i)
            if (inside(grid.at(i, j))) c.dot(paper(grid.point(i, j)), 0.6f, blue);
    for (const Segment2& s : marchingSquares(grid))
        c.segment(paper(s.a), paper(s.b), glm::vec3(0.0f), 0.5f);
}

cg::Canvas contourPicture(const Scene& scene, int cells) {
    const SliceFrame frame = sliceFrame(scene, cells);
    cg::Canvas c(frame.widthMm(), frame.heightMm());
    drawSlice(c, scene, frame);
    return c;
}

cg::Image meshPicture(const cg::TriMesh& mesh, const Scene& scene, int width, int height) {
    cg::MeshPicture style;
    style.width = width;
    style.height = height;
    return cg::renderMesh(mesh, sceneCamera(scene), style);
}

Traced tracedPicture(const Scene& scene, int width, int height, double minStep) {
    const cg::Camera camera = sceneCamera(scene);
    const cg::MeshPicture colours;
    const Field3 f = [&](Vec3 p) { return scene(p); };
    TraceOptions options;
    options.lipschitz = scene.lipschitz();
    options.minStep = minStep;
    // The normal's difference step: far below the features, far above the rounding of f.
    const double h = 1e-5 * glm::distance(scene.lo, scene.hi);
    Traced out{cg::Image(width, height), 0, 0};
    long steps = 0;
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const Ray eye = eyeRay(camera, width, height, x, y);
            // The march runs only through the bounds (the slab test): a blobby field far from
            // its blobs is the threshold everywhere, which says nothing about the distance, and
            // a ray that misses would creep on in steps of T / L.
            double enter = 0, leave = INFINITY;
            for (int a = 0; a < 3; ++a) {
                const double t0 = (scene.lo[a] - eye.origin[a]) / eye.direction[a];
                const double t1 = (scene.hi[a] - eye.origin[a]) / eye.direction[a];
                enter = std::max(enter, std::min(t0, t1));
                leave = std::min(leave, std::max(t0, t1));
            }
            if (!(enter < leave)) {
                out.image.setRgb(x, y, colours.background);
                continue;
            }
            const Ray ray{eye.origin + enter * eye.direction, eye.direction};
            options.tMax = leave - enter;
            const Hit hit = traceSurface(f, ray, options);
            steps += hit.steps;
            glm::vec3 c = colours.background;
            if (hit.hit) {
                ++out.hits;
                const Vec3 n = surfaceNormal(f, ray.origin + hit.t * ray.direction, h);
                const double facing = glm::dot(n, -ray.direction);
                const float light = float(0.15 + 0.85 * std::fabs(facing));
                c = (facing >= 0 ? colours.front : colours.back) * light;
            }
            out.image.setRgb(x, y, c);
        }
    out.meanSteps = double(steps) / (double(width) * height);
    return out;
}

} // namespace implicits
