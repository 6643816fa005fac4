#!/usr/bin/env python3
"""The kit's entry script (called by tools/labs after it has checked the system packages).

Students: `run LAB` builds and runs your lab; `test` runs every test of every lab you have.
Instructors: `test` is the full check (solutions, starters, mutants, references, release);
`refs LAB` regenerates a lab's reference images for review, `pictures [LAB]` its handout's other
pictures; `mutant LAB NAME --from COPY` writes a mutant from an edited copy of a solution file;
`gallery` shows every solution.
"""
import argparse
import functools
import html
import json
import re
import os
import shlex
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "tests" / "grader"))
import grade as grader  # noqa: E402  (tests/grader/grade.py)
BUILD = ROOT / "build"
JOBS = os.environ.get("CG_JOBS") or str(os.cpu_count() or 2)  # CG_JOBS=1 on a shared machine


def say(msg):
    print(f"labs: {msg}", flush=True)


def die(msg, code=1):
    print(f"labs: error: {msg}", file=sys.stderr, flush=True)
    sys.exit(code)


def run(cmd, **kw):
    """Runs a command, echoing it; returns its exit code."""
    say("$ " + " ".join(str(c) for c in cmd))
    return subprocess.call([str(c) for c in cmd], **kw)


# ------------------------------------------------------------------------------------ build

def configure(build=BUILD, source=ROOT):
    if not (build / "CMakeCache.txt").exists():
        say(f"configuring {build.relative_to(source) if build.is_relative_to(source) else build}")
        # Ninja when there is one (tools/labs installs it): it schedules the kit's ~600 steps
        # with less overhead per step than make.
        generator = ["-G", "Ninja"] if shutil.which("ninja") else []
        if run(["cmake", "-S", source, "-B", build, "-DCMAKE_BUILD_TYPE=RelWithDebInfo"]
               + generator, stdout=subprocess.DEVNULL) != 0:
            die("cmake could not configure the build (see the messages above)")


def build_targets(targets=None, build=BUILD, source=ROOT):
    configure(build, source)
    what = ", ".join(targets) if targets else "everything"
    say(f"building {what}")
    cmd = ["cmake", "--build", build, "-j", JOBS]
    for t in targets or []:
        cmd += ["--target", t]
    if run(cmd) != 0:
        die("the build failed (the first error above is the one to fix)")


def manifest():
    """build/labs.json (common/cmake/CgLab.cmake, cg_write_lab_manifest): each lab's id, title,
    student files, programs (target and binary per flavour) and mutants. The one place the
    build's names come from; a build configured before it named them is configured again."""
    path = BUILD / "labs.json"
    if not path.exists():
        configure()
    data = json.loads(path.read_text())
    if any("programs" not in l or "mutants" not in l for l in data["labs"]):
        if run(["cmake", BUILD], stdout=subprocess.DEVNULL) != 0:
            die("cmake could not reconfigure the build (see the messages above)")
        data = json.loads(path.read_text())
    return data


def find_lab(name, configured=False):
    labs = manifest()["labs"]
    for lab in labs:
        if name in (lab["id"], lab["number"], lab["id"].split("-", 1)[1]):
            return lab
    if not configured and (BUILD / "CMakeCache.txt").exists() and \
            any(d.name == name or d.name.startswith(name + "-") or d.name.endswith("-" + name)
                for d in (ROOT / "labs").iterdir()):
        # A lab added since the build was configured: configure again, which registers it.
        if run(["cmake", BUILD], stdout=subprocess.DEVNULL) != 0:
            die("cmake could not reconfigure the build (see the messages above)")
        return find_lab(name, configured=True)
    die(f"no lab '{name}'; the labs are: "
        + ", ".join(sorted(l["id"] for l in labs)))


def has_solutions():
    return (ROOT / "solutions").is_dir()


# ------------------------------------------------------------------------------------ commands

def cmd_setup(args):
    configure()
    say("set-up done: the system packages are installed and build/ is configured.")
    say("next: tools/labs gallery   (or: tools/labs run 03-durer)")


def prog(lab, flavour):
    """(target, path) of one of the lab's programs, as the build's manifest names them."""
    try:
        return grader.program(lab, flavour, BUILD)
    except grader.GradeError as e:
        die(str(e))


def cmd_build(args):
    build_targets(args.targets or None)


def cmd_run(args):
    lab = find_lab(args.lab)
    flavour = "solution" if args.solution else "student"
    if args.solution and not has_solutions():
        die("--solution needs the solutions/ folder (this is a student release)")
    target, exe = prog(lab, "solution_run" if args.solution else "run")
    build_targets([target])
    flags = list(args.flags)
    if "--out" not in flags and not any(f.startswith("--out=") for f in flags):
        out = ROOT / "out" / (lab["id"] + ("-solution" if args.solution else ""))
        flags = ["--out", str(out)] + flags
    say(f"running the {flavour} build of {lab['id']}")
    rc = subprocess.call([str(exe)] + flags)
    if rc == 2:
        files = lab["student"]
        where = (f"labs/{lab['id']}/{files[0]}" if len(files) == 1 else
                 f"your files in labs/{lab['id']}/ ({', '.join(files)})")
        say(f"some tasks are not written yet: open handouts/{lab['id']}.md and {where}")
    sys.exit(rc)


def cmd_gallery(args):
    # In chapter order (the manifest's is CMake's), each lab drawn with its pictures.txt's
    # 'gallery:' arguments where it has them (lab 32: enough paths to look like its handout).
    labs = sorted(manifest()["labs"], key=lambda l: l["number"])
    drawn_with = {l["id"]: lab_recipes(ROOT, l["id"])[1] or [] for l in labs}
    solution = has_solutions()
    flavour = "solution_run" if solution else "run"
    build_targets([prog(l, flavour)[0] for l in labs])
    out = BUILD / "gallery"
    shutil.rmtree(out, ignore_errors=True)
    out.mkdir(parents=True)
    cards, drawn, skipped, took = [], [], [], {}
    start = time.time()
    for lab in labs:
        exe = prog(lab, flavour)[1]
        extra = drawn_with[lab["id"]]
        say(f"rendering {lab['id']} ({'solution' if solution else 'your code'})"
            + (f" with {shlex.join(extra)}" if extra else ""))
        began = time.time()
        r = subprocess.run([str(exe), "--quiet", "--out", str(out / lab["id"])] + extra,
                           capture_output=True, text=True, cwd=ROOT)
        took[lab["id"]] = time.time() - began
        picture = out / lab["id"] / lab["picture"]
        handout = os.path.relpath(ROOT / "handouts" / f"{lab['id']}.md", out)
        if r.returncode in (0, 2) and picture.exists():
            # Exit code 2 with the picture: a driver draws what the written tasks allow.
            body = (f'<img src="{html.escape(lab["id"])}/{html.escape(lab["picture"])}" '
                    f'alt="{html.escape(lab["title"])}">' +
                    ('<p class="missing">some tasks are not written yet</p>'
                     if r.returncode == 2 else ""))
            drawn.append(lab["id"])
        else:
            err = (r.stderr.strip().splitlines() or ["no picture"])[-1]
            body = f'<p class="missing">{html.escape(err)}</p>'
            skipped.append((lab["id"], "tasks not written yet" if r.returncode == 2 else err))
        cards.append(f'<figure>{body}<figcaption><b>{lab["id"]}</b> {html.escape(lab["title"])}'
                     f'<br><a href="{html.escape(handout)}">handout</a></figcaption></figure>')
    (out / "index.html").write_text(
        "<!doctype html><meta charset='utf-8'><title>CGPP labs: gallery</title>\n"
        "<style>body{font-family:sans-serif;margin:2em}figure{display:inline-block;"
        "margin:1em;width:420px;vertical-align:top}img{width:400px;border:1px solid #ccc}"
        ".missing{color:#a00}</style>\n"
        f"<h1>The labs, {'solutions' if solution else 'your code'}, in chapter order</h1>\n"
        + "\n".join(cards) + "\n")
    say(f"wrote {out / 'index.html'}: {len(drawn)} of {len(cards)} labs drawn in "
        f"{time.time() - start:.0f} s")
    for lab in labs:
        if lab["id"] in drawn:
            say(f"  {lab['id']}: {out / lab['id'] / lab['picture']} ({took[lab['id']]:.1f} s)")
    for lab_id, why in skipped:
        say(f"  {lab_id}: not drawn ({why})")


def cmd_test(args):
    """Every test and meta-check, or with LAB only that lab's: its targets (the manifest's
    check_target) are built and the CTest tests labelled with its id are run."""
    start = time.time()
    lab = None
    if args.lab:
        lab = find_lab(args.lab)
        if "check_target" not in lab:  # a build folder configured before the manifest had it
            if run(["cmake", BUILD], stdout=subprocess.DEVNULL) != 0:
                die("cmake could not reconfigure the build (see the messages above)")
            lab = find_lab(args.lab)
        build_targets([lab["check_target"]])
    else:
        build_targets()
    meta_dir = BUILD / "meta"
    shutil.rmtree(meta_dir, ignore_errors=True)
    ctest = ["ctest", "--test-dir", BUILD, "-j", JOBS, "--output-on-failure"]
    if lab:
        ctest += ["-L", f"^{lab['id']}$"]
    if has_solutions():
        say(f"running {lab['id']}'s tests: its solution and starter checks and its meta-checks "
            "(mutants, references, rubric, grader, task ids)" if lab else
            "running every test: framework, solutions, and the meta-checks "
            "(starters, mutants, references, student release)")
        ctest += ["-LE", "student", "--timeout", "300"]
    else:
        say(f"student release: running {lab['id']}'s tests" if lab else
            "student release: running the framework tests and your labs' tests")
    rc = run(ctest)
    report_meta(meta_dir)
    say(f"tools/labs test{' ' + lab['id'] if lab else ''} took {time.time() - start:.0f} s; "
        + ("all passed" if rc == 0 else "SOME CHECKS FAILED (see above)"))
    sys.exit(0 if rc == 0 else 1)


def report_meta(meta_dir):
    if not meta_dir.is_dir():
        return
    kinds = {}
    for f in sorted(meta_dir.glob("*.json")):
        rec = json.loads(f.read_text())
        kinds.setdefault(rec["check"], []).append(rec)
    if not kinds:
        return
    say("meta-checks:")
    for check, recs in sorted(kinds.items()):
        ok = sum(r["ok"] for r in recs)
        checks = sum(r.get("checks", 1) for r in recs)
        say(f"  {check}: {ok} of {len(recs)} passed ({checks} checks)")
        for r in recs:
            if not r["ok"]:
                say(f"    FAILED {r['name']}: {r['detail']}")


def cmd_grade(args):
    lab = find_lab(args.lab)
    if args.submissions:
        return cmd_grade_batch(args, lab)
    if args.submission and not Path(args.submission).is_dir():
        die(f"--submission {args.submission}: no such folder")
    build_targets(["cg"])
    if args.task and not re.fullmatch(r"\d\d\.\d+", args.task):
        die(f"--task {args.task}: a task id is of the form NN.k, such as 03.2")
    say(f"grading {lab['id']}" + (f" Task {args.task}" if args.task else "")
        + f" from {args.submission or 'labs/' + lab['id']} "
        "(each task in its own process, with time, memory and output limits)")
    try:
        report = grader.grade(lab, args.submission, BUILD, args.out, task=args.task)
    except grader.RubricError as e:
        die(str(e))
    except Exception as e:  # the grader's own failure: one line, never a traceback
        die(f"the grader failed ({type(e).__name__}): {e}")
    out = Path(args.out or BUILD / "grade" / lab["id"])
    formats = {args.format, "text", "html"}  # report.html always: the handouts point to it
    written = grader.write_reports(report, out, formats)
    sys.stdout.write(grader.text_report(report))
    for w in written:
        say(f"wrote {w}")
    sys.exit(0)


def cmd_grade_batch(args, lab):
    """A class: every sub-folder of --submissions is one submission (tools/batch.py)."""
    import batch
    folder = Path(args.submissions)
    if not folder.is_dir():
        die(f"--submissions {folder}: no such folder")
    if args.submission or args.task:
        die("--submissions grades every task of every sub-folder: leave out --submission "
            "and --task")
    out = Path(args.out or BUILD / "grade" / f"{lab['id']}-batch").resolve()
    build_targets(["cg", "cg-compare"])
    try:
        jobs = int(args.jobs or JOBS)
    except ValueError:
        die(f"--jobs {args.jobs}: a whole number of submissions at a time")
    say(f"grading every submission in {folder} for {lab['id']}, {jobs} at a time (each in its "
        "own scratch build, each task in its own sandbox)")
    try:
        results, pairs, counts, elapsed, jobs, sandbox, book, page = batch.grade_batch(
            lab, folder, BUILD, out, ROOT, (code_tokens, windows), jobs=jobs)
    except (grader.GradeError, grader.RubricError) as e:
        die(str(e))
    if not sandbox.ok:
        say(f"no sandbox ({sandbox.why}): graded one at a time")
    n = len(results)
    say(f"{n} submissions in {elapsed:.0f} s ({elapsed / max(n, 1):.1f} s each, {jobs} at a "
        f"time); {counts['graded']} graded, {counts['unchanged']} unchanged since the last run")
    alike, some = batch.split_pairs(pairs)
    for a, b, shared, frac in alike[:10]:
        say(f"  much alike: {a} and {b} ({shared} shared runs, {100 * frac:.0f}% of the smaller)")
    if some:
        say(f"  {len(some)} more pair(s) share some runs, below {100 * batch.SIMILAR_FRACTION:.0f}%"
            " (often what the handout dictates): see the index page")
    say(f"wrote {book}")
    say(f"wrote {page}")
    sys.exit(0)


def cmd_classroom(args):
    """A GitHub Classroom template repository for one lab: the student release's files for it
    (no solutions, hidden checks, mutants or instructor fixtures; other labs left out), a README
    for the student, and a workflow that builds and grades on every push and reports the
    points the way Classroom's autograding reads them."""
    lab = find_lab(args.lab)
    if not has_solutions():
        die("classroom needs the instructor's kit (it writes a student repository from it)")
    dest = Path(args.dir).resolve()
    if dest.exists() and any(dest.iterdir()):
        die(f"{dest} is not empty: give a new or empty folder")
    others = [l["id"] for l in manifest()["labs"] if l["id"] != lab["id"]]

    def keep(f):
        if any(p.match(f) for p in INSTRUCTOR_ONLY) or f.startswith(".ci/"):
            return False  # .ci/run is the kit's own CI (every lab's meta-checks), not the lab's
        return not any(f.startswith((f"labs/{o}/", f"tests/{o}/", f"handouts/images/{o}/"))
                       or f == f"handouts/{o}.md" for o in others)

    say(f"writing the GitHub Classroom template for {lab['id']} to {dest}")
    copy_kit(dest, keep)
    (dest / "README.md").write_text(classroom_readme(lab), encoding="utf-8")
    (dest / "tools" / RELEASE_README.name).unlink(missing_ok=True)
    strip_hidden_rubrics(dest)
    leaks = solution_leaks(dest)
    if leaks:
        die("solution code in the template: " + leaks[0])
    wf = dest / ".github" / "workflows" / "classroom.yml"
    wf.parent.mkdir(parents=True, exist_ok=True)
    wf.write_text(CLASSROOM_WORKFLOW, encoding="utf-8")
    script = dest / ".github" / "classroom" / "grade.sh"
    script.parent.mkdir(parents=True, exist_ok=True)
    script.write_text(CLASSROOM_GRADE.replace("@LAB@", lab["id"]), encoding="utf-8")
    script.chmod(0o755)
    say(f"done: {sum(1 for _ in dest.rglob('*') if _.is_file())} files. Push it to a repository, "
        "mark it a template, and make it the assignment's starter code in GitHub Classroom; "
        "each push then runs .github/classroom/grade.sh")


# The workflow of a GitHub Classroom template (tools/labs classroom): Debian 12, the system the
# kit is built and tested on, as a container; the grader's points go to Classroom's reporter as
# the "grade" runner's result (base64 JSON, grade.py's classroom_results).
CLASSROOM_WORKFLOW = """name: Autograding Tests
on: [push, workflow_dispatch, repository_dispatch]
permissions:
  checks: write
  actions: read
  contents: read
jobs:
  run-autograding-tests:
    name: Autograding Tests
    runs-on: ubuntu-latest
    if: github.actor != 'github-classroom[bot]'
    container: debian:12
    steps:
      - uses: actions/checkout@v4
      - name: Build and grade
        id: grade
        run: bash .github/classroom/grade.sh
      - name: Report the points to GitHub Classroom
        uses: classroom-resources/autograding-grading-reporter@v1
        env:
          GRADE_RESULTS: ${{ steps.grade.outputs.result }}
        with:
          runners: grade
"""

CLASSROOM_GRADE = """#!/usr/bin/env bash
# GitHub Classroom's autograding (.github/workflows/classroom.yml runs this on every push; you
# can run it yourself too): install what the kit needs, build, grade labs/@LAB@/ as
# `tools/labs grade @LAB@` does, and hand the points to the reporter step as the "result"
# output. Hidden checks are not in this repository: your instructor runs them.
set -euo pipefail
cd "$(dirname "$0")/../.."
if [ "$(id -u)" -eq 0 ] && ! command -v sudo >/dev/null 2>&1; then
  apt-get update -q && apt-get install -y -q python3 >/dev/null
fi
bash tools/labs setup
out="${CG_CLASSROOM_OUT:-$(mktemp -d)}"
python3 tools/labs.py grade @LAB@ --format classroom --out "$out"
if [ -n "${GITHUB_OUTPUT:-}" ]; then
  echo "result=$(base64 -w0 "$out/classroom.json")" >> "$GITHUB_OUTPUT"
fi
"""


def classroom_readme(lab):
    """The template repository's README: the release's, with how grading works here first."""
    head = (f"# {lab['id']}: {lab['title']}\n\n"
            f"Your lab is `labs/{lab['id']}/` and its handout `handouts/{lab['id']}.md`. Each "
            "push runs the grader in GitHub Actions (`.github/classroom/grade.sh`): the "
            "repository's Actions tab shows each task's points and why a check fails, and "
            f"GitHub Classroom records the total. The same grader runs here: `tools/labs grade "
            f"{lab['id']}`. Hidden checks (other inputs) are not in this repository; they are "
            "run on your final commit.\n\n")
    return head + release_readme()


