// Stand-ins for the framework functions that the parsers' files call elsewhere (a points file's
// writer, lab 03's drawing) but that pull in Cairo and OpenImageIO, which the fuzz targets leave
// out. The parsers never reach them; if a target ever did, that would be a finding.
#include "cg/canvas.h"
#include "cg/plot.h"
#include "fuzz.h"

namespace cg {

std::string CsvTable::number(double) { cg_fuzz::finding("CsvTable::number is not fuzzed"); }

void Canvas::segment(glm::vec2, glm::vec2, glm::vec3, float) {
    cg_fuzz::finding("Canvas::segment is not fuzzed");
}

} // namespace cg
