// Errors the framework and the labs report to a person: one line, naming the file and line.
#pragma once
#include <stdexcept>
#include <string>
#include <vector>

namespace cg {

// Bad input from outside the program (a model file, a scene, a flag): exit 1 with its message.
class InputError : public std::runtime_error {
public:
    explicit InputError(const std::string& message) : std::runtime_error(message) {}
    // "cube.txt:12: expected 3 numbers (x y z), found 2"
    InputError(const std::string& file, int line, const std::string& message)
        : std::runtime_error(file + ":" + std::to_string(line) + ": " + message), file_(file),
          line_(line) {}
    const std::string& file() const { return file_; }
    int line() const { return line_; } // 1-based; 0 when the error is about the whole file

private:
    std::string file_;
    int line_ = 0;
};

// One word of a text file read as a finite number: all of the word must be the number ("0.5x"
// is not one), and "nan", "inf" and a value past a double's range ("1e999") are not finite. A
// value too small for a double ("1e-400") reads as the nearest one, 0 or a denormal.
//
// numberProblem returns "" and sets `value` when the word is one, or the reason it is not:
//   "'ten' is not a number"            "'1e999' is not a finite number"
// `unit`, when given, ends the second ("... is not a finite number of mm"); `what`, when
// given, ends both in parentheses ("'bright' is not a number (ambient R G B)").
std::string numberProblem(const std::string& word, double& value, const std::string& unit = "",
                          const std::string& what = "");
// The same, thrown as InputError(file, line, reason).
double finiteNumber(const std::string& word, const std::string& file, int line,
                    const std::string& unit = "", const std::string& what = "");

// The words of one line of a text file before its comment ('#' to the end), split at blanks:
// what every line-based reader of the kit parses.
std::vector<std::string> lineWords(const std::string& line);

} // namespace cg