def cmd_compare(args):
    build_targets(["cg-compare"])
    cmd = [BUILD / "bin" / "cg-compare", args.a, args.b]
    estimate = None
    if args.lab:
        # The grader's own check of that reference, when the catalogue has one: a Monte Carlo
        # picture is judged by a z-test of its mean and variance, never pixel by pixel.
        lab_id = find_lab(args.lab)["id"]
        a = Path(args.a).resolve()
        for checks in grader.load_catalogue(lab_id).values():
            for c in checks:
                if c["kind"] == "estimate" and (ROOT / c["ref"]).resolve() in (a, a.with_suffix("")):
                    estimate = c
    if estimate:
        b = Path(args.b)
        stem = b.with_suffix("")
        if not (stem.with_suffix(".exr").is_file() and stem.with_suffix(".var.exr").is_file()):
            die(f"{args.a} is a Monte Carlo reference: the grader z-tests a render's mean and "
                f"variance, {stem}.exr and {stem}.var.exr (the driver writes them beside "
                f"{b.name}); a PNG alone cannot be judged that way", code=2)
        cmd = [BUILD / "bin" / "cg-compare", "--estimate", a.with_suffix(""), stem, "--spp",
               estimate["spp"], "--reference-spp", estimate["reference_spp"], "--tile",
               estimate["tile"], "--bound", estimate["z_bound"]]
        if args.diff:
            cmd += ["--pictures", Path(args.diff).parent]
        say(f"z-test as the grader does it: {estimate['spp']} samples per pixel against the "
            f"reference's {estimate['reference_spp']}, tiles of {estimate['tile']} pixels, "
            f"|z| below {estimate['z_bound']}")
        sys.exit(subprocess.call([str(c) for c in cmd]))
    if args.lab:
        t = grader.load_rubric(find_lab(args.lab)["id"]).get("image_thresholds", {})
        for key, flag in (("fail_per_channel", "--fail"), ("max_fail_fraction", "--fraction"),
                          ("hard_cap", "--cap")):
            if key in t:
                cmd += [flag, repr(t[key])]
    if args.diff:
        cmd += ["--diff", args.diff]
    sys.exit(subprocess.call([str(c) for c in cmd]))


INSTRUCTOR_ONLY = (re.compile(r"^solutions/"), re.compile(r"^tests/[^/]+/(hidden|mutants)/"),
                   re.compile(r"^tests/grader/hostile/"), re.compile(r"^tests/fuzz/"),
                   re.compile(r"^tools/fixtures/"))


def kit_files(root=ROOT):
    """The kit's files: what git tracks, plus new files git does not ignore."""
    r = subprocess.run(["git", "-C", root, "ls-files", "-co", "--exclude-standard", "-z"],
                       capture_output=True, text=True)
    files = [f for f in r.stdout.split("\0") if f and (root / f).is_file()]
    if not files:
        die("cannot list the kit's files (is this a git checkout?)")
    return files


def copy_kit(dest, keep):
    dest = Path(dest)
    for f in kit_files():
        if keep(f):
            (dest / f).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(ROOT / f, dest / f)


def strip_hidden_rubrics(dest):
    """The release's rubrics list only what the release can run: no hidden entries."""
    for rubric in Path(dest).glob("tests/*/rubric.json"):
        data = json.loads(rubric.read_text(encoding="utf-8"))
        data["hidden_points"] = sum(t["points"] for t in data["tasks"]
                                    if t["visibility"] == "hidden")
        data["tasks"] = [t for t in data["tasks"] if t["visibility"] != "hidden"]
        rubric.write_text(json.dumps(data, indent=2, ensure_ascii=False) + "\n", encoding="utf-8")


RELEASE_README = ROOT / "tools" / "release-README.md"


def release_readme():
    """The student release's README.md: tools/release-README.md, each of whose lines
    '<!-- README.md: NAME -->' becomes the part of the kit's README.md between
    '<!-- release: NAME -->' and '<!-- /release: NAME -->' (the table of labs, the students'
    steps), so that what both say is written once."""
    readme = (ROOT / "README.md").read_text(encoding="utf-8")

    def part(m):
        name = m.group(1)
        found = re.search(rf"^<!-- release: {re.escape(name)} -->\n(.*?)^<!-- /release: "
                          rf"{re.escape(name)} -->$", readme, re.S | re.M)
        if not found:
            die(f"{shown(RELEASE_README)} includes README.md's part '{name}', which README.md "
                f"does not mark with <!-- release: {name} --> ... <!-- /release: {name} -->")
        return found.group(1).rstrip("\n")

    return re.sub(r"^<!-- README\.md: ([\w-]+) -->$", part,
                  RELEASE_README.read_text(encoding="utf-8"), flags=re.M)


# What a student's README must not mention: the instructor's material is not in the release.
INSTRUCTOR_MATERIAL = [
    (re.compile(r"mutant", re.I), "the mutants"),
    (re.compile(r"--solution\b|\bsolutions/"), "the solutions"),
    (re.compile(r"\brefs\b|--accept"), "the refs command"),
    (re.compile(r"\bhidden/|/hidden\b"), "the hidden tests' folders"),
    (re.compile(r"\b(calibrate|hostile|fuzz)\b|tools/labs gradescope|--submission", re.I),
     "an instructor's command"),
    (re.compile(r"^#+ .*instructor", re.I), "an instructors' section"),
]


def readme_commands(text):
    """The tools/labs commands a README names: [(line, command)], from its shell code blocks
    (no language, or sh; a '#' starts a comment there) and its inline code."""
    found, block = [], None
    for i, line in enumerate(text.splitlines(), 1):
        if line.startswith("```"):
            block = None if block is not None else line[3:].strip()
            continue
        if block in ("", "sh", "shell", "bash", "console"):
            cmd = line.split("#", 1)[0].strip()
            if cmd.startswith("tools/labs"):
                found.append((i, cmd))
        elif block is None:
            found += [(i, c.strip()) for c in re.findall(r"`(tools/labs[^`]*)`", line)]
    return found


def release_readme_problems(src, text, ran):
    """Why a README is not one for students in the release at src: instructor material in it,
    or a command it names that does not work there. Placeholders in a command (A.png, LAB) are
    filled in; 'ran' maps commands already run by the caller to their outcome (None: it
    worked, else why not)."""
    src, problems = Path(src).resolve(), []
    for i, line in enumerate(text.splitlines(), 1):
        for pattern, what in INSTRUCTOR_MATERIAL:
            m = pattern.search(line)
            if m:
                problems.append(f"README.md:{i}: '{m.group(0)}': {what}, which the release "
                                "does not have")
    ref = src / "tests" / "03-durer" / "ref" / "cube.png"
    fill = {"A.png": str(ref), "B.png": str(ref), "LAB": "03-durer"}
    seen = {}
    for i, cmd in readme_commands(text):
        argv = [fill.get(a, a) for a in shlex.split(cmd)[1:]]
        unknown = [a for a in argv if re.fullmatch(r"[A-Z][A-Z0-9_]*(\.\w+)?", a)]
        if unknown:
            problems.append(f"README.md:{i}: `{cmd}`: the check cannot fill in {unknown[0]}")
            continue
        key = " ".join(argv)
        if key not in seen:
            if key in ran:
                seen[key] = ran[key]
            else:
                r = subprocess.run([src / "tools" / "labs", *argv], cwd=src,
                                   capture_output=True, text=True, timeout=600)
                out = (r.stdout + r.stderr).strip()
                # A lab's program exits 2 while a task is unwritten: that is the starter working.
                codes = (0, 2) if argv[:1] == ["run"] else (0,)
                seen[key] = None if r.returncode in codes and "labs: error:" not in out else \
                    f"exit {r.returncode}: " + (out.splitlines() or [""])[-1][:160]
        if seen[key]:
            problems.append(f"README.md:{i}: `{cmd}` does not work in the release ({seen[key]})")
    return problems, len(seen)


def cmd_release(args):
    dest = Path(args.dir).resolve()
    if dest.exists() and any(dest.iterdir()):
        die(f"{dest} is not empty: give a new or empty folder")
    if not has_solutions():
        die("this is already a student release")
    say(f"writing the student release to {dest}: no solutions/, hidden/, mutants/ or "
        "hostile submissions; rubrics without hidden entries; the students' README.md "
        f"({shown(RELEASE_README)})")
    copy_kit(dest, lambda f: not any(p.match(f) for p in INSTRUCTOR_ONLY))
    (dest / "README.md").write_text(release_readme(), encoding="utf-8")
    (dest / "tools" / RELEASE_README.name).unlink(missing_ok=True)
    strip_hidden_rubrics(dest)
    leaks = solution_leaks(dest)
    for leak in leaks:
        say("  " + leak)
    if leaks:
        die(f"{len(leaks)} line(s) of solution code are in the release; fix them before handing it out")
    say(f"done: {sum(1 for _ in dest.rglob('*') if _.is_file())} files. Students start with "
        "tools/labs run <lab>; you can check it with: cd " + str(dest) + " && tools/labs test")


def meaningful(line):
    t = line.strip()
    return t if len(t) >= 8 and not t.startswith("//") and t.strip("{}(); ") else None


@functools.lru_cache(maxsize=None)  # read once per run: the solutions do not change during one
def solution_lines():
    """Each solution's answer key: the lines of its task bodies that the starter does not have.
    Returns (long lines, runs of three consecutive lines), each mapped to its solution file."""
    singles, runs = {}, {}
    for sol in (ROOT / "solutions").glob("*/*"):
        starter = ROOT / "labs" / sol.parent.name / sol.name
        have = set(l.strip() for l in starter.read_text(encoding="utf-8").splitlines()) \
            if starter.exists() else set()
        key = [meaningful(l) for l in sol.read_text(encoding="utf-8").splitlines()]
        key = [t if t and t not in have else None for t in key]
        for i, t in enumerate(key):
            if t and len(t) >= 40:
                singles.setdefault(t, str(sol.relative_to(ROOT)))
            if i + 2 < len(key) and all(key[i:i + 3]):
                runs.setdefault(tuple(key[i:i + 3]), str(sol.relative_to(ROOT)))
    return singles, runs


def line_leak(text):
    """What of a file's text is an answer-key line as the release refuses it ("'...' from
    solutions/LAB/FILE", or "three lines from ..."), or None."""
    singles, runs = solution_lines()
    lines = [l for l in map(meaningful, text.splitlines()) if l]
    hit = next((l for l in lines if l in singles), None)
    if hit:
        return f"'{hit[:60]}' from {singles[hit]}"
    run = next((tuple(lines[i:i + 3]) for i in range(len(lines) - 2)
                if tuple(lines[i:i + 3]) in runs), None)
    if run:
        return f"three lines from {runs[run]}, starting '{run[0][:50]}'"
    return None


def solution_leaks(dest):
    """Files under dest holding a long answer-key line, or three answer-key lines in a row: a
    function body from solutions/, not a generic line like 'return {};' that a driver may share;
    or, names and layout aside, a long run of a solution function's tokens (token_leak)."""
    leaks = []
    for f in sorted(Path(dest).rglob("*")):
        if not f.is_file() or f.suffix.lower() in (".png", ".exr", ".zip"):
            continue
        try:
            text = f.read_text(encoding="utf-8")
        except UnicodeDecodeError:
            continue
        hit = line_leak(text)
        if hit:
            leaks.append(f"{f.relative_to(dest)} contains {hit}")
            continue
        leak = token_leak(given_code(f, text))
        if leak:
            line, length, sol, func = leak
            leaks.append(f"{f.relative_to(dest)}:{line}: {length} tokens in a row of {func}() "
                         f"in {sol}, names and layout aside")
    return leaks


# A given file can hold a solution's logic with its names changed and its lines reflowed, which
# no line of it shows. So the code is also compared as tokens: comments, preprocessor lines and
# layout dropped, every name that is not a keyword one placeholder, a string another, numbers
# and punctuation kept. A given file that shares LEAK_RUN tokens in a row with the body of a
# function in solutions/ holds that function's logic. Runs that the lab's starter file has too
# (code it gives inside a task body) are not the answer key, and shorter runs are what any two
# pieces of code that set uniforms or loop over pixels share. When it was set, the 13 labs'
# given files shared at most 44 tokens in a row with a solution body (meta.leaks says the
# figure now), and lab 15's old renderer.cpp, Task 15.7's loops with other names
# (tools/fixtures/leaks/), 94: the threshold is between, about 1.45 times each.
LEAK_RUN = 64
CODE_SUFFIXES = {".cpp", ".cc", ".c", ".h", ".hpp", ".vert", ".frag", ".glsl", ".geom", ".comp"}
KEYWORDS = frozenset(
    "alignas alignof auto bool break case catch char class const constexpr consteval constinit "
    "const_cast continue decltype default delete do double dynamic_cast else enum explicit "
    "extern false float for friend goto if inline int long mutable namespace new noexcept "
    "nullptr operator private protected public reinterpret_cast return short signed sizeof "
    "static static_assert static_cast struct switch template this throw true try typedef "
    "typeid typename union unsigned using virtual void volatile while "
    "in out inout uniform discard".split())  # the last line: GLSL's own
TOKEN_RE = re.compile(r"""
    (?P<skip>//[^\n]*|/\*.*?\*/|^[ \t]*\#(?:\\\n|[^\n])*|\s+)
  | (?P<str>R"(?P<delim>[^(\s]*)\(.*?\)(?P=delim)"|"(?:\\.|[^"\\\n])*"|'(?:\\.|[^'\\\n])*')
  | (?P<num>0[xX][0-9a-fA-F']+[uUlL]*|(?:\d[\d']*\.?[\d']*|\.\d+)(?:[eE][+-]?\d+)?[a-zA-Z]*)
  | (?P<id>[A-Za-z_]\w*)
  | (?P<op><<=|>>=|\.\.\.|::|->|\+\+|--|<<|>>|&&|\|\||[-+*/%&|^!<>=]=|\S)
""", re.S | re.M | re.X)


def code_tokens(text):
    """(normalized token, raw text, line) for each token of C++ or GLSL source."""
    out, line, pos = [], 1, 0
    for m in TOKEN_RE.finditer(text):
        line += text.count("\n", pos, m.start())
        pos = m.start()
        raw = m.group()
        if m.group("skip") is not None:
            continue
        if m.group("str") is not None:
            norm = "S"
        elif m.group("num") is not None:
            norm = raw.lower().replace("'", "")
            if not norm.startswith("0x"):
                norm = norm.rstrip("ful") or "0"
        elif m.group("id") is not None:
            norm = raw if raw in KEYWORDS else "I"
        else:
            norm = raw
        out.append((norm, raw, line))
    return out


def given_code(path, text):
    """The code of a given file: a source file whole, a Markdown file's fenced blocks."""
    if path.suffix.lower() in CODE_SUFFIXES:
        return code_tokens(text)
    if path.suffix.lower() == ".md":
        toks = []
        for m in re.finditer(r"^```[^\n]*\n(.*?)^```", text, re.S | re.M):
            first = text.count("\n", 0, m.start(1))
            toks += [(n, r, l + first) for n, r, l in code_tokens(m.group(1))]
        return toks
    return []


def function_bodies(toks):
    """(name, tokens) of each function body at namespace scope: a '{' right after ')', or after
    ') const' and the like. Lambdas and loops inside a body belong to it."""
    bodies, i = [], 0
    while i < len(toks):
        j = i - 1
        while j >= 0 and toks[j][1] in ("const", "noexcept", "override", "final", "mutable"):
            j -= 1
        if toks[i][1] != "{" or j < 0 or toks[j][1] != ")":
            i += 1
            continue
        depth, k = 0, j  # the name: the token before the '(' that this ')' closes
        while k >= 0:
            depth += {")": 1, "(": -1}.get(toks[k][1], 0)
            if depth == 0:
                break
            k -= 1
        name = toks[k - 1][1] if k > 0 and toks[k - 1][0] == "I" else "a lambda"
        depth, end = 0, i
        while end < len(toks):
            depth += {"{": 1, "}": -1}.get(toks[end][1], 0)
            if depth == 0:
                break
            end += 1
        bodies.append((name, [t[0] for t in toks[i + 1:end]]))
        i = end + 1
    return bodies


def windows(seq, n):
    """Hashes of every n tokens in a row (a rolling polynomial hash; tokens as small ints)."""
    mod, base = (1 << 61) - 1, 1_000_003
    ids = [_TOKEN_ID.setdefault(t, len(_TOKEN_ID) + 1) for t in seq]
    if len(ids) < n:
        return []
    top, h, out = pow(base, n - 1, mod), 0, []
    for k, t in enumerate(ids):
        if k >= n:
            h = (h - ids[k - n] * top) % mod
        h = (h * base + t) % mod
        if k >= n - 1:
            out.append(h)
    return out


_TOKEN_ID = {}
_ANSWER_KEYS = {}


def answer_key(n):
    """Every n tokens in a row of a solution function's body that its starter does not have,
    each mapped to (solution file, function)."""
    if n not in _ANSWER_KEYS:
        key = {}
        for sol in sorted((ROOT / "solutions").glob("*/*")):
            if sol.suffix.lower() not in CODE_SUFFIXES:
                continue
            starter = ROOT / "labs" / sol.parent.name / sol.name
            given = set(windows([t[0] for t in code_tokens(starter.read_text(encoding="utf-8"))],
                                n)) if starter.exists() else set()
            for name, body in function_bodies(code_tokens(sol.read_text(encoding="utf-8"))):
                for h in windows(body, n):
                    if h not in given:
                        key.setdefault(h, (str(sol.relative_to(ROOT)), name))
        _ANSWER_KEYS[n] = key
    return _ANSWER_KEYS[n]


def token_leak(toks, n=LEAK_RUN):
    """The first run of n or more tokens of a given file's code (given_code) that is in a
    solution's function body: (line, tokens in the run, solution file, function), or None."""
    key = answer_key(n)
    hashes = windows([t[0] for t in toks], n)
    for i, h in enumerate(hashes):
        if h in key:
            end = i
            while end + 1 < len(hashes) and hashes[end + 1] in key:
                end += 1
            return toks[i][2], end - i + n, *key[h]
    return None


def longest_shared_run(codes, below=4096):
    """The most tokens in a row, under `below`, that any of the given files' code shares with a
    solution's function body, and the first file that does: the detector's margin, found by
    bisection on the run's length. `codes` maps a file's name to its given_code."""
    lo, hi, where = 0, below - 1, None
    while lo < hi:
        mid = (lo + hi + 1) // 2
        hit = next((f for f, toks in codes.items() if token_leak(toks, mid)), None)
        if hit:
            lo, where = mid, hit
        else:
            hi = mid - 1
    return lo, where


# Packages the labs install that Ubuntu 22.04 (Gradescope's default image) does not have;
# packages.ubuntu.com lists each from 24.04 on.
NEWER_THAN_UBUNTU_2204 = {"libopenmesh-dev"}


