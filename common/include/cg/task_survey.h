// Which of a lab's tasks are written, so that a driver draws every picture its written tasks
// make possible and names the rest (common/README.md, "Adding a lab": a picture as early as
// the lab allows).
#pragma once
#include "cg/todo.h"
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace cg {

class TaskSurvey {
public:
    // Calls every probe; prints nothing yet.
    TaskSurvey(std::string lab, const std::vector<TaskProbe>& tasks);

    // Whether every task named is written.
    bool written(const std::vector<std::string>& ids) const;

    // For a picture the driver leaves out: "raster.png needs Task 15.5 (edge functions), ...".
    void skip(const std::string& picture, const std::vector<std::string>& ids);

    // Makes one picture (or one printed result): runs make, and when it stops at an unwritten
    // task, records the picture as left out, naming the task whose function threw ("lamp.png
    // needs Task 10.3 (composition): compose is not written yet"). Returns whether make ran to
    // the end. The driver writes a picture only when this returned true, so nothing is half
    // written. Other exceptions (bad input, a crash in written code) pass through.
    bool attempt(const std::string& picture, const std::function<void()>& make);

    // At the end of the run: nothing when every task is written; otherwise the list of tasks
    // (written or not) and of the pictures left out on stderr, then the first NotImplemented
    // thrown again (the driver's exit code 2).
    void finish() const;

private:
    struct Task {
        std::string id, title, status;
    };
    std::string lab_;
    std::vector<Task> tasks_;
    std::set<std::string> missing_;
    // Where each unwritten function's CG_TODO is (file:line: overloads such as operator() share
    // a name) -> its task in tasks_.
    std::map<std::string, size_t> byPlace_;
    std::optional<NotImplemented> first_;
    std::vector<std::string> skipped_;
};

} // namespace cg
