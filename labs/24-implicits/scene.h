// Lab 24-implicits (given): a field file, the scene of this lab. One shape a line:
//
//   bounds X0 Y0 Z0 X1 Y1 Z1     the box the grid and the camera cover (once, required)
//   threshold T                  the blobby sum's level, T > 0 (default 0.5)
//   blob X Y Z R W               a blob of radius R > 0 and weight W != 0 (negative carves)
//   sphere X Y Z R               the signed distance to a sphere of radius R > 0
//   torus X Y Z R r              a torus around the z axis through (X, Y, Z), 0 < r < R
//   ellipsoid X Y Z A B C        semi-axes A, B, C > 0 along x, y, z
//   smooth K                     the smooth union's blending radius, K >= 0 (default 0: min)
//
// '#' starts a comment. The field is the blobs' blobbyField (if there are blobs) joined with
// each other shape by smoothUnion with K, in the order of the file (§24.5). A bad line stops the
// reader with the file, the line and why (cg::InputError).
#pragma once
#include "implicits.h"

#include <string>
#include <vector>

namespace implicits {

struct Primitive {
    enum class Kind { Sphere, Torus, Ellipsoid };
    Kind kind = Kind::Sphere;
    Vec3 centre{0.0};
    Vec3 size{1.0}; // sphere: (R, -, -); torus: (R, r, -); ellipsoid: (A, B, C)
};

struct Scene {
    Vec3 lo{-1.0}, hi{1.0}; // bounds
    double threshold = 0.5;
    double smooth = 0;
    std::vector<Blob> blobs;
    std::vector<Primitive> primitives;

    // The field at p (calls Task 24.3's blobbyField and smoothUnion).
    double operator()(Vec3 p) const;
    // A bound L on |f(p) - f(q)| / |p - q|: 1 for the distance fields (the ellipsoid's is scaled
    // to make it so), the sum of |W| kFalloffSlope / R for the blobs, the larger of the two for
    // their smooth union (its weights h are in [0, 1] and sum to one).
    double lipschitz() const;
    // A grid over the bounds with `cells` cells along the longest side (and at least 1 along
    // the others), its spacing the longest side over `cells`.
    Grid3 grid(int cells) const;
};

// The signed distance fields (given: they are not what this lab teaches, only its test shapes).
double sphereField(Vec3 p, Vec3 centre, double radius);
double torusField(Vec3 p, Vec3 centre, double major, double minor);
// |(p - c) / (A, B, C)| - 1, times min(A, B, C): negative inside, and 1-Lipschitz.
double ellipsoidField(Vec3 p, Vec3 centre, Vec3 axes);

Scene readScene(const std::string& path);
Scene parseScene(const std::string& text, const std::string& name);

} // namespace implicits
