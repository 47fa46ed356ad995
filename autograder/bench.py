"""``python -m autograder bench`` (``make bench``): the kit's grading against stock nbgrader.

Builds N submitted notebooks (default 200, spread over the four assignments, of the example
class's kinds: full marks, each misconception, partly right, blank), grades them with stock
``nbgrader autograde`` (its command line, in a copy of the course) and with ``grade-class`` in the
same run, checks that the gradebooks agree cell by cell, and prints the times. Also the kit's time
with feedback pages and pictures, and the median latency of a student-side ``check()`` beside
``nbgrader validate`` on the same notebook. The last line is::

    kit vs nbgrader autograde: N notebooks, nbgrader S1 s, kit S2 s, ratio R

Hostile and corrupt hand-ins are left out here: stock nbgrader is fooled or stopped by them (that
is what the kit's confinement is for), so their scores cannot agree.
"""

from __future__ import annotations

import json
import os
import platform
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from . import ASSIGNMENTS

#: Hand-in kinds of the example class that stock nbgrader grades honestly.
BENCH_KINDS = ("correct", "buggy", "blank")


def add_arguments(parser) -> None:
    parser.add_argument("--notebooks", type=int, default=200, metavar="N",
                        help="submitted notebooks to grade (default 200)")
    parser.add_argument("--workers", type=int, default=None,
                        help="the kit's local worker processes (default: the cores available)")
    parser.add_argument("--keep", type=Path, default=None,
                        help="build the courses here and keep them (default: a temporary folder)")
    parser.add_argument("--checks", type=int, default=7,
                        help="repetitions of check() and nbgrader validate for the medians")


