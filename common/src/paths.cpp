#include "cg/paths.h"
#include "cg/error.h"

#include <filesystem>
#include <fstream>
#include <mutex>
#include <stdexcept>

namespace cg {

namespace fs = std::filesystem;

std::string kitPath(const std::string& relative) {
    static std::once_flag once;
    static std::string root;
    std::call_once(once, [] {
        std::error_code ec;
        const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
        const fs::path record = exe.parent_path() / "cg-source-root.txt";
        std::ifstream in(record);
        if (!ec && in && std::getline(in, root) && !root.empty())
            return;
        root.clear();
    });
    if (root.empty())
        throw InputError("cannot find the kit's source tree: cg-source-root.txt is missing "
                         "beside the program (run it from the build's bin/ folder, or rerun "
                         "cmake to write it)");
    return root + "/" + relative;
}

} // namespace cg
