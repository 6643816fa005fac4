// Lab 35-dynamics: your file. Book chapter 35, "Motion" (§35.5-35.7).
//
// Tasks, in order (handouts/35-dynamics.md has the details and the pictures):
//   35.1 locateKey, keyPose       key poses in time: a Catmull-Rom path and slerp
//   35.2 springForce, dragForce,  the forces on the particles, and their accelerations
//        accelerations
//   35.3 explicitEuler,           the two Euler steps: old velocity or new velocity
//        symplecticEuler
//   35.4 velocityVerlet           kick, drift, kick
//   35.5 rk4                      the classical fourth-order Runge-Kutta step
//   35.6 collidePlane,            collisions with restitution, resting contact, no tunnelling
//        collideSphere
//
// Each CG_TODO throws "not implemented" until you replace it with your code.
#include "dynamics.h"

#include <cmath>
#include <glm/geometric.hpp>
#include <string>

namespace dynamics {

// Task 35.1 (§35.5, §35.5.2): clamp the time to the keys, then find the interval it is in
// (the last key belongs to the last interval) and the fraction s within it.
KeySegment locateKey(const std::vector<KeyPose>& keys, double time) {
    if (keys.size() < 2)
        throw cg::InputError("locateKey: " + std::to_string(keys.size()) +
                             " key(s); interpolation needs at least 2");
    if (!std::isfinite(time)) throw cg::InputError("locateKey: the time is not finite");
    const std::size_t last = keys.size() - 1;
    if (time <= keys[0].time) return {0, 0.0};
    if (time >= keys[last].time) return {last - 1, 1.0};
    std::size_t k = 0;
    while (k + 1 < last && keys[k + 1].time <= time)
        ++k;
    return {k, (time - keys[k].time) / (keys[k + 1].time - keys[k].time)};
}

// Task 35.1 (§35.5.2): the Hermite cubic between the interval's keys with the Catmull-Rom
// velocities (in m/s, so times h to make them per unit s), and the given slerp.
Pose keyPose(const std::vector<KeyPose>& keys, double time) {
    const KeySegment at = locateKey(keys, time);
    const std::size_t k = at.segment, last = keys.size() - 1;
    auto velocity = [&](std::size_t j) {
        const std::size_t before = j == 0 ? 0 : j - 1, after = j == last ? last : j + 1;
        return (keys[after].position - keys[before].position) /
               (keys[after].time - keys[before].time);
    };
    const double s = at.s, s2 = s * s, s3 = s2 * s;
    const double h = keys[k + 1].time - keys[k].time;
    const Vec3 p = (2 * s3 - 3 * s2 + 1) * keys[k].position + (s3 - 2 * s2 + s) * h * velocity(k) +
                   (-2 * s3 + 3 * s2) * keys[k + 1].position + (s3 - s2) * h * velocity(k + 1);
    return {p, orientationBetween(keys[k], keys[k + 1], s)};
}

// Task 35.2 (§35.6.4): Hooke's law plus damping on the stretching rate, both along u.
Vec3 springForce(const Spring& s, Vec3 xa, Vec3 xb, Vec3 va, Vec3 vb) {
    const Vec3 d = xb - xa;
    const double length = glm::length(d);
    if (length == 0) return Vec3(0.0);
    const Vec3 u = d / length;
    return (s.stiffness * (length - s.restLength) + s.damping * glm::dot(vb - va, u)) * u;
}

// Task 35.2 (§35.6.4): against the velocity.
Vec3 dragForce(double b, Vec3 v) {
    return -b * v;
}

// Task 35.2 (§35.6.4): sum the forces per particle, then a = g + F / m (0 when pinned).
void accelerations(const System& system, const State& state, std::vector<Vec3>& a) {
    const std::size_t n = system.mass.size();
    if (state.x.size() != n || state.v.size() != n)
        throw cg::InputError("accelerations: the state has " + std::to_string(state.x.size()) +
                             " positions and " + std::to_string(state.v.size()) +
                             " velocities for " + std::to_string(n) + " particles");
    std::vector<Vec3> force(n, Vec3(0.0));
    for (std::size_t i = 0; i < n; ++i) {
        force[i] = dragForce(system.drag, state.v[i]);
        const double r = glm::length(state.x[i]);
        if (system.attraction != 0 && r > 0)
            force[i] -= system.attraction * system.mass[i] / (r * r * r) * state.x[i];
    }
    for (const Spring& s : system.springs) {
        if (s.a >= n || s.b >= n)
            throw cg::InputError("accelerations: a spring joins particles " + std::to_string(s.a) +
                                 " and " + std::to_string(s.b) + " of " + std::to_string(n));
        const Vec3 f = springForce(s, state.x[s.a], state.x[s.b], state.v[s.a], state.v[s.b]);
        force[s.a] += f;
        force[s.b] -= f;
    }
    a.resize(n);
    for (std::size_t i = 0; i < n; ++i)
        a[i] = std::isinf(system.mass[i]) ? Vec3(0.0) : system.gravity + force[i] / system.mass[i];
}

// Task 35.3 (§35.6.3, §35.6.7): both rates from the start of the step.
void explicitEuler(const Accelerations& accel, State& state, double dt) {
    std::vector<Vec3> a;
    accel(state, a);
    for (std::size_t i = 0; i < state.x.size(); ++i) {
        state.x[i] += state.v[i] * dt;
        state.v[i] += a[i] * dt;
    }
}

// Task 35.3 (§35.6.7): the velocity first, then the position with it.
void symplecticEuler(const Accelerations& accel, State& state, double dt) {
    std::vector<Vec3> a;
    accel(state, a);
    for (std::size_t i = 0; i < state.x.size(); ++i) {
        state.v[i] += a[i] * dt;
        state.x[i] += state.v[i] * dt;
    }
}

// Task 35.4 (§35.6.7): half a kick, a drift, the accelerations there, the other half kick.
void velocityVerlet(const Accelerations& accel, State& state, double dt) {
    std::vector<Vec3> a;
    accel(state, a);
    for (std::size_t i = 0; i < state.x.size(); ++i) {
        state.v[i] += a[i] * (dt / 2);
        state.x[i] += state.v[i] * dt;
    }
    accel(state, a);
    for (std::size_t i = 0; i < state.v.size(); ++i)
        state.v[i] += a[i] * (dt / 2);
}

// Task 35.5 (§35.6.7): four slopes of (x, v), each from the state the last one reached.
void rk4(const Accelerations& accel, State& state, double dt) {
    const std::size_t n = state.x.size();
    State probe = state;
    std::vector<Vec3> kx[4], kv[4];
    const double reach[4] = {0, dt / 2, dt / 2, dt};
    for (int j = 0; j < 4; ++j) {
        if (j > 0)
            for (std::size_t i = 0; i < n; ++i) {
                probe.x[i] = state.x[i] + kx[j - 1][i] * reach[j];
                probe.v[i] = state.v[i] + kv[j - 1][i] * reach[j];
            }
        kx[j] = probe.v;
        accel(probe, kv[j]);
    }
    for (std::size_t i = 0; i < n; ++i) {
        state.x[i] += (kx[0][i] + 2.0 * kx[1][i] + 2.0 * kx[2][i] + kx[3][i]) * (dt / 6);
        state.v[i] += (kv[0][i] + 2.0 * kv[1][i] + 2.0 * kv[2][i] + kv[3][i]) * (dt / 6);
    }
}

// Task 35.6 (§35.6.5): behind the face, and in the slab or swept through its face this step.
bool collidePlane(const Plane& plane, const Contact& contact, Vec3 xOld, Vec3& x, Vec3& v) {
    const double depth = glm::dot(plane.normal, x) - plane.offset;
    const double before = glm::dot(plane.normal, xOld) - plane.offset;
    if (!(depth < 0) || (depth < -plane.thickness && before < 0)) return false;
    x -= depth * plane.normal; // back onto the face
    const double vn = glm::dot(v, plane.normal);
    if (vn < 0) v -= (1 + contact.restitution) * vn * plane.normal; // the normal part only
    const double after = glm::dot(v, plane.normal);
    if (std::fabs(after) < contact.restingSpeed) v -= after * plane.normal; // resting
    return true;
}

// Task 35.6 (§35.6.5): inside the ball: out along the radius, then the same response.
bool collideSphere(const Sphere& sphere, const Contact& contact, Vec3& x, Vec3& v) {
    const Vec3 d = x - sphere.centre;
    const double r = glm::length(d);
    if (!(r < sphere.radius)) return false;
    const Vec3 n = r > 0 ? d / r : Vec3(0, 1, 0);
    x = sphere.centre + sphere.radius * n;
    const double vn = glm::dot(v, n);
    if (vn < 0) v -= (1 + contact.restitution) * vn * n;
    const double after = glm::dot(v, n);
    if (std::fabs(after) < contact.restingSpeed) v -= after * n;
    return true;
}

} // namespace dynamics