def bench_handins(n: int):
    """``n`` hand-ins spread over the four assignments in the example class's proportions.

    Per assignment, the honest hand-ins of the class (see :data:`BENCH_KINDS`) in student order
    are repeated, so the benchmark grades what a class hands in: mostly full marks, every
    catalogued misconception, some partly right, a blank one.
    """
    from .demo import example_class_module

    make_class = example_class_module()
    plan = make_class.plan(make_class.load_roster())
    kinds = {a: [per[a].kind for _, per in sorted(plan.items())
                 if per[a].kind.split(":")[0] in BENCH_KINDS] for a in ASSIGNMENTS}
    handins = []
    for i in range(n):
        assignment = ASSIGNMENTS[i % len(ASSIGNMENTS)]
        kind = kinds[assignment][(i // len(ASSIGNMENTS)) % len(kinds[assignment])]
        handins.append(make_class.Handin(f"s{i:04d}", assignment, kind, None))
    return make_class, handins


def _timed(command: list[str], cwd: Path, env: dict) -> float:
    started = time.perf_counter()
    subprocess.run(command, cwd=cwd, env=env, check=True, stdout=subprocess.DEVNULL,
                   stderr=subprocess.DEVNULL)
    return time.perf_counter() - started


def check_latency(notebook: Path, function: str, repetitions: int, env: dict) -> float:
    """Median seconds of one student-side ``check(function)`` in a warm Jupyter kernel.

    The kernel runs the notebook's code cells first, as a student who pressed "Run All" (so the
    imports and the first check are paid for); then ``check`` of a right answer is executed
    ``repetitions`` times, each timed from the request to the kernel going idle, table and
    picture included.
    """
    import nbformat
    from jupyter_client.manager import start_new_kernel

    nb = nbformat.read(str(notebook), as_version=4)
    manager, client = start_new_kernel(kernel_name="python3", env=env, cwd=str(notebook.parent),
                                       stderr=subprocess.DEVNULL)
    try:
        for cell in nb.cells:
            if cell.cell_type == "code":
                client.execute_interactive(cell.source, timeout=120, output_hook=_drop)
        times = []
        for _ in range(repetitions):
            started = time.perf_counter()
            reply = client.execute_interactive(f"check({function})", timeout=60,
                                               output_hook=_drop)
            times.append(time.perf_counter() - started)
            if reply["content"]["status"] != "ok":
                raise RuntimeError(f"check({function}) failed in the kernel: "
                                   f"{reply['content'].get('evalue')}")
        return statistics.median(times)
    finally:
        client.stop_channels()
        manager.shutdown_kernel(now=True)


def _drop(message) -> None:
    """Output of the kernel, not shown (the benchmark prints its own lines)."""


def compare_gradebooks(theirs: dict, ours: dict) -> tuple[list, list]:
    """Cells whose scores differ, and (student, assignment) pairs graded by only one side.

    Both are :func:`autograder.classroom.gradebook.read_scores` dicts. A cell either side left
    for manual grading (``None``) counts as 0, as nbgrader's totals count it.
    """
    disagree = [(key, cell, theirs.get(key, {}).get(cell), value)
                for key, cells in ours.items() for cell, value in cells.items()
                if abs((theirs.get(key, {}).get(cell) or 0.0) - (value or 0.0)) > 1e-6]
    return disagree, sorted(set(theirs) ^ set(ours))


def profile_lines(phases: dict, notebooks: int, wall: float, workers: int) -> list[str]:
    """The kit's time per submission by phase (ms), from :attr:`ClassRun.phases`."""
    lines = [f"  wall {wall / notebooks * 1000:.0f} ms per notebook on {workers} workers"]
    for phase, label in (("grade", "grading in a worker (sandbox, comparisons, diagnosis)"),
                         ("pictures", "pictures in a worker"),
                         ("autograded", "autograded/ notebook"), ("pages", "feedback page"),
                         ("gradebook", "gradebook transaction"), ("journal", "journal row"),
                         ("reports", "class reports (once)")):
        if phase in phases:
            per = phases[phase] if phase == "reports" else phases[phase] / notebooks
            lines.append(f"  {label}: {per * 1000:.0f} ms" + ("" if phase == "reports" else
                                                               " per notebook"))
    return lines


def run(args) -> int:
    from .classroom.cli import grade_class
    from .classroom.gradebook import read_scores
    from .classroom.layout import load_layout
    from .classroom.runner import default_workers

    work = Path(args.keep) if args.keep else Path(tempfile.mkdtemp(prefix="rotkit-bench-"))
    make_class, handins = bench_handins(args.notebooks)
    env = make_class.nbgrader_env()
    workers = args.workers or default_workers()
    print(f"building the course and {len(handins)} notebooks in {work} ...", flush=True)
    base = work / "course"
    if base.exists():
        shutil.rmtree(base)
    make_class.build_course(base)
    for handin in handins:
        make_class.write_handin(base, handin)
    copies = {}
    for name in ("nbgrader", "kit", "kit-feedback"):
        copies[name] = work / name
        if copies[name].exists():
            shutil.rmtree(copies[name])
        shutil.copytree(base, copies[name])

    print("stock nbgrader autograde ...", flush=True)
    nbgrader_s = sum(_timed([sys.executable, "-m", "nbgrader", "autograde", a, "--force"],
                            copies["nbgrader"], env) for a in ASSIGNMENTS)
    print(f"  {nbgrader_s:.1f} s", flush=True)

    print(f"kit grade-class, {workers} workers (scores) ...", flush=True)
    started = time.perf_counter()
    scores_run = grade_class(copies["kit"], workers=workers, feedback=False, stream=_Quiet())
    kit_s = time.perf_counter() - started
    print(f"  {kit_s:.1f} s", flush=True)
    print("\n".join(profile_lines(scores_run.phases, len(handins), kit_s, workers)), flush=True)

    print(f"kit grade-class, {workers} workers (scores, feedback pages and pictures) ...",
          flush=True)
    started = time.perf_counter()
    pages_run = grade_class(copies["kit-feedback"], workers=workers, feedback=True,
                            stream=_Quiet())
    kit_feedback_s = time.perf_counter() - started
    print(f"  {kit_feedback_s:.1f} s", flush=True)
    print("\n".join(profile_lines(pages_run.phases, len(handins), kit_feedback_s, workers)),
          flush=True)
    pictures = sum(len(list(page.parent.glob("*.png"))) for page in pages_run.pages.values())

    theirs = read_scores(*_db(load_layout(copies["nbgrader"])))
    ours = read_scores(*_db(load_layout(copies["kit"])))
    disagree, missing = compare_gradebooks(theirs, ours)

    print("student-side check() and nbgrader validate ...", flush=True)
    notebook = work / "check" / "clipping.ipynb"
    notebook.parent.mkdir(exist_ok=True)
    notebook.write_bytes(make_class.handin_bytes(
        make_class.Handin("check", "clipping", "correct", None),
        base / "release" / "clipping" / "clipping.ipynb"))
    validate = statistics.median(
        _timed([sys.executable, "-m", "nbgrader", "validate", str(notebook)], work, env)
        for _ in range(max(1, args.checks // 2)))
    check_s = check_latency(notebook, "clip_line", args.checks, env)

    print(f"machine: {platform.machine()}, {_cores()} cores, Python {platform.python_version()}, "
          f"load average {os.getloadavg()[0]:.1f} at the end, {time.strftime('%Y-%m-%d')}")
    print(f"scores agree: {'yes' if not disagree and not missing else 'NO'} "
          f"({sum(len(c) for c in ours.values())} grade cells compared)")
    for key, cell, nbg, kit in disagree[:10]:
        print(f"  {key[0]}/{key[1]} {cell}: nbgrader {nbg}, kit {kit}")
    for key in missing[:10]:
        print(f"  {key[0]}/{key[1]}: graded by only one of the two")
    print(f"kit with feedback pages and pictures ({len(pages_run.pages)} pages, {pictures} "
          f"pictures): {kit_feedback_s:.1f} s, ratio {nbgrader_s / kit_feedback_s:.1f}")
    print(f"student-side check() median {check_s * 1000:.0f} ms; "
          f"nbgrader validate median {validate * 1000:.0f} ms (same notebook)")
    summary = {"notebooks": len(handins), "workers": workers, "nbgrader_s": nbgrader_s,
               "kit_s": kit_s, "kit_feedback_s": kit_feedback_s, "check_s": check_s,
               "validate_s": validate, "phases_scores": scores_run.phases,
               "phases_feedback": pages_run.phases, "agree": not disagree and not missing}
    (work / "bench.json").write_text(json.dumps(summary, indent=1) + "\n")
    if not args.keep:
        shutil.rmtree(work, ignore_errors=True)
    print(f"kit vs nbgrader autograde: {len(handins)} notebooks, nbgrader {nbgrader_s:.1f} s, "
          f"kit {kit_s:.1f} s, ratio {nbgrader_s / kit_s:.1f}")
    return 0 if not disagree and not missing else 1


def _db(layout):
    return layout.db_url, layout.course_id


def _cores() -> int:
    from .classroom.runner import default_workers

    return default_workers()


class _Quiet:
    """A stream that drops progress lines (the benchmark prints its own)."""

    def write(self, text: str) -> int:
        return len(text)

    def flush(self) -> None:
        pass

    def isatty(self) -> bool:
        return False
