// Lab 33: shaders (Chapter 33, "Shaders"). You write GLSL and a little C++:
//   shading.cpp   task 33.1  the matrices the shaders need, from the camera's
//   gouraud.vert  task 33.2  Blinn-Phong lighting once per vertex (Gouraud shading)
//   phong.frag    task 33.3  the same lighting once per fragment (Phong shading)
//   envmap.frag   task 33.4  a mirror that reflects an environment map
//   toon.frag     task 33.5  cel shading: lighting in bands, inked silhouettes
//   gooch.frag    task 33.5  tone shading from cool to warm (Gooch)
//   xtoon.frag    task 33.6  XToon: a 2D toon texture indexed by light and by depth
// renderer.h gives the scene (one torus, one light, one environment map) and draws it with
// each program; shade.vert and colour.frag are given shaders.
#pragma once
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>

namespace lab33 {

// Task 33.1 (§33.4; §10.12 on normals as covectors). The matrix that takes a
// model-space normal to eye space, for a model-view matrix that may scale unevenly: normals
// must stay perpendicular to the surface's tangents after the transformation.
glm::mat3 normalMatrix(const glm::mat4& modelView);

// Task 33.1. The rotation that takes an eye-space direction to world space, for a view matrix
// (world to eye) made of a rotation and a translation: the environment map is indexed by
// world directions, the shaders compute theirs in eye space.
glm::mat3 eyeToWorld(const glm::mat4& view);

} // namespace lab33