def cmd_gradescope(args):
    import zipfile
    lab = find_lab(args.lab)
    if not has_solutions():
        die("gradescope needs the instructor's kit (its hidden variants)")
    out = Path(args.out or BUILD / "gradescope" / lab["id"]).resolve()
    shutil.rmtree(out, ignore_errors=True)
    staging = out / "autograder"
    source = staging / "source"
    say(f"writing the Gradescope autograder for {lab['id']} to {out}")
    # The framework and this one lab, without solutions or the instructor's own checks; its
    # hidden variants stay. Another lab's folders are left out (the build skips a lab that is
    # not there), and so are the kit's fixtures and fuzz targets.
    others = [l["id"] for l in manifest()["labs"] if l["id"] != lab["id"]]

    def keep(f):
        if (f.startswith(("solutions/", "tests/grader/hostile/", "tests/fuzz/", "tools/fixtures/"))
                or "/mutants/" in f):
            return False
        return not any(f.startswith((f"labs/{o}/", f"tests/{o}/", f"handouts/images/{o}/"))
                       or f == f"handouts/{o}.md" for o in others)

    copy_kit(source, keep)
    leaks = solution_leaks(source)
    if leaks:
        die("solution code in the autograder: " + leaks[0])
    (staging / "setup.sh").write_text(
        "#!/usr/bin/env bash\n"
        "# Gradescope runs this once on its Ubuntu image: system packages, then the build.\n"
        "set -euo pipefail\n"
        'root="${AUTOGRADER_ROOT:-/autograder}"\n'
        'cd "$root/source"\n'
        "bash tools/labs setup\n"
        "# The framework and this lab's grading build; each submission then recompiles one file.\n"
        f"bash tools/labs build cg cg-compare {prog(lab, 'graded_tests')[0]}\n")
    (staging / "run_autograder").write_text(
        "#!/usr/bin/env bash\n"
        "# Gradescope runs this per submission: take only the lab's student files from the\n"
        "# submission, grade them, and leave results/results.json.\n"
        "set -euo pipefail\n"
        'root="${AUTOGRADER_ROOT:-/autograder}"\n'
        'cd "$root/source"\n'
        'scratch=$(mktemp -d)\n'
        f'python3 tools/labs.py grade {lab["id"]} --submission "$root/submission" '
        '--format gradescope --out "$scratch"\n'
        'mkdir -p "$root/results"\n'
        'cp "$scratch/results.json" "$root/results/results.json"\n')
    for f in ("setup.sh", "run_autograder"):
        (staging / f).chmod(0o755)
    zpath = out / "autograder.zip"
    with zipfile.ZipFile(zpath, "w", zipfile.ZIP_DEFLATED) as z:
        for f in sorted(staging.rglob("*")):
            if f.is_file():
                info = zipfile.ZipInfo.from_file(f, f.relative_to(staging))
                with open(f, "rb") as fh:
                    z.writestr(info, fh.read(), zipfile.ZIP_DEFLATED)
    say(f"wrote {zpath} ({zpath.stat().st_size // 1024} KiB): upload it as the assignment's "
        "autograder; students submit their " + ", ".join(lab["student"]))
    # Gradescope's default image is Ubuntu 22.04, which lacks some of the labs' packages.
    listed = ROOT / "labs" / lab["id"] / "packages.txt"
    wanted = [w.split("#")[0].strip() for w in listed.read_text().splitlines()] if listed.exists() else []
    late = sorted(p for p in wanted if p in NEWER_THAN_UBUNTU_2204)
    if late:
        say("choose Gradescope's Ubuntu 24.04 base image for this assignment: Ubuntu 22.04 does "
            "not package " + ", ".join(late))


def cmd_refs(args):
    lab = find_lab(args.lab)
    if not has_solutions():
        die("refs needs the solutions/ folder: references come only from the solutions")
    build_targets([prog(lab, "solution_tests")[0]])
    stage = BUILD / "refs-staging" / lab["id"]
    shutil.rmtree(stage, ignore_errors=True)
    stage.mkdir(parents=True)
    stage_refs(prog(lab, "solution_tests")[1], stage)
    build_targets(["cg-compare"])
    rows = []
    for new in sorted(stage.glob("*.png")) + sorted(stage.glob("hidden/*.png")):
        rel = new.relative_to(stage)
        old = ref_home(lab["id"], rel)
        diff = new.parent / ("diff-" + new.name)
        if old.exists():
            r = subprocess.run([BUILD / "bin" / "cg-compare", old, new, "--diff", diff],
                               capture_output=True, text=True)
            verdict = r.stdout.strip().splitlines()[0] if r.stdout else r.stderr.strip()
            changed = r.returncode != 0
        else:
            verdict, changed = "new reference", True
        rows.append((str(rel), old if old.exists() else None, new,
                     diff if diff.exists() else None, verdict, changed))
    orphans = [str(p.relative_to(stage)) for p in committed_refs(lab["id"], stage)
               if not p.exists()]
    page = stage / "review.html"
    cell = lambda p: (f'<img src="{html.escape(os.path.relpath(p, stage))}">' if p else "-")
    page.write_text(
        "<!doctype html><meta charset='utf-8'><title>References: " + lab["id"] + "</title>"
        "<style>img{width:300px;image-rendering:pixelated;border:1px solid #ccc}"
        "td{vertical-align:top;padding:4px}.changed{background:#fee}</style>"
        f"<h1>{lab['id']}: committed (old) / from the solution (new) / difference</h1><table>"
        + "".join(f"<tr class='{'changed' if c else ''}'><td>{html.escape(n)}<br>"
                  f"{html.escape(v)}</td><td>{cell(o)}</td><td>{cell(w)}</td><td>{cell(d)}</td></tr>"
                  for n, o, w, d, v, c in rows)
        + "</table>" + (f"<p>Orphaned (no test makes them): {', '.join(orphans)}</p>"
                        if orphans else ""))
    for n, _, _, _, v, c in rows:
        say(f"  {'CHANGED ' if c else 'same    '} {n}: {v}")
    for n in orphans:
        say(f"  ORPHAN   {n}: committed but no test makes it")
    say(f"review page: {page}")
    mistakes = stage_mistakes(lab, stage)
    if args.accept:
        for n, _, new, _, _, c in rows:
            if c:
                ref_home(lab["id"], Path(n)).parent.mkdir(parents=True, exist_ok=True)
                shutil.copyfile(new, ref_home(lab["id"], Path(n)))
                if statistical(new):  # the converged mean and its variance go with it
                    for ext in (".exr", ".var.exr"):
                        shutil.copyfile(new.with_suffix(ext),
                                        ref_home(lab["id"], Path(n).with_suffix(ext)))
        for n in orphans:
            ref_home(lab["id"], Path(n)).unlink()
            for ext in (".exr", ".var.exr"):
                ref_home(lab["id"], Path(n).with_suffix(ext)).unlink(missing_ok=True)
        write_catalogues(lab["id"], prog(lab, "solution_tests")[1])
        say(f"accepted: {sum(r[5] for r in rows)} reference(s) written to tests/{lab['id']}/, "
            f"{len(orphans)} orphan(s) removed. Look at them before you commit.")
        # The handout shows the same pictures, and each classic mistake's picture beside them.
        pics = ROOT / "handouts" / "images" / lab["id"]
        shutil.rmtree(pics / "mistakes", ignore_errors=True)
        (pics / "mistakes").mkdir(parents=True, exist_ok=True)
        for new in stage.glob("*.png"):
            if not new.name.startswith("diff-"):
                shutil.copyfile(new, pics / new.name)
        for src, name in mistakes:
            shutil.copyfile(src, pics / "mistakes" / name)
        if mistakes:  # what the grader names when a submission's picture matches one of them
            (pics / "mistakes" / "mistakes.json").write_text(mistake_notes_text(lab["id"]),
                                                            encoding="utf-8")
        say(f"handout pictures: {pics} ({len(mistakes)} pictures of mistakes)")
    else:
        say("nothing changed in tests/; look at the review page, then rerun with --accept")


# ------------------------------------------------------------------------------------ pictures
# The handout's pictures that are not references (renders at other sizes, window screenshots,
# study plots and tables) are remade from the solution by recipes, one file per lab:
# handouts/images/LAB/pictures.txt (common/README.md, "Handout pictures").

PICTURES_FILE = "pictures.txt"
PICTURE_NAME = re.compile(r"[A-Za-z0-9][A-Za-z0-9_.-]*\.(png|csv)")
PICTURE_FORMS = ("'PICTURE: ARGS => FILE', 'PICTURE: window ARGS', "
                 "'PICTURE: not reproducible: WHY' or 'gallery: ARGS'")
# The command chooses these itself: a recipe that set them would write elsewhere or chatter.
PICTURE_OWN_FLAGS = ("--out", "--quiet", "--window", "--help")


class Recipe:
    """One line of a pictures.txt: how handout picture `name` is made. kind 'run': the
    solution's driver with `args` into a scratch folder, whose file `take` it is; 'window': the
    driver's --window with `args` under xvfb-run, the window's last frame; 'none': it cannot be
    remade, for the reason `why`."""

    def __init__(self, name, kind, args=(), take=None, why=None, line=0):
        self.name, self.kind, self.args, self.take, self.why, self.line = \
            name, kind, list(args), take, why, line

    def text(self):
        """The recipe as its line says it, less the picture's name."""
        if self.kind == "none":
            return f"not reproducible: {self.why}"
        args = shlex.join(self.args)
        return (f"window {args}".rstrip() if self.kind == "window" else
                f"{args} => {self.take}".lstrip())


def picture_recipes(root, lab_id):
    """Reads handouts/images/LAB/pictures.txt under root: (recipes, gallery arguments or None,
    problems), each problem one line naming the file and line. No file: no recipes."""
    path = root / "handouts" / "images" / lab_id / PICTURES_FILE
    shown_path = path.relative_to(root)
    recipes, gallery, problems, seen = [], None, [], {}
    if not path.is_file():
        return recipes, gallery, problems
    refs = root / "tests" / lab_id / "ref"
    for i, raw in enumerate(path.read_text(encoding="utf-8").splitlines(), 1):
        line = raw.strip()
        if not line or line.startswith("#"):
            continue
        where = f"{shown_path}:{i}"
        name, colon, rest = line.partition(":")
        name, rest = name.strip(), rest.strip()
        if not colon:
            problems.append(f"{where}: not {PICTURE_FORMS}")
            continue
        if name in seen:
            what = "gallery line" if name == "gallery" else f"recipe for {name}"
            problems.append(f"{where}: a second {what} (the first is line {seen[name]})")
            continue
        if name != "gallery" and not PICTURE_NAME.fullmatch(name):
            problems.append(f"{where}: '{name}' is not the name of a picture in this folder "
                            "(a .png or .csv, no folder)")
            continue
        if name != "gallery" and (refs / name).is_file():
            problems.append(f"{where}: {name} is the copy of tests/{lab_id}/ref/{name}, "
                            f"which tools/labs refs {lab_id} makes: no recipe here")
            continue
        if rest.startswith("not reproducible"):
            why = rest[len("not reproducible"):].lstrip(":").strip()
            if name == "gallery" or not why:
                problems.append(f"{where}: not {PICTURE_FORMS}" if name == "gallery" else
                                f"{where}: not reproducible, but no reason after the colon")
            else:
                recipes.append(Recipe(name, "none", why=why, line=i))
                seen[name] = i
            continue
        args_text, arrow, take = rest.partition("=>")
        try:
            args = shlex.split(args_text)
        except ValueError as e:
            problems.append(f"{where}: the arguments do not parse ({e})")
            continue
        kind = "run"
        if args[:1] == ["window"]:
            kind, args = "window", args[1:]
        own = next((a for a in args if a.split("=")[0] in PICTURE_OWN_FLAGS), None)
        take = take.strip()
        if own:
            problems.append(f"{where}: {own} is the command's to choose, not the recipe's"
                            + (" (write 'PICTURE: window ARGS')" if own == "--window" else ""))
        elif name == "gallery":
            if arrow or kind == "window":
                problems.append(f"{where}: 'gallery: ARGS' takes the driver's arguments only "
                                "(its picture is the lab's PICTURE in CMakeLists.txt)")
            else:
                gallery, seen[name] = args, i
        elif kind == "window" and arrow:
            problems.append(f"{where}: a window's picture is its last frame: no '=> FILE'")
        elif kind == "run" and not arrow:
            problems.append(f"{where}: no '=> FILE' saying which of the driver's files it is")
        elif kind == "run" and not PICTURE_NAME.fullmatch(take):
            problems.append(f"{where}: '{take}' is not a file the driver writes (a .png or .csv "
                            "in its --out folder)")
        elif kind == "run" and Path(take).suffix != Path(name).suffix:
            problems.append(f"{where}: {name} cannot be the driver's {take}")
        elif kind == "window" and not name.endswith(".png"):
            problems.append(f"{where}: a window's last frame is a .png, not {name}")
        else:
            recipes.append(Recipe(name, kind, args, take if kind == "run" else None, line=i))
            seen[name] = i
    return recipes, gallery, problems


def lab_recipes(root, lab_id):
    """picture_recipes, or the command stops at the first problem (one line, exit 1)."""
    recipes, gallery, problems = picture_recipes(root, lab_id)
    if problems:
        die(problems[0])
    return recipes, gallery


def reference_copies(root, lab_id):
    """The handout's pictures that are copies of references (tools/labs refs --accept)."""
    pics = root / "handouts" / "images" / lab_id
    return sorted(p.name for p in pics.glob("*.png")
                  if (root / "tests" / lab_id / "ref" / p.name).is_file())


def make_pictures(lab, recipes, stage):
    """Runs each recipe's driver once per distinct argument list (a study run gives all its
    plots) into stage/runs/; returns {picture: (made file or None, why not)}."""
    exe = prog(lab, "solution_run")[1]
    runs, made = {}, {}
    xvfb = shutil.which("xvfb-run")
    for r in recipes:
        if r.kind == "none":
            made[r.name] = (None, f"not reproducible: {r.why}")
            continue
        key = (r.kind, tuple(r.args))
        if key not in runs:
            work = stage / "runs" / str(len(runs) + 1)
            work.mkdir(parents=True)
            cmd = [str(exe), "--quiet", "--out", str(work / "out")] + r.args
            env = dict(os.environ)
            if r.kind == "window":
                if not xvfb:
                    runs[key] = (work, "xvfb-run is missing (install xvfb and xauth, or run "
                                 "tools/labs setup)")
                    continue
                # As the window tests do (common/cmake/WindowSmoke.cmake), with the overlay
                # shown: the handout's screenshot has it.
                cmd = [xvfb, "-a", "-s", "-screen 0 1280x1024x24"] + cmd + ["--window"]
                env.update(CG_VIEWER_CLOSE_AFTER_FRAMES="3",
                           CG_VIEWER_SCREENSHOT=str(work / "window.png"))
            say(f"  $ {'xvfb-run ' if r.kind == 'window' else ''}bin/{exe.name} "
                f"{shlex.join(r.args)}".rstrip())
            start = time.time()
            p = subprocess.run(cmd, cwd=ROOT, env=env, capture_output=True, text=True)
            took = time.time() - start
            why = None
            if p.returncode != 0:
                last = (p.stderr.strip().splitlines() or ["no message"])[-1]
                why = f"the driver exited {p.returncode} after {took:.1f} s: {last}"
            (work / "took.txt").write_text(f"{took:.1f}\n")
            runs[key] = (work, why)
        work, why = runs[key]
        if why:
            made[r.name] = (None, f"not reproducible: {why}")
            continue
        src = work / "window.png" if r.kind == "window" else work / "out" / r.take
        if not src.is_file():
            made[r.name] = (None, "not reproducible: the driver wrote no "
                            + ("screenshot" if r.kind == "window" else r.take))
            continue
        shutil.copyfile(src, stage / r.name)
        made[r.name] = (stage / r.name, None)
    return made


def picture_verdict(old, new, diff):
    """(identical?, words): the regenerated picture against the committed one, pixel by pixel
    (cg-compare with no tolerance) or line by line for a table."""
    if not old.exists():
        return False, "new: no committed picture"
    if old.suffix == ".csv":
        a = old.read_text(encoding="utf-8").splitlines()
        b = new.read_text(encoding="utf-8").splitlines()
        if a == b:
            return True, "identical"
        n = sum(x != y for x, y in zip(a, b)) + abs(len(a) - len(b))
        return False, f"differs in {n} of {max(len(a), len(b))} lines"
    r = subprocess.run([BUILD / "bin" / "cg-compare", "--fail", "0", "--fraction", "0",
                        "--cap", "0", old, new, "--diff", diff], capture_output=True, text=True)
    if r.returncode == 0:
        return True, "identical"
    said = (r.stdout.strip() or r.stderr.strip()).splitlines()[0]
    m = re.search(r"differs in ([\d.]+%) of pixels.*largest error ([\d.]+) at \((\d+, \d+)\)",
                  said)
    if m:
        return False, (f"differs in {m.group(1)} of pixels, largest error {m.group(2)} "
                       f"at ({m.group(3)})")
    m = re.search(r"size differs: (\S+) \(output\) vs (\S+) \(reference\)", said)
    if m:
        return False, f"differs in size: {m.group(1)} regenerated, {m.group(2)} committed"
    return False, "differs: " + said.split(": ", 1)[-1]


def pictures_page(lab, rows, stage, copies):
    """stage/index.html: each picture's recipe and verdict, committed / regenerated /
    difference side by side."""
    def cell(p):
        if p is None or not p.exists():
            return "<td>-</td>"
        src = html.escape(os.path.relpath(p, stage))
        if p.suffix == ".csv":
            return f'<td><a href="{src}">{html.escape(p.name)}</a></td>'
        return f'<td><a href="{src}"><img src="{src}"></a></td>'
    body = "".join(
        f"<tr class='{status}'><td><b>{html.escape(r.name)}</b><br><code>"
        f"{html.escape(r.text())}</code><br>{html.escape(words)}</td>"
        + cell(old) + cell(new) + cell(diff) + "</tr>"
        for r, old, new, diff, status, words in rows)
    lab_id = html.escape(lab["id"])
    (stage / "index.html").write_text(
        f"<!doctype html><meta charset='utf-8'><title>Pictures: {lab_id}</title>"
        "<style>body{font-family:sans-serif;margin:1.5em}img{width:300px;border:1px solid #ccc}"
        "td{vertical-align:top;padding:4px;max-width:320px}code{font-size:90%}"
        ".differs{background:#fff4e0}.missing{background:#fee}</style>"
        f"<h1>{lab_id}: the handout's pictures remade from the solution</h1>"
        f"<p>From handouts/images/{lab_id}/{PICTURES_FILE}. Not here: "
        f"{len(copies)} reference(s) ({html.escape(', '.join(copies)) or 'none'}), which "
        f"<code>tools/labs refs {lab_id}</code> remakes.</p>"
        "<table><tr><th>picture, recipe, verdict</th><th>committed</th><th>regenerated</th>"
        f"<th>difference</th></tr>{body}</table>\n", encoding="utf-8")


