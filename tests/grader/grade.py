"""The autograder (common/README.md, "Grading").

Grades one lab's student files. The kit's own grading build (build/grade-src/<lab>/ holds the
starter) is brought up to date first; then the submission's files are compiled in a sandbox,
their includes checked, and linked into a folder of their own (the build is never changed by a
submission). Each rubric entry runs in its own sandboxed process with a wall-time, memory and
output limit; its tests report over a pipe the grader owns; its pictures are compared with the
references by the grader, outside the sandbox. Reports: text, a self-contained HTML page,
Gradescope's results.json.

The sandbox is bubblewrap: the process sees the system's files, the lab's own folders (a copy,
checked afterwards for changes) and nothing else of the kit: no solutions/, no hidden tests or
references, no other lab, no grader; a private /tmp; no network; a PID namespace, so nothing it
starts outlives its rubric entry; an unprivileged user. Where bubblewrap cannot run, the report
says so in one line and the entries run with the process limits alone.

Used through `tools/labs grade LAB`; the functions here are also used by tools/labs.py.
"""
import base64
import fnmatch
import hashlib
import html
import json
import os
import re
import resource
import shlex
import shutil
import signal
import stat
import subprocess
import tempfile
import threading
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent.parent
VISIBILITIES = ("visible", "hidden", "after_due_date", "after_published")
DEFAULT_LIMITS = {"timeout_s": 20, "memory_mb": 2048, "output_mb": 10}


# ------------------------------------------------------------------------------ rubric

class RubricError(Exception):
    pass


def program(lab, flavour, build):
    """(target, path) of one of the lab's programs ("graded_tests", "solution_run", ...), as the
    build's manifest (labs.json, common/cmake/CgLab.cmake) names them: never rebuilt here."""
    entry = lab.get("programs", {}).get(flavour)
    if not entry:
        raise GradeError(f"{lab['id']}: the build's labs.json names no '{flavour}' program "
                         "(configure the build again: tools/labs build)")
    return entry["target"], Path(build) / entry["binary"]


