// What the fuzz targets share (tests/fuzz/*_fuzz.cpp): the one kind of refusal a parser may
// give, and a scratch folder for the parsers that read a file by its path.
//
// A parser meets any input in one of two ways: it returns a value (which the target checks), or
// it throws cg::InputError with one line that starts with the file's name. Anything else is a
// finding: a crash, a sanitizer report, another exception (std::terminate), a message of several
// lines or about another file, a result that breaks the parser's promises, a hang.
#pragma once
#include "cg/error.h"

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

namespace cg_fuzz {

[[noreturn]] inline void finding(const std::string& what) {
    std::fprintf(stderr, "\nFINDING: %s\n", what.c_str());
    std::abort(); // libFuzzer saves the input (crash-...) and stops
}

inline void check(bool ok, const std::string& what) {
    if (!ok) finding(what);
}

// An expected refusal: one line, non-empty, naming the file it was about first.
inline void checkRefusal(const cg::InputError& e, const std::string& file) {
    const std::string m = e.what();
    check(m.rfind(file + ":", 0) == 0, "the error does not start with \"" + file + ":\": " + m);
    check(m.size() > file.size() + 2, "an empty error message: " + m);
    check(m.find_first_of("\n\r") == std::string::npos, "an error of more than one line: " + m);
}

// A folder of this process's own, cg-fuzz-PID: in /dev/shm where there is one (memory: a file
// rewritten on a disk at every run costs ten times the parse), else in $TMPDIR or /tmp. It is
// removed at a normal exit; libFuzzer ends a run with a finding or at -max_total_time without
// one, so each start also removes the folders of processes that have ended.
inline const std::filesystem::path& scratch() {
    namespace fs = std::filesystem;
    static const fs::path dir = [] {
        const char* tmp = std::getenv("TMPDIR");
        fs::path base = access("/dev/shm", W_OK) == 0 ? "/dev/shm" : tmp && *tmp ? tmp : "/tmp";
        std::error_code ec;
        for (const fs::directory_entry& e : fs::directory_iterator(base, ec)) {
            const std::string name = e.path().filename().string();
            if (name.rfind("cg-fuzz-", 0) != 0) continue;
            const long pid = std::strtol(name.c_str() + 8, nullptr, 10);
            if (pid > 0 && kill(pid_t(pid), 0) != 0 && errno == ESRCH) fs::remove_all(e, ec);
        }
        const fs::path d = base / ("cg-fuzz-" + std::to_string(getpid()));
        fs::create_directories(d, ec);
        if (ec) finding("cannot make a scratch folder " + d.string());
        std::atexit([] { std::error_code ec; fs::remove_all(scratch(), ec); });
        return d;
    }();
    return dir;
}

inline void writeFile(const std::filesystem::path& path, const char* data, size_t size) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(data, std::streamsize(size));
    if (!out) finding("cannot write " + path.string());
}

} // namespace cg_fuzz
