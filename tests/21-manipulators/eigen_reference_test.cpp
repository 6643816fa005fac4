// Lab 21-manipulators: Eigen's umeyama, the tests' reference for Task 21.1, in a file of its own
// so that Eigen's headers (heavy to compile) are read once (support.h declares these).
#include "support.h"

#include <Eigen/Geometry>

namespace mtest {

// Umeyama (1991): the least-squares similarity of two point sets, exact for two points.
Similarity2Reference umeyama(const Vec2& p1, const Vec2& p2, const Vec2& q1, const Vec2& q2) {
    Eigen::Matrix2d src, dst;
    src << p1.x, p2.x, p1.y, p2.y;
    dst << q1.x, q2.x, q1.y, q2.y;
    const Eigen::Matrix3d t = Eigen::umeyama(src, dst, true);
    Similarity2Reference r;
    for (int i = 0; i < 2; ++i)
        for (int j = 0; j < 3; ++j)
            r.m[i][j] = t(i, j);
    return r;
}

} // namespace mtest
