// Hidden variants of lab 24-implicits (instructor only: left out of the student release). Other
// fields than the visible tests use: an ellipsoid, a genus-2 blob of two tori, blobs of other
// radii and weights, and rays on an ellipsoid, so that a submission tuned to the sphere and the
// torus loses these points.
#include "../support.h"

using namespace implicits;
using namespace imptest;

namespace {
const Vec3 kAxes(1.1, 0.75, 0.55);
// The ray-ellipsoid hit, exactly: scale space by 1 / axes and hit the unit sphere.
double ellipsoidHit(const Ray& ray) {
    const Ray scaled{(ray.origin - kOff) / kAxes, ray.direction / kAxes};
    const double a = glm::dot(scaled.direction, scaled.direction);
    const double b = glm::dot(scaled.origin, scaled.direction);
    const double c = glm::dot(scaled.origin, scaled.origin) - 1, d = b * b - a * c;
    return d < 0 ? INFINITY : (-b - std::sqrt(d)) / a;
}
} // namespace

// The ellipsoid's volume is 4/3 pi a b c; its area has no closed form.
TEST(Hidden, Task2_EllipsoidVolumeConverges) {
    const Field3 f = [](Vec3 p) { return ellipsoidField(p, kOff, kAxes); };
    std::vector<double> e;
    for (int n : {16, 32, 64}) {
        const cg::TriMesh m = marchingCubes(gridAround(f, n, 1.25, 0.7));
        EXPECT_EQ(badEdges(m), 0u) << "a hidden variant: the ellipsoid's mesh must be closed";
        e.push_back(std::fabs(meshVolume(m) / (4 * M_PI / 3 * kAxes.x * kAxes.y * kAxes.z) - 1));
    }
    EXPECT_GE(order(e[0], e[1]), 1.7) << "a hidden variant: the ellipsoid's volume, errors " << e[0]
                                      << ", " << e[1] << ", " << e[2];
    EXPECT_GE(order(e[1], e[2]), 1.7);
}

// Two tori side by side, overlapping in the middle and joined by the plain union (the smooth
// union is Task 24.3's, graded apart): a surface of genus 2, whose Euler characteristic is
// 2 - 2g = -2.
TEST(Hidden, Task2_GenusTwoBlob) {
    const Field3 f = [](Vec3 p) {
        const double a = std::hypot(std::hypot(p.x + 0.7, p.y) - 0.8, p.z) - 0.25;
        const double b = std::hypot(std::hypot(p.x - 0.7, p.y) - 0.8, p.z) - 0.25;
        return std::min(a, b);
    };
    const cg::TriMesh m = marchingCubes(gridAround(f, 64, 1.8, 0.35));
    EXPECT_EQ(badEdges(m), 0u) << "a hidden variant: a genus-2 shape's mesh must be closed";
    EXPECT_EQ(eulerCharacteristic(m), -2L) << "a hidden variant: genus 2 has V - E + F = -2";
}

TEST(Hidden, Task3_BlobsOfOtherRadii) {
    for (double R : {0.25, 1.7, 40.0})
        for (double T : {0.1, 0.6}) {
            const double r = R * std::sqrt(1 - std::cbrt(T / 0.8));
            EXPECT_NEAR(blobbyField({{kOff, R, 0.8}}, T, kOff + Vec3(0, r, 0)), 0.0, 1e-13)
                << "a hidden variant: one blob of radius " << R << ", weight 0.8, threshold " << T;
        }
}

TEST(Hidden, Task6_EllipsoidTraced) {
    const Field3 f = [](Vec3 p) { return ellipsoidField(p, kOff, kAxes); };
    for (double dx : {0.0, 0.4, 0.9})
        for (double dy : {0.0, 0.3}) {
            const Ray ray{Vec3(dx, dy, 3), glm::normalize(Vec3(-0.1, 0.05, -1))};
            const double exact = ellipsoidHit(ray);
            const Hit hit = traceSurface(f, ray, TraceOptions{});
            ASSERT_EQ(hit.hit, std::isfinite(exact))
                << "a hidden variant: ray " << dx << ", " << dy;
            if (hit.hit) {
                EXPECT_NEAR(hit.t, exact, 1e-9) << "a hidden variant: the ellipsoid's hit";
            }
        }
}
