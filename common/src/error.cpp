#include "cg/error.h"

#include <cmath>
#include <cstdlib>
#include <sstream>

namespace cg {

std::string numberProblem(const std::string& word, double& value, const std::string& unit,
                          const std::string& what) {
    const std::string tail = what.empty() ? "" : " (" + what + ")";
    // strtod, not stod: stod throws on "1e999" (out of range) where strtod gives infinity, which
    // is a number, just not a finite one; and strtod tells how much of the word it read.
    char* end = nullptr;
    const double x = std::strtod(word.c_str(), &end);
    if (word.empty() || end != word.c_str() + word.size())
        return "'" + word + "' is not a number" + tail;
    if (!std::isfinite(x))
        return "'" + word + "' is not a finite number" + (unit.empty() ? "" : " of " + unit) +
               tail;
    value = x;
    return "";
}

double finiteNumber(const std::string& word, const std::string& file, int line,
                    const std::string& unit, const std::string& what) {
    double value = 0;
    const std::string why = numberProblem(word, value, unit, what);
    if (!why.empty()) throw InputError(file, line, why);
    return value;
}

std::vector<std::string> lineWords(const std::string& line) {
    std::istringstream in(line.substr(0, line.find('#')));
    std::vector<std::string> w;
    for (std::string s; in >> s;)
        w.push_back(s);
    return w;
}

} // namespace cg