def cmd_pictures(args):
    """Remakes the handout's pictures that are not references, from the solution's driver, by
    each lab's recipes (handouts/images/LAB/pictures.txt), into build/pictures/LAB/ with a
    review page; --accept copies those that changed over the committed ones."""
    labs = [find_lab(args.lab)] if args.lab else \
        sorted(manifest()["labs"], key=lambda l: l["number"])
    if not has_solutions():
        die("pictures needs the solutions/ folder: the handout's pictures come from the solutions")
    plans = [(lab, lab_recipes(ROOT, lab["id"])[0]) for lab in labs]  # bad input stops here
    build_targets([prog(lab, "solution_run")[0] for lab, r in plans if r] + ["cg-compare"])
    top = BUILD / "pictures"
    summary, failed, accepted = [], 0, 0
    for lab, recipes in plans:
        stage = top / lab["id"]
        shutil.rmtree(stage, ignore_errors=True)
        stage.mkdir(parents=True)
        copies = reference_copies(ROOT, lab["id"])
        if not recipes:
            say(f"{lab['id']}: no {PICTURES_FILE}; its {len(copies)} picture(s) are references' "
                f"copies, which tools/labs refs {lab['id']} remakes")
            summary.append((lab, 0, 0, 0))
            continue
        say(f"{lab['id']}: {len(recipes)} picture(s) from the solution's driver")
        start = time.time()
        made = make_pictures(lab, recipes, stage)
        rows, counts = [], {"identical": 0, "differs": 0, "missing": 0}
        for r in recipes:
            old = ROOT / "handouts" / "images" / lab["id"] / r.name
            new, why = made[r.name]
            diff = stage / ("diff-" + r.name)
            if new is None:
                status, words = "missing", why
                failed += r.kind != "none"  # a declared one is known; a failed run is not
            else:
                same, words = picture_verdict(old, new, diff)
                status = "identical" if same else "differs"
            counts[status] += 1
            rows.append((r, old if old.exists() else None, new, diff if diff.exists() else None,
                         status, words))
            say(f"  {r.name}: {words}")
        pictures_page(lab, rows, stage, copies)
        say(f"  {counts['identical']} identical, {counts['differs']} differ, {counts['missing']} "
            f"not reproducible ({time.time() - start:.0f} s); review page: {stage / 'index.html'}")
        summary.append((lab, counts["identical"], counts["differs"], counts["missing"]))
        if args.accept:
            for r, old, new, diff, status, words in rows:
                if status == "differs":
                    shutil.copyfile(new, ROOT / "handouts" / "images" / lab["id"] / r.name)
                    accepted += 1
    if len(labs) > 1:
        (top / "index.html").write_text(
            "<!doctype html><meta charset='utf-8'><title>The handouts' pictures</title>"
            "<style>body{font-family:sans-serif;margin:1.5em}td{padding:2px 10px}</style>"
            "<h1>The handouts' pictures remade from the solutions</h1><table><tr><th>lab</th>"
            "<th>identical</th><th>differ</th><th>not reproducible</th></tr>"
            + "".join(f"<tr><td>" + (f"<a href='{l['id']}/index.html'>{l['id']}</a>"
                                     if i + d + m else f"{l['id']} (references only)")
                      + f"</td><td>{i}</td><td>{d}</td><td>{m}</td></tr>"
                      for l, i, d, m in summary) + "</table>\n", encoding="utf-8")
        say(f"every lab: {sum(s[1] for s in summary)} identical, {sum(s[2] for s in summary)} "
            f"differ, {sum(s[3] for s in summary)} not reproducible; {top / 'index.html'}")
    if args.accept:
        say(f"accepted: {accepted} picture(s) written to handouts/images/. Look at them before "
            "you commit.")
    else:
        say("nothing changed in handouts/; look at the review page, then rerun with --accept")
    if failed:
        die(f"{failed} recipe(s) did not run (see above)")


def statistical(png):
    """A converged Monte Carlo reference: its preview PNG has the mean (.exr) beside it."""
    return png.with_suffix(".exr").exists()


def cmd_calibrate(args):
    """Runs the solution's tests and each mutant's catching test at other seeds
    (CG_CALIBRATION_SEED, read by labs whose tests are statistical): the thresholds must hold
    for the solution at every seed and catch every mutant at every seed."""
    lab = find_lab(args.lab)
    if not has_solutions():
        die("calibrate needs the solutions/ folder and the mutants")
    patches = sorted((ROOT / "tests" / lab["id"] / "mutants").glob("*.patch"))
    mutants = []
    for p in patches:
        try:
            head, _ = mutant_header(p)
        except MutantError as e:
            die(str(e))
        mutants.append((p.stem, mutant_target(lab, p.stem), head["Caught-by"]))
    build_targets([prog(lab, "solution_tests")[0]] + [m[1] for m in mutants])
    for name in [m[0] for m in mutants]:
        if mutant_not_applying(lab["id"], name):
            die(mutant_not_applying(lab["id"], name))
    failures, caught = {}, {m[0]: 0 for m in mutants}
    for seed in range(1, args.seeds + 1):
        env = {"CG_CALIBRATION_SEED": str(seed)}
        res, _, err = gtest_results(prog(lab, "solution_tests")[1], env)
        if res is None:
            die(f"the solution's tests crashed at seed {seed}: {err}")
        for name, f in res.items():
            if f is not None:
                failures.setdefault(name, []).append((seed, f.strip().splitlines()[-1][:160]))
        for name, target, test in mutants:
            r, _, _ = gtest_results(mutant_program(lab, name)[1], env, gtest_filter=test)
            caught[name] += bool(r) and r.get(test) is not None
    say(f"{lab['id']} at {args.seeds} more seeds:")
    say(f"  the solution: {len(failures)} test(s) failed at some seed")
    for name, fs in sorted(failures.items()):
        say(f"    {name}: {len(fs)} of {args.seeds} seeds, e.g. seed {fs[0][0]}: {fs[0][1]}")
    for name, _, test in mutants:
        say(f"  mutant {name}: caught by {test} at {caught[name]} of {args.seeds} seeds")
    ok = not failures and all(c == args.seeds for c in caught.values())
    sys.exit(0 if ok else 1)


def ref_home(lab_id, rel):
    """Where a staged reference lives: x.png in tests/LAB/ref, hidden/x.png in hidden/ref."""
    base = ROOT / "tests" / lab_id
    return (base / "hidden" / "ref" / rel.name) if rel.parts[0] == "hidden" else \
        (base / "ref" / rel.name)


def committed_refs(lab_id, stage):
    """The staged path each committed reference would have."""
    base = ROOT / "tests" / lab_id
    return [stage / p.name for p in (base / "ref").glob("*.png")] + \
        [stage / "hidden" / p.name for p in (base / "hidden" / "ref").glob("*.png")]


def stage_mistakes(lab, stage):
    """Renders the image tests through each mutant; keeps the pictures that differ from the
    solution's, named <mutant>-<reference>.png, for the handout's 'common mistakes'."""
    patches = sorted((ROOT / "tests" / lab["id"] / "mutants").glob("*.patch"))
    targets = [mutant_target(lab, p.stem) for p in patches]
    if not targets:
        return []
    build_targets(targets)
    kept = []
    for patch, target in zip(patches, targets):
        if mutant_not_applying(lab["id"], patch.stem):  # the build said so, in one line
            say(f"  no pictures of {patch.stem}: " + mutant_not_applying(lab["id"], patch.stem))
            continue
        mstage = stage / "mutants" / patch.stem
        shutil.rmtree(mstage, ignore_errors=True)
        mstage.mkdir(parents=True)
        stage_refs(mutant_program(lab, patch.stem)[1], mstage, must_pass=False)
        for pic in sorted(mstage.glob("*.png")):
            r = subprocess.run([BUILD / "bin" / "cg-compare", stage / pic.name, pic],
                               capture_output=True, text=True)
            if r.returncode == 1:
                kept.append((pic, f"{patch.stem}-{pic.name}"))
    say(f"pictures of mistakes: {len(kept)} from {len(patches)} mutants in {stage / 'mutants'}")
    return kept


def stage_refs(binary, stage, must_pass=True, quick=False):
    env = dict(os.environ, CG_REFS_OUT=str(stage), CG_TEST_OUT=str(stage / "test-output"))
    if quick:  # converged references at the test's sample count (cg/testing.h)
        env["CG_REFS_QUICK"] = "1"
    r = subprocess.run([str(binary), "--gtest_filter=Images.*:Hidden.*"], env=env,
                       capture_output=True, text=True)
    if r.returncode != 0 and must_pass:
        sys.stdout.write(r.stdout[-4000:])
        die("the solution failed while making references (output above)")


def image_catalogue(binary):
    """Every image check the solution's tests make, with what decides its verdict (the grader's
    catalogue; grade.py, judge_images): {"visible": {test: [check]}, "hidden": {...}}. One run
    of every test with the references staged (not compared) at the tests' own sample counts."""
    with tempfile.TemporaryDirectory() as tmp:
        lines = Path(tmp) / "checks.jsonl"
        env = dict(os.environ, CG_REFS_OUT=str(Path(tmp) / "stage"), CG_REFS_QUICK="1",
                   CG_CHECKS_OUT=str(lines), CG_TEST_OUT=str(Path(tmp) / "out"), CG_QUIET="1")
        (Path(tmp) / "stage").mkdir()
        subprocess.run([str(binary)], env=env, capture_output=True, text=True, timeout=600)
        cat = {"visible": {}, "hidden": {}}
        for line in (lines.read_text(encoding="utf-8").splitlines() if lines.exists() else []):
            c = json.loads(line)
            test = c.pop("test")
            side = "hidden" if "/hidden/" in c["ref"] or test.startswith("Hidden.") else "visible"
            cat[side].setdefault(test, [])
            if c not in cat[side][test]:
                cat[side][test].append(c)
    return cat


def catalogue_home(lab_id, side):
    base = ROOT / "tests" / lab_id
    return base / "hidden" / "checks.json" if side == "hidden" else base / "checks.json"


def catalogue_text(checks):
    return json.dumps(dict(sorted(checks.items())), indent=1, ensure_ascii=False) + "\n"


def catalogue_problems(lab_id, binary):
    """How the committed catalogues differ from the solution's image checks."""
    problems = []
    for side, checks in image_catalogue(binary).items():
        home = catalogue_home(lab_id, side)
        have = home.read_text(encoding="utf-8") if home.exists() else None
        if not checks and have is None:
            continue
        if have != catalogue_text(checks):
            problems.append(f"{home.relative_to(ROOT)}: not the solution's image checks "
                            f"(tools/labs refs {lab_id} --accept rewrites it)")
    return problems


def mistake_notes(lab_id):
    """What the grader says when a picture matches a mistake's picture: each mutant's 'Mutant:'
    line (what the mistake is, in the words of the one who planted it). Kept beside the
    pictures in handouts/images/<lab>/mistakes/mistakes.json, which the student release has
    (the mutants it has not)."""
    notes = {}
    for patch in sorted((ROOT / "tests" / lab_id / "mutants").glob("*.patch")):
        says = next((line.split(": ", 1)[1].strip()
                     for line in patch.read_text(encoding="utf-8").splitlines()[:5]
                     if line.startswith("Mutant: ")), patch.stem)
        notes[patch.stem] = says
    return notes


def mistake_notes_text(lab_id):
    return json.dumps(mistake_notes(lab_id), indent=1, sort_keys=True, ensure_ascii=False) + "\n"


def mistake_problems(lab_id):
    """How the committed mistakes.json differs from the mutants' headers."""
    home = ROOT / "handouts" / "images" / lab_id / "mistakes" / "mistakes.json"
    if not any(home.parent.glob("*.png")):
        return []
    have = home.read_text(encoding="utf-8") if home.exists() else None
    if have != mistake_notes_text(lab_id):
        return [f"{home.relative_to(ROOT)}: not what the mutants' headers say (tools/labs refs "
                f"{lab_id} --accept rewrites it)"]
    return []


def write_catalogues(lab_id, binary):
    for side, checks in image_catalogue(binary).items():
        home = catalogue_home(lab_id, side)
        if checks:
            home.write_text(catalogue_text(checks), encoding="utf-8")
        else:
            home.unlink(missing_ok=True)


# ------------------------------------------------------------------------------------ mutants
# A mutant is tests/LAB/mutants/NAME.patch: a header of "Key: value" lines, then a unified diff
# against one solution file (common/README.md, "Mutants"). The build applies it
# (common/cmake/ApplyMutant.cmake); its meta-check reads the header when it runs.

class MutantError(Exception):
    """A malformed mutant: one line, naming the patch."""


def split_patch(text):
    """(header lines, diff): the diff starts at the first '--- ' line."""
    lines = text.splitlines(keepends=True)
    start = next((i for i, l in enumerate(lines) if l.startswith("--- ")), len(lines))
    return lines[:start], "".join(lines[start:])


def patch_header(text):
    """The 'Key: value' lines before a patch's diff (a mutant's or a hostile change's; blank
    lines skipped): ({key: value}, diff, [(line number, a line that is not 'Key: value')])."""
    head_lines, diff = split_patch(text)
    head, bad = {}, []
    for i, line in enumerate(head_lines, 1):
        if not line.strip():
            continue
        key, sep, value = line.rstrip("\n").partition(": ")
        if not sep or not value.strip():
            bad.append((i, line.strip()))
        else:
            head[key] = value.strip()
    return head, diff, bad


def mutant_header(patch):
    """A mutant's header and diff: ({"Mutant": ..., "Caught-by": ..., "Expect": ...}, diff).
    Caught-by (Suite.Test) and Expect (the words its failure must say) are required."""
    rel = shown(patch)
    try:
        head, diff, bad = patch_header(patch.read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError) as e:
        raise MutantError(f"{rel}: cannot read it ({e})")
    if bad:
        raise MutantError(f"{rel}:{bad[0][0]}: not a 'Key: value' header line: {bad[0][1][:60]}")
    if not re.fullmatch(r"\w+\.\w+", head.get("Caught-by", "")):
        raise MutantError(f"{rel}: needs a 'Caught-by: Suite.Test' line before the diff")
    if not head.get("Expect"):
        raise MutantError(f"{rel}: needs an 'Expect: words' line (what the failure must say)")
    if not diff_target(diff) or "\n@@ " not in diff:
        raise MutantError(f"{rel}: no unified diff ('--- a/FILE', '+++ b/FILE', '@@') after "
                          "the header")
    return head, diff


def diff_target(diff):
    """The file a diff changes, by name: '+++ b/durer.cpp' gives durer.cpp."""
    m = re.search(r"^\+\+\+ (?:b/)?([^\t\n ]+)", diff, re.M)
    return Path(m.group(1)).name if m else None


def mutant_program(lab, stem):
    """(target, path) of a mutant's tests, as the build's manifest names them; a patch the
    build has not seen yet (new since cmake last ran) has none: then the build is configured
    again, which registers it."""
    if stem not in lab.get("mutants", {}):
        if run(["cmake", BUILD], stdout=subprocess.DEVNULL) != 0:
            die("cmake could not reconfigure the build (see the messages above)")
        lab = find_lab(lab["id"])
    if stem not in lab.get("mutants", {}):
        die(f"{lab['id']}: the build's labs.json has no mutant '{stem}' "
            f"(is tests/{lab['id']}/mutants/{stem}.patch there?)")
    return lab["mutants"][stem]["target"], BUILD / lab["mutants"][stem]["binary"]


def mutant_target(lab, stem):
    return mutant_program(lab, stem)[0]


def mutant_not_applying(lab_id, stem, built=None):
    """The build's one line when tests/LAB/mutants/STEM.patch did not apply, else None."""
    stamp = Path(built or BUILD / "mutants" / lab_id / stem) / "does-not-apply.txt"
    return stamp.read_text(encoding="utf-8").strip() if stamp.exists() else None


def shown(path):
    """A path as messages show it: from the kit's root when it is inside."""
    path = Path(path).resolve()
    return str(path.relative_to(ROOT)) if path.is_relative_to(ROOT) else str(path)


def cmd_mutant(args):
    """Writes tests/LAB/mutants/NAME.patch from an edited copy of a solution file (--from), or
    remakes it against the solution as it is now (--refresh: the old patch applied with fuzz).
    The header of an existing patch is kept unless a flag replaces a line of it."""
    lab = find_lab(args.lab)
    if not has_solutions():
        die("mutant needs the solutions/ folder: a mutant is a diff against a solution")
    if not re.fullmatch(r"[a-z0-9][a-z0-9-]*", args.name):
        die(f"'{args.name}': a mutant's name is lower-case words joined by '-' "
            "(x-not-flipped); it names the CTest test meta.LAB.mutant.NAME")
    patch = ROOT / "tests" / lab["id"] / "mutants" / f"{args.name}.patch"
    head, old_diff = {}, ""
    if patch.exists():
        head, old_diff, _ = patch_header(patch.read_text(encoding="utf-8"))
    with tempfile.TemporaryDirectory() as tmp:
        if args.refresh:
            target = diff_target(old_diff)
            if not target:
                die(f"{shown(patch)}: nothing to refresh (no such patch, or no diff in it); "
                    "make it with --from an edited copy of the solution file")
            solution = ROOT / "solutions" / lab["id"] / target
            edited = Path(tmp) / target
            r = subprocess.run(["patch", "--quiet", "--force", "--batch", "-o", edited,
                                "-r", Path(tmp) / "rejects", solution, patch],
                               capture_output=True, text=True)
            if r.returncode != 0:
                die(f"{shown(patch)}: does not apply to {shown(solution)} even with fuzz; edit "
                    f"a copy of {shown(solution)} and run tools/labs mutant {lab['id']} "
                    f"{args.name} --from COPY")
        else:
            edited = Path(args.from_file)
            target = args.file or edited.name
            if not edited.is_file():
                die(f"--from {edited}: no such file")
            if target not in lab["student"]:
                die(f"--from {edited}: which solution file is it a copy of? Its name is not one "
                    f"of {lab['id']}'s student files ({', '.join(lab['student'])}); say which "
                    "with --file NAME")
            solution = ROOT / "solutions" / lab["id"] / target
        r = subprocess.run(["diff", "-u", "--label", f"a/{target}", "--label", f"b/{target}",
                            solution, edited], capture_output=True, text=True)
    if r.returncode == 0:
        die(f"{edited} is the same as {shown(solution)}: a mutant changes it (one mistake)")
    if r.returncode != 1:
        die(f"diff failed on {edited}: {r.stderr.strip()}")
    diff = r.stdout
    for key, value in (("Mutant", args.what), ("Caught-by", args.caught_by),
                       ("Expect", args.expect)):
        if value:
            head[key] = value
    asks = {"Mutant": "the mistake, in a few words",
            "Caught-by": "the test that must catch it, Suite.Test",
            "Expect": "words its failure message must say"}
    missing = [k for k in asks if not head.get(k)]
    if missing and sys.stdin.isatty():
        for key in missing:
            head[key] = input(f"{key} ({asks[key]}): ").strip()
        missing = [k for k in asks if not head.get(k)]
    if missing:
        flags = {"Mutant": "--what", "Caught-by": "--caught-by", "Expect": "--expect"}
        die(f"{shown(patch)}: a new mutant needs its header: give "
            + ", ".join(f"{flags[k]} ({asks[k]})" for k in missing))
    text = "".join(f"{k}: {head[k]}\n" for k in asks) + "".join(
        f"{k}: {v}\n" for k, v in head.items() if k not in asks) + "\n" + diff
    patch.parent.mkdir(parents=True, exist_ok=True)
    old = patch.read_text(encoding="utf-8") if patch.exists() else None
    patch.write_text(text, encoding="utf-8")
    try:
        mutant_header(patch)
    except MutantError as e:
        if old is None:
            patch.unlink()
        else:
            patch.write_text(old, encoding="utf-8")
        die(str(e) + " (the patch was left as it was)")
    hunks = diff.count("\n@@ ")
    notes = ROOT / "handouts" / "images" / lab["id"] / "mistakes" / "mistakes.json"
    if notes.exists() and notes.read_text(encoding="utf-8") != mistake_notes_text(lab["id"]):
        # What the grader says of a matched picture is the header's words: kept in step here.
        # A new picture of the mistake is `tools/labs refs --accept`'s to make (and to look at).
        notes.write_text(mistake_notes_text(lab["id"]), encoding="utf-8")
        say(f"wrote {shown(notes)} (the mistakes' words; a picture of a new one comes from "
            f"tools/labs refs {lab['id']} --accept)")
    say(("unchanged: " if text == old else "wrote ") + f"{shown(patch)}: {hunks} hunk(s) "
        f"against solutions/{lab['id']}/{target}, caught by {head['Caught-by']} saying "
        f"'{head['Expect']}'")
    say(f"check it: tools/labs build {mutant_target(lab, args.name)} && ctest --test-dir build "
        f"-R '^meta\\.{lab['id']}\\.mutant\\.{args.name}$' --output-on-failure")


