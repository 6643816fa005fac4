// Lab 37-bvh: pictures through each structure, against the solution's references. A picture
// depends only on which triangle each pixel's ray hits first, so every correct structure draws
// the same one; a missing patch or a speckle is a lost or a wrong closest hit.
#include "pictures.h"
#include "support.h"

using namespace bvhtest;

namespace {

const Triangles& sphere() {
    static const Triangles s = bumpySphere(3000);
    return s;
}

void expectSphere(Structure s, const std::string& hint) {
    const auto q = makeQuery(s, sphere());
    cg::testing::expectMatchesReference(
        "sphere", shadedPicture(*q, sphere(), sphereCamera(), 64, 64),
        "the bumpy sphere through the " + structureName(s) + ": " + hint);
}

} // namespace

TEST(Images, Task3_SphereThroughTheList) {
    expectSphere(Structure::List, "tasks 37.1 and 37.3: far facets drawn over near ones are a "
                                  "closest hit that keeps the first hit found (§37.2.1)");
}

TEST(Images, Task5_SphereThroughTheGrid) {
    expectSphere(Structure::Grid, "task 37.5: holes in rows or columns are cells the walk skips "
                                  "or a walk that stops in the cell before its hit (§37.7.2)");
}

TEST(Images, Task7_SphereThroughTheBvh) {
    expectSphere(Structure::Bvh, "tasks 37.6 and 37.7: missing patches are nodes skipped too "
                                 "early, far facets over near ones a traversal that stops at the "
                                 "first hit (§37.6.3)");
}

TEST(Images, Task8_SphereThroughTheKdTree) {
    expectSphere(Structure::KdTree, "task 37.8: missing slices along a plane are triangles lost "
                                    "at a split, or a far side never visited (§37.6.2)");
}