def load_rubric(lab_id, root=ROOT):
    path = root / "tests" / lab_id / "rubric.json"
    try:
        rubric = json.loads(path.read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise RubricError(f"{path}: no rubric")
    except json.JSONDecodeError as e:
        raise RubricError(f"{path}:{e.lineno}: {e.msg}")
    for i, t in enumerate(rubric.get("tasks", [])):
        where = f"{path}: tasks[{i}]"
        for key in ("id", "title", "points", "visibility", "tests"):
            if key not in t:
                raise RubricError(f"{where}: missing '{key}'")
        if not re.fullmatch(r"\d\d\.\d+", t["id"]):
            raise RubricError(f"{where}: id '{t['id']}' is not of the form NN.k")
        if not (isinstance(t["points"], (int, float)) and t["points"] > 0):
            raise RubricError(f"{where}: points must be a positive number")
        if t["visibility"] not in VISIBILITIES:
            raise RubricError(f"{where}: visibility must be one of {', '.join(VISIBILITIES)}")
        if not t["tests"]:
            raise RubricError(f"{where}: no tests")
        deps = t.get("depends_on", [])
        ids = deps if isinstance(deps, list) else [d for v in deps.values() for d in v]
        known = {u["id"] for u in rubric.get("tasks", [])}
        for d in ids:
            if d not in known:
                raise RubricError(f"{where}: depends_on names {d}, which is no task of the rubric")
    if not rubric.get("tasks"):
        raise RubricError(f"{path}: no tasks")
    rubric["limits"] = dict(DEFAULT_LIMITS, **rubric.get("limits", {}))
    # The kit's own checks of the grader (tools/labs meta hostile) shorten the time limit so an
    # endless loop costs seconds, not the rubric's full limit, per entry it hangs.
    if os.environ.get("CG_GRADER_TIMEOUT_S"):
        rubric["limits"]["timeout_s"] = min(rubric["limits"]["timeout_s"],
                                            float(os.environ["CG_GRADER_TIMEOUT_S"]))
    # And the memory limit, so that filling it (a hostile allocation) takes a second, not ten.
    if os.environ.get("CG_GRADER_MEMORY_MB"):
        rubric["limits"]["memory_mb"] = min(rubric["limits"]["memory_mb"],
                                            int(os.environ["CG_GRADER_MEMORY_MB"]))
    return rubric


def matches(pattern, name):
    return fnmatch.fnmatchcase(name, pattern)


def rubric_problems(rubric, tests):
    """Every test covered by exactly one entry; every pattern matching some test."""
    problems = []
    for t in rubric["tasks"]:
        for p in t["tests"]:
            if not any(matches(p, n) for n in tests):
                problems.append(f"rubric entry {t['id']} ({t['title']}): '{p}' matches no test")
        deps = t.get("depends_on")
        for p in (deps if isinstance(deps, dict) else {}):
            if not any(matches(p, n) for n in tests if any(matches(q, n) for q in t["tests"])):
                problems.append(f"rubric entry {t['id']} ({t['title']}): depends_on's '{p}' "
                                "matches none of its tests")
    for n in tests:
        owners = [f"{t['id']} ({t['visibility']})" for t in rubric["tasks"]
                  if any(matches(p, n) for p in t["tests"])]
        if not owners:
            problems.append(f"test {n} is not covered by any rubric entry")
        elif len(owners) > 1:
            problems.append(f"test {n} is covered by several rubric entries: {', '.join(owners)}")
    return problems


# ------------------------------------------------------------------------------ limits and reasons

def tree_snapshot(root):
    """Contents of every source file a submission could tamper with, by path."""
    snap = {}
    for top in ("common", "labs", "solutions", "tests", "handouts", "tools"):
        for dirpath, dirs, files in os.walk(root / top):
            dirs[:] = [d for d in dirs if d != "__pycache__"]  # Python's own caches
            for f in files:
                p = Path(dirpath) / f
                try:
                    snap[p] = p.read_bytes()
                except OSError:
                    pass
    return snap


def tampered(root, snap):
    """Restores any file the tests changed, added or removed; returns their paths."""
    now = tree_snapshot(root)
    changed = [p for p in snap if now.get(p) != snap[p]]
    added = [p for p in now if p not in snap]
    for p in changed:
        p.parent.mkdir(parents=True, exist_ok=True)
        p.write_bytes(snap[p])
    for p in added:
        p.unlink()
    return [str(p.relative_to(root)) for p in changed + added]


def limit_resources(limits, new_session=True):
    def apply():
        if new_session:
            os.setsid()  # its own process group, so a timeout kills everything it started
        mem = int(limits["memory_mb"]) << 20
        if mem > 0:  # 0: none (CG_GRADER_MEMORY_MB=0, for a sanitizer's build, which maps 20 TB)
            resource.setrlimit(resource.RLIMIT_AS, (mem, mem))
        out = int(limits["output_mb"]) << 20
        resource.setrlimit(resource.RLIMIT_FSIZE, (out, out))
        resource.setrlimit(resource.RLIMIT_CORE, (0, 0))
        if os.geteuid() == 0:
            # For the sandbox's user, nobody, once bubblewrap has switched to it: a fork bomb
            # stops at 512 processes. (Root itself is not held by it; an ordinary user's limit
            # would count every process of theirs, so it is left alone.)
            resource.setrlimit(resource.RLIMIT_NPROC, (512, 512))
    return apply


def signal_name(num):
    try:
        return signal.Signals(num).name
    except ValueError:
        return f"signal {num}"


def gtest_text(text):
    """GoogleTest's JSON writes each UTF-8 byte as its own code point ("§" as "Â§"): undo it."""
    try:
        return text.encode("latin-1").decode("utf-8")
    except (UnicodeEncodeError, UnicodeDecodeError):
        return text


def _gtest_parts(message):
    """Splits one GoogleTest failure message into (what GoogleTest measured, in a few words;
    the test's own words). GoogleTest puts its description of the assertion first (the
    "Value of:", "Which is:", "evaluates to" lines) and the test's streamed message after it."""
    lines = message.splitlines()
    if lines and re.fullmatch(r"\S+:\d+", lines[0].strip()):
        lines = lines[1:]  # the file:line the channel puts first
    summary, i = "", 0
    if lines and lines[0] == "Expected equality of these values:":
        i, shown = 1, []
        while i < len(lines) and lines[i].startswith("  "):
            expr = lines[i].strip()
            i += 1
            if i < len(lines) and lines[i].strip().startswith("Which is:"):
                value = lines[i].strip()[len("Which is:"):].strip()
                if "-byte object <" not in value:  # raw bytes: the expression says more
                    expr = value
                i += 1
            shown.append(expr)
        summary = " and ".join(shown[:2]) + " differ"
    elif lines and lines[0].startswith("Value of: "):
        expr = lines[0][len("Value of: "):]
        i = 1
        actual = expected = ""
        while i < len(lines) and re.match(r"\s*(Actual|Expected|Which is):", lines[i]):
            key, _, val = lines[i].strip().partition(":")
            actual = val.strip() if key == "Actual" else actual
            expected = val.strip() if key == "Expected" else expected
            i += 1
        summary = f"{expr} is {actual}" + (f", not {expected}" if expected else "")
    elif lines and lines[0].startswith("The difference between "):
        m = re.match(r"The difference between (.*) and (.*) is (.*), which exceeds (.*), where",
                     lines[0])
        i, vals = 1, {}
        while i < len(lines) and " evaluates to " in lines[i]:
            k, _, v = lines[i].partition(" evaluates to ")
            vals[k.strip()] = v.strip().rstrip(",.").removesuffix(", and")
            i += 1
        if m:
            a, b, d, t = m.groups()
            summary = (f"{a} = {vals.get(a, a)} and {b} = {vals.get(b, b)} differ by {d}, more "
                       f"than {vals.get(t, t)}")
    elif lines and re.match(r"Expected: .*, actual: ", lines[0]):
        m = re.match(r"Expected: (.*), actual: (.*)", lines[0])
        summary, i = f"expected {m.group(1)}, got {m.group(2)}", 1
    elif lines and lines[0].startswith("Expected: "):
        summary, i = lines[0][len("Expected: "):], 1
        while i < len(lines) and re.match(r"\s+(Actual|Which is):", lines[i]):
            summary += "; " + lines[i].strip().lower()
            i += 1
    elif lines and lines[0] in ("Failed", "Failure"):
        i = 1
    own = " ".join(" ".join(l.split()) for l in lines[i:] if l.strip())
    return summary, own


def _shorten(text, limit=600):
    """At a sentence's end, never mid-word: the report and Gradescope can wrap a long line."""
    if len(text) <= limit:
        return text
    cut = max(text.rfind(". ", 0, limit), text.rfind("; ", 0, limit))
    cut = cut + 1 if cut > limit // 2 else text.rfind(" ", 0, limit)
    return text[:cut].rstrip() + " ... (the whole message is in the task's log)"


def failure_reason(failures, limits):
    """One line for a person from a test's failure texts: the words the test wrote, whole, with
    what GoogleTest measured where the test's words carry no number of their own."""
    text = "\n".join(failures)
    m = re.search(r"not implemented: [^\n\"]*?\([^)\n]*:\d+\)", text)
    if m:
        return m.group(0)
    if "std::bad_alloc" in text:
        return f"ran out of memory (limit {limits['memory_mb']} MB)"
    m = re.search(r'C\+\+ exception with description "(.*?)" thrown', text, re.S)
    if m:
        return _shorten("threw an exception: " + " ".join(m.group(1).split()))
    if "unknown C++ exception" in text:
        return "threw an exception that is not a std::exception"
    # Each distinct message once (a loop's failures differ only in their numbers), the first
    # with what GoogleTest measured where its words carry no number, up to three of them.
    said, shown = [], set()
    for f in failures:
        summary, own = _gtest_parts(f)
        key = re.sub(r"[-+.\deE]+", "#", own or summary)
        if key in shown:
            continue
        shown.add(key)
        # The test's words, less the task ids and sections they cite: do they carry a number?
        bare = re.sub(r"Task \d+\.\d+|§[\d.\-]+|(Eq|Figure)\. ?[\d.]+", "", own)
        if "-byte object <" in summary:
            summary = ""  # a value GoogleTest could only print as raw bytes says nothing
        if own and summary and not said and not re.search(r"\d", bare):
            said.append(f"{own} (measured: {summary})")
        else:
            said.append(own or summary or "failed")
        if len(said) == 3:
            break
    reason = _shorten("; also: ".join(said))
    rest = len(failures) - 1
    if rest:
        reason += f" ({len(failures)} failures in all)"
    return reason


def list_tests(binary, limits=None):
    """The test names of the kit's own grading build (linked with the starter, not with the
    submission): the list each entry's reports are held against. Raises GradeError."""
    try:
        r = subprocess.run([str(binary), "--gtest_list_tests"], capture_output=True, text=True,
                           timeout=60, preexec_fn=limit_resources(limits or DEFAULT_LIMITS))
    except subprocess.TimeoutExpired:
        raise GradeError(f"listing the tests of {binary.name} took over 60 s")
    except OSError as e:
        raise GradeError(f"cannot run {binary}: {e.strerror}")
    if r.returncode != 0:
        raise GradeError(f"{binary.name} --gtest_list_tests failed (exit {r.returncode}): "
                         + (r.stderr.strip().splitlines() or ["no output"])[-1])
    tests, suite = [], None
    for line in r.stdout.splitlines():
        if not line.strip() or line.startswith("Running main"):
            continue
        if not line.startswith(" "):
            suite = line.split("#")[0].strip()
        else:
            tests.append(suite + line.split("#")[0].strip())
    return tests


class GradeError(Exception):
    """A step of grading that failed for a reason the report states in one line."""


# ------------------------------------------------------------------------------ sandbox

NOBODY = 65534


class Sandbox:
    """bubblewrap, or the reason it cannot run here (then `ok` is False and `why` says why)."""

    def __init__(self):
        self.ok, self.why = False, ""
        if os.environ.get("CG_GRADER_NO_SANDBOX"):
            self.why = "the sandbox was turned off (CG_GRADER_NO_SANDBOX)"
            return
        self.bwrap = shutil.which("bwrap")
        if not self.bwrap:
            self.why = "bubblewrap (bwrap) is not installed"
            return
        # As root, bubblewrap itself runs as nobody, so the sandbox's user owns none of the
        # files it can see (a user namespace of root's own would map its files to the sandbox).
        self.prefix = []
        if os.geteuid() == 0:
            setpriv = shutil.which("setpriv")
            if not setpriv:
                self.why = "setpriv (util-linux) is missing, and the grader runs as root"
                return
            self.prefix = [setpriv, f"--reuid={NOBODY}", f"--regid={NOBODY}", "--clear-groups",
                           "--inh-caps=-all"]
        try:
            r = subprocess.run(self.command(["true"], env={}), capture_output=True, text=True,
                               timeout=30)
        except (OSError, subprocess.TimeoutExpired) as e:
            self.why = f"bubblewrap cannot start: {e}"
            return
        if r.returncode != 0:
            self.why = "bubblewrap cannot run here: " + " ".join(r.stderr.split())[:200]
            return
        self.ok = True

    def give(self, path):
        """Makes `path` (a scratch folder or file) the sandbox user's, so it can write there."""
        if os.geteuid() != 0:
            return
        for dirpath, dirs, files in os.walk(path):
            os.chown(dirpath, NOBODY, NOBODY)
            for f in files:
                os.chown(os.path.join(dirpath, f), NOBODY, NOBODY, follow_symlinks=False)
        if os.path.isfile(path):
            os.chown(path, NOBODY, NOBODY)

    def command(self, argv, env, ro=(), rw=(), hide=(), cwd=None):
        """The command line that runs `argv` in the sandbox: the system read-only, `ro` and
        `rw` ((source, destination) pairs) bound in, `hide` (paths) covered by empty folders,
        the environment exactly `env`."""
        cmd = self.prefix + [self.bwrap, "--unshare-all", "--die-with-parent", "--new-session",
                             "--clearenv"]
        for top in ("/usr", "/etc"):
            cmd += ["--ro-bind", top, top]
        for top in ("/bin", "/sbin", "/lib", "/lib32", "/lib64", "/libx32"):
            if os.path.islink(top):
                cmd += ["--symlink", os.readlink(top), top]
            elif os.path.isdir(top):
                cmd += ["--ro-bind", top, top]
        cmd += ["--proc", "/proc", "--dev", "/dev", "--tmpfs", "/tmp"]
        for d in hide:
            cmd += ["--tmpfs", str(d)]
        for src, dst in ro:
            cmd += ["--ro-bind", str(src), str(dst)]
        for src, dst in rw:
            cmd += ["--bind", str(src), str(dst)]
        if cwd:
            cmd += ["--chdir", str(cwd)]
        for k, v in env.items():
            cmd += ["--setenv", k, str(v)]
        return cmd + [str(a) for a in argv]


def sandbox_env(extra):
    """The environment a submission's process gets: a few variables, never the grader's own."""
    env = {"PATH": "/usr/local/bin:/usr/bin:/bin", "HOME": "/tmp", "TMPDIR": "/tmp",
           "LANG": "C.UTF-8", "MESA_SHADER_CACHE_DISABLE": "true"}
    for k in ("__EGL_VENDOR_LIBRARY_FILENAMES", "LP_NUM_THREADS", "GALLIUM_DRIVER",
              "LIBGL_ALWAYS_SOFTWARE", "ASAN_OPTIONS", "UBSAN_OPTIONS", "LSAN_OPTIONS"):
        if k in os.environ:
            env[k] = os.environ[k]
    env.update(extra)
    return env


# ------------------------------------------------------------------------------ building

def _tokens_paths(tok):
    """The paths a command-line token may name: itself, the value after '=', '|'-lists."""
    out = [tok]
    if "=" in tok:
        out += tok.split("=", 1)[1].split("|")
    return out


class SubmissionBuild:
    """The grading build's commands that involve the student files, replayed on a submission's
    copies in a scratch folder: compiles in the sandbox (after the include check), the archive
    and the links outside it (they run no code of the submission). The kit's build is only read."""

    def __init__(self, lab, build, scratch, sandbox, root=ROOT, reference_headers=None):
        self.lab, self.build, self.scratch, self.sandbox, self.root = lab, Path(build), \
            Path(scratch), sandbox, Path(root)
        # The rubric's "reference_headers": {"fftw3.h": "FFTW", "opensubdiv/": "OpenSubdiv"}, the
        # system headers (a file, or a folder ending in /) of the library the tests hold the
        # submission to. Its library is linked into the tests only (TEST_LIBS), but a library
        # the framework itself links (OpenImageIO) would still link: refused here by name.
        self.reference_headers = dict(reference_headers or {})
        self.src = self.scratch / "src"
        self.out = self.scratch / "b"  # the build's relative layout, for what the submission makes
        self.target, self.test_binary = program(lab, "graded_tests", self.out)
        self.driver = program(lab, "graded_run", self.out)[1]

    def prepare_kit_build(self):
        """The grading flavour as the kit has it (the starter's files in grade-src/), up to date:
        everything a submission's objects are linked with, and the trusted list of tests."""
        dest = self.build / "grade-src" / self.lab["id"]
        dest.mkdir(parents=True, exist_ok=True)
        for name in self.lab["student"]:
            starter = self.root / "labs" / self.lab["id"] / name
            if not (dest / name).exists() or (dest / name).read_bytes() != starter.read_bytes():
                shutil.copyfile(starter, dest / name)
        r = subprocess.run(["cmake", "--build", str(self.build), "--target",
                            self.target, "-j", str(os.cpu_count() or 2)],
                           capture_output=True, text=True)
        if r.returncode != 0:
            raise GradeError("the kit's own grading build failed (not the submission's fault): "
                             + ((r.stdout + r.stderr).strip().splitlines() or ["?"])[-1])
        if not shutil.which("ninja") or not (self.build / "build.ninja").exists():
            raise GradeError("grading needs a Ninja build (tools/labs configures one when "
                             "ninja-build is installed)")

    def commands(self):
        """[(kind, argv)] for the submission: kind is 'compile' or 'plain'."""
        r = subprocess.run(["ninja", "-C", str(self.build), "-t", "commands", self.target],
                           capture_output=True, text=True)
        if r.returncode != 0:
            raise GradeError("ninja -t commands failed: " + r.stderr.strip()[:200])
        grade_src = self.build / "grade-src" / self.lab["id"]
        mapped = {str(grade_src / n): str(self.src / n) for n in self.lab["student"]}

        def norm(p):
            q = Path(p) if os.path.isabs(p) else self.build / p
            return os.path.normpath(str(q))

        def out_for(p):
            q = norm(p)
            if q not in mapped:
                rel = os.path.relpath(q, self.build)
                if rel.startswith(".."):
                    raise GradeError(f"an output outside the build: {p}")
                mapped[q] = str(self.out / rel)
            return mapped[q]

        result = []
        for line in r.stdout.splitlines():
            parts, cur = [], []
            for t in shlex.split(line):
                if t == "&&":
                    parts.append(cur)
                    cur = []
                else:
                    cur.append(t)
            parts.append(cur)
            for argv in parts:
                argv = [t for t in argv if t != ":"]
                if not argv:
                    continue
                if not any(norm(p) in mapped for t in argv for p in _tokens_paths(t)
                           if p and not p.startswith("-")):
                    continue  # the kit's own: already built
                # Outputs first, so that a command's own output is never taken for an input.
                new = list(argv)
                for i, t in enumerate(argv):
                    if i > 0 and argv[i - 1] in ("-o", "-MF", "-MT", "qc"):
                        new[i] = out_for(t)
                    elif t.startswith("-DOUT="):
                        new[i] = "-DOUT=" + out_for(t[6:])
                for i, t in enumerate(new):
                    if i > 0 and argv[i - 1] in ("-o", "-MF", "-MT", "qc") or \
                            t.startswith("-DOUT="):
                        continue
                    if "=" in t and not os.path.isabs(t) and not t.startswith("-D"):
                        continue
                    if t.startswith("-D") and "=" in t:
                        key, val = t.split("=", 1)
                        vals = [mapped.get(norm(v), v) if v else v for v in val.split("|")]
                        new[i] = key + "=" + "|".join(vals)
                    elif not t.startswith("-") and norm(t) in mapped:
                        new[i] = mapped[norm(t)]
                ccache = next((i for i, t in enumerate(new) if os.path.basename(t) == "ccache"),
                              None)
                if ccache is not None:
                    new = new[ccache + 1:]  # no cache: nothing of a submission is kept
                kind = "compile" if "-c" in new else "plain"
                result.append((kind, new))
        if not any(k == "compile" for k, _ in result):
            raise GradeError("found no compile step for the student files in the build")
        return result

    def allowed_include(self, dep):
        """A submission may include the lab's given headers, the framework's headers and the
        system's: nothing else of the kit, and no path that climbs out with '..'."""
        if not os.path.isabs(dep):
            return ".." not in Path(dep).parts
        p = os.path.normpath(dep)
        under = lambda r: p == str(r) or p.startswith(str(r) + os.sep)
        # Not the test framework's own headers: a submission has no business with its results.
        if any(under(Path("/usr/include") / d) for d in ("gtest", "gmock")):
            return False
        roots = [self.root / "common" / "include", self.root / "labs" / self.lab["id"], self.src,
                 self.out, Path("/usr")]
        return any(under(r) for r in roots)

    def reference_header(self, dep):
        """(header, library) when `dep` is one of the rubric's reference headers, else None."""
        p = os.path.normpath(dep) if os.path.isabs(dep) else None
        for root in (Path("/usr/include"), Path("/usr/local/include")):
            if p and p.startswith(str(root) + os.sep):
                rel = p[len(str(root)) + 1:]
                for header, library in self.reference_headers.items():
                    if rel == header or (header.endswith("/") and rel.startswith(header)):
                        return rel, library
        return None

    def run_sandboxed(self, argv, limits, rw=()):
        ro = [(self.root / "common" / "include", self.root / "common" / "include"),
              (self.root / "labs" / self.lab["id"], self.root / "labs" / self.lab["id"]),
              (self.src, self.src),
              (self.out, self.out)]  # what earlier steps made of it (a shader lab's table)
        hide = [self.root] + ([self.build] if not self.build.is_relative_to(self.root) else [])
        if self.sandbox.ok:
            cmd = self.sandbox.command(argv, sandbox_env({}), ro=ro, rw=rw, hide=hide,
                                       cwd=self.scratch)
        else:
            cmd = argv
        try:
            return subprocess.run(cmd, capture_output=True, text=True, cwd=self.scratch,
                                  timeout=limits.get("compile_timeout_s", 120),
                                  preexec_fn=limit_resources(dict(
                                      limits, memory_mb=max(int(limits["memory_mb"]), 4096)
                                      if int(limits["memory_mb"]) > 0 else 0,
                                      output_mb=max(int(limits["output_mb"]), 512)),
                                      new_session=False))
        except subprocess.TimeoutExpired:
            raise GradeError(f"does not compile: the compiler ran for over "
                             f"{limits.get('compile_timeout_s', 120)} s")

    def run_plain(self, argv):
        """A step that runs none of the submission's code (embedding shader text, the archive,
        a link), outside the sandbox; returns None or the one-line reason it failed."""
        r = subprocess.run(argv, capture_output=True, text=True, cwd=self.build, timeout=300)
        if r.returncode == 0:
            return None
        text = r.stdout + r.stderr
        for pattern in (r"(undefined reference to .*)", r"(multiple definition of .*)"):
            m = re.search(pattern, text)
            if m:
                return f"does not link: {m.group(1)}"
        return "does not build: " + (text.strip().splitlines() or ["(no output)"])[-1]

    def make(self, files, label, limits):
        """Compiles and links the submission; returns None or the one-line reason it failed."""
        self.src.mkdir(parents=True, exist_ok=True)
        for name, path in files.items():
            shutil.copyfile(path, self.src / name)
        for d in (self.out, self.out / "bin"):
            d.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(self.build / "bin" / "cg-source-root.txt",
                        self.out / "bin" / "cg-source-root.txt")
        os.chmod(self.scratch, 0o755)
        cmds = self.commands()
        for kind, argv in cmds:
            outputs = [argv[i + 1] for i, t in enumerate(argv[:-1]) if t in ("-o", "-MF")]
            outputs += [t[6:] for t in argv if t.startswith("-DOUT=")]
            for o in outputs:
                Path(o).parent.mkdir(parents=True, exist_ok=True)
        self.sandbox.ok and self.sandbox.give(self.out)
        for kind, argv in cmds:  # in the build's own order (a shader table before its compile)
            if kind != "compile":
                failure = self.run_plain(argv)
                if failure:
                    return failure
                continue
            source = argv[argv.index("-c") + 1] if argv.index("-c") + 1 < len(argv) else ""
            out_dir = Path(argv[argv.index("-o") + 1]).parent
            r = self.run_sandboxed(argv, limits, rw=[(out_dir, out_dir)])
            # The include check, from the compiler's own list of what the file read (-MD); when
            # it did not compile, from the preprocessor's (-MG lists a header that does not
            # exist as written, where a path into the kit would have led).
            if r.returncode == 0 and "-MF" in argv:
                deps = Path(argv[argv.index("-MF") + 1]).read_text(errors="replace")
            else:
                deps_cmd = [t for i, t in enumerate(argv) if t not in ("-c", "-MD") and
                            not (i > 0 and argv[i - 1] in ("-o", "-MT", "-MF")) and
                            t not in ("-o", "-MT", "-MF")]
                deps = self.run_sandboxed(deps_cmd + ["-M", "-MG"], limits).stdout
            for d in " ".join(deps.replace("\\\n", " ").split(":", 1)[1:]).split():
                reference = self.reference_header(d)
                if d != source and reference:
                    return (f"does not compile: {label}/{Path(source).name} includes {reference[0]}, "
                            f"from {reference[1]}: the reference library the tests hold your "
                            "code to; the lab is to write that part yourself")
                if d != source and not self.allowed_include(d):
                    shown = d.replace(str(self.src) + os.sep, "")
                    return (f"does not compile: {label}/{Path(source).name} includes {shown}, "
                            "which a submission may not (only the lab's given headers, the "
                            "framework's cg/ headers and the system's, not GoogleTest's)")
            if r.returncode != 0:
                text = (r.stdout + r.stderr).replace(str(self.src) + os.sep, label + "/")
                m = re.search(r"(\S+):(\d+):(?:\d+:)? (?:fatal )?error: (.*)", text)
                if m:
                    return f"does not compile: {m.group(1)}:{m.group(2)}: {m.group(3)}"
                return "does not compile: " + (text.strip().splitlines() or ["(no output)"])[-1]
        if not self.test_binary.exists() or not self.driver.exists():
            return "does not build: the grading build made no test program"
        return None


# ------------------------------------------------------------------------------ image checks

def load_catalogue(lab_id, root=ROOT):
    """The committed catalogue of image checks (tests/<lab>/checks.json and hidden/checks.json,
    written by `tools/labs refs --accept` from the solution): test -> [check]."""
    cat = {}
    for f in (root / "tests" / lab_id / "checks.json",
              root / "tests" / lab_id / "hidden" / "checks.json"):
        if f.exists():
            try:
                for test, checks in json.loads(f.read_text(encoding="utf-8")).items():
                    cat.setdefault(test, []).extend(checks)
            except (json.JSONDecodeError, AttributeError) as e:
                raise GradeError(f"{f}: not a catalogue of image checks ({e})")
    return cat


class ImageJudge:
    """Decides image checks from the pictures a submission's tests wrote (art/<test>/<image>/),
    against the references, with the catalogue's thresholds, outside the sandbox: all of them
    in one cg-compare process at the end."""

    def __init__(self, compare, root, limits, lab_id=None):
        self.compare, self.root, self.limits = compare, root, limits
        self.jobs = []  # (record, argv or None)
        self.verdicts = []  # (test's records, catalogue entries, directory)
        # The pictures of known mistakes (the mutants', made by `tools/labs refs --accept`), and
        # what each mistake is: a failed picture that matches one is named by it, evidence
        # where the test's own hint can only guess.
        self.mistakes_dir = root / "handouts" / "images" / (lab_id or "") / "mistakes"
        self.mistakes = {}
        notes = self.mistakes_dir / "mistakes.json"
        if lab_id and notes.is_file():
            try:
                self.mistakes = {str(k): str(v) for k, v in
                                 json.loads(notes.read_text(encoding="utf-8")).items()}
            except (json.JSONDecodeError, AttributeError):
                self.mistakes = {}  # no names for mistakes: the hints still stand
        self.mistake_jobs = []  # (record, what the mistake is, its picture, argv)

    def add(self, test, checks, art):
        """Queues `test`'s checks; returns a handle for reason(handle) once run() has run."""
        records = []
        tdir = art / test
        wrote = {p.name for p in tdir.iterdir() if p.is_dir()} if tdir.is_dir() else set()
        for c in checks:
            d = tdir / c["image"]
            d.mkdir(parents=True, exist_ok=True)
            mistakes = []  # (what the mistake is, its picture, the comparison against it)
            wrote.discard(c["image"])
            ref = self.root / c["ref"]
            if c["kind"] == "estimate":
                have = all((d / f).is_file() and not (d / f).is_symlink()
                           for f in ("output.exr", "output.var.exr"))
                argv = ["--estimate", ref, d / "output", "--spp", c["spp"], "--reference-spp",
                        c["reference_spp"], "--tile", c["tile"], "--bound", c["z_bound"],
                        "--pictures", d]
            else:
                # Never through a link: scrub() removed those, and one made later is not read.
                have = (d / "output.png").is_file() and not (d / "output.png").is_symlink()
                argv = [ref, d / "output.png", "--fail", repr(c["fail_per_channel"]),
                        "--fraction", repr(c["max_fail_fraction"]), "--cap",
                        repr(c["hard_cap"]), "--diff", d / "diff.png"]
                if ref.is_file():
                    shutil.copyfile(ref, d / "reference.png")
                for mutant, says in sorted(self.mistakes.items()):
                    pic = self.mistakes_dir / f"{mutant}-{Path(c['ref']).name}"
                    if have and pic.is_file():
                        mistakes.append((says, pic, argv[:8]))  # the same thresholds, no diff
            # The hint (the likely mistake, the section to reread) is the test's own words,
            # as its process wrote them: advice, not a verdict.
            hint = d / "hint.txt"
            hint = hint.read_text(encoding="utf-8", errors="replace")[:2000] \
                if hint.is_file() and not hint.is_symlink() else ""
            rec = {"name": c["image"], "passed": False, "dir": str(d),
                   "metric": "no picture was written", "hint": " ".join(hint.split()),
                   "picture": "z.png" if c["kind"] == "estimate" else "diff.png"}
            records.append(rec)
            self.jobs.append((rec, [str(x) for x in argv] if have else None))
            self.mistake_jobs += [(rec, says, pic, [pic] + a[1:]) for says, pic, a in mistakes]
        for extra in sorted(wrote):
            records.append({"name": extra, "passed": False, "dir": str(tdir / extra),
                            "metric": "the grader has no record of this image check (the "
                                      "instructor makes it with: tools/labs refs <lab> --accept)",
                            "hint": "", "picture": ""})
        return records

    def run(self):
        todo = [(rec, argv) for rec, argv in self.jobs if argv]
        if not todo:
            return
        mistakes = [(rec, says, pic, [str(x) for x in argv])
                    for rec, says, pic, argv in self.mistake_jobs]
        lines = "".join("\t".join(argv) + "\n" for _, argv in todo)
        lines += "".join("\t".join(argv) + "\n" for _, _, _, argv in mistakes)
        try:
            r = subprocess.run([str(self.compare), "--batch"], input=lines, capture_output=True,
                               text=True, timeout=60 + 10 * len(todo),
                               preexec_fn=limit_resources(self.limits))
            answers = r.stdout.splitlines()
        except subprocess.TimeoutExpired:
            answers = []
        for i, (rec, _) in enumerate(todo):
            if i >= len(answers) or "\t" not in answers[i]:
                rec["metric"] = "the comparison did not finish"
                continue
            code, verdict = answers[i].split("\t", 1)
            rec["passed"] = code == "0"
            verdict = verdict.split(": ", 1)[1] if ": " in verdict else verdict
            rec["metric"] = ("the picture cannot be read: " + verdict) if code == "2" else verdict
        for i, (rec, says, pic, _) in enumerate(mistakes, start=len(todo)):
            if (not rec["passed"] and "mistake" not in rec and i < len(answers)
                    and answers[i].startswith("0\t")):
                rec["mistake"] = (says, pic)
        for rec, _ in self.jobs:
            Path(rec["dir"]).mkdir(parents=True, exist_ok=True)
            (Path(rec["dir"]) / "compare.txt").write_text(
                ("pass" if rec["passed"] else "fail") + "\n" + rec["metric"] + "\n",
                encoding="utf-8")

    def reason(self, records):
        """The first failed picture's reason, or None, and the hint it carries (the test's
        guess at the mistake, which trace_causes leaves out when an earlier task is the
        likelier cause). A picture that matches a known mistake's is named by it instead."""
        for rec in records:
            if not rec["passed"]:
                pic = Path(rec["dir"]) / rec["picture"] if rec["picture"] else None
                where = f"; see {pic}" if pic and pic.exists() else ""
                hint = rec["hint"]
                if rec.get("mistake"):
                    says, mistake = rec["mistake"]
                    shown = mistake.relative_to(self.root) if mistake.is_relative_to(
                        self.root) else mistake
                    hint = (f"It matches the picture of a known mistake ({shown}): {says}.")
                return f"{rec['name']}: {rec['metric']}{where}. {hint}".strip(), hint
        return None, ""


def scrub(folder):
    """Removes from a folder the submission wrote into anything but plain files and folders
    (a link there could make the grader read, and the report show, a file of the kit's)."""
    removed = []
    for dirpath, dirs, files in os.walk(folder):
        for name in dirs + files:
            p = os.path.join(dirpath, name)
            st = os.lstat(p)
            if not (stat.S_ISREG(st.st_mode) or stat.S_ISDIR(st.st_mode)):
                os.unlink(p)
                removed.append(os.path.relpath(p, folder))
        dirs[:] = [d for d in dirs if os.path.isdir(os.path.join(dirpath, d))
                   and not os.path.islink(os.path.join(dirpath, d))]
    return removed


# ------------------------------------------------------------------------------ running

def kit_copy(lab_id, dest, root=ROOT):
    """The lab's folders as a submission's process sees them: labs/<lab>/ and tests/<lab>/
    without hidden/, mutants/ or the rubric. Returns {relative path: bytes} of what it copied."""
    files = {}
    for top, skip in ((Path("labs") / lab_id, ()),
                      (Path("tests") / lab_id, ("hidden", "mutants"))):
        src = root / top
        for dirpath, dirs, names in os.walk(src):
            dirs[:] = [d for d in dirs if not (Path(dirpath) == src and d in skip)]
            for n in names:
                rel = (Path(dirpath) / n).relative_to(root)
                if rel.name in ("rubric.json",) and rel.parent == Path("tests") / lab_id:
                    continue
                (dest / rel).parent.mkdir(parents=True, exist_ok=True)
                data = (root / rel).read_bytes()
                (dest / rel).write_bytes(data)
                files[str(rel)] = data
        (dest / top).mkdir(parents=True, exist_ok=True)
    return files


def copy_changes(dest, files):
    """The files of a kit copy that differ from what was copied, or were added or removed."""
    now = {}
    for dirpath, dirs, names in os.walk(dest):
        for n in names:
            p = Path(dirpath) / n
            rel = str(p.relative_to(dest))
            try:
                now[rel] = p.read_bytes() if not p.is_symlink() else b"\0link"
            except OSError:
                now[rel] = b"\0unreadable"
    return sorted(r for r in set(now) | set(files) if now.get(r) != files.get(r))


class Channel:
    """The pipe a test process reports over: one JSON line per test start and end."""
    LIMIT = 8 << 20

    def __init__(self):
        self.r, self.w = os.pipe()
        self.data, self.flooded = bytearray(), False
        self.thread = threading.Thread(target=self._read, daemon=True)

    def _read(self):
        while True:
            try:
                chunk = os.read(self.r, 65536)
            except OSError:
                break
            if not chunk:
                break
            if len(self.data) + len(chunk) > self.LIMIT:
                self.flooded = True
                continue  # keep draining, so the writer is never blocked
            self.data += chunk

    def start(self):
        self.thread.start()
        os.close(self.w)

    def finish(self):
        self.thread.join(timeout=5)
        try:
            os.close(self.r)
        except OSError:
            pass

    def events(self):
        out = []
        for line in bytes(self.data).decode("utf-8", errors="replace").splitlines():
            try:
                e = json.loads(line)
            except json.JSONDecodeError:
                return out, f"a line that is not a report: {line[:80]!r}"
            if not isinstance(e, dict) or not ({"start"} == set(e) or
                                               {"end", "passed", "failures"} == set(e)):
                return out, f"a report of the wrong shape: {line[:80]!r}"
            out.append(e)
        return out, None


def check_reports(events, expected, rc):
    """Holds a finished process's reports against the tests it was asked to run. Returns
    (results {test: None or [failure texts]}, running test or None, tamper reason or None,
    unfinished reason or None)."""
    results, running, order = {}, None, []
    for e in events:
        if "start" in e:
            running = e["start"]
            continue
        name = e["end"]
        if name in results:
            return results, None, f"{name} reported twice", None
        if name not in expected:
            return results, None, f"{name} is not one of the tests it was asked to run", None
        if e["passed"] and e["failures"]:
            return results, None, f"{name} reported as passed with failures", None
        results[name] = None if e["passed"] else [str(f) for f in e["failures"]] or ["failed"]
        order.append(name)
        running = None
    if order != [n for n in expected if n in results]:
        return results, None, "the tests reported out of order", None
    if rc is None or rc < 0:
        return results, running, None, None  # the limits' verdict; reports up to there stand
    missing = [n for n in expected if n not in results]
    if missing:
        if running:  # it left in the middle of a test: exit() or _exit() in the code under test
            return results, running, None, (f"the test process exited (code {rc}) in the "
                                            f"middle of {running}")
        if not results and rc == 0:
            return results, None, "no test reported over the grader's channel", None
        return results, None, (f"exit status {rc}, but {len(missing)} of {len(expected)} tests "
                               "never reported"), None
    failed = sum(1 for v in results.values() if v is not None)
    if rc not in (0, 1) or (rc == 0) != (failed == 0):
        return results, None, f"exit status {rc} with {failed} failed test(s)", None
    return results, None, None, None


def run_group(binary, patterns, expected, limits, env, root, log_dir, label, lab_id=None,
              sandbox=None, scratch=None):
    """Runs the tests matching `patterns` (`expected`, in order) in one limited process, in the
    sandbox when there is one. Returns (status, detail, {test: failure texts or None})."""
    log_dir.mkdir(parents=True, exist_ok=True)
    stdout = log_dir / "stdout.txt"
    art = Path(env["CG_TEST_OUT"])
    art.mkdir(parents=True, exist_ok=True)
    channel = Channel()
    env = dict(env, CG_RESULT_FD=str(channel.w))
    argv = [str(binary), "--gtest_filter=" + ":".join(patterns)]
    snap, copy, copied = None, None, None
    if sandbox and sandbox.ok:
        copy = Path(scratch) / f"kit-{log_dir.name}"
        shutil.rmtree(copy, ignore_errors=True)
        copied = kit_copy(lab_id, copy, root)
        sandbox.give(copy)
        sandbox.give(art)
        bindir = Path(binary).parent  # the submission's programs, in its scratch folder
        rw = [(copy / "labs" / lab_id, root / "labs" / lab_id),
              (copy / "tests" / lab_id, root / "tests" / lab_id), (art, art)]
        cmd = sandbox.command(argv, sandbox_env(env), ro=[(bindir, bindir)],
                              rw=rw, hide=[root], cwd=art)
    else:
        snap = tree_snapshot(root)
        cmd = argv
        env = dict(os.environ, **env)
    start = time.time()
    with open(stdout, "wb") as out:
        try:
            proc = subprocess.Popen(cmd, stdout=out, stderr=subprocess.STDOUT, env=env if not
                                    (sandbox and sandbox.ok) else {"PATH": os.environ.get(
                                        "PATH", "/usr/bin:/bin")},
                                    preexec_fn=limit_resources(limits), cwd=log_dir,
                                    pass_fds=(channel.w,))
        except OSError as e:
            channel.finish()
            return "crashed", f"the test program could not start: {e.strerror}", {}
        channel.start()
        try:
            rc = proc.wait(timeout=limits["timeout_s"])
        except subprocess.TimeoutExpired:
            os.killpg(proc.pid, signal.SIGKILL)
            proc.wait()
            rc = None
    channel.finish()
    elapsed = time.time() - start
    touched = tampered(root, snap) if snap is not None else \
        copy_changes(copy, copied)
    links = scrub(art)
    if copy is not None:
        shutil.rmtree(copy, ignore_errors=True)
    events, bad_line = channel.events()
    results, running, forged, unfinished = check_reports(events, expected, rc)
    # A sandboxed process with a bad exit reports through bwrap: 128 + signal for a signal.
    if sandbox and sandbox.ok and rc is not None and rc > 128:
        rc = -(rc - 128)
    where = f" in {running}" if running else ""
    if touched:
        return ("tampered", "changed files of the kit" +
                (" (in its own copy: the kit itself is read-only to a submission): "
                 if copy is not None else ", which were restored: ") +
                ", ".join(touched[:5]), results)
    if channel.flooded:
        return ("tampered", "the test process's report was tampered with: over "
                f"{Channel.LIMIT >> 20} MB on the grader's result channel", {})
    if bad_line or forged:
        return ("tampered", "the test process's report was tampered with: "
                + (bad_line or forged), {})
    if links:
        return ("tampered", "left links among its pictures, which were removed: "
                + ", ".join(links[:3]), results)
    if rc is None:
        return "timeout", f"timed out after {limits['timeout_s']} s{where}", results
    if rc < 0 and -rc == signal.SIGXFSZ:
        return ("output", f"printed more than {limits['output_mb']} MB of output{where}",
                results)
    if rc < 0:
        return "crashed", f"crashed: {signal_name(-rc)}{where} (Task {label})", results
    if unfinished or (rc > 1 and running):
        return "crashed", unfinished or f"exited with code {rc}{where}", results
    if rc not in (0, 1):
        tail = stdout.read_text(encoding="utf-8", errors="replace")[-300:].strip()
        return "crashed", f"exited with code {rc} before reporting results: {tail}", results
    return "ok", f"ran in {elapsed:.1f} s", results


def prerequisites(entry, test):
    """The tasks `test` (of rubric entry `entry`) relies on: "depends_on" is a list of task ids
    for every test of the entry, or {test glob: [task ids]} for some of them."""
    deps = entry.get("depends_on") or []
    if isinstance(deps, dict):
        return [d for pat, ids in deps.items() if matches(pat, test) for d in ids]
    return list(deps)


def trace_causes(rubric, report):
    """A check that fails while a task it relies on fails too says so first: the earlier task
    is the likelier cause, and the check's own hint may blame code that is right. It names the
    tasks that fail on their own (a failing check of theirs that relies on nothing failing),
    so that a mistake in Task 15.1 is named as the cause everywhere, not each task in between."""
    failing = {t["id"] for t in report["tasks"]
               if t["status"] or any(not c["passed"] for c in t["checks"])}
    needs = {}
    for entry, task in zip(rubric["tasks"], report["tasks"]):
        for c in task["checks"]:
            if not c["passed"]:
                need = []
                for d in prerequisites(entry, c["test"]):
                    if d in failing and d != task["id"] and d not in need:
                        need.append(d)
                needs[id(c)] = need
    on_their_own = {t["id"] for t in report["tasks"]
                    if t["status"] or any(not c["passed"] and not needs[id(c)]
                                          for c in t["checks"])}
    for task in report["tasks"]:
        if task["status"]:
            continue  # its process failed as a whole (a crash, a time-out): the status says why
        for c in task["checks"]:
            need = needs.get(id(c)) or []
            if not need or c["reason"].startswith("not implemented: "):
                continue  # an unwritten function is named with its file and line already
            # Only a task that fails on its own is a cause; with none (a prerequisite failing
            # only because this task does), the check's own words are the better guide.
            need = [d for d in need if d in on_their_own]
            if not need:
                continue
            tasks = " and ".join(f"Task {d}" for d in need)
            c["cause"] = need
            says = c["reason"]
            if c.get("hint") and says.endswith(c["hint"]):
                # The picture's hint guesses at a mistake in this task; the evidence points
                # at the earlier one, so only the measurement is kept.
                says = says[:-len(c["hint"])].rstrip()
            c["reason"] = (f"fails because {tasks}'s checks fail: fix "
                           f"{'that' if len(need) == 1 else 'those'} first. This check "
                           f"says: {says}")


def memory_cap_mb():
    """Three quarters of the memory this machine or container lets the grader use (its cgroup's
    limit, else the RAM), so that a task's limit is reached before the container's (a
    Gradescope container may have less than a rubric's 2048 MB); None when it cannot tell."""
    for f in ("/sys/fs/cgroup/memory.max", "/sys/fs/cgroup/memory/memory.limit_in_bytes"):
        try:
            text = Path(f).read_text().strip()
        except OSError:
            continue
        if text.isdigit() and int(text) < 1 << 50:  # a number, not "max" or v1's "unlimited"
            return int(text) * 3 // 4 >> 20
    try:
        for line in Path("/proc/meminfo").read_text().splitlines():
            if line.startswith("MemTotal:"):
                return int(line.split()[1]) * 3 // 4 >> 10
    except (OSError, ValueError, IndexError):
        pass
    return None


def find_student_files(folder, names, most=20000):
    """Each student file of the lab in a submission folder, at any depth (a zip of a folder,
    a repository's layout): {name: path}, the names not found, and a one-line reason when a
    name is found more than once (which of them is meant is not the grader's to guess).
    Links are never followed; at most `most` entries are looked at."""
    files, missing, found = {}, [], {n: [] for n in names}
    seen = 0
    for dirpath, dirs, entries in os.walk(folder):
        dirs[:] = sorted(d for d in dirs if not d.startswith(".")
                         and not os.path.islink(os.path.join(dirpath, d)))
        for e in sorted(entries):
            seen += 1
            p = Path(dirpath) / e
            if e in found and p.is_file() and not p.is_symlink():
                found[e].append(p)
        if seen > most:
            break
    for n in names:
        if not found[n]:
            missing.append(n)
        else:
            files[n] = found[n][0]
    twice = [(n, ps) for n, ps in found.items() if len(ps) > 1]
    if twice:
        n, ps = twice[0]
        shown = ", ".join(str(x.relative_to(folder)) for x in ps[:3])
        return files, missing, (f"the submission has {len(ps)} files named {n} ({shown}"
                                f"{', ...' if len(ps) > 3 else ''}): keep only the one to grade")
    return files, missing, None


def grade(lab, submission=None, build=ROOT / "build", out=None, root=ROOT, task=None,
          kit_ready=False, cap_share=1):
    """Grades `lab` (a manifest entry) from `submission` (a folder) or labs/<id>/. Returns
    the report as a dict; writes artifacts under `out`. Never raises for a submission's fault:
    every failure is a one-line reason in the report. With `task` ("03.2"), only the rubric's
    entries of that id (visible and hidden) are graded, and the report says so. A batch
    (tools/batch.py) builds the kit's side once (`kit_ready`) and shares the machine's memory
    among the `cap_share` submissions it grades at a time."""
    rubric = load_rubric(lab["id"], root)
    entries = len(rubric["tasks"])
    if task:
        chosen = [t for t in rubric["tasks"] if t["id"] == task]
        if not chosen:
            ids = sorted({t["id"] for t in rubric["tasks"]})
            raise RubricError(f"tests/{lab['id']}/rubric.json has no Task {task}; its tasks "
                              f"are {', '.join(ids)}")
        rubric = dict(rubric, tasks=chosen)
    limits = rubric["limits"]
    cap = memory_cap_mb()
    cap = cap // max(1, cap_share) if cap else cap
    if cap and int(limits["memory_mb"]) > cap:  # 0 is no limit (a sanitizer's build)
        limits = dict(limits, memory_mb=cap)
    build = Path(build)
    src_dir = Path(submission) if submission else root / "labs" / lab["id"]
    label = str(submission) if submission else f"labs/{lab['id']}"
    files, missing, ambiguous = find_student_files(src_dir, lab["student"])
    out = Path(out or build / "grade" / lab["id"])
    shutil.rmtree(out, ignore_errors=True)
    out.mkdir(parents=True)
    sandbox = Sandbox()
    report = {"lab": lab["id"], "title": lab["title"], "submission": label, "tasks": [],
              "limits": limits, "started": time.strftime("%Y-%m-%d %H:%M:%S"),
              "hidden_points": rubric.get("hidden_points", 0) if not task else 0,
              "only_task": task, "rubric_entries": entries,
              "sandbox": "bubblewrap" if sandbox.ok else
              f"none: {sandbox.why}; graded with the process limits alone"}
    scratch = Path(tempfile.mkdtemp(prefix=f"cg-grade-{lab['id']}-"))
    os.chmod(scratch, 0o755)
    error, tests, catalogue = None, [], {}
    try:
        if ambiguous:
            error = ambiguous
        elif missing:
            error = (f"the submission has no {', '.join(missing)} (looked for in {label}/ and "
                     "the folders in it)")
        else:
            sb = SubmissionBuild(lab, build, scratch, sandbox, root,
                                 rubric.get("reference_headers"))
            if not kit_ready:
                sb.prepare_kit_build()
            tests = list_tests(program(lab, "graded_tests", build)[1], limits)
            catalogue = load_catalogue(lab["id"], root)
            error = sb.make(files, label, limits)
        compare = build / "bin" / "cg-compare"
        judge = ImageJudge(compare, root, limits, lab["id"])
        if not error and catalogue and not compare.exists():
            r = subprocess.run(["cmake", "--build", str(build), "--target", "cg-compare"],
                               capture_output=True, text=True)
            if r.returncode != 0:
                raise GradeError("cannot build cg-compare, the grader's image comparison")
        for i, entry in enumerate(rubric["tasks"]):
            task = {"id": entry["id"], "title": entry["title"], "max": entry["points"],
                    "visibility": entry["visibility"], "score": 0.0, "checks": [], "status": ""}
            report["tasks"].append(task)
            if error:
                task["status"] = error
                continue
            names = [n for n in tests if any(matches(p, n) for p in entry["tests"])]
            art = out / "artifacts" / f"{i:02d}-{entry['id']}"
            env = {"CG_TEST_OUT": str(art), "CG_ARTIFACTS_ALWAYS": "1", "CG_QUIET": "1",
                   "CG_DEFER_IMAGES": "1", "CG_LAB_DRIVER": str(sb.driver)}
            status, detail, results = run_group(
                sb.test_binary, entry["tests"], names, limits, env, root,
                out / "logs" / f"{i:02d}-{entry['id']}", entry["id"], lab["id"], sandbox,
                scratch)
            task["status"] = detail if status != "ok" else ""
            task["_ok"] = status == "ok"
            task["log"] = f"logs/{i:02d}-{entry['id']}/stdout.txt"
            if art.is_dir() and any(art.iterdir()):
                task["artifacts"] = f"artifacts/{i:02d}-{entry['id']}/"
            for n in names:
                text = results.get(n, "not run")
                ok = status == "ok" and n in results and text is None
                if text not in ("not run", None):
                    reason = failure_reason(text, limits)  # it finished, and failed: say why
                elif status != "ok":
                    reason = detail  # passed or never ran: the task's process failed as a whole
                elif n not in results:
                    reason = "did not run"
                else:
                    reason = ""
                check = {"test": n, "passed": ok, "reason": reason}
                wrote = (art / n).is_dir() and any(p.is_dir() for p in (art / n).iterdir())
                if n in catalogue or wrote:
                    check["images"] = judge.add(n, catalogue.get(n, []), art)
                task["checks"].append(check)
        judge.run()
        for task in report["tasks"]:
            ok_run = task.pop("_ok", False)
            for check in task["checks"]:
                why, hint = judge.reason(check.get("images", []))
                if check["passed"] and why:
                    check["passed"], check["reason"] = False, why
                    if hint and not any(r.get("mistake") for r in check["images"]):
                        check["hint"] = hint  # a guess: left out if an earlier task fails
                for rec in check.get("images", []):
                    rec.pop("hint", None), rec.pop("picture", None)
                    if rec.get("mistake"):
                        says, pic = rec.pop("mistake")
                        rec["mistake"] = {"says": says, "picture": str(pic)}
                for old in (f"build/grade-src/{lab['id']}/", f"grade-src/{lab['id']}/",
                            str(scratch / "src") + "/"):
                    check["reason"] = check["reason"].replace(old, label + "/")
            if ok_run and task["checks"]:
                passed = sum(c["passed"] for c in task["checks"])
                task["score"] = round(task["max"] * passed / len(task["checks"]), 2)
        trace_causes(rubric, report)
        for task in report["tasks"]:
            for check in task["checks"]:
                check.pop("hint", None)
    except (GradeError, RubricError) as e:
        for t in report["tasks"]:
            t.pop("_ok", None)
            t["score"], t["status"] = 0.0, t["status"] or str(e)
        for entry in rubric["tasks"][len(report["tasks"]):]:
            report["tasks"].append({"id": entry["id"], "title": entry["title"],
                                    "max": entry["points"], "visibility": entry["visibility"],
                                    "score": 0.0, "checks": [], "status": str(e)})
        report["error"] = str(e)
    finally:
        shutil.rmtree(scratch, ignore_errors=True)
    report["score"] = round(sum(t["score"] for t in report["tasks"]), 2)
    report["max_score"] = sum(t["max"] for t in report["tasks"])
    return report


# ------------------------------------------------------------------------------ reports

def score_context(report):
    """What the score is out of: the hidden points graded here, or, in the student release
    (whose rubrics list only the visible entries), those it does not have."""
    hidden = sum(t["max"] for t in report["tasks"] if t["visibility"] != "visible")
    elsewhere = report.get("hidden_points", 0)
    if hidden:
        return (f"{report['score']:g} / {report['max_score']:g} points, of which "
                f"{hidden:g} are for hidden checks (other inputs than the visible tests')")
    if elsewhere:
        return (f"{report['score']:g} of the {report['max_score']:g} visible points; another "
                f"{elsewhere:g} points of hidden checks (other inputs) are graded on submission")
    return f"{report['score']:g} / {report['max_score']:g} points"


def only_task_note(report):
    """'' for a whole grade; for `grade --task`, which entries were graded of how many."""
    if not report.get("only_task"):
        return ""
    return (f"only Task {report['only_task']} graded ({len(report['tasks'])} of the rubric's "
            f"{report['rubric_entries']} entries; the score is out of that task's points)")


def text_report(report):
    lines = [f"{report['lab']}: {score_context(report)} (graded {report['submission']})"]
    if only_task_note(report):
        lines.append(f"  {only_task_note(report)}")
    if not report.get("sandbox", "bubblewrap").startswith("bubblewrap"):
        lines.append(f"  sandbox: {report['sandbox']}")
    for t in report["tasks"]:
        hidden = "" if t["visibility"] == "visible" else f"  [{t['visibility']}]"
        lines.append(f"  Task {t['id']} {t['title']}: {t['score']:g} / {t['max']:g}{hidden}")
        if t["status"]:
            lines.append(f"      {t['status']}")
        for c in t["checks"]:
            if not c["passed"] and c["reason"] != t["status"]:
                lines.append(f"      {c['test']}: {c['reason']}")
    return "\n".join(lines) + "\n"


def _img(path):
    p = Path(path)
    if not p.exists():
        return "<i>none</i>"
    data = base64.b64encode(p.read_bytes()).decode()
    return f'<img src="data:image/png;base64,{data}">'


def unpathed(reason):
    """A reason without its "; see .../diff.png" (or z.png): a page shows the picture itself."""
    return re.sub(r"; see [^;]*?/(diff|z)\.png", "", reason)


def image_tables(check):
    """HTML tables of a check's pictures: the reference, the output, the picture of the verdict
    (the difference, or for a Monte Carlo check z.png, its z-score per tile), and the picture
    of a known mistake the output matches; the images embedded, so a page needs no files."""
    e = html.escape
    rows = []
    for im in check.get("images", []):
        d = Path(im["dir"])
        third = ("z-score per tile (red: too bright, blue: too dark)", d / "z.png") \
            if (d / "z.png").exists() else ("difference (x16)", d / "diff.png")
        heads = ["reference", "your output", third[0]]
        cells = [_img(d / "reference.png"), _img(d / "output.png"), _img(third[1])]
        if im.get("mistake"):  # the evidence for the mistake the reason names
            heads.append("a known mistake's picture")
            cells.append(_img(im["mistake"]["picture"]))
        rows.append(
            '<table class="img"><tr>' + "".join(f"<th>{h}</th>" for h in heads) + "</tr><tr>"
            + "".join(f"<td>{x}</td>" for x in cells)
            + f'</tr><tr><td colspan="{len(heads)}"><b>{e(im["name"])}</b>: '
            f'{e(im["metric"])}</td></tr></table>')
    return rows


def html_report(report):
    e = html.escape
    rows = []
    for t in report["tasks"]:
        cls = "full" if t["score"] >= t["max"] else ("zero" if t["score"] == 0 else "part")
        rows.append(f'<h2 class="{cls}">Task {e(t["id"])} {e(t["title"])}: '
                    f'{t["score"]:g} / {t["max"]:g}'
                    + (f' <small>[{e(t["visibility"])}]</small>' if t["visibility"] != "visible"
                       else "") + "</h2>")
        if t["status"]:
            rows.append(f'<p class="status">{e(t["status"])}</p>')
        if t.get("log"):
            rows.append(f'<p class="log"><a href="{e(t["log"])}">the tests\' output</a>'
                        + (f' &middot; <a href="{e(t["artifacts"])}">their pictures</a>'
                           if t.get("artifacts") else "") + "</p>")
        rows.append("<ul>")
        for c in t["checks"]:
            mark = "&#10003;" if c["passed"] else "&#10007;"
            rows.append(f'<li class="{"pass" if c["passed"] else "fail"}">{mark} '
                        f'<code>{e(c["test"])}</code>'
                        + (f': {e(unpathed(c["reason"]))}'
                           if c["reason"] and c["reason"] != t["status"]
                           else "") + "</li>")
            rows += image_tables(c)
        rows.append("</ul>")
    return ("<!doctype html><meta charset='utf-8'>"
            f"<title>{e(report['lab'])}: {report['score']:g} / {report['max_score']:g}</title>"
            "<style>body{font-family:sans-serif;max-width:60em;margin:2em auto;color:#222}"
            "h2{font-size:1.1em;border-left:6px solid #999;padding-left:.5em}"
            "h2.full{border-color:#2a2}h2.part{border-color:#e90}h2.zero{border-color:#c22}"
            ".fail{color:#a00}.pass{color:#060}.status{color:#a00;font-weight:bold}"
            "table.img img{width:200px;image-rendering:pixelated;border:1px solid #ccc}"
            "table.img td,table.img th{padding:2px 6px;font-size:.9em;text-align:left;"
            "color:#222;font-weight:normal}li{margin:.2em 0}</style>"
            f"<h1>{e(report['lab'])}: {e(report['title'])}</h1>"
            f"<p><b>{e(score_context(report))}</b> for "
            f"<code>{e(report['submission'])}</code>, graded {e(report['started'])}. "
            + (f"<p><b>{e(only_task_note(report))}</b></p>" if only_task_note(report) else "")
            + (f"<p class='status'>sandbox: {e(report['sandbox'])}</p>"
               if not report.get("sandbox", "bubblewrap").startswith("bubblewrap") else "") +
            f"<p>Limits per task: {report['limits']['timeout_s']} s, "
            f"{report['limits']['memory_mb']} MB of memory, "
            f"{report['limits']['output_mb']} MB of output.</p>" + "\n".join(rows))


def gradescope_results(report, most_pictures=3):
    """Gradescope's results.json: one test per rubric entry. An entry whose failed checks have
    pictures is written as HTML (Gradescope's "html" output format) with the pictures embedded,
    at most `most_pictures` tables of them, since a student there has no files to open."""
    tests = []
    for t in report["tasks"]:
        failed = [c for c in t["checks"] if not c["passed"] and c["reason"] != t["status"]]
        passed = [c for c in t["checks"] if c["passed"]]
        test = {"name": f"Task {t['id']}: {t['title']}", "score": t["score"],
                "max_score": t["max"],
                "status": "passed" if t["score"] >= t["max"] else "failed",
                "visibility": t["visibility"]}
        if any(c.get("images") for c in failed):
            e = html.escape
            out = [f"<p><b>{e(t['status'])}</b></p>"] if t["status"] else []
            shown = 0
            for c in failed:
                out.append(f"<p>&#10007; <code>{e(c['test'])}</code>: {e(unpathed(c['reason']))}"
                           "</p>")
                more = image_tables(c)[:max(0, most_pictures - shown)]
                out += more
                shown += len(more)
            out += [f"<p>&#10003; <code>{e(c['test'])}</code>: passed</p>" for c in passed]
            test.update(output="\n".join(out), output_format="html")
        else:
            out = [t["status"]] if t["status"] else []
            out += [f"{c['test']}: {c['reason']}" for c in failed]
            out += [f"{c['test']}: passed" for c in passed]
            test["output"] = "\n".join(out)
        tests.append(test)
    return {"score": report["score"], "tests": tests, "visibility": "visible",
            "stdout_visibility": "hidden"}


def classroom_results(report):
    """What GitHub Classroom's autograding reporter reads from a runner (its "result" output,
    base64-encoded): one test per rubric entry with its points, and a message saying why."""
    tests = []
    for t in report["tasks"]:
        failed = [c for c in t["checks"] if not c["passed"]]
        why = [t["status"]] if t["status"] else []
        why += [f"{c['test']}: {unpathed(c['reason'])}" for c in failed
                if c["reason"] != t["status"]][:3]
        tests.append({"name": f"Task {t['id']}: {t['title']}",
                      "status": "pass" if t["score"] >= t["max"] else "fail",
                      "score": t["score"], "message": "\n".join(why), "line_no": 0,
                      "execution_time": ""})
    return {"version": 1, "status": "pass" if report["score"] >= report["max_score"] else "fail",
            "max_score": report["max_score"], "tests": tests}


def write_reports(report, out, formats):
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    (out / "report.json").write_text(json.dumps(report, indent=1), encoding="utf-8")
    written = []
    if "text" in formats:
        (out / "report.txt").write_text(text_report(report), encoding="utf-8")
        written.append(out / "report.txt")
    if "html" in formats:
        (out / "report.html").write_text(html_report(report), encoding="utf-8")
        written.append(out / "report.html")
    if "classroom" in formats:
        (out / "classroom.json").write_text(json.dumps(classroom_results(report)),
                                            encoding="utf-8")
        written.append(out / "classroom.json")
    if "gradescope" in formats:
        (out / "results.json").write_text(json.dumps(gradescope_results(report), indent=1),
                                          encoding="utf-8")
        written.append(out / "results.json")
    return written