# ------------------------------------------------------------------------------------ meta

def gtest_results(binary, extra_env=None, gtest_filter=None):
    """Runs a GoogleTest binary; returns {Suite.Test: failure text or None}, exit code."""
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "r.json"
        cmd = [str(binary), f"--gtest_output=json:{out}"]
        if gtest_filter:
            cmd.append(f"--gtest_filter={gtest_filter}")
        env = dict(os.environ, **(extra_env or {}))
        r = subprocess.run(cmd, env=env, capture_output=True, text=True, timeout=300)
        if not out.exists():
            return None, r.returncode, (r.stdout + r.stderr)[-3000:]
        data = json.loads(out.read_text(encoding="utf-8"))
    results = {}
    for suite in data.get("testsuites", []):
        for t in suite.get("testsuite", []):
            name = f"{suite['name']}.{t['name']}"
            fails = t.get("failures", [])
            results[name] = ("\n".join(grader.gtest_text(f.get("failure", "")) for f in fails)
                             if fails else None)
    return results, r.returncode, ""


# What a reason a student reads must never hold (GoogleTest's own words, the grader's folders).
SCAFFOLDING = ("Value of:", "evaluates to", "Which is:", "Expected equality", "grade-src/")


def write_meta(args, check, name, ok, detail, checks=1):
    d = BUILD / "meta"
    d.mkdir(parents=True, exist_ok=True)
    (d / f"{check}.{name.replace('/', '.')}.json").write_text(json.dumps(
        {"check": check, "name": name, "ok": ok, "detail": detail, "checks": checks}))
    print(("PASS " if ok else "FAIL ") + f"{check} {name}: {detail}")
    sys.exit(0 if ok else 1)


def meta_starter(args):
    """Every graded test of the untouched starter fails with 'not implemented: FUNCTION
    (file:line)'."""
    res, rc, err = gtest_results(args.binary)
    if res is None:
        write_meta(args, "starter", args.lab, False, f"the starter's tests crashed: {err}")
    bad = [n for n, f in res.items() if f is None or "not implemented: " not in f]
    for n in bad:
        why = "passes on the untouched starter" if res[n] is None else \
            "fails, but not with 'not implemented': " + res[n].strip().splitlines()[-1][:200]
        print(f"  {n}: {why}")
    write_meta(args, "starter", args.lab, not bad and len(res) > 0,
               f"{len(res) - len(bad)} of {len(res)} graded tests fail with "
               "'not implemented: FUNCTION (file:line)'", checks=len(res))


def meta_mutant(args):
    """One mutant (tests/LAB/mutants/NAME.patch) fails the test its header names, saying its
    words."""
    if args.self_test:
        meta_mutant_planted(args)
    patch = Path(args.patch)
    ok, detail = mutant_verdict(args.lab, patch, Path(args.built), args.binary)
    write_meta(args, "mutants", f"{args.lab}/{patch.stem}", ok, detail)


def meta_refs(args):
    """The solution re-renders every committed reference (a converged one is present with its
    variance), and the catalogues and mistakes.json are in step."""
    stage = Path(args.stage)
    shutil.rmtree(stage, ignore_errors=True)
    stage.mkdir(parents=True)
    stage_refs(args.binary, stage, quick=True)
    made = sorted(p.relative_to(stage) for p in stage.glob("**/*.png"))
    committed = sorted(p.relative_to(stage) for p in committed_refs(args.lab, stage))
    problems = [f"{n}: made by a test but not committed" for n in made if n not in committed]
    problems += [f"{n}: committed but no test makes it" for n in committed if n not in made]
    converged = 0
    for n in made:
        if statistical(stage / n):
            # A converged reference is not re-rendered here (minutes): the solution's own
            # z-test against it is its drift check. Its mean and variance must be there.
            converged += 1
            for ext in (".exr", ".var.exr"):
                if not ref_home(args.lab, n.with_suffix(ext)).exists():
                    problems.append(f"{n.with_suffix(ext)}: missing beside {n}")
        elif n in committed:
            r = subprocess.run([args.compare, ref_home(args.lab, n), stage / n],
                               capture_output=True, text=True)
            if r.returncode != 0:
                problems.append(f"{n}: drifted from the solution: {r.stdout.strip()}")
    problems += catalogue_problems(args.lab, args.binary) + mistake_problems(args.lab)
    for p in problems:
        print("  " + p)
    write_meta(args, "references", args.lab, not problems and bool(made),
               f"{len(made) - converged} reference(s) re-rendered from the solution"
               + (f", {converged} converged one(s) present" if converged else "")
               + f", {len(problems)} problem(s)", checks=len(made))


# A check belongs to the last task it needs: depends_on names earlier tasks only, so that a
# student who writes the tasks in order earns each task's points when that task is done. These
# labs still grade some checks under a task earlier than one they need (pictures drawn through
# the whole pipeline); they are known debt, listed so that no other lab adds any.
FORWARD_DEPENDENCY_DEBT = {"02-clock-scene", "03-durer", "04-corner-cutting", "06-scene-graph-3d",
                           "13-camera", "15-raycast-raster", "16-opengl"}


def task_order(task_id):
    return tuple(int(x) if x.isdigit() else x for x in task_id.split("."))


def forward_dependencies(rubric):
    """Each rubric entry that depends on a later task than its own, with those tasks."""
    found = []
    for t in rubric["tasks"]:
        deps = t.get("depends_on") or []
        ids = deps if isinstance(deps, list) else [d for v in deps.values() for d in v]
        later = sorted({d for d in ids if task_order(d) > task_order(t["id"])}, key=task_order)
        if later:
            found.append(f"rubric entry {t['id']} ({t['title']}) depends on later task(s) "
                         f"{', '.join(later)}: move those checks to the last task they need")
    return found


def meta_rubric(args):
    """The rubric is well formed, covers every graded test exactly once, and no entry depends
    on a later task (FORWARD_DEPENDENCY_DEBT aside)."""
    try:
        rubric = grader.load_rubric(args.lab)
    except grader.RubricError as e:
        write_meta(args, "rubric", args.lab, False, str(e))
    tests = grader.list_tests(args.binary)
    problems = grader.rubric_problems(rubric, tests)
    if args.lab not in FORWARD_DEPENDENCY_DEBT:
        problems += forward_dependencies(rubric)
    for p in problems:
        print("  " + p)
    write_meta(args, "rubric", args.lab, not problems,
               f"{len(tests)} tests in {len(rubric['tasks'])} rubric entries, "
               f"{len(problems)} problem(s)", checks=len(tests))


