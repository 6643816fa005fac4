// labDriverPath and runLabDriver, in a file of their own: they need labDriverPathText(), which
// the build generates for each lab's test program only, so the framework's own tests must not
// pull it in.
#include "cg/testing.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <sys/wait.h>
#include <unistd.h>

namespace cg::testing {

namespace detail {
const char* labDriverPathText(); // generated for each lab's test program (CgLab.cmake)
}

std::string labDriverPath() {
    // The grader links each submission's driver in a folder of its own and names it here.
    if (const char* graded = std::getenv("CG_LAB_DRIVER"); graded && *graded) return graded;
    return detail::labDriverPathText();
}
namespace fs = std::filesystem;

int runLabDriver(const std::string& args, std::string& err) {
    const fs::path log =
        fs::temp_directory_path() / ("cg-driver-" + std::to_string(getpid()) + ".stderr");
    const std::string cmd =
        labDriverPath() + " --quiet " + args + " 2>" + log.string() + " >/dev/null";
    const int status = std::system(cmd.c_str());
    std::ifstream in(log);
    std::stringstream s;
    s << in.rdbuf();
    err = s.str();
    fs::remove(log);
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

} // namespace cg::testing
