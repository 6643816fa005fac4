// Eye rays by GLM's unProject (cg/eye_ray.h).
#include "cg/eye_ray.h"

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/vec4.hpp>

namespace cg {

EyeRay eyeRayThrough(const Camera& camera, int width, int height, double x, double y) {
    const glm::dmat4 view = camera.worldToCamera();
    const glm::dmat4 projection = camera.cameraToClip(double(width) / double(height));
    const glm::dvec4 viewport(0.0, 0.0, double(width), double(height));
    // unProject's window has its origin at the bottom left, ours at the top left.
    const glm::dvec3 nearPoint =
        glm::unProject(glm::dvec3(x, double(height) - y, 0.0), view, projection, viewport);
    const glm::dvec3 farPoint =
        glm::unProject(glm::dvec3(x, double(height) - y, 1.0), view, projection, viewport);
    const glm::dvec3 direction = glm::normalize(farPoint - nearPoint);
    if (camera.projection == Camera::Projection::Orthographic)
        return {nearPoint - camera.zNear * direction, direction};
    return {camera.position, direction};
}

} // namespace cg
