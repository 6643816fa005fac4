// The flags every lab shares (common/README.md): each lab asks only for the ones it uses, so
// `--spp` on a lab without sampling is an error, not a silently ignored number. CLI11 underneath.
#pragma once
#include <CLI/CLI.hpp>
#include <cstdint>
#include <functional>
#include <string>

namespace cg {

struct CommonFlags {
    std::string out = ".";   // output folder
    std::string scene;       // scene or model file
    int width = 512;         // pixels
    int height = 512;        // pixels
    int spp = 1;             // samples per pixel
    uint64_t seed = 1;
    int threads = 0;         // 0: one per core
    bool window = false;
    bool study = false;
    bool quiet = false;
};

enum Flag : unsigned {
    kOut = 1u << 0, kScene = 1u << 1, kWidth = 1u << 2, kHeight = 1u << 3, kSpp = 1u << 4,
    kSeed = 1u << 5, kThreads = 1u << 6, kWindow = 1u << 7, kStudy = 1u << 8, kQuiet = 1u << 9,
};

// Adds the chosen common flags to `app`, bound to `flags`. Sizes and counts are range-checked.
void addCommonFlags(CLI::App& app, CommonFlags& flags, unsigned which);

// Runs a lab's main: parses the command line, then body(). Every failure becomes one line on
// stderr and a non-zero exit: 1 for bad input (cg::InputError, a bad flag), 2 for a task not
// yet written (cg::NotImplemented), 3 for anything else. Nothing is thrown out of it.
int runMain(CLI::App& app, int argc, char** argv, const std::function<void()>& body);

} // namespace cg
