"""Grading a class: every sub-folder of a folder is one submission (tools/labs grade LAB
--submissions DIR). Each is graded by the same grader as one submission (tests/grader/grade.py:
its own scratch build, every task in its own sandbox), several at a time, and the batch writes
a gradebook (CSV), each submission's report, and an index page sorted by score with the pairs
of submissions whose code is much alike (a courtesy for the instructor, never a verdict)."""
import concurrent.futures
import csv
import hashlib
import html
import json
import os
import re
import sys
import threading
import time
from pathlib import Path

import grade as grader

# A submission's code counts as shared with another's from this many tokens in a row (after
# names, numbers' spelling, comments and layout are set aside, as the release's leak check does,
# and braces and `const`, which a copier adds or drops for free), when the starter does not have
# them. Measured on two labs (10, 12) with two solutions each written from the handout alone,
# without the official one: the two students shared no run of 64 (their longest: 35 and 39
# tokens), but a student who follows the handout's recipes closely shares up to 39% of the
# smaller file's runs with the official solution (lab 12: forced one-line bodies chain through
# the starter's signatures), while copies of it, commented, renamed, reflowed, braced and with
# `const` dropped, share 100%. So a pair is "much alike" from SIMILAR_FRACTION of the smaller
# one's runs; pairs below it that share some runs are listed apart, as what a handout dictates.
SIMILAR_RUN = 64
SIMILAR_DROP = frozenset({"{", "}", "const"})
SIMILAR_FRACTION = 0.5


def similarity_tokens(text, code_tokens):
    """The token sequence the similarity list compares: code_tokens' spellings without
    SIMILAR_DROP."""
    return [t[0] for t in code_tokens(text) if t[0] not in SIMILAR_DROP]


def fingerprint(lab, files, root):
    """A hash of what decides a submission's grade: its student files and the kit's side (the
    grader, the framework, the lab's given code, tests, references and rubric). A rerun with the
    same fingerprint keeps the earlier report."""
    h = hashlib.sha256()
    for name in sorted(files):
        h.update(name.encode() + b"\0" + Path(files[name]).read_bytes() + b"\0")
    kit = [root / "tests" / "grader" / "grade.py", root / "CMakeLists.txt"]
    for top in (root / "common", root / "labs" / lab["id"], root / "tests" / lab["id"]):
        kit += sorted(p for p in top.rglob("*") if p.is_file())
    for p in kit:
        if p.is_file():
            h.update(str(p.relative_to(root)).encode() + b"\0" + p.read_bytes() + b"\0")
    return h.hexdigest()


def status_of(report):
    """A few words for the gradebook: the first task's status (a submission that does not
    compile, crashed, tampered), cut before its details; "not implemented" for a starter;
    else "graded"."""
    if report.get("error"):
        return "grader error: " + report["error"][:80]
    for t in report["tasks"]:
        if t["status"]:
            return re.split(r" \(|: ", t["status"], maxsplit=1)[0][:80]
    reasons = [c["reason"] for t in report["tasks"] for c in t["checks"] if not c["passed"]]
    if reasons and all(r.startswith("not implemented: ") for r in reasons):
        return "not implemented"
    return "graded"


class Progress:
    """One line for the batch, rewritten in place on a terminal."""

    def __init__(self, total, quiet=False):
        self.total, self.done, self.quiet = total, 0, quiet
        self.start = time.time()
        self.lock = threading.Lock()
        self.tty = sys.stdout.isatty()

    def step(self, name, what):
        with self.lock:
            self.done += 1
            if self.quiet:
                return
            width = 30
            filled = width * self.done // max(self.total, 1)
            line = (f"labs: [{'#' * filled}{'.' * (width - filled)}] {self.done}/{self.total} "
                    f"{time.time() - self.start:5.0f} s  {name}: {what}")
            print(("\r\033[K" if self.tty else "") + line, end="" if self.tty else "\n",
                  flush=True)

    def finish(self):
        if self.tty and not self.quiet:
            print(flush=True)


def submissions_in(folder):
    """The sub-folders of `folder`, sorted by name (hidden ones left out): one per submission."""
    subs = sorted(p for p in Path(folder).iterdir() if p.is_dir() and not p.name.startswith("."))
    return subs


