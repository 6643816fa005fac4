// cg::numberProblem and cg::finiteNumber: the one way the kit's file readers read a number.
#include "cg/error.h"

#include <gtest/gtest.h>

namespace {

std::string problem(const std::string& word, const std::string& unit = "",
                    const std::string& what = "") {
    double value = -1;
    return cg::numberProblem(word, value, unit, what);
}

TEST(Number, ReadsWholeFiniteWords) {
    double value = 0;
    EXPECT_EQ(cg::numberProblem("-2.5e3", value), "");
    EXPECT_EQ(value, -2500);
    EXPECT_EQ(cg::numberProblem("0x1p-2", value), ""); // C's hex floats are numbers too
    EXPECT_EQ(value, 0.25);
    // Too small for a double is the nearest one, not an error: strtod's ERANGE on underflow.
    EXPECT_EQ(cg::numberProblem("1e-400", value), "");
    EXPECT_EQ(value, 0);
}

TEST(Number, NamesWhatIsWrong) {
    EXPECT_EQ(problem(""), "'' is not a number");
    EXPECT_EQ(problem("ten"), "'ten' is not a number");
    EXPECT_EQ(problem("0.5x"), "'0.5x' is not a number"); // all of the word, not its start
    EXPECT_EQ(problem("1e999"), "'1e999' is not a finite number");
    EXPECT_EQ(problem("-inf"), "'-inf' is not a finite number");
    EXPECT_EQ(problem("nan"), "'nan' is not a finite number");
    EXPECT_EQ(problem("nan", "mm"), "'nan' is not a finite number of mm");
    EXPECT_EQ(problem("x", "mm"), "'x' is not a number"); // the unit only where it helps
    EXPECT_EQ(problem("x", "", "radius"), "'x' is not a number (radius)");
    EXPECT_EQ(problem("inf", "m", "radius"), "'inf' is not a finite number of m (radius)");
}

TEST(Number, LeavesTheValueAloneOnAProblem) {
    double value = 7;
    EXPECT_NE(cg::numberProblem("nan", value), "");
    EXPECT_EQ(value, 7);
}

TEST(Number, ThrowsWithFileAndLine) {
    EXPECT_EQ(cg::finiteNumber("3", "a.txt", 2), 3);
    try {
        cg::finiteNumber("1e999", "a.txt", 12);
        FAIL() << "no error for 1e999";
    } catch (const cg::InputError& e) {
        EXPECT_STREQ(e.what(), "a.txt:12: '1e999' is not a finite number");
        EXPECT_EQ(e.file(), "a.txt");
        EXPECT_EQ(e.line(), 12);
    }
}

} // namespace