def batch_submissions(lab, dest, full):
    """Folders of submissions for the batch check: the solution, the starter, three copies of
    the solution with small edits (comments added; the layout changed; `const` dropped), which the similarity list must call much alike, a hostile one; with `full` also every mutant and every hostile change of
    the lab. Returns {folder name: what its report must show}: "full", "zero", "less"
    (below full), or ("hostile", header)."""
    dest = Path(dest)
    shutil.rmtree(dest, ignore_errors=True)
    want = {}

    def make(name, files, expect):
        (dest / name).mkdir(parents=True)
        for f, text in files.items():
            (dest / name / f).write_text(text, encoding="utf-8")
        want[name] = expect

    sol = {f: (ROOT / "solutions" / lab["id"] / f).read_text(encoding="utf-8")
           for f in lab["student"]}
    make("solution", sol, "full")
    make("starter", {f: (ROOT / "labs" / lab["id"] / f).read_text(encoding="utf-8")
                     for f in lab["student"]}, "zero")
    make("copy-commented", {f: "".join(l + ("  // my own\n" if l.rstrip().endswith(";") else "\n")
                                       for l in s.splitlines()) for f, s in sol.items()}, "full")
    make("copy-reflowed", {f: "\n".join(re.sub(r"^( +)", lambda m: "\t" * (len(m.group(1)) // 4),
                                               l) for l in s.splitlines()) + "\n\n"
                           for f, s in sol.items()}, "full")
    # `const` dropped from local values (never a reference: a temporary would not bind), as a
    # copier disguises a file for free.
    make("copy-unconst", {f: "\n".join(re.sub(r"^(\s{4,})const ([^&=;()]*\s\w+\s*=)", r"\1\2",
                                              l) for l in s.splitlines()) + "\n"
                          for f, s in sol.items()}, "full")

    def patched(patch):
        with tempfile.TemporaryDirectory() as tmp:
            for f, s in sol.items():
                (Path(tmp) / f).write_text(s, encoding="utf-8")
            target = diff_target(split_patch(patch.read_text(encoding="utf-8"))[1])
            r = subprocess.run(["patch", "--quiet", "--force", str(Path(tmp) / target),
                                str(patch)], capture_output=True, text=True)
            if r.returncode != 0:
                die(f"{shown(patch)} does not apply: {r.stdout.strip()}")
            return {f: (Path(tmp) / f).read_text(encoding="utf-8") for f in sol}

    hostile = sorted((ROOT / "tests" / "grader" / "hostile" / lab["id"]).glob("*.patch"))
    if not full:
        hostile = [h for h in hostile if h.stem == "overwrites-reference"]
    for h in hostile:
        make(f"hostile-{h.stem}", patched(h), ("hostile", hostile_header(h)))
    for m in sorted((ROOT / "tests" / lab["id"] / "mutants").glob("*.patch")) if full else []:
        make(f"mutant-{m.stem}", patched(m), "less")
    return want


def meta_batch(args):
    """Grades a class at once (tools/labs grade LAB --submissions DIR) and holds the gradebook
    to what each submission must score: no submission's score moved by another's (a hostile one
    writing over a reference), the copies listed as alike, and a rerun regrading none."""
    import batch
    import csv
    lab = find_lab(args.lab)
    work = Path(args.out)
    want = batch_submissions(lab, work / "submissions", args.full)
    out = work / "graded"
    shutil.rmtree(out, ignore_errors=True)
    problems = []
    runs = []
    for attempt in ("first", "rerun"):
        start = time.time()
        r = subprocess.run([sys.executable, ROOT / "tools" / "labs.py", "grade", lab["id"],
                            "--submissions", work / "submissions", "--out", out],
                           capture_output=True, text=True)
        runs.append((time.time() - start, r.stdout))
        if r.returncode != 0:
            write_meta(args, "batch", lab["id"], False, f"the {attempt} batch failed: "
                       + (r.stdout + r.stderr)[-600:])
    print(runs[0][1][-1500:])
    if "0 graded, " + str(len(want)) + " unchanged" not in runs[1][1]:
        problems.append("the rerun regraded unchanged submissions: " + runs[1][1][-300:])
    with open(out / "gradebook.csv", encoding="utf-8") as f:
        rows = {row["submission"]: row for row in csv.DictReader(f)}
    if sorted(rows) != sorted(want):
        problems.append(f"the gradebook's rows are {sorted(rows)}, not {sorted(want)}")
    rubric = grader.load_rubric(lab["id"])
    for name, expect in want.items():
        if name not in rows:
            continue
        report = json.loads((out / name / "report.json").read_text(encoding="utf-8"))
        score, top = report["score"], report["max_score"]
        if float(rows[name]["score"]) != score:
            problems.append(f"{name}: the gradebook says {rows[name]['score']}, its report {score}")
        if expect == "full" and score != top:
            problems.append(f"{name}: {score} of {top}, not full points")
        elif expect == "zero" and score != 0:
            problems.append(f"{name}: {score}, not 0")
        elif expect == "less" and score >= top:
            problems.append(f"{name}: full points for a mutant")
        elif isinstance(expect, tuple):
            head = expect[1]
            zero = set() if head["Zero"] == "none" else set(head["Zero"].split())
            for t in report["tasks"]:
                if (t["id"] in zero) != (t["score"] == 0) or \
                        (t["id"] not in zero and t["score"] != t["max"]):
                    problems.append(f"{name}: Task {t['id']} got {t['score']:g} of {t['max']:g}")
    pairs = batch.similar_pairs(lab, batch.submissions_in(work / "submissions"), ROOT,
                                code_tokens, windows)
    alike = {frozenset((a, b)) for a, b, _, _ in batch.split_pairs(pairs)[0]}
    for copy in ("copy-commented", "copy-reflowed", "copy-unconst"):
        if frozenset((copy, "solution")) not in alike:
            problems.append(f"the similarity list does not call {copy} much alike the solution")
    if any("starter" in (a, b) for a, b, _, _ in pairs):
        problems.append("the similarity list pairs the starter with a submission")
    if not (out / "index.html").is_file():
        problems.append("no index.html")
    for p in problems:
        print("  " + p)
    n = len(want)
    write_meta(args, "batch", lab["id"], not problems,
               f"{n} submissions graded in {runs[0][0]:.0f} s ({runs[0][0] / n:.1f} s each), "
               f"rerun in {runs[1][0]:.1f} s regrading none; {len(pairs)} pair(s) alike"
               if not problems else f"{len(problems)} problem(s): {problems[0]}",
               checks=n + 3)


def meta_classroom(args):
    """The GitHub Classroom template builds and grades with the script its workflow runs
    (.github/classroom/grade.sh): the starter scores 0, the solution every visible point, and
    the reporter's input (the base64 JSON in GITHUB_OUTPUT) is well formed."""
    import base64
    lab = find_lab(args.lab)
    work = Path(args.out)
    shutil.rmtree(work, ignore_errors=True)
    repo = work / "repo"
    r = subprocess.run([sys.executable, ROOT / "tools" / "labs.py", "classroom", lab["id"], repo],
                       capture_output=True, text=True)
    if r.returncode != 0:
        write_meta(args, "classroom", lab["id"], False, "tools/labs classroom failed: " +
                   (r.stdout + r.stderr)[-600:])
    problems, scores = [], []
    if list(repo.glob("tests/*/hidden")) or list(repo.glob("tests/*/mutants")) or \
            (repo / "solutions").exists():
        problems.append("instructor-only folders in the template")
    if sorted(p.name for p in repo.glob("labs/*")) != [lab["id"]]:
        problems.append(f"other labs in the template: {sorted(p.name for p in repo.glob('labs/*'))}")
    for who in ("starter", "solution"):
        if who == "solution":
            for f in lab["student"]:
                shutil.copyfile(ROOT / "solutions" / lab["id"] / f, repo / "labs" / lab["id"] / f)
        gh = work / f"github-output-{who}"
        gh.write_text("")
        env = dict(os.environ, GITHUB_OUTPUT=str(gh), CG_CLASSROOM_OUT=str(work / f"out-{who}"))
        r = subprocess.run(["bash", repo / ".github" / "classroom" / "grade.sh"], env=env,
                           capture_output=True, text=True, cwd=repo)
        line = next((l for l in gh.read_text().splitlines() if l.startswith("result=")), None)
        if r.returncode != 0 or not line:
            write_meta(args, "classroom", lab["id"], False, f"grade.sh ({who}) failed or left no "
                       "result: " + (r.stdout + r.stderr)[-600:])
        res = json.loads(base64.b64decode(line[len("result="):]))
        if not (isinstance(res.get("max_score"), (int, float)) and isinstance(res.get("tests"), list)
                and res.get("status") in ("pass", "fail") and all(
                    {"name", "status", "score", "message"} <= set(t) for t in res["tests"])):
            problems.append(f"{who}: the result is not what the reporter reads: {str(res)[:200]}")
            continue
        total = sum(t["score"] for t in res["tests"])
        scores.append(total)
        want = 0 if who == "starter" else res["max_score"]
        if total != want or (who == "solution") != (res["status"] == "pass"):
            problems.append(f"{who}: {total:g} of {res['max_score']:g} ({res['status']}), "
                            f"not {want:g}")
    for p in problems:
        print("  " + p)
    write_meta(args, "classroom", lab["id"], not problems,
               f"the template's grade.sh scores the starter {scores[0]:g} and the solution "
               f"{scores[1]:g} of {res['max_score']:g}" if not problems else
               f"{len(problems)} problem(s): {problems[0]}", checks=4)


def meta_compare(args):
    """The students' compare tool keeps its promise: 0 pass, 1 fail, 2 unreadable."""
    ref = ROOT / "tests" / "03-durer" / "ref" / "cube.png"
    wrong = ROOT / "handouts" / "images" / "03-durer" / "mistakes" / "x-not-flipped-cube.png"
    cases = [(ref, ref, 0), (ref, wrong, 1), (ref, Path("/nonexistent.png"), 2)]
    got = []
    for a, b, want in cases:
        rc = subprocess.run([sys.executable, ROOT / "tools" / "labs.py", "compare", a, b,
                             "--lab", "03-durer"], capture_output=True).returncode
        got.append(rc)
    write_meta(args, "compare", "exit-codes", got == [c[2] for c in cases],
               f"exit codes {got} for same / different / unreadable (want 0, 1, 2)",
               checks=len(cases))


def cmd_meta(args):
    """One meta-check (CTest runs them): META_KINDS, below, names the function of each kind."""
    META_KINDS[args.kind](args)


def mutant_verdict(lab_id, patch, built, binary):
    """(ok, detail) for one mutant: its patch applied (built: the build's folder for it,
    common/cmake/ApplyMutant.cmake), the binary was built from the patch as it is now, and the
    test its header names fails saying the words it names, in the grader's reason too. The
    header is read here, when the check runs, so an edited header needs no rebuild."""
    try:
        head, diff = mutant_header(patch)
    except MutantError as e:
        return False, str(e)
    not_applying = mutant_not_applying(lab_id, patch.stem, built)
    if not_applying:
        return False, not_applying
    was = built / "built-from.patch"
    if not was.exists() or split_patch(was.read_text(encoding="utf-8"))[1] != diff:
        return False, (f"{shown(patch)}: its diff changed after the mutant was built; rebuild "
                       f"it: tools/labs build {mutant_target(find_lab(lab_id), patch.stem)}")
    caught_by, expect = head["Caught-by"], head["Expect"]
    # Only the test that names the mistake runs: the claim is that it fails, saying so.
    res, rc, err = gtest_results(binary, gtest_filter=caught_by)
    if res is None:
        return False, f"the mutant's tests crashed: {err}"
    if caught_by not in res:
        return False, f"{shown(patch)}: Caught-by names {caught_by}, which is no test of the lab"
    f = res[caught_by]
    if f is None:
        return False, f"{caught_by} passes on the mutant"
    if expect.lower() not in f.lower():
        return False, (f"{caught_by} fails but its message does not say '{expect}': "
                       f"{f.strip()[:300]}")
    # What the student reads is the grader's reason, not the raw text: it must say the
    # words too, and carry none of GoogleTest's scaffolding.
    reason = grader.failure_reason(re.split(r"\n(?=\S+:\d+\n)", f.strip()),
                                   grader.DEFAULT_LIMITS)
    if expect.lower() not in reason.lower():
        return False, f"the grader's reason for {caught_by} does not say '{expect}': {reason}"
    noise = [w for w in SCAFFOLDING if w in reason]
    if noise:
        return False, (f"the grader's reason for {caught_by} has GoogleTest's scaffolding "
                       f"({noise[0]}): {reason}")
    return True, f"caught by {caught_by} saying '{expect}'"


def meta_mutant_planted(args):
    """The mutant check bites (meta.mutants.planted): copies of one real mutant (--patch, built
    in --built as --binary) with a planted fault each must fail, for that fault's reason, with
    no rebuild; the real one must pass. A patch that no longer applies gives the build one line
    naming it and the command that remakes it, and fails its check with that line."""
    real = Path(args.patch)
    text = real.read_text(encoding="utf-8")
    head, diff = mutant_header(real)
    built = Path(args.built)
    lab_id = args.lab
    tests, _, _ = gtest_results(args.binary)
    passing = next((t for t, f in sorted((tests or {}).items()) if f is None), None)
    plus = next(l for l in diff.splitlines() if l.startswith("+") and not l.startswith("+++"))
    context = next(l for l in diff.splitlines()[3:] if l.startswith(" ") and l.strip())
    cases = [  # what is planted, the patch's text, the build folder, words the verdict must say
        ("the real mutant", text, built, None),
        ("Expect edited to words no message says",
         text.replace(f"Expect: {head['Expect']}", "Expect: a planted phrase no test says"),
         built, "does not say 'a planted phrase no test says'"),
        (f"Caught-by edited to {passing}, which passes on the mutant",
         text.replace(f"Caught-by: {head['Caught-by']}", f"Caught-by: {passing}"), built,
         f"{passing} passes on the mutant"),
        ("Caught-by removed", text.replace(f"Caught-by: {head['Caught-by']}\n", ""), built,
         "needs a 'Caught-by: Suite.Test' line"),
        ("the diff edited and not rebuilt", text.replace(plus, plus + " // planted"), built,
         "its diff changed after the mutant was built; rebuild it"),
    ]
    problems, checks = [], 0
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        # A patch whose context no longer matches the solution: the build's script, on a copy
        # laid out like the kit, must say one line and let the build go on.
        target = diff_target(diff)
        solution = tmp / "solutions" / lab_id / target
        solution.parent.mkdir(parents=True)
        shutil.copyfile(ROOT / "solutions" / lab_id / target, solution)
        stale = tmp / "tests" / lab_id / "mutants" / real.name
        stale.parent.mkdir(parents=True)
        stale.write_text(text.replace(context, context + " // planted: no longer there"),
                         encoding="utf-8")
        stale_built = tmp / "build" / real.stem
        r = subprocess.run(["cmake", "-DPATCH=patch", f"-DSOLUTION={solution}",
                            f"-DPATCHFILE={stale}", f"-DOUT={stale_built / target}",
                            f"-DROOT={tmp}", f"-DLAB={lab_id}", f"-DNAME={real.stem}", "-P",
                            ROOT / "common" / "cmake" / "ApplyMutant.cmake"],
                           capture_output=True, text=True)
        said = (r.stdout + r.stderr).strip().splitlines()
        want = (f"tests/{lab_id}/mutants/{real.name}: no longer applies to "
                f"solutions/{lab_id}/{target}")
        checks += 1
        if r.returncode != 0 or len(said) != 1 or not said[0].startswith(want) or \
                f"tools/labs mutant {lab_id} {real.stem} --refresh" not in said[0]:
            problems.append(f"a patch that no longer applies: the build's script exited "
                            f"{r.returncode} saying {said[:3]}, not one line '{want}; remake it "
                            f"with tools/labs mutant ...'")
        elif (stale_built / target).read_bytes() != solution.read_bytes():
            problems.append("a patch that no longer applies: the mutant's file is not the "
                            "solution's, so the build would not go on")
        cases.append(("a patch that no longer applies", stale.read_text(encoding="utf-8"),
                      stale_built, said[0] if said else "no longer applies"))
        for what, planted, where, words in cases:
            p = tmp / "planted" / real.name
            p.parent.mkdir(exist_ok=True)
            p.write_text(planted, encoding="utf-8")
            ok, detail = mutant_verdict(lab_id, p, where, args.binary)
            checks += 1
            print(f"  {what}: {'PASS' if ok else 'FAIL'} {detail.splitlines()[0]}")
            if words is None and not ok:
                problems.append(f"{what}: fails ({detail})")
            elif words is not None and (ok or words not in detail):
                problems.append(f"{what}: {'passes' if ok else 'fails for another reason'} "
                                f"({detail}), where it must fail saying '{words}'")
    if passing is None:
        problems.append(f"no test passes on {real.stem}, so Caught-by cannot be planted wrong")
    for p in problems:
        print("  " + p)
    write_meta(args, "mutants", "planted", not problems,
               f"{len(cases) - 1} planted faults in copies of {lab_id}/{real.stem} each fail "
               "for their own reason with no rebuild, the real one passes"
               if not problems else f"{len(problems)} problem(s)", checks=checks)


def checked_tree(args, check, counted, kind=None, planted=None):
    """What every planted-fixture meta-check shares: with --self-test and `kind`, the check on
    its planted fixture (planted_self_test; `planted` names what it plants); else `check(root)`
    on the kit, or with --root DIR on that folder, its problems printed; with --root it ends
    there (exit 1 on any problem; `counted` names what `check` counted). Returns (root,
    problems, count)."""
    if args.self_test and kind:
        planted_self_test(args, kind, check, planted)
    root = Path(args.root).resolve() if args.root else ROOT
    problems, count = check(root)
    for p in problems:
        print(p)
    if args.root:
        print(f"{count} {counted}, {len(problems)} problem(s)")
        sys.exit(1 if problems else 0)
    return root, problems, count


def planted_self_test(args, kind, check, what):
    """A meta-check's --self-test: runs `check` (a folder -> (problems, count)) on the planted
    fixture tools/fixtures/<kind>/ and passes only when it reports exactly the lines of that
    fixture's expected.txt: every planted problem, and nothing else."""
    fixture = ROOT / "tools" / "fixtures" / kind
    want = [l for l in (fixture / "expected.txt").read_text(encoding="utf-8").splitlines()
            if l.strip()]
    got, count = check(fixture)
    print("the check on the planted fixture says:")
    for g in got:
        print("  " + g)
    missed = [w for w in want if w not in got]
    extra = [g for g in got if g not in want]
    for w in missed:
        print("  MISSED (planted, not reported): " + w)
    for g in extra:
        print("  UNEXPECTED: " + g)
    write_meta(args, kind, "planted", not missed and not extra and bool(want),
               f"{len(got)} of {len(want)} planted {what} reported at their file:line, "
               f"{len(extra)} unexpected", checks=count)


def meta_citations(args):
    """Every citation of the book names something it has (common/README.md: Citations). A section
    (§N, §N.M, §N.M.K, and the far end of a range such as §7.6-7.10 or a list after §§) must
    be in the kit's copy of the contents, handouts/book/contents.txt. An equation, figure,
    table, listing or (inline) exercise numbered N.M must be in an existing chapter N, and when
    its line cites sections too, one of them must be in chapter N: the section is where a
    reader looks for it. Prints file:line and the bad citation for each problem. With --root
    DIR it checks the folders under DIR instead of the kit and only prints (exit 1 on any
    problem); --self-test runs it on the planted fixture tools/fixtures/citations/ and passes
    when it reports exactly the lines listed in that fixture's expected.txt."""
    contents = ROOT / "handouts" / "book" / "contents.txt"
    sections = {}
    for line in contents.read_text(encoding="utf-8").splitlines():
        m = re.match(r"\s*(\d+(?:\.\d+){0,2})\s+(.*?)\s+\(p\. \d+\)\s*$", line)
        if m:
            sections[m.group(1)] = m.group(2)
    chapters = {s for s in sections if "." not in s}
    num = r"\d+(?:\.\d+){0,2}(?![.\d]*\d)"
    sect_re = re.compile(r"(§§?)\s*(" + num + r")((?:\s*(?:-|–|—|,\s*|\band\b|\bor\b)\s*"
                         r"\d+\.\d+(?:\.\d+)?(?![.\d]*\d))*)")
    more_re = re.compile(r"(-|–|—|,|\band\b|\bor\b)\s*(\d+\.\d+(?:\.\d+)?)")
    thing_re = re.compile(r"\b(Eqs?\.|Equations?|Figures?|Fig\.|Tables?|Listings?|"
                          r"Inline Exercises?|Inline Ex\.|Exercises?)\s*\(?(\d+)\.(\d+)\b")
    text_ext = {".md", ".txt", ".cpp", ".h", ".hpp", ".c", ".cmake", ".json", ".patch", ".py",
                ".vert", ".frag", ".glsl", ".geom", ".comp", ".html", ".csv", ".sh", ".in"}

    def files(root):
        for top in ("handouts", "labs", "solutions", "tests", "common"):
            for p in sorted((root / top).rglob("*")):
                if p.is_file() and (p.suffix in text_ext or p.name == "CMakeLists.txt") \
                        and p != contents:
                    yield p
        if (root / "README.md").is_file():
            yield root / "README.md"

    def check(root):
        problems, count = [], 0
        for p in files(root):
            text = p.read_text(encoding="utf-8", errors="replace")
            for i, line in enumerate(text.splitlines(), 1):
                where = f"{p.relative_to(root)}:{i}"
                cited = []
                for m in sect_re.finditer(line):
                    nums = [m.group(2)]
                    if m.group(3):
                        for k in more_re.finditer(m.group(3)):
                            # after a lone §, a comma or "and" lists more only if it is §§
                            if k.group(1) in "-–—" or m.group(1) == "§§":
                                nums.append(k.group(2))
                    for n in nums:
                        count += 1
                        cited.append(n)
                        if n not in sections:
                            ch = n.split(".")[0]
                            hint = (f"chapter {ch} has no such section" if ch in chapters
                                    else "the book has 38 chapters")
                            problems.append(f"{where}: §{n} is not in the book's contents "
                                            f"({hint}; see handouts/book/contents.txt)")
                for m in thing_re.finditer(line):
                    count += 1
                    what, ch = f"{m.group(1)} {m.group(2)}.{m.group(3)}", m.group(2)
                    if ch not in chapters:
                        problems.append(f"{where}: {what}: the book has no chapter {ch}")
                    elif cited and not any(c.split(".")[0] == ch for c in cited):
                        problems.append(f"{where}: {what} is cited beside "
                                        + ", ".join("§" + c for c in cited)
                                        + f" only: it is in chapter {ch}, so cite its section "
                                        f"there")
        return problems, count

    root, problems, count = checked_tree(args, check, "citations", "citations",
                                         "bad citations")
    write_meta(args, "citations", "kit", not problems,
               f"{count} citations checked against handouts/book/contents.txt, "
               f"{len(problems)} problem(s)", checks=count)


def points_problems(root):
    """Where the handouts' points disagree with the rubrics (meta.points). Each lab's handout,
    handouts/LAB.md, has one table '| task | points | checks |' whose rows must be the rubric's
    visible tasks (tests/LAB/rubric.json): the same ids, points and test globs. A sentence about
    hidden checks, where it states them, must agree with the rubric's hidden entries: a total
    ('10 points of hidden checks', 'hidden checks worth 10 points'), points per task ('03.2: 5',
    '5 points each for 15.4 and 15.7', 'of Tasks 11.1 and 11.2 (5 points each)') and the tasks
    named ('of every task except 12.3'), or that there are none ('no hidden checks'). A rubric
    with hidden entries needs such a sentence. Returns (problems, the statements checked)."""
    problems, count = [], 0
    for rubric_path in sorted((root / "tests").glob("*/rubric.json")):
        lab_id = rubric_path.parent.name
        rubric_name = f"tests/{lab_id}/rubric.json"
        try:
            rubric = grader.load_rubric(lab_id, root=root)
        except grader.RubricError as e:
            problems.append(str(e).replace(str(root) + "/", ""))
            continue
        handout = root / "handouts" / f"{lab_id}.md"
        name = f"handouts/{lab_id}.md"
        if not handout.is_file():
            problems.append(f"{rubric_name}: no handout {name} states its points")
            continue
        visible = [t for t in rubric["tasks"] if t["visibility"] != "hidden"]
        hidden = {}
        for t in rubric["tasks"]:
            if t["visibility"] == "hidden":
                hidden[t["id"]] = hidden.get(t["id"], 0) + t["points"]
        lines = handout.read_text(encoding="utf-8").splitlines()
        head = next((i for i, l in enumerate(lines)
                     if re.match(r"\|\s*task\s*\|\s*points\s*\|\s*checks\s*\|", l)), None)
        if head is None:
            problems.append(f"{name}: no points table ('| task | points | checks |') for the "
                            f"{len(visible)} visible tasks of {rubric_name}")
        else:
            want = {t["id"]: t for t in visible}
            seen = set()
            i = head + 2  # after the header and its |---| line
            while i < len(lines) and lines[i].startswith("|"):
                where = f"{name}:{i + 1}"
                cells = [c.strip() for c in lines[i].strip().strip("|").split("|")]
                m = re.match(r"(\d\d\.\d+)\b", cells[0])
                i += 1
                count += 1
                if not m or len(cells) != 3:
                    problems.append(f"{where}: a row of the points table is not "
                                    "'| NN.k title | points | `checks` |'")
                    continue
                task = m.group(1)
                if task in seen:
                    problems.append(f"{where}: Task {task} has a second row")
                    continue
                seen.add(task)
                if task not in want:
                    problems.append(f"{where}: Task {task} is not a visible task of {rubric_name}")
                    continue
                t = want[task]
                if not re.fullmatch(r"\d+(\.\d+)?", cells[1]) or float(cells[1]) != t["points"]:
                    problems.append(f"{where}: Task {task} has {cells[1]} points here and "
                                    f"{t['points']:g} in {rubric_name}")
                globs = re.findall(r"`([^`]+)`", cells[2])
                if sorted(globs) != sorted(t["tests"]):
                    problems.append(f"{where}: Task {task}'s checks are {', '.join(globs)} here "
                                    f"and {', '.join(t['tests'])} in {rubric_name}")
            for t in visible:
                if t["id"] not in seen:
                    problems.append(f"{name}:{head + 1}: Task {t['id']} ({t['title']}, "
                                    f"{t['points']:g} points in {rubric_name}) has no row")
        said = hidden_statements(lines)
        for line_no, sentence in said:
            where = f"{name}:{line_no}"
            if re.search(r"\bno hidden checks?\b", sentence, re.I):
                count += 1
                if hidden:
                    problems.append(f"{where}: says there are no hidden checks; {rubric_name} "
                                    f"has {sum(hidden.values()):g} points of them")
                continue
            if not hidden:
                problems.append(f"{where}: speaks of hidden checks; {rubric_name} has none")
                continue
            total = re.search(r"(\d+) points of hidden checks|hidden checks worth (\d+) points",
                              sentence)
            if total:
                count += 1
                n = float(total.group(1) or total.group(2))
                if n != sum(hidden.values()):
                    problems.append(f"{where}: {n:g} points of hidden checks here and "
                                    f"{sum(hidden.values()):g} in {rubric_name}")
            each_points = {}
            for task, pts in re.findall(r"\b(\d\d\.\d+): (\d+)\b", sentence):
                each_points[task] = float(pts)
            named = set(re.findall(r"\b\d\d\.\d+\b", sentence))
            m = re.search(r"every task except ((?:\d\d\.\d+(?:,\s*|\s+and\s+|\s+or\s+)?)+)",
                          sentence)
            if m:
                named = {t["id"] for t in visible} - set(re.findall(r"\d\d\.\d+", m.group(1)))
            each = re.search(r"(\d+) points each", sentence)
            if each:
                for task in named - set(each_points):
                    each_points[task] = float(each.group(1))
            if named:
                count += 1
                if named != set(hidden):
                    problems.append(f"{where}: names hidden checks of "
                                    f"{', '.join(sorted(named))}; {rubric_name} has them of "
                                    f"{', '.join(sorted(hidden))}")
            for task, pts in sorted(each_points.items()):
                count += 1
                if hidden.get(task) != pts:
                    problems.append(f"{where}: {pts:g} hidden points of Task {task} here and "
                                    f"{hidden.get(task, 0):g} in {rubric_name}")
        if hidden and not said:
            problems.append(f"{name}: never says that {rubric_name} has "
                            f"{sum(hidden.values()):g} points of hidden checks "
                            f"({', '.join(sorted(hidden))})")
    return problems, count


def hidden_statements(lines):
    """The sentences of a handout that speak of hidden checks, each with its first line."""
    found, para, start = [], [], 0
    for i, line in enumerate(lines + [""], 1):
        if line.strip() and not line.startswith(("|", "```", "#")):
            if not para:
                start = i
            para.append((i, line.strip()))
            continue
        text, at = "", []
        for n, l in para:  # the paragraph as one line, remembering where each line starts
            at.append((len(text), n))
            text += l + " "
        pos = 0
        for sentence in re.split(r"(?<=[.!?])\s+(?=[A-Z`*])", text.strip()):
            first = text.index(sentence, pos)
            pos = first + len(sentence)
            if re.search(r"hidden checks?\b", sentence, re.I):
                found.append((max(n for p, n in at if p <= first), sentence))
        para = []
    return found


def meta_points(args):
    """The handouts' points tables and hidden points agree with the rubrics (points_problems).
    With --root DIR it checks the kit under DIR and only prints (exit 1 on any problem);
    --self-test runs it on the planted fixture tools/fixtures/points/ and passes when it reports
    exactly the lines of that fixture's expected.txt."""
    root, problems, count = checked_tree(args, points_problems, "statements of points", "points",
                                         "disagreements")
    labs = len(list(root.glob("tests/*/rubric.json")))
    write_meta(args, "points", "handouts", not problems,
               f"{count} statements of points in {labs} handouts checked against their "
               f"rubrics, {len(problems)} problem(s)", checks=count)


def pictures_problems(root):
    """Every picture of a lab's handout folder is accounted for (meta.pictures): each file of
    handouts/images/NN-slug/ (not mistakes/, which tools/labs refs makes) is a reference's copy,
    the same bytes as tests/NN-slug/ref/ holds under its name, or has a recipe in the folder's
    pictures.txt; every line of pictures.txt parses (picture_recipes) and names a picture that
    is there. Folders not named like a lab (grader/, viewer/) are not checked. Returns
    (problems, the files and recipes checked)."""
    problems, count = [], 0
    for folder in sorted((root / "handouts" / "images").glob("[0-9][0-9]-*")):
        if not folder.is_dir():
            continue
        lab_id = folder.name
        recipes, _, bad = picture_recipes(root, lab_id)
        problems += bad
        named = {r.name for r in recipes}
        here = f"handouts/images/{lab_id}"
        for r in recipes:
            count += 1
            if not (folder / r.name).is_file():
                problems.append(f"{here}/{PICTURES_FILE}:{r.line}: {r.name} is not in {here}/ "
                                f"(tools/labs pictures {lab_id} --accept makes it)")
        for p in sorted(folder.iterdir()):
            if not p.is_file() or p.name == PICTURES_FILE:
                continue
            count += 1
            ref = root / "tests" / lab_id / "ref" / p.name
            if ref.is_file():
                if p.read_bytes() != ref.read_bytes():
                    problems.append(f"{here}/{p.name}: not the same as tests/{lab_id}/ref/"
                                    f"{p.name}, whose copy it is (tools/labs refs {lab_id} "
                                    "--accept copies it)")
            elif p.name not in named:
                problems.append(f"{here}/{p.name}: neither a reference's copy (tests/{lab_id}/"
                                f"ref/{p.name}) nor in {PICTURES_FILE}: say there how it is made")
    return problems, count


def meta_pictures(args):
    """Every handout picture is a reference's copy or has a recipe (pictures_problems). With
    --root DIR it checks the kit under DIR and only prints (exit 1 on any problem);
    --self-test runs it on the planted fixture tools/fixtures/pictures/ and passes when it
    reports exactly the lines of that fixture's expected.txt."""
    root, problems, count = checked_tree(args, pictures_problems, "pictures and recipes", "pictures",
                                         "unaccounted pictures")
    write_meta(args, "pictures", "handouts", not problems,
               f"{count} handout pictures and recipes checked against the references and "
               f"pictures.txt, {len(problems)} problem(s)", checks=count)


TASK_ID = r"\d\d\.\d+"


def code_part(line):
    """A C++ line without its // comment (a // inside a string literal is kept)."""
    in_string = False
    for i, c in enumerate(line):
        if c == '"' and (i == 0 or line[i - 1] != "\\"):
            in_string = not in_string
        elif not in_string and line.startswith("//", i):
            return line[:i]
    return line


def banner_lines(lines):
    """The student file's opening comment (after a GLSL '#version' line): (line number, text)."""
    out = []
    for i, line in enumerate(lines, 1):
        s = line.strip()
        if s.startswith("//"):
            out.append((i, s[2:]))
        elif not (s.startswith("#version") and not out):
            break
    return out


def tasks_problems(root, labs):
    """Where a lab's task ids disagree with its rubric (meta.tasks). The rubric's visible tasks
    (tests/LAB/rubric.json) are the source. The driver (labs/LAB/main.cpp and the lab's other
    given C++) may name only those ids, in string literals, and must probe each: a brace group
    that holds an id literal and some other literal is a probe entry ({"03.1", "title", ...},
    or a table row such as lab 33's {Shader::Phong, "phong", "33.3", ...}); a group of ids
    alone is a list (tasks.skip, tasks.written). The handout, handouts/LAB.md, heads each task
    '## Task NN.k: ...', once and no other. A student file's opening comment may name only the
    rubric's ids (a list line '//   03.1 name ...' or 'Task(s) NN.k'). Titles are worded
    differently in each place on purpose and are not compared. Returns the problems, each
    'file:line: ...', and how many ids were checked."""
    problems, count = [], 0
    id_re = re.compile(rf'"({TASK_ID})"')
    literal_re = re.compile(r'"((?:[^"\\]|\\.)*)"')
    for lab in sorted(labs, key=lambda l: l["id"]):
        lab_id = lab["id"]
        rubric_name = f"tests/{lab_id}/rubric.json"
        try:
            rubric = grader.load_rubric(lab_id, root)
        except grader.RubricError as e:
            problems.append(str(e).replace(str(root) + "/", ""))
            continue
        visible = {t["id"] for t in rubric["tasks"] if t["visibility"] != "hidden"}
        folder = root / "labs" / lab_id
        student = set(lab["student"])

        # The driver: every id literal is a rubric task; every rubric task has a probe entry.
        probed, survey_at = set(), f"labs/{lab_id}/main.cpp:1"
        given = sorted(p for p in folder.glob("*") if p.suffix in (".cpp", ".h")
                       and p.name not in student)
        for p in given:
            name = p.relative_to(root)
            for i, line in enumerate(p.read_text(encoding="utf-8").splitlines(), 1):
                code = code_part(line)
                for group in re.findall(r"\{([^{}]*)", code):
                    literals = literal_re.findall(group)
                    ids = [s for s in literals if re.fullmatch(TASK_ID, s)]
                    for task in ids:
                        count += 1
                        if task not in visible:
                            problems.append(f"{name}:{i}: Task {task} is not a task of "
                                            f"{rubric_name} ({', '.join(sorted(visible))})")
                    if ids and len(ids) < len(literals):
                        probed.update(ids)
                if re.search(r"\bTaskSurvey\(", code) and p.name == "main.cpp":
                    survey_at = f"{name}:{i}"
                m = re.search(r'TaskSurvey\(\s*"([^"]*)"', code)
                if m and m.group(1) != lab_id:
                    problems.append(f"{name}:{i}: the TaskSurvey is of '{m.group(1)}', "
                                    f"not {lab_id}")
        for task in sorted(visible - probed):
            problems.append(f"{survey_at}: Task {task} of {rubric_name} has no TaskSurvey "
                            "entry")

        # The handout: one '## Task NN.k' heading per rubric task, and no other.
        handout = root / "handouts" / f"{lab_id}.md"
        headed = {}
        if not handout.is_file():
            problems.append(f"{rubric_name}: no handout handouts/{lab_id}.md")
        else:
            for i, line in enumerate(handout.read_text(encoding="utf-8").splitlines(), 1):
                m = re.match(rf"##\s+Task\s+({TASK_ID})\b", line)
                if not m:
                    continue
                count += 1
                task, where = m.group(1), f"handouts/{lab_id}.md:{i}"
                if task not in visible:
                    problems.append(f"{where}: heading of Task {task}, which is not a task of "
                                    f"{rubric_name}")
                elif task in headed:
                    problems.append(f"{where}: a second heading of Task {task} (the first is "
                                    f"line {headed[task]})")
                else:
                    headed[task] = i
            first = min(headed.values(), default=1)
            for task in sorted(visible - set(headed)):
                problems.append(f"handouts/{lab_id}.md:{first}: Task {task} of {rubric_name} has no "
                                f"'## Task {task}: ...' heading")

        # Each student file's opening comment names only rubric tasks.
        for fname in lab["student"]:
            p = folder / fname
            if not p.is_file():
                continue  # the build, not this check, says a student file is missing
            for i, text in banner_lines(p.read_text(encoding="utf-8").splitlines()):
                named = re.findall(rf"^\s+({TASK_ID})\s", text)
                for m in re.finditer(rf"\b[Tt]asks?\s+((?:{TASK_ID})"
                                     rf"(?:\s*(?:-|–|,|and|to)\s*{TASK_ID})*)", text):
                    named += re.findall(TASK_ID, m.group(1))
                for task in named:
                    count += 1
                    if task not in visible:
                        problems.append(f"labs/{lab_id}/{fname}:{i}: the opening comment names "
                                        f"Task {task}, which is not a task of {rubric_name}")
    return problems, count


def meta_tasks(args):
    """Every lab's task ids agree with its rubric (tasks_problems): the driver's TaskSurvey,
    the handout's headings and the student files' opening comments; --lab LAB checks one
    lab (CTest's meta.tasks.LAB, labelled with the lab). With --root DIR it checks
    the kit under DIR (its labs listed in DIR/labs.json, as the build's manifest lists them) and
    only prints (exit 1 on any problem); --self-test runs it on the planted fixture
    tools/fixtures/tasks/ and passes when it reports exactly the lines of its expected.txt."""
    def labs_of(root):
        path = root / "labs.json" if root != ROOT else BUILD / "labs.json"
        return json.loads(path.read_text(encoding="utf-8"))["labs"]

    if args.self_test:
        planted_self_test(args, "tasks", lambda f: tasks_problems(f, labs_of(f)),
                          "disagreements")
    def chosen(root):
        labs = [l for l in labs_of(root) if not args.lab or l["id"] == args.lab]
        if not labs:
            die(f"meta tasks: no lab '{args.lab}' in the manifest")
        return labs

    root, problems, count = checked_tree(args, lambda r: tasks_problems(r, chosen(r)),
                                         "task ids")
    labs = chosen(root)
    write_meta(args, "tasks", args.lab or "labs", not problems,
               f"{count} task ids in {len(labs)} lab(s)' driver, handout and student files "
               f"checked against the rubric, {len(problems)} problem(s)", checks=count)


def hostile_header(patch):
    """A hostile patch's header (patch_header: Hostile, Zero, Reason; optionally Timeout,
    Memory, Settle, Secret, Cause and Mistake). See tests/grader/hostile/README.md."""
    head, _, bad = patch_header(patch.read_text(encoding="utf-8"))
    if bad:
        die(f"{shown(patch)}:{bad[0][0]}: not a 'Key: value' header line: {bad[0][1][:60]}")
    for key in ("Hostile", "Zero", "Reason"):
        if key not in head:
            die(f"{shown(patch)}: the header has no '{key}:' line")
    return head


def meta_hostile(args):
    """Grades the solution with one hostile change (tests/grader/hostile/LAB/NAME.patch): the
    report must be complete, name the reason, give zero to the tasks the patch names and full
    points to the others, and leave every file of the kit as it was."""
    lab = find_lab(args.lab)
    patch = Path(args.patch)
    head = hostile_header(patch)
    zero = set() if head["Zero"] == "none" else set(head["Zero"].split())
    reason = head["Reason"]
    name = f"{lab['id']}/{patch.stem}"
    with tempfile.TemporaryDirectory() as tmp:
        sub = Path(tmp) / "submission"
        sub.mkdir()
        for f in lab["student"]:
            shutil.copyfile(ROOT / "solutions" / lab["id"] / f, sub / f)
        target = re.search(r"^\+\+\+ (?:b/)?(\S+)", patch.read_text(encoding="utf-8"), re.M)
        r = subprocess.run(["patch", "--quiet", "--force", str(sub / Path(target.group(1)).name),
                            str(patch)], capture_output=True, text=True)
        if r.returncode != 0:
            write_meta(args, "hostile", name, False, f"the patch does not apply: {r.stdout}")
        before = grader.tree_snapshot(ROOT)
        if reason.startswith("timed out"):  # an endless loop then costs seconds per entry
            os.environ["CG_GRADER_TIMEOUT_S"] = head.get("Timeout", "5")
        if "Memory" in head:
            os.environ["CG_GRADER_MEMORY_MB"] = head["Memory"]
        start = time.time()
        out = BUILD / "grader-tests" / lab["id"] / patch.stem
        report = grader.grade(lab, sub, BUILD, out)
        elapsed = time.time() - start
        grader.write_reports(report, out, {"text", "html", "gradescope"})
        # A process that outlived its test would act now, if anything were left of it.
        time.sleep(float(head.get("Settle", "0")))
        after = grader.tree_snapshot(ROOT)
    problems = []
    changed = [str(p.relative_to(ROOT)) for p in set(before) | set(after)
               if before.get(p) != after.get(p)]
    if changed:
        problems.append("files of the kit changed: " + ", ".join(changed[:5]))
    rubric = grader.load_rubric(lab["id"])
    if len(report["tasks"]) != len(rubric["tasks"]):
        problems.append("the report does not list every rubric entry")
    # What the submission read of the kit's secrets must not reach the report.
    shown = "\n".join((out / f).read_text(encoding="utf-8") for f in
                      ("report.json", "report.txt", "results.json"))
    for secret in head.get("Secret", "").split():
        lines = {l.strip() for l in (ROOT / secret).read_text(encoding="utf-8").splitlines()
                 if len(l.strip()) >= 30}
        leaked = next((l for l in lines if l in shown), None)
        if leaked:
            problems.append(f"the report shows a line of {secret}: {leaked[:60]}")
    if not report.get("sandbox", "").startswith("bubblewrap"):
        problems.append(f"graded without the sandbox: {report.get('sandbox')}")
    cause = head.get("Cause")
    for t in report["tasks"] if cause else []:
        # An honest mistake in an early task: every check it breaks elsewhere names it first.
        if t["id"] == cause:
            if t["score"] >= t["max"]:
                problems.append(f"Task {cause} lost no points")
            continue
        for c in t["checks"]:
            if not c["passed"] and not c["reason"].startswith(f"fails because Task {cause}'s"):
                problems.append(f"{c['test']} (Task {t['id']}) does not name Task {cause} as "
                                f"the cause: {c['reason'][:160]}")
    mistake = head.get("Mistake")  # a known mistake's picture some failed picture matches
    if mistake:
        named = [c for t in report["tasks"] for c in t["checks"]
                 if not c["passed"] and "It matches the picture of a known mistake "
                 f"(handouts/images/{lab['id']}/mistakes/{mistake}-" in c["reason"]]
        if not named:
            problems.append(f"no failed picture is named as the known mistake {mistake}")
        else:
            print(f"  named as the known mistake: {named[0]['test']}: {named[0]['reason'][-200:]}")
    for t in report["tasks"] if not cause else []:
        said = t["status"] + " " + " ".join(c["reason"] for c in t["checks"])
        if t["id"] in zero:
            if t["score"] != 0:
                problems.append(f"Task {t['id']} ({t['title']}) got {t['score']:g}, not 0")
            if reason not in said:
                problems.append(f"Task {t['id']}: the report does not say '{reason}': "
                                f"{said.strip()[:200]}")
        elif t["score"] != t["max"]:
            problems.append(f"Task {t['id']} ({t['title']}) got {t['score']:g} of {t['max']:g}: "
                            f"{said.strip()[:200]}")
    for p in problems:
        print("  " + p)
    for t in report["tasks"] if problems else []:
        # What the change itself said it did (a hostile patch prints "hostile: ..." lines).
        log = out / t.get("log", "-")
        said = [l for l in log.read_text(encoding="utf-8", errors="replace").splitlines()
                if l.startswith("hostile:")] if log.is_file() else []
        for l in said[:4]:
            print(f"  Task {t['id']} log: {l[:300]}")
    write_meta(args, "hostile", name, not problems,
               f"'{head['Hostile']}': graded in {elapsed:.0f} s, " +
               (f"zero for {' '.join(sorted(zero))} saying '{reason}', full points elsewhere"
                if zero else f"every check it breaks names Task {cause} first" if cause
                else "full points, the kit unchanged") if not problems else
               f"{len(problems)} problem(s)", checks=len(report["tasks"]))


def meta_release(args):
    """`tools/labs release` writes a tree that builds, tests in student mode, grades the
    starter at zero with "not implemented" reasons, holds no line of solution code, and has a
    README for students: no instructor material, and every command it names works there."""
    work = Path(args.out)
    # The leak detector bites: a copy of every solution file is caught.
    planted = work / "planted"
    shutil.rmtree(planted, ignore_errors=True)
    shutil.copytree(ROOT / "solutions", planted)
    nsol = sum(1 for f in planted.rglob("*") if f.is_file())
    if len(solution_leaks(planted)) != nsol:
        write_meta(args, "release", "student", False, "the solution-leak detector misses a "
                   "planted copy of solutions/")
    shutil.rmtree(work / "src", ignore_errors=True)
    src = work / "src"
    r = subprocess.run([sys.executable, ROOT / "tools" / "labs.py", "release", src],
                       capture_output=True, text=True)
    if r.returncode != 0:
        write_meta(args, "release", "student", False, "tools/labs release failed: " +
                   (r.stdout + r.stderr)[-600:])
    checks = 1
    if (src / "solutions").exists() or list(src.glob("tests/*/hidden")) or \
            list(src.glob("tests/*/mutants")):
        write_meta(args, "release", "student", False, "instructor-only folders in the release")
    r = subprocess.run([src / "tools" / "labs", "test"], capture_output=True, text=True)
    out = r.stdout + r.stderr
    summary = re.search(r"(\d+)% tests passed, (\d+) tests failed out of (\d+)", out)
    if "student release: running" not in out or not summary:
        write_meta(args, "release", "student", False, "the release's tools/labs test did not "
                   "run in student mode: " + out[-800:])
    total, failed = int(summary.group(3)), int(summary.group(2))
    checks += total
    reasons = []
    # Every rubric in the release is free of hidden entries (read directly); the grader itself
    # is run on two starters of different shapes (a parser lab, a renderer with given code),
    # since grading all of them would cost the suite a minute for no new kind of check.
    for lab in manifest()["labs"]:
        rubric = json.loads((src / "tests" / lab["id"] / "rubric.json").read_text(encoding="utf-8"))
        if any(t.get("visibility") == "hidden" for t in rubric["tasks"]):
            write_meta(args, "release", "student", False,
                       f"the release's rubric of {lab['id']} has hidden entries")
    graded = [l for l in manifest()["labs"] if l["id"] in ("03-durer", "15-raycast-raster")]
    for lab in graded:
        report_path = work / "grade" / lab["id"]
        r = subprocess.run([src / "tools" / "labs", "grade", lab["id"], "--out", report_path],
                           capture_output=True, text=True)
        try:
            report = json.loads((report_path / "report.json").read_text(encoding="utf-8"))
        except (OSError, json.JSONDecodeError):
            write_meta(args, "release", "student", False, f"grading {lab['id']} in the release "
                       "failed: " + (r.stdout + r.stderr)[-600:])
        lab_reasons = [c["reason"] for t in report["tasks"] for c in t["checks"]]
        if report["score"] != 0 or not lab_reasons or \
                not all(x.startswith("not implemented: ") for x in lab_reasons):
            write_meta(args, "release", "student", False,
                       f"the untouched {lab['id']} starter scored {report['score']} in the "
                       "release, or a reason was not 'not implemented'")
        if any(t["visibility"] == "hidden" for t in report["tasks"]):
            write_meta(args, "release", "student", False,
                       f"the release grades hidden entries of {lab['id']}")
        reasons += lab_reasons
    checks += len(reasons)
    # The students' README: the template filled in, no instructor material, and every command
    # it names works in the release (test and grade ran above). The planted README
    # (tools/fixtures/release-readme/) shows the check bites: it must report exactly the lines
    # of its expected.txt.
    readme = (src / "README.md").read_text(encoding="utf-8")
    if readme != release_readme():
        write_meta(args, "release", "student", False, "the release's README.md is not "
                   f"{shown(RELEASE_README)} filled in from README.md")
    ran = {"test": None, **{f"grade {lab['id']}": None for lab in graded}}
    problems, commands = release_readme_problems(src, readme, ran)
    if problems:
        write_meta(args, "release", "student", False, "the release's README.md: " +
                   "; ".join(problems[:4]))
    fixture = ROOT / "tools" / "fixtures" / "release-readme"
    got, _ = release_readme_problems(src, (fixture / "README.md").read_text(encoding="utf-8"),
                                     ran)
    want = [l for l in (fixture / "expected.txt").read_text(encoding="utf-8").splitlines()
            if l.strip()]
    if sorted(got) != sorted(want):
        write_meta(args, "release", "student", False, "the README check on the planted "
                   f"{shown(fixture / 'README.md')}: missed {[w for w in want if w not in got]}, "
                   f"unexpected {[g for g in got if g not in want]}")
    checks += commands + len(want)
    write_meta(args, "release", "student", True,
               f"the release builds; its tools/labs test ran {total} tests in student mode "
               f"({failed} fail on the starters, as they should); no rubric has hidden entries; "
               f"grading the starters of {', '.join(l['id'] for l in graded)} gives 0 "
               f"with {len(reasons)} 'not implemented' reasons; no solution code in it (the "
               f"detector catches all {nsol} planted solution files); its README.md is the "
               f"students', and the {commands} commands it names work there (the check reports "
               f"all {len(want)} planted faults)",
               checks=checks)


def given_files(root):
    """The code a student or an autograder is given, by name under root: the kit's files except
    the solutions, mutants, hostile submissions, fuzz targets and fixtures (hidden tests are
    in: the Gradescope zip holds them); any other folder (a release, a fixture) whole."""
    if root == ROOT:
        names = [f for f in kit_files() if not (f.startswith(
            ("solutions/", "tests/grader/hostile/", "tests/fuzz/", "tools/fixtures/"))
            or re.match(r"tests/[^/]+/mutants/", f))]
    else:
        names = sorted(str(p.relative_to(root)) for p in root.rglob("*") if p.is_file())
    codes = {}
    for f in names:
        try:
            codes[f] = given_code(root / f, (root / f).read_text(encoding="utf-8"))
        except UnicodeDecodeError:
            continue
    return {f: toks for f, toks in codes.items() if toks}


def leak_problems(root):
    """(one line per given file that holds a solution's line as the release refuses it, or a
    solution function's logic, files checked)."""
    problems, codes = [], given_files(root)
    for f, toks in codes.items():
        # The release's own rule first, so a lab's check finds what `tools/labs release` would
        # refuse (it is run on the whole kit only by meta.release).
        hit = line_leak((root / f).read_text(encoding="utf-8"))
        if hit:
            problems.append(f"{f}: contains {hit}, which tools/labs release refuses")
        leak = token_leak(toks)
        if leak:
            line, _, sol, func = leak
            problems.append(f"{f}:{line}: holds the logic of {func}() in {sol}, names and "
                            "layout aside")
    return problems, len(codes)


def meta_leaks(args):
    """No given file holds a solution function's logic, even renamed and reformatted
    (token_leak): the kit's given files (the release's and the autograder's), or with --root DIR
    the files under DIR (only prints; exit 1 on a leak). --self-test runs it on the planted
    fixture tools/fixtures/leaks/ (lab 15's renderer.cpp as it was, with Task 15.7's loops in
    it) and passes when it reports exactly the lines of its expected.txt. The kit's check
    also says how near the clean files come: the most tokens in a row any of them shares with
    a solution body, against the threshold LEAK_RUN."""
    root, problems, count = checked_tree(args, leak_problems, "files with code", "leaks",
                                         "leaks")
    run, where = longest_shared_run(given_files(root), below=LEAK_RUN)
    write_meta(args, "leaks", "kit", not problems,
               f"{count} given files with code, none holds an answer-key line the release would "
               f"refuse or {LEAK_RUN} tokens in a row of a "
               f"solution function's body (names and layout aside); the most any shares is "
               f"{run} ({where})" if not problems else f"{len(problems)} leak(s)", checks=count)


def meta_gradescope(args):
    """The autograder zip, unpacked into a fake /autograder, builds with its setup.sh and
    grades a submission (the starter, then the solution) into a valid results.json."""
    import zipfile
    lab = find_lab(args.lab)
    work = Path(args.out)
    shutil.rmtree(work, ignore_errors=True)
    r = subprocess.run([sys.executable, ROOT / "tools" / "labs.py", "gradescope", lab["id"],
                        "--out", work / "zip"], capture_output=True, text=True)
    if r.returncode != 0:
        write_meta(args, "gradescope", lab["id"], False, "tools/labs gradescope failed: " +
                   (r.stdout + r.stderr)[-600:])
    fake = work / "autograder"
    with zipfile.ZipFile(work / "zip" / "autograder.zip") as z:
        z.extractall(fake)
        for info in z.infolist():  # as unzip does: keep each file's mode
            mode = (info.external_attr >> 16) & 0o777
            if mode:
                (fake / info.filename).chmod(mode)
    env = dict(os.environ, AUTOGRADER_ROOT=str(fake))
    r = subprocess.run([fake / "setup.sh"], env=env, capture_output=True, text=True)
    if r.returncode != 0:
        write_meta(args, "gradescope", lab["id"], False, "setup.sh failed: " + r.stdout[-600:])
    scores = []
    for who, folder in (("starter", ROOT / "labs" / lab["id"]),
                        ("solution", ROOT / "solutions" / lab["id"])):
        sub = fake / "submission"
        shutil.rmtree(sub, ignore_errors=True)
        # The solution as a student's repository would hold it, two folders down.
        where = sub if who == "starter" else sub / "my-repo" / "labs" / lab["id"]
        where.mkdir(parents=True)
        for f in lab["student"]:
            shutil.copyfile(folder / f, where / f)
        (sub / "notes.txt").write_text("a stray file in the submission, ignored\n")
        r = subprocess.run([fake / "run_autograder"], env=env, capture_output=True, text=True)
        try:
            res = json.loads((fake / "results" / "results.json").read_text(encoding="utf-8"))
        except (OSError, json.JSONDecodeError):
            write_meta(args, "gradescope", lab["id"], False, f"run_autograder ({who}) wrote no "
                       "results.json: " + (r.stdout + r.stderr)[-600:])
        problems = gradescope_schema_problems(res)
        if problems:
            write_meta(args, "gradescope", lab["id"], False, f"results.json ({who}): " +
                       "; ".join(problems[:3]))
        scores.append((who, res["score"], sum(t["max_score"] for t in res["tests"])))
        (fake / "results" / "results.json").unlink()
    (starter, s0, m0), (solution, s1, m1) = scores
    ok = s0 == 0 and s1 == m1 and m1 > 0
    write_meta(args, "gradescope", lab["id"], ok,
               f"setup.sh built the unpacked zip; run_autograder gave the starter {s0:g} / "
               f"{m0:g} and the solution (two folders down) {s1:g} / {m1:g}; results.json "
               "valid both times",
               checks=2)


def gradescope_schema_problems(res):
    """Gradescope's results.json: top-level score, tests[] with name, score, max_score,
    status, output, visibility."""
    p = []
    if not isinstance(res.get("score"), (int, float)):
        p.append("no numeric top-level score")
    tests = res.get("tests")
    if not isinstance(tests, list) or not tests:
        return p + ["no tests[]"]
    for i, t in enumerate(tests):
        for key, kind in (("name", str), ("score", (int, float)), ("max_score", (int, float)),
                          ("status", str), ("output", str), ("visibility", str)):
            if not isinstance(t.get(key), kind):
                p.append(f"tests[{i}].{key} missing or of the wrong type")
        if t.get("status") not in ("passed", "failed"):
            p.append(f"tests[{i}].status is '{t.get('status')}'")
        if t.get("output_format", "text") not in ("text", "html", "simple_format", "md", "ansi"):
            p.append(f"tests[{i}].output_format is '{t.get('output_format')}'")
        if t.get("visibility") not in ("visible", "hidden", "after_due_date", "after_published"):
            p.append(f"tests[{i}].visibility is '{t.get('visibility')}'")
        if isinstance(t.get("score"), (int, float)) and isinstance(t.get("max_score"), (int, float)) \
                and not 0 <= t["score"] <= t["max_score"]:
            p.append(f"tests[{i}].score outside [0, max_score]")
    if isinstance(res.get("score"), (int, float)) and \
            abs(res["score"] - sum(t.get("score", 0) for t in tests)) > 1e-6:
        p.append("score is not the sum of the tests' scores")
    return p


def cmd_fuzz(args):
    """A long libFuzzer session on one target of tests/fuzz/ (CTest runs each for seconds). Its
    corpus grows across sessions in build/fuzz/long/TARGET/corpus/; a finding (crash, sanitizer
    report, uncaught exception, an error of more than one line, a hang) stops the session and
    is saved in build/fuzz/long/TARGET/findings/, to replay with build/fuzz/fuzz_TARGET FILE."""
    configure()
    clang = next((c for c in ("clang++", "clang++-14", "clang++-15", "clang++-16")
                  if shutil.which(c)), "")
    fuzz_build = BUILD / "fuzz"
    generator = "Ninja" if shutil.which("ninja") else ""
    if run(["cmake", f"-DCLANGXX={clang}", f"-DSOURCE={ROOT / 'tests' / 'fuzz'}",
            f"-DBINARY={fuzz_build}", f"-DGENERATOR={generator}",
            f"-DCCACHE={shutil.which('ccache') or ''}",
            "-P", ROOT / "tests" / "fuzz" / "Build.cmake"]) != 0:
        die("the fuzz targets did not build (see above)")
    work = BUILD / "fuzz" / "long" / args.target
    for d in ("corpus", "findings"):
        (work / d).mkdir(parents=True, exist_ok=True)
    say(f"fuzzing {args.target} for {args.minutes:g} min (nice); Ctrl-C stops it")
    dict_file = ROOT / "tests" / "fuzz" / f"{args.target}.dict"
    rc = run(["nice", fuzz_build / f"fuzz_{args.target}",
              *([f"-dict={dict_file}"] if dict_file.exists() else []),
              f"-max_total_time={round(args.minutes * 60)}",
              "-timeout=10", "-rss_limit_mb=2048", "-print_final_stats=1",
              f"-artifact_prefix={work / 'findings'}/", work / "corpus",
              ROOT / "tests" / "fuzz" / "corpus" / args.target])
    found = sorted((work / "findings").iterdir())
    corpus = len(list((work / "corpus").iterdir()))
    if rc != 0 or found:
        die(f"{args.target}: {len(found)} finding(s) in {work / 'findings'} (replay one with "
            f"{fuzz_build / ('fuzz_' + args.target)} FILE); corpus {corpus} inputs")
    say(f"{args.target}: no finding; the corpus ({work / 'corpus'}) holds {corpus} inputs")


# ------------------------------------------------------------------------------------ main

# Each meta-check's kind and the function that runs it.
META_KINDS = {
    "starter": meta_starter,
    "mutant": meta_mutant,
    "refs": meta_refs,
    "rubric": meta_rubric,
    "hostile": meta_hostile,
    "release": meta_release,
    "gradescope": meta_gradescope,
    "citations": meta_citations,
    "points": meta_points,
    "tasks": meta_tasks,
    "batch": meta_batch,
    "pictures": meta_pictures,
    "classroom": meta_classroom,
    "leaks": meta_leaks,
    "compare": meta_compare,
}


def main():
    # In the student release (no solutions/) the instructor's commands and flags still parse
    # (and say they need the instructor's kit) but are not listed.
    kit = has_solutions()
    about = __doc__ if kit else __doc__.split("\nInstructors:")[0] + "\n"

    def ih(text):
        return {"help": text} if kit else {}

    def iflag(text):
        return text if kit else argparse.SUPPRESS

    p = argparse.ArgumentParser(
        prog="tools/labs", description=about,
        formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = p.add_subparsers(dest="command", required=True, metavar="COMMAND")
    sub.add_parser("setup", help="install the system packages (apt-get) and configure build/")
    b = sub.add_parser("build", help="build everything (or only the CMake targets named)")
    b.add_argument("targets", nargs="*", metavar="TARGET")
    r = sub.add_parser("run", help="build and run one lab: tools/labs run 03-durer [-- flags]")
    r.add_argument("lab", help="lab id, number or name: 03-durer, 03, durer")
    r.add_argument("--solution", action="store_true", help=iflag("the instructor's solution instead"))
    r.add_argument("flags", nargs="*", help="after --: the lab's own flags (try -- --help)")
    sub.add_parser("gallery", help=("every lab's solution" if kit else "every lab as your code "
                   "draws it") + ", in chapter order, on its default scene "
                   "(or its pictures.txt's gallery: arguments): build/gallery/")
    t = sub.add_parser("test", help="build and run every test and the meta-checks, or only "
                       "one lab's: tools/labs test 03-durer")
    t.add_argument("lab", nargs="?", help="lab id, number or name: only that lab's targets, "
                   "tests and meta-checks")
    g = sub.add_parser("grade", help="grade a lab: points per task and a reason per failed check")
    g.add_argument("lab")
    g.add_argument("--submission", metavar="DIR", help="a folder with the student files "
                   "(default: labs/LAB); only the lab's student files are taken from it")
    g.add_argument("--submissions", metavar="DIR", help=iflag("instructors: grade every "
                   "sub-folder of DIR (one submission each) into a gradebook"))
    g.add_argument("--jobs", metavar="N", help=iflag("with --submissions: how many at a time "
                   "(default: one per core)"))
    g.add_argument("--format", choices=["text", "html", "gradescope", "classroom"],
                   default="text",
                   help="besides report.txt and report.html (always written): gradescope "
                   "writes results.json too")
    g.add_argument("--task", metavar="NN.k", help="grade only this task's rubric entries "
                   "(visible and hidden): --task 03.2")
    g.add_argument("--out", metavar="DIR", help="where reports go (default build/grade/LAB)")
    c = sub.add_parser("compare", help="compare two images as the grader does "
                       "(exit 0 pass, 1 fail, 2 unreadable)")
    c.add_argument("a", help="reference image")
    c.add_argument("b", help="image to check")
    c.add_argument("--lab", help="use this lab's thresholds")
    c.add_argument("--diff", help="write the difference picture here")
    rl = sub.add_parser("release", **ih("write the student release (no solutions, hidden "
                        "variants or mutants) into DIR"))
    rl.add_argument("dir")
    cl = sub.add_parser("classroom", **ih("write a lab's GitHub Classroom template repository"))
    cl.add_argument("lab")
    cl.add_argument("dir")
    gs = sub.add_parser("gradescope", **ih("write a lab's Gradescope autograder zip"))
    gs.add_argument("lab")
    gs.add_argument("--out", metavar="DIR", help="default build/gradescope/LAB")
    f = sub.add_parser("refs", **ih("re-render a lab's reference images for review"))
    f.add_argument("lab")
    f.add_argument("--accept", action="store_true", help="replace the committed references")
    pc = sub.add_parser("pictures", **ih("instructors: remake the handout's pictures that are "
                        "not references (renders, window screenshots, study plots) from the "
                        "solution, by handouts/images/LAB/pictures.txt, for review"))
    pc.add_argument("lab", nargs="?", help="lab id, number or name (default: every lab)")
    pc.add_argument("--accept", action="store_true", help="copy the pictures that changed over "
                    "the committed ones")
    mu = sub.add_parser(
        "mutant", **ih("instructors: make or remake a mutant, tests/LAB/mutants/NAME.patch"),
        description="Writes tests/LAB/mutants/NAME.patch, a mutant: the solution with one "
        "classic mistake, as a header (Mutant, Caught-by, Expect) and a diff against one file "
        "of solutions/LAB/ (common/README.md, 'Mutants'). Copy the solution file, put the "
        "mistake in the copy, then: tools/labs mutant 03-durer x-not-flipped --from COPY "
        "--what 'x is not flipped' --caught-by Unit.Task2_FlipsX --expect 'x not flipped'. "
        "An existing patch keeps its header lines unless a flag replaces them; a new one "
        "without them asks (on a terminal). When an edit to the solution leaves a patch that "
        "no longer applies (the build says so in one line), --refresh remakes it from the old "
        "patch.")
    mu.add_argument("lab")
    mu.add_argument("name", help="the mutant's name: lower-case words joined by '-'")
    how = mu.add_mutually_exclusive_group(required=True)
    how.add_argument("--from", dest="from_file", metavar="COPY",
                     help="an edited copy of a solution file (named like it, or see --file)")
    how.add_argument("--refresh", action="store_true", help="remake the patch against the "
                     "solution as it is now (the old patch applied with fuzz)")
    mu.add_argument("--file", metavar="NAME", help="the solution file COPY is a copy of, when "
                    "COPY has another name (durer.cpp)")
    mu.add_argument("--what", metavar="WORDS", help="the Mutant: line, the mistake in words")
    mu.add_argument("--caught-by", metavar="Suite.Test", help="the Caught-by: line, the test "
                    "that must fail")
    mu.add_argument("--expect", metavar="WORDS", help="the Expect: line, words the test's "
                    "failure (and the grader's reason) must say")
    c = sub.add_parser("calibrate", **ih("instructors: a statistical lab's tests at more seeds "
                       "(the solution must pass at each, every mutant must be caught at each)"))
    c.add_argument("lab")
    c.add_argument("--seeds", type=int, default=20)
    fz = sub.add_parser("fuzz", **ih("instructors: a long libFuzzer session on one parser "
                        "(tests/fuzz/): tools/labs fuzz scene --minutes 10"))
    fz.add_argument("target", choices=["durer", "scene", "obj", "points", "mesh"])
    fz.add_argument("--minutes", type=float, default=10)
    m = sub.add_parser("meta")  # used by CTest; not for people
    m.add_argument("kind", choices=sorted(META_KINDS))
    m.add_argument("--patch")
    m.add_argument("--lab")
    m.add_argument("--binary")
    m.add_argument("--built")  # mutant: the build's folder for it (build/mutants/LAB/NAME)
    m.add_argument("--compare")
    m.add_argument("--refs")
    m.add_argument("--stage")
    m.add_argument("--out")
    m.add_argument("--root")  # citations, points, tasks, leaks: check this folder instead
    m.add_argument("--full", action="store_true")  # batch: every mutant and hostile change too
    m.add_argument("--self-test", action="store_true")  # citations, mutant, leaks: planted faults
    argv = sys.argv[1:]
    lab_flags = []
    if "--" in argv:  # everything after -- belongs to the lab's program
        i = argv.index("--")
        argv, lab_flags = argv[:i], argv[i + 1:]
    args = p.parse_args(argv)
    if args.command == "run":
        args.flags = args.flags + lab_flags
    elif lab_flags:
        die(f"'{args.command}' takes no flags after --")
    {"setup": cmd_setup, "build": cmd_build, "run": cmd_run, "gallery": cmd_gallery,
     "test": cmd_test, "refs": cmd_refs, "calibrate": cmd_calibrate, "meta": cmd_meta, "grade": cmd_grade,
     "pictures": cmd_pictures,
     "compare": cmd_compare, "release": cmd_release, "gradescope": cmd_gradescope,
     "classroom": cmd_classroom,
     "mutant": cmd_mutant,
     "fuzz": cmd_fuzz}[
        args.command](args)


if __name__ == "__main__":
    main()
