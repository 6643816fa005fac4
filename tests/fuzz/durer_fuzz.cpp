// Lab 03's model file parser (durer::parseModel, the instructor's solution) on arbitrary bytes:
// a model whose edges all name existing vertices, or a cg::InputError naming the file and line.
#include "durer.h"
#include "fuzz.h"

#include <cmath>
#include <sstream>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string name = "model.txt";
    std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
    try {
        const durer::Model m = durer::parseModel(in, name);
        for (const glm::vec3& v : m.vertices)
            cg_fuzz::check(std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z),
                           "a vertex that is not finite");
        for (const glm::ivec2& e : m.edges)
            cg_fuzz::check(e.x >= 0 && e.y >= 0 && size_t(e.x) < m.vertices.size() &&
                               size_t(e.y) < m.vertices.size(),
                           "an edge names a vertex that does not exist");
    } catch (const cg::InputError& e) {
        cg_fuzz::checkRefusal(e, name);
    }
    return 0;
}
