// The 2D test bed's points file reader (cg::parsePoints, common/src/points_file.cpp, what
// readPointsFile calls on a file's text): finite points, at most kMaxPointsInFile of them, or a
// cg::InputError naming the file and line.
#include "cg/points_file.h"
#include "fuzz.h"

#include <cmath>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string name = "points.txt";
    try {
        const auto points =
            cg::parsePoints(std::string(reinterpret_cast<const char*>(data), size), name);
        cg_fuzz::check(points.size() <= cg::kMaxPointsInFile, "more points than the limit");
        for (const glm::dvec2& p : points)
            cg_fuzz::check(std::isfinite(p.x) && std::isfinite(p.y), "a point that is not finite");
    } catch (const cg::InputError& e) {
        cg_fuzz::checkRefusal(e, name);
    }
    return 0;
}