def grade_one(lab, sub, build, out, root, cap_share):
    """Grades one submission into out/<name>/, unless its fingerprint is unchanged. Returns
    (name, report, 'graded' or 'unchanged')."""
    dest = out / sub.name
    files, missing, ambiguous = grader.find_student_files(sub, lab["student"])
    mark = dest / "fingerprint.txt"
    fp = fingerprint(lab, files, root) if not (missing or ambiguous) else None
    if fp and mark.is_file() and mark.read_text().strip() == fp and (dest / "report.json").is_file():
        try:
            return sub.name, json.loads((dest / "report.json").read_text(encoding="utf-8")), \
                "unchanged"
        except json.JSONDecodeError:
            pass
    try:
        report = grader.grade(lab, sub, build, dest, root, kit_ready=True, cap_share=cap_share)
    except Exception as e:  # the grader's own failure on this one: the batch goes on
        dest.mkdir(parents=True, exist_ok=True)
        rubric = grader.load_rubric(lab["id"], root)
        report = {"lab": lab["id"], "title": lab["title"], "submission": str(sub),
                  "tasks": [{"id": t["id"], "title": t["title"], "max": t["points"],
                             "visibility": t["visibility"], "score": 0.0, "checks": [],
                             "status": f"the grader failed: {e}"} for t in rubric["tasks"]],
                  "score": 0.0, "max_score": sum(t["points"] for t in rubric["tasks"]),
                  "error": f"{type(e).__name__}: {e}", "limits": rubric["limits"],
                  "started": time.strftime("%Y-%m-%d %H:%M:%S"), "hidden_points": 0,
                  "only_task": None, "rubric_entries": len(rubric["tasks"]), "sandbox": "?"}
    grader.write_reports(report, dest, {"text", "html"})
    if fp and not report.get("error"):
        mark.write_text(fp + "\n")
    else:
        mark.unlink(missing_ok=True)
    return sub.name, report, "graded"


def code_windows(lab, sub, starter, n, code_tokens, windows):
    """Hashes of every n tokens in a row of a submission's student files that the starter
    does not have (tools/labs.py's tokenizer, `code_tokens` and `windows`, as the release's
    leak check uses it: names become one placeholder)."""
    files, missing, ambiguous = grader.find_student_files(sub, lab["student"])
    if missing or ambiguous:
        return set()
    seen = set()
    for name, path in files.items():
        try:
            text = Path(path).read_text(encoding="utf-8", errors="replace")
        except OSError:
            continue
        seen |= set(windows(similarity_tokens(text, code_tokens), n))
    return seen - starter


def similar_pairs(lab, subs, root, code_tokens, windows, n=SIMILAR_RUN):
    """[(a, b, shared windows, fraction of the smaller one's own code)] for each pair of
    submissions that share a run of n or more tokens the starter lacks, most alike first."""
    starter = set()
    for name in lab["student"]:
        p = root / "labs" / lab["id"] / name
        if p.is_file():
            starter |= set(windows(similarity_tokens(p.read_text(encoding="utf-8"), code_tokens),
                                   n))
    sets = {s.name: code_windows(lab, s, starter, n, code_tokens, windows) for s in subs}
    names = sorted(sets)
    pairs = []
    for i, a in enumerate(names):
        for b in names[i + 1:]:
            shared = len(sets[a] & sets[b])
            if shared:
                smaller = min(len(sets[a]), len(sets[b])) or 1
                pairs.append((a, b, shared, shared / smaller))
    return sorted(pairs, key=lambda p: (-p[3], -p[2], p[0], p[1]))


def split_pairs(pairs):
    """(much alike, sharing some runs): similar_pairs' pairs at or above SIMILAR_FRACTION of the
    smaller one's runs, and the rest."""
    return ([p for p in pairs if p[3] >= SIMILAR_FRACTION],
            [p for p in pairs if p[3] < SIMILAR_FRACTION])


def gradebook(lab, results, out, rubric):
    """gradebook.csv: a row per submission, the total, each rubric entry and a status."""
    heads = [f"{t['id']} {t['title']}" + (" (hidden)" if t["visibility"] != "visible" else "")
             for t in rubric["tasks"]]
    path = out / "gradebook.csv"
    with open(path, "w", newline="", encoding="utf-8") as f:
        w = csv.writer(f)
        w.writerow(["submission", "score", "max"] + heads + ["status"])
        for name, report in sorted(results.items()):
            by = [t["score"] for t in report["tasks"]]
            w.writerow([name, f"{report['score']:g}", f"{report['max_score']:g}"]
                       + [f"{s:g}" for s in by] + [status_of(report)])
    return path


