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
    CG_TODO("Task 35.1: clamp the time to the keys, then the interval k and the fraction s");
}

// Task 35.1 (§35.5.2): the Hermite cubic between the interval's keys with the Catmull-Rom
// velocities (in m/s, so times h to make them per unit s), and the given slerp.
Pose keyPose(const std::vector<KeyPose>& keys, double time) {
    CG_TODO("Task 35.1: the Hermite cubic with the Catmull-Rom velocities, and orientationBetween");
}

// Task 35.2 (§35.6.4): Hooke's law plus damping on the stretching rate, both along u.
Vec3 springForce(const Spring& s, Vec3 xa, Vec3 xb, Vec3 va, Vec3 vb) {
    CG_TODO("Task 35.2: k (L - L0) plus c times the stretching rate, along the unit u");
}

// Task 35.2 (§35.6.4): against the velocity.
Vec3 dragForce(double b, Vec3 v) {
    CG_TODO("Task 35.2: the force -b v");
}

// Task 35.2 (§35.6.4): sum the forces per particle, then a = g + F / m (0 when pinned).
void accelerations(const System& system, const State& state, std::vector<Vec3>& a) {
    CG_TODO("Task 35.2: the forces on each particle, then g + F / m (0 when pinned)");
}

// Task 35.3 (§35.6.3, §35.6.7): both rates from the start of the step.
void explicitEuler(const Accelerations& accel, State& state, double dt) {
    CG_TODO("Task 35.3: x += v dt and v += a dt, both from the old state");
}

// Task 35.3 (§35.6.7): the velocity first, then the position with it.
void symplecticEuler(const Accelerations& accel, State& state, double dt) {
    CG_TODO("Task 35.3: v += a dt first, then x += v dt with the new v");
}

// Task 35.4 (§35.6.7): half a kick, a drift, the accelerations there, the other half kick.
void velocityVerlet(const Accelerations& accel, State& state, double dt) {
    CG_TODO("Task 35.4: half a kick, a drift, the new accelerations, the other half kick");
}

// Task 35.5 (§35.6.7): four slopes of (x, v), each from the state the last one reached.
void rk4(const Accelerations& accel, State& state, double dt) {
    CG_TODO("Task 35.5: four slopes of (x, v), weighed (k1 + 2 k2 + 2 k3 + k4) / 6");
}

// Task 35.6 (§35.6.5): behind the face, and in the slab or swept through its face this step.
bool collidePlane(const Plane& plane, const Contact& contact, Vec3 xOld, Vec3& x, Vec3& v) {
    CG_TODO("Task 35.6: the slab or swept test, back onto the face, restitution, resting");
}

// Task 35.6 (§35.6.5): inside the ball: out along the radius, then the same response.
bool collideSphere(const Sphere& sphere, const Contact& contact, Vec3& x, Vec3& v) {
    CG_TODO("Task 35.6: inside the ball: out along the radius, restitution, resting");
}

} // namespace dynamics
