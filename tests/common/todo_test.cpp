#include "cg/task_survey.h"
#include "cg/todo.h"
#include <gtest/gtest.h>

namespace {
constexpr int kTodoLine = __LINE__ + 2; // the CG_TODO's line
int unwritten() {
    CG_TODO("Task 00.1: return 42");
}
const std::string kWhere = "tests/common/todo_test.cpp:" + std::to_string(kTodoLine);
} // namespace

// The message names the function, a source-relative file and the line, as the grader prints it.
TEST(Todo, NamesFunctionFileAndLine) {
    try {
        unwritten();
        FAIL();
    } catch (const cg::NotImplemented& e) {
        const std::string m = e.what();
        EXPECT_EQ(m.rfind("not implemented: unwritten (" + kWhere + ")", 0), 0u) << m;
        EXPECT_NE(m.find("Task 00.1"), std::string::npos);
        EXPECT_EQ(e.function(), "unwritten");
        EXPECT_EQ(e.where(), kWhere);
    }
}

TEST(TaskSurvey, FinishListsEveryTaskThenThrowsTheFirst) {
    ::testing::internal::CaptureStderr();
    try {
        cg::TaskSurvey("00-lab", {{"00.1", "first", [] { unwritten(); }},
                                  {"00.2", "second", [] {}},
                                  {"00.3", "third", [] { unwritten(); }}})
            .finish();
        FAIL();
    } catch (const cg::NotImplemented&) {
    }
    const std::string err = ::testing::internal::GetCapturedStderr();
    EXPECT_NE(err.find("Task 00.1 first: not implemented (unwritten, tests/common/todo_test.cpp"),
              std::string::npos)
        << err;
    EXPECT_NE(err.find("Task 00.2 second: written"), std::string::npos) << err;
    // Task 00.3's probe stopped in Task 00.1's function: it may be written, but cannot run.
    EXPECT_NE(err.find("Task 00.3 third: cannot run yet: it calls unwritten (Task 00.1)"),
              std::string::npos)
        << err;
}

TEST(TaskSurvey, SilentWhenAllAreWritten) {
    ::testing::internal::CaptureStderr();
    cg::TaskSurvey survey("00-lab", {{"00.1", "first", [] {}}});
    EXPECT_TRUE(survey.attempt("a.png", [] {}));
    EXPECT_NO_THROW(survey.finish());
    EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");
}

// A picture that reaches an unwritten function is left out, naming the task the function
// belongs to; one that does not is made; other errors are not the survey's to swallow.
TEST(TaskSurvey, AttemptLeavesOutAPictureNamingItsTask) {
    cg::TaskSurvey survey("00-lab",
                          {{"00.1", "first", [] { unwritten(); }}, {"00.2", "second", [] {}}});
    bool made = false;
    EXPECT_FALSE(survey.attempt("one.png", [] { unwritten(); }));
    EXPECT_TRUE(survey.attempt("two.png", [&] { made = true; }));
    EXPECT_TRUE(made);
    EXPECT_THROW(survey.attempt("three.png", [] { throw std::runtime_error("bad input"); }),
                 std::runtime_error);
    EXPECT_TRUE(survey.written({"00.2"}));
    EXPECT_FALSE(survey.written({"00.1", "00.2"}));
    ::testing::internal::CaptureStderr();
    EXPECT_THROW(survey.finish(), cg::NotImplemented);
    const std::string err = ::testing::internal::GetCapturedStderr();
    EXPECT_NE(err.find("left out: one.png needs Task 00.1 (first): unwritten is not written yet"),
              std::string::npos)
        << err;
    EXPECT_EQ(err.find("two.png"), std::string::npos) << err;
}

// A function no probe reached still makes the run exit 2, and is named by its place.
TEST(TaskSurvey, AttemptNamesAnUnprobedFunctionByItsPlace) {
    cg::TaskSurvey survey("00-lab", {{"00.2", "second", [] {}}});
    EXPECT_FALSE(survey.attempt("one.png", [] { unwritten(); }));
    ::testing::internal::CaptureStderr();
    EXPECT_THROW(survey.finish(), cg::NotImplemented);
    const std::string err = ::testing::internal::GetCapturedStderr();
    EXPECT_NE(err.find("left out: one.png needs " + kWhere + ": unwritten is not written yet"),
              std::string::npos)
        << err;
}
