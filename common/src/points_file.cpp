#include "cg/points_file.h"
#include "cg/error.h"
#include "cg/plot.h" // CsvTable::number: the shortest text that reads back exactly

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;

namespace cg {

namespace {

// One number, all of the word, finite; what went wrong otherwise.
bool number(const std::string& word, double& value, std::string& why) {
    why = numberProblem(word, value, "mm");
    return why.empty();
}

} // namespace

std::vector<glm::dvec2> parsePoints(const std::string& text, const std::string& name) {
    std::vector<glm::dvec2> points;
    std::istringstream in(text);
    int lineNumber = 0;
    for (std::string line; std::getline(in, line);) {
        ++lineNumber;
        const std::vector<std::string> w = lineWords(line);
        if (w.empty()) continue;
        if (w.size() != 2)
            throw InputError(name, lineNumber,
                             "expected two numbers x y (mm), found " + std::to_string(w.size()) +
                                 " word" + (w.size() == 1 ? "" : "s"));
        glm::dvec2 p;
        std::string why;
        if (!number(w[0], p.x, why) || !number(w[1], p.y, why))
            throw InputError(name, lineNumber, "expected two numbers x y (mm): " + why);
        if (points.size() == kMaxPointsInFile)
            throw InputError(name, lineNumber,
                             "more than " + std::to_string(kMaxPointsInFile) + " points");
        points.push_back(p);
    }
    return points;
}

std::vector<glm::dvec2> readPointsFile(const std::string& path) {
    std::error_code ec;
    if (fs::is_directory(path, ec)) throw InputError(path + ": is a folder, not a points file");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path + ": cannot open the points file");
    std::ostringstream all;
    all << in.rdbuf();
    return parsePoints(all.str(), path);
}

void writePointsFile(const std::string& path, const std::vector<glm::dvec2>& points,
                     const std::string& comment) {
    std::string text;
    if (!comment.empty()) text += "# " + comment + "\n";
    for (const glm::dvec2& p : points)
        text += CsvTable::number(p.x) + " " + CsvTable::number(p.y) + "\n";
    const fs::path target(path);
    std::error_code ec;
    // Written beside the target, then renamed: a reader never sees half a file.
    const fs::path tmp = target.parent_path() / ("." + target.filename().string() + ".partial");
    {
        std::ofstream out(tmp, std::ios::binary);
        out << text;
        out.close();
        if (!out) {
            fs::remove(tmp, ec);
            throw InputError(path + ": cannot write the points file");
        }
    }
    fs::rename(tmp, target, ec);
    if (ec) {
        fs::remove(tmp, ec);
        throw InputError(path + ": cannot write the points file");
    }
}

} // namespace cg
