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
            const auto earlier = byPlace_.find(e.where());
            if (earlier != byPlace_.end() && tasks_[earlier->second].id != t.id) {
                // The probe reached another task's unwritten function first: this one may
                // well be written, but cannot run until that one is.
                status = "cannot run yet: it calls " + e.function() + " (Task " +
                         tasks_[earlier->second].id + "), not written yet";
            } else {
                byPlace_.emplace(e.where(), tasks_.size());
                status = "not implemented (" + e.function() + ", " + e.where() + ")";
            }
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

bool TaskSurvey::attempt(const std::string& picture, const std::function<void()>& make) {
    try {
        make();
        return true;
    } catch (const NotImplemented& e) {
        if (!first_) first_ = e; // a task no probe reached: still exit 2, naming it
        const auto found = byPlace_.find(e.where());
        skipped_.push_back(picture + " needs " +
                           (found != byPlace_.end() ? "Task " + tasks_[found->second].id + " (" +
                                                          tasks_[found->second].title + ")"
                                                    : e.where()) +
                           ": " + e.function() + " is not written yet");
        return false;
    }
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
