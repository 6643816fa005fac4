#include "cg/todo.h"
#include "cg/task_survey.h"

namespace cg {

void checkTasks(const std::string& lab, const std::vector<TaskProbe>& tasks) {
    TaskSurvey(lab, tasks).finish(); // every task or nothing: the all-or-nothing survey
}

} // namespace cg
