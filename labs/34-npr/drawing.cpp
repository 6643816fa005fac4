// Lab 34-npr: the line drawing (given). See drawing.h.
#include "drawing.h"

#include "cg/raytrace.h"
#include "cg/scene.h"

#include <cmath>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

namespace npr {

View viewOf(const cg::Camera& camera) {
    View v;
    v.perspective = camera.projection == cg::Camera::Projection::Perspective;
    v.eye = camera.position;
    v.direction = camera.target - camera.position;
    return v;
}

cg::Camera orbitCamera(const cg::TriMesh& mesh, double azimuthDegrees, double elevationDegrees) {
    const double az = glm::radians(azimuthDegrees), el = glm::radians(elevationDegrees);
    const glm::dvec3 direction(std::cos(el) * std::sin(az), std::sin(el),
                               std::cos(el) * std::cos(az));
    return cg::frameMesh(mesh, direction, 30.0, 0.9);
}

LineSet extractLines(const cg::TriMesh& mesh, const Edges& edges, const View& view,
                     double creaseRadians) {
    LineSet lines;
    lines.contours = contourEdges(mesh, edges, view);
    RidgesAndValleys rv = ridgesAndValleys(mesh, edges, creaseRadians);
    lines.ridges = std::move(rv.ridges);
    lines.valleys = std::move(rv.valleys);
    return lines;
}

glm::vec2 toCanvas(const cg::Camera& camera, const glm::dvec3& p, float canvasMm) {
    const glm::dvec4 clip = camera.cameraToClip(1.0) * camera.worldToCamera() * glm::dvec4(p, 1);
    const glm::dvec2 ndc = glm::dvec2(clip) / clip.w;
    return glm::vec2((ndc + 1.0) * (0.5 * canvasMm));
}

Edges visibleEdges(const cg::TriMesh& mesh, const Edges& edges, const cg::Camera& camera) {
    cg::Scene scene;
    for (const glm::ivec3& t : mesh.triangles) {
        cg::Triangle tri;
        for (int k = 0; k < 3; ++k)
            tri.p[k] = mesh.positions[std::size_t(t[k])];
        scene.triangles.push_back(tri);
    }
    const cg::RayScene rays(scene);
    const bool perspective = camera.projection == cg::Camera::Projection::Perspective;
    const glm::dvec3 ahead = camera.target - camera.position;
    Edges seen;
    for (const Edge& e : edges) {
        const glm::dvec3 mid =
            0.5 * (mesh.positions[std::size_t(e.v0)] + mesh.positions[std::size_t(e.v1)]);
        // Perspective: from the eye to the midpoint. Orthographic: from far back along the view.
        const glm::dvec3 from =
            perspective ? camera.position
                        : mid - ahead * ((10 * glm::length(mid - camera.position) + 10) /
                                         glm::length(ahead));
        const double length = glm::length(mid - from);
        if (!rays.anyHit(from, (mid - from) / length, 0.0, length * (1 - 1e-4))) seen.push_back(e);
    }
    return seen;
}

cg::Canvas drawLines(const cg::TriMesh& mesh, const cg::Camera& camera, const LineSet& lines,
                     const LineStyle& style) {
    cg::Canvas canvas(style.canvasMm, style.canvasMm);
    auto draw = [&](const Edges& set, double widthMm, glm::vec3 colour) {
        const Edges shown = style.hiddenRemoved ? visibleEdges(mesh, set, camera) : set;
        for (const std::vector<int>& chain : chainEdges(shown)) {
            std::vector<glm::vec2> points;
            for (int v : chain)
                points.push_back(toCanvas(camera, mesh.positions[std::size_t(v)], style.canvasMm));
            const std::vector<glm::vec2> outline = strokeOutline(points, widthMm, style.taper);
            if (outline.size() >= 3) canvas.polygon(outline, true, true, colour);
        }
    };
    draw(lines.valleys, style.featureWidthMm, {0.10f, 0.25f, 0.75f});
    draw(lines.ridges, style.featureWidthMm, {0.55f, 0.08f, 0.05f});
    draw(lines.contours, style.contourWidthMm, {0.0f, 0.0f, 0.0f});
    return canvas;
}

} // namespace npr
