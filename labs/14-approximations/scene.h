// Lab 14-approximations: the given scene (read it, don't edit it). A lights file read into the
// unified point-light model, the small scene the lights shine on (a grey floor and a glossy
// sphere), its picture through your shade(), the banding picture of a dim ramp stored in each
// buffer format, and the buffer-format study.
//
// Lights files: one light a line, '#' starts a comment, at most kMaxLights lights:
//   omni        X Y Z  R G B                  a point at (X, Y, Z) m of power (R, G, B) W
//   spot        X Y Z  AX AY AZ  DEG  R G B   pointing along (AX, AY, AZ), a cone of half-angle
//                                             DEG degrees in (0, 180], the power it would have
//                                             shining every way
//   directional DX DY DZ  R G B               at infinity towards (DX, DY, DZ), irradiance
//                                             (R, G, B) W/m^2 on a surface facing it
#pragma once
#include "approximations.h"
#include "cg/camera.h"
#include "cg/image.h"
#include "cg/mesh.h"

#include <string>
#include <vector>

namespace approx {

constexpr int kMaxLights = 16;

// The lights of a lights file, axes and directions made unit. Throws cg::InputError naming the
// file and line: an unknown kind, a count of numbers other than the kind's, a word that is not
// a finite number, a negative power, a zero axis or direction, a half-angle outside (0, 180],
// no light at all, more than kMaxLights.
std::vector<PointLight> readLightsFile(const std::string& path);
std::vector<PointLight> parseLights(const std::string& text, const std::string& name);

enum class LightKind { Omni, Spot, Directional };
LightKind kindOf(const PointLight& light); // w = 0: directional; a cone: spot; else omni
const char* kindName(LightKind kind);      // "omni", "spot", "directional"

// The scene: a 8 m x 8 m floor at y = 0 and a sphere of radius 1 m resting on it, seen from
// the camera; the sphere's triangles come after the floor's in the mesh.
struct Scene {
    cg::TriMesh mesh;
    int floorTriangles = 0;
    glm::dvec3 sphereCentre{0.0, 1.0, 0.0};
    double sphereRadius = 1.0;
    Material floor, sphere;
    cg::Camera camera;
};
// The sphere's material has the Blinn-Phong exponent s = smoothness.
Scene lightScene(double smoothness);

// What each pixel sees (cg::meshHits), computed once for a size.
struct SceneView {
    int width = 0, height = 0;
    std::vector<cg::MeshHit> hits;
};
SceneView viewScene(const Scene& scene, int width, int height);

// The radiance each pixel sees, by your shade() at the surface point it sees (the sphere with
// its own round normal, not the facet's), times `exposure`; 0 where it sees nothing.
// Linear RGB in W/(m^2 sr), unclipped: a highlight may pass 1. A progress bar on a terminal
// unless quiet.
cg::Image renderLights(const Scene& scene, const SceneView& view,
                       const std::vector<PointLight>& lights, double exposure = 1,
                       bool quiet = true);

// The banding picture (Tasks 14.1, 14.2): a dim ramp from 0 to 1/32 stored in 8-bit unorm
// (top), half (middle) and float (bottom), each read back and shown 32 times brighter.
cg::Image bandingPicture(int width, int height);

// The study: the light scene's HDR radiance at exposures from 2^-24 to 2^24, stored in each
// format; the error against the double-precision picture, the memory, the time. Writes
// study.csv, study.png (error against exposure), study_memory.png (error against bytes) and
// study_time.png (time against error) into `out`; prints a table unless quiet.
void runStudy(const Scene& scene, const std::vector<PointLight>& lights, int width, int height,
              const std::string& out, bool quiet);

} // namespace approx
