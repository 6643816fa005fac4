#include "cg/task_survey.h"
#include <algorithm>
#include <iostream>

namespace cg {

TaskSurvey::TaskSurvey(std::string lab, const std::vector<TaskProbe>& tasks)
    : lab_(std::move(lab)) {
    for (const TaskProbe& t : tasks) {
        std::string status = "written";
        try {
            t.probe();
        } catch (const NotImplemented& e) {
            if (!first_) first_ = e;
            missing_.insert(t.id);
            status = "not implemented (" + e.function() + ", " + e.where() + ")";
        } catch (const std::exception&) {
            // Written, but this trivial input upset it: the real run will say more.
        }
        tasks_.push_back({t.id, t.title, status});
    }
}

bool TaskSurvey::written(const std::vector<std::string>& ids) const {
    for (const std::string& id : ids)
        if (missing_.count(id)) return false;
    return true;
}

void TaskSurvey::skip(const std::string& picture, const std::vector<std::string>& ids) {
    std::string needs;
    for (const Task& t : tasks_)
        if (missing_.count(t.id) && std::find(ids.begin(), ids.end(), t.id) != ids.end() &&
            needs.find("Task " + t.id + " ") == std::string::npos)
            needs += (needs.empty() ? "" : ", ") + ("Task " + t.id + " (" + t.title + ")");
    skipped_.push_back(picture + " needs " + needs);
}

void TaskSurvey::finish() const {
    if (!first_) return;
    std::cerr << lab_ << ": some tasks are not written yet (see handouts/" << lab_ << ".md):\n";
    for (const Task& t : tasks_)
        std::cerr << "  Task " << t.id << " " << t.title << ": " << t.status << "\n";
    for (const std::string& s : skipped_)
        std::cerr << "  left out: " << s << "\n";
    throw *first_;
}

} // namespace cg
