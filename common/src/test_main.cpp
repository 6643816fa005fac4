// The main() of every lab's test program (GoogleTest's own, plus one listener for the grader).
//
// With CG_RESULT_FD set (tools/labs grade), each test's start and end go to that descriptor
// as one JSON line each, written as the test ends: the grader reads them from a pipe of its
// own instead of trusting a report file the program writes at exit, and it checks that every
// test reported exactly once, in order, in agreement with the exit status.
#include <cerrno>
#include <cstdlib>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <string>
#include <unistd.h>

namespace {

class ResultChannel : public ::testing::EmptyTestEventListener {
public:
    explicit ResultChannel(int fd) : fd_(fd) {}

    void OnTestStart(const ::testing::TestInfo& info) override { send({{"start", name(info)}}); }

    void OnTestEnd(const ::testing::TestInfo& info) override {
        nlohmann::json failures = nlohmann::json::array();
        const ::testing::TestResult* r = info.result();
        for (int i = 0; i < r->total_part_count(); ++i) {
            const ::testing::TestPartResult& part = r->GetTestPartResult(i);
            if (!part.failed()) continue;
            std::string text = part.file_name() ? std::string(part.file_name()) + ":" +
                                                      std::to_string(part.line_number()) + "\n"
                                                : std::string();
            failures.push_back(text + part.message());
        }
        send({{"end", name(info)}, {"passed", !r->Failed()}, {"failures", failures}});
    }

private:
    static std::string name(const ::testing::TestInfo& info) {
        return std::string(info.test_suite_name()) + "." + info.name();
    }

    void send(const nlohmann::json& message) {
        // Replace, not throw, on bytes that are not UTF-8: a failure message may quote them.
        const std::string line =
            message.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
        size_t done = 0;
        while (done < line.size()) {
            const ssize_t n = ::write(fd_, line.data() + done, line.size() - done);
            if (n < 0 && errno == EINTR) continue;
            if (n <= 0) return; // the grader has gone: nothing more to say
            done += size_t(n);
        }
    }

    int fd_;
};

} // namespace

int main(int argc, char** argv) {
    ::testing::InitGoogleTest(&argc, argv);
    if (const char* fd = std::getenv("CG_RESULT_FD"); fd && *fd)
        ::testing::UnitTest::GetInstance()->listeners().Append(new ResultChannel(std::atoi(fd)));
    return RUN_ALL_TESTS();
}
