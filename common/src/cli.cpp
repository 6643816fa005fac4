#include "cg/cli.h"
#include "cg/error.h"
#include "cg/todo.h"
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <iostream>

namespace cg {

namespace {

// An exception that no runMain catches (a default path worked out before it, in a driver's
// main; one thrown on a worker thread) would abort with a core dump and a C++ runtime message.
// It ends the program with one line and an exit code instead, as runMain's catches would.
[[noreturn]] void uncaught() {
    const char* name = program_invocation_short_name;
    try {
        if (const std::exception_ptr e = std::current_exception()) std::rethrow_exception(e);
    } catch (const InputError& e) {
        std::fprintf(stderr, "%s: error: %s\n", name, e.what());
        std::_Exit(1);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "%s: internal error: %s\n", name, e.what());
        std::_Exit(3);
    } catch (...) {
    }
    std::fprintf(stderr, "%s: internal error: the program ended without a reason\n", name);
    std::_Exit(3);
}

const std::terminate_handler previous = std::set_terminate(uncaught);

} // namespace

void addCommonFlags(CLI::App& app, CommonFlags& f, unsigned which) {
    if (which & kOut) app.add_option("--out", f.out, "Output folder")->capture_default_str();
    if (which & kScene)
        app.add_option("--scene", f.scene, "Scene or model file")->check(CLI::ExistingFile);
    if (which & kWidth)
        app.add_option("--width", f.width, "Image width in pixels")
            ->check(CLI::Range(1, 16384))->capture_default_str();
    if (which & kHeight)
        app.add_option("--height", f.height, "Image height in pixels")
            ->check(CLI::Range(1, 16384))->capture_default_str();
    if (which & kSpp)
        app.add_option("--spp", f.spp, "Samples per pixel")
            ->check(CLI::Range(1, 1 << 20))->capture_default_str();
    if (which & kSeed) app.add_option("--seed", f.seed, "Random seed")->capture_default_str();
    if (which & kThreads)
        app.add_option("--threads", f.threads, "Threads (0: one per core)")
            ->check(CLI::Range(0, 1024))->capture_default_str();
    if (which & kWindow) app.add_flag("--window", f.window, "Show the result in a window");
    if (which & kStudy) app.add_flag("--study", f.study, "Run the speed/accuracy study");
    if (which & kQuiet) app.add_flag("--quiet,-q", f.quiet, "No progress bar");
}

int runMain(CLI::App& app, int argc, char** argv, const std::function<void()>& body) {
    const std::string name = app.get_name();
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp&) {
        std::cout << app.help();
        return 0;
    } catch (const CLI::ParseError& e) {
        std::cerr << name << ": error: " << e.what() << " (try --help)\n";
        return 1;
    }
    try {
        body();
        return 0;
    } catch (const InputError& e) {
        std::cerr << name << ": error: " << e.what() << "\n";
        return 1;
    } catch (const NotImplemented& e) {
        std::cerr << name << ": " << e.what() << "\n";
        return 2;
    } catch (const std::exception& e) {
        std::cerr << name << ": internal error: " << e.what() << "\n";
        return 3;
    }
}

} // namespace cg