def index_page(lab, results, pairs, out, elapsed, jobs, counts):
    e = html.escape
    rows = []
    for name, report in sorted(results.items(), key=lambda kv: (-kv[1]["score"], kv[0])):
        rows.append(f"<tr><td><a href='{e(name)}/report.html'>{e(name)}</a></td>"
                    f"<td class='n'>{report['score']:g} / {report['max_score']:g}</td>"
                    f"<td>{e(status_of(report))}</td></tr>")
    def table(rows):
        return ("<table><tr><th>one</th><th>the other</th><th>shared runs</th>"
                "<th>of the smaller</th></tr>"
                + "".join(f"<tr><td>{e(a)}</td><td>{e(b)}</td><td class='n'>{n}</td>"
                          f"<td class='n'>{100 * frac:.0f}%</td></tr>" for a, b, n, frac in rows)
                + "</table>") if rows else "<p>None.</p>"
    alike, some = split_pairs(pairs)
    page = (
        "<!doctype html><meta charset='utf-8'>"
        f"<title>{e(lab['id'])}: {len(results)} submissions</title>"
        "<style>body{font-family:sans-serif;max-width:60em;margin:2em auto;color:#222}"
        "td,th{padding:2px 10px;text-align:left}.n{text-align:right}"
        "tr:nth-child(even){background:#f4f4f4}</style>"
        f"<h1>{e(lab['id'])}: {e(lab['title'])}</h1>"
        f"<p>{len(results)} submissions: {counts['graded']} graded in this run, {jobs} at a "
        f"time, in {elapsed:.0f} s; {counts['unchanged']} unchanged since an earlier run (their "
        "files and the kit's are the same) kept their reports. The scores are in "
        "<a href='gradebook.csv'>gradebook.csv</a>.</p>"
        "<table><tr><th>submission</th><th>score</th><th>status</th></tr>"
        + "".join(rows) + "</table>"
        "<h2>Submissions whose code is much alike</h2>"
        f"<p>Pairs that share runs of {SIMILAR_RUN} or more tokens in a row that the starter "
        "does not have, once names, comments, layout, braces and <code>const</code> are set "
        f"aside, for {100 * SIMILAR_FRACTION:.0f}% or more of the smaller one's runs. A "
        "courtesy, not a verdict: look at the two before you conclude anything.</p>"
        + table(alike)
        + "<h2>Pairs that share some runs</h2>"
        f"<p>Below {100 * SIMILAR_FRACTION:.0f}%: most often code the handout and the header "
        "leave no choice about (honest solutions written from the handout have shared up to "
        "39% with the official one); a copy of one task only also lands here.</p>"
        + table(some))
    (out / "index.html").write_text(page, encoding="utf-8")
    return out / "index.html"


def grade_batch(lab, folder, build, out, root, tokenizer, jobs=None, quiet=False):
    """Grades every submission in `folder`. `tokenizer` is (code_tokens, windows) from
    tools/labs.py. Returns (results {name: report}, similar pairs, counts, seconds, jobs,
    the sandbox, the gradebook's path, the index page's path)."""
    subs = submissions_in(folder)
    if not subs:
        raise grader.GradeError(f"{folder}: no sub-folders (one per submission)")
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    sandbox = grader.Sandbox()
    jobs = max(1, int(jobs or os.cpu_count() or 1))
    if not sandbox.ok and jobs > 1:
        # Without the sandbox a submission could reach another's files: one at a time, and
        # each checked against a snapshot of the kit as a single grading is.
        jobs = 1
    rubric = grader.load_rubric(lab["id"], root)
    # The kit's grading build once, before any submission: graders running side by side must
    # not build the same folder at once.
    grader.SubmissionBuild(lab, build, out, sandbox, root).prepare_kit_build()
    start = time.time()
    progress = Progress(len(subs), quiet)
    results, counts = {}, {"graded": 0, "unchanged": 0}
    with concurrent.futures.ThreadPoolExecutor(max_workers=jobs) as pool:
        futures = [pool.submit(grade_one, lab, s, build, out, root, jobs) for s in subs]
        for fut in concurrent.futures.as_completed(futures):
            name, report, how = fut.result()
            results[name] = report
            counts[how] += 1
            progress.step(name, f"{report['score']:g} / {report['max_score']:g}"
                          + (" (unchanged, not regraded)" if how == "unchanged" else ""))
    progress.finish()
    elapsed = time.time() - start
    pairs = similar_pairs(lab, subs, root, *tokenizer)
    book = gradebook(lab, results, out, rubric)
    page = index_page(lab, results, pairs, out, elapsed, jobs, counts)
    return results, pairs, counts, elapsed, jobs, sandbox, book, page
