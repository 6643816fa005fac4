// The given part of lab 32 (read it; do not edit): the scene with its ray queries (Embree,
// through cg::RayScene), the emissive triangles as lights, and the pixel loop that averages
// your pathRadiance into an image estimate with its variance.
#pragma once
#include <cg/image.h>
#include <cg/parallel.h>
#include <cg/raytrace.h>
#include <cg/scene.h>
#include <cg/stats.h>
#include <cstdint>
#include <functional>
#include <glm/vec3.hpp>
#include <optional>
#include <string>
#include <vector>

namespace lab32 {

struct Ray {
    glm::dvec3 origin;
    glm::dvec3 direction; // unit
};

// How a path's next direction is drawn (Task 32.1).
enum class Sampler { Uniform, Cosine };

// The estimator pathRadiance uses: the study compares these.
struct Strategy {
    Sampler sampler = Sampler::Cosine; // the bounce directions
    bool nextEvent = true;             // a light sample at every bounce (next-event estimation)
    bool mis = true;                   // with nextEvent: weight both ways of finding the light
};

// The emissive triangles, for light sampling (Task 32.3).
struct Lights {
    const cg::Scene* scene = nullptr;
    std::vector<int> triangles; // indices into scene->triangles
    std::vector<double> cdf;    // cdf[i]: the area of triangles[0..i] over totalArea
    double totalArea = 0.0;     // square metres
};
Lights findLights(const cg::Scene& scene);

// A ray's hit on a surface, as the path tracer needs it.
struct Surface {
    glm::dvec3 point;  // origin + t direction
    glm::dvec3 normal; // unit face normal, on the side the ray came from
    bool front;        // the ray hit the triangle's front side (lights emit there)
    double distance;   // t: the ray's direction is unit, so metres
    const cg::Material* material;
};

class Tracer {
public:
    explicit Tracer(const cg::Scene& scene); // the scene must outlive the tracer
    const cg::Scene& scene() const { return scene_; }
    const Lights& lights() const { return lights_; }
    // The length of the scene's bounding box diagonal, metres (Task 32.5).
    double sceneSize() const { return sceneSize_; }

    // The nearest surface along the ray (t > 0), if any.
    std::optional<Surface> hit(const Ray& ray) const;
    // Whether anything lies on the segment from `from` to `to`; the last 1e-4 of its length is
    // left out, so the surface at `to` (a point on a light) does not count.
    bool occluded(const glm::dvec3& from, const glm::dvec3& to) const;
    // Ray queries answered by this thread so far (the benchmark's ray segments).
    static long queriesOnThisThread();

private:
    const cg::Scene& scene_;
    cg::RayScene rays_;
    Lights lights_;
    double sceneSize_;
};

struct RenderOptions {
    int width = 64, height = 64; // pixels
    int spp = 16;                // paths per pixel
    uint64_t seed = 1;
    Strategy strategy;
    bool quiet = false;         // no progress bar
    long* rayQueries = nullptr; // if set, the frame's ray queries are added to it (benchmark)
    // Called as each tile is finished (the --window viewer shows the mean), from any thread.
    std::function<void(const cg::Image&, const cg::Tile&)> tileDone;
};

// A photon (Tasks 32.7 and 32.8): light power arriving at a point of a surface.
struct Photon {
    glm::dvec3 position; // on the surface
    glm::dvec3 incoming; // unit, towards where the photon came from
    glm::vec3 power;     // watts
};

// The photons in a uniform grid of cells one search radius wide, for the density estimate's
// search (Task 32.8): every photon within the radius of a point is in one of the 27 cells
// around the point's cell.
class PhotonMap {
public:
    PhotonMap(std::vector<Photon> photons, double radius);
    double radius() const { return radius_; } // metres
    size_t size() const { return photons_.size(); }
    // Calls visit(photon) for every photon within radius() of p.
    void forEachNear(const glm::dvec3& p, const std::function<void(const Photon&)>& visit) const;

private:
    uint64_t key(const glm::ivec3& cell) const;
    glm::ivec3 cellOf(const glm::dvec3& p) const;
    std::vector<Photon> photons_;                    // sorted by cell key
    std::vector<std::pair<uint64_t, size_t>> cells_; // (key, first photon), sorted by key
    double radius_;
};

// The photon mapper's picture (§32.6): at each pixel sample, the eye ray's first surface,
// its emission if it is a lamp, plus photonRadiance there. opts.strategy is not used; the
// variance is that of the pixel samples alone, not of the photon map (one map for the image).
cg::ImageEstimate renderPhotons(const Tracer& tracer, const PhotonMap& map,
                                const RenderOptions& opts);

// Each pixel's mean radiance over opts.spp paths through random points of the pixel, and the
// variance of that mean (from the same samples). Pixel (x, y), sample s draws from
// cg::Rng::forPixel(x, y, s, seed): the image does not depend on the thread count.
cg::ImageEstimate render(const Tracer& tracer, const RenderOptions& opts);

// A direction given in the frame of a unit normal (local z along the normal; x and y any two
// unit tangents at right angles), in world space (Duff et al. 2017, "Building an orthonormal
// basis, revisited").
glm::dvec3 fromLocal(const glm::dvec3& normal, const glm::dvec3& local);

// The eye ray through image point (x, y) in pixels (y down), by the framework's
// cg::eyeRayThrough (GLM's unProject).
Ray eyeRay(const cg::Camera& camera, int width, int height, double x, double y);

// The scene features this lab reads: no point lights (a path can never hit one), emissive
// materials, glossy materials; cg::loadScene reports anything else with its line.
cg::SceneFeatures labSceneFeatures();

// The same scene with every position (and the camera) multiplied by `factor`: radiance does
// not change with scale, so neither must the picture (the self-intersection extremes).
cg::Scene scaled(cg::Scene scene, double factor);

} // namespace lab32
