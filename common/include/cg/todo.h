// CG_TODO marks a task the student has not written yet. It throws cg::NotImplemented, naming the
// function, the file and the line, so the driver and the grader report "not implemented" instead
// of a crash or a wrong picture.
#pragma once
#include <stdexcept>
#include <string>

namespace cg {

class NotImplemented : public std::logic_error {
public:
    NotImplemented(const char* function, const char* file, int line, const std::string& task)
        : std::logic_error("not implemented: " + std::string(function) + " (" + file + ":" +
                           std::to_string(line) + ")" + (task.empty() ? "" : " - " + task)),
          function_(function), where_(std::string(file) + ":" + std::to_string(line)) {}
    const std::string& function() const { return function_; }
    const std::string& where() const { return where_; } // "labs/03-durer/durer.cpp:41"

private:
    std::string function_, where_;
};

} // namespace cg

// Use as the whole body of an unwritten function: CG_TODO("Task 03.1: divide x and y by z");
#define CG_TODO(task) throw ::cg::NotImplemented(__func__, __FILE__, __LINE__, (task))

#include <functional>
#include <vector>

namespace cg {

// One task of a lab and a call that exercises it (a probe), for cg::TaskSurvey
// (cg/task_survey.h), which every driver uses to draw what the written tasks allow.
struct TaskProbe {
    std::string id;    // "03.1"
    std::string title; // "project onto the picture plane"
    std::function<void()> probe;
};

} // namespace cg
