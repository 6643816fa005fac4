// Hidden variants of lab 37-bvh (instructor only: left out of the student release). Other
// soups, seeds, build options and a real mesh than the visible tests use, so a submission that
// is right only on the visible cases loses these points.
#include "../support.h"

using namespace bvhtest;

namespace {

// A closed mesh, many shared edges: the bumpy sphere of 6000 triangles, rays from all around.
const Triangles& hiddenSphere() {
    static const Triangles s = bumpySphere(6000);
    return s;
}

} // namespace

TEST(Hidden, Task5_GridOnTheSphereAndAFlatScene) {
    const auto q = makeQuery(Structure::Grid, hiddenSphere());
    const Agreement a = agreeWithBruteForce(*q, hiddenSphere(), raysAt(hiddenSphere(), 300, 91));
    EXPECT_EQ(a.closestWrong + a.anyWrong, 0) << "a hidden variant (the sphere): " << a.first;
    const Triangles flat = flatGrid(20);
    const auto f = makeQuery(Structure::Grid, flat);
    const Agreement b = agreeWithBruteForce(*f, flat, raysAt(flat, 300, 92));
    EXPECT_EQ(b.closestWrong + b.anyWrong, 0) << "a hidden variant (a flat grid): " << b.first;
}

TEST(Hidden, Task6_SahOnOtherScenes) {
    double worst = 1;
    for (int scene = 0; scene < 30; ++scene) {
        Triangles t = randomTriangles(5 + scene % 4, 0.3f, 700 + scene);
        for (Triangle& x : t)
            x = {3.0f * x.p0, 3.0f * x.p1, 3.0f * x.p2};
        const Bvh bvh = buildBvh(t, BuildOptions{24, 16});
        worst = std::max(worst, sahCost(bvh) / optimalSahCost(t));
    }
    EXPECT_LE(worst, 1.25) << "a hidden variant: the SAH cost is up to " << worst
                           << " times the best possible (§37.6.3)";
}

TEST(Hidden, Task7_BvhOnTheSphereWithOtherOptions) {
    for (BuildOptions o : {BuildOptions{2, 1}, BuildOptions{7, 3}, BuildOptions{64, 8}}) {
        const auto q = makeQuery(Structure::Bvh, hiddenSphere(), o);
        const Agreement a =
            agreeWithBruteForce(*q, hiddenSphere(), raysAt(hiddenSphere(), 300, 93));
        EXPECT_EQ(a.closestWrong + a.anyWrong, 0)
            << "a hidden variant (bins " << o.bins << ", leaves of " << o.maxLeafSize
            << "): " << a.first;
    }
}

TEST(Hidden, Task8_KdTreeOnTheSphereWithOtherLeaves) {
    for (int leaf : {1, 9}) {
        const KdTree tree = buildKdTree(hiddenSphere(), leaf);
        int wrong = 0;
        std::string first;
        for (const Ray& r : raysAt(hiddenSphere(), 300, 94)) {
            TraceStats s;
            const std::string p = closestProblem(hiddenSphere(), r,
                                                 traceKdTree(tree, r, Query::Closest, s));
            if (!p.empty() && ++wrong == 1) first = p;
        }
        EXPECT_EQ(wrong, 0) << "a hidden variant (leaves of " << leaf << "): " << first;
    }
}
