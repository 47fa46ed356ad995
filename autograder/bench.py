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
    """``n`` hand-ins cycling through the example class's honest kinds, per assignment."""
    from .demo import example_class_module

    make_class = example_class_module()
    plan = make_class.plan(make_class.load_roster())
    kinds = {a: sorted({h.kind for per in plan.values() for h in [per[a]]
                        if h.kind.split(":")[0] in BENCH_KINDS}) for a in ASSIGNMENTS}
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


def check_latency(repetitions: int) -> float:
    """Median seconds of one student-side ``check()`` of a right answer, in a warm kernel."""
    import matplotlib

    matplotlib.use("Agg")
    from solutions.clipping import clip_line

    from .student import check

    check(clip_line)  # the first call imports; a student's kernel pays that once
    times = []
    for _ in range(repetitions):
        started = time.perf_counter()
        check(clip_line)
        times.append(time.perf_counter() - started)
    return statistics.median(times)


def run(args) -> int:
    from .classroom.cli import grade_class
    from .classroom.gradebook import read_scores
    from .classroom.layout import load_layout

    work = Path(args.keep) if args.keep else Path(tempfile.mkdtemp(prefix="rotkit-bench-"))
    make_class, handins = bench_handins(args.notebooks)
    env = make_class.nbgrader_env()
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

    print("kit grade-class (scores) ...", flush=True)
    started = time.perf_counter()
    grade_class(copies["kit"], workers=args.workers, feedback=False, stream=_Quiet())
    kit_s = time.perf_counter() - started
    print(f"  {kit_s:.1f} s", flush=True)

    print("kit grade-class (scores, feedback pages and pictures) ...", flush=True)
    started = time.perf_counter()
    grade_class(copies["kit-feedback"], workers=args.workers, feedback=True, stream=_Quiet())
    kit_feedback_s = time.perf_counter() - started
    print(f"  {kit_feedback_s:.1f} s", flush=True)

    theirs = read_scores(*_db(load_layout(copies["nbgrader"])))
    ours = read_scores(*_db(load_layout(copies["kit"])))
    disagree = [(key, cell, theirs.get(key, {}).get(cell), value)
                for key, cells in ours.items() for cell, value in cells.items()
                if abs((theirs.get(key, {}).get(cell) or 0.0) - (value or 0.0)) > 1e-6]
    missing = sorted(set(theirs) ^ set(ours))

    notebook = copies["nbgrader"] / "release" / "clipping" / "clipping.ipynb"
    validate = statistics.median(
        _timed([sys.executable, "-m", "nbgrader", "validate", str(notebook)], work, env)
        for _ in range(max(1, args.checks // 2)))
    check_s = check_latency(args.checks)

    print(f"machine: {platform.machine()}, {_cores()} cores, {platform.python_version()}, "
          f"{time.strftime('%Y-%m-%d')}")
    print(f"scores agree: {'yes' if not disagree and not missing else 'NO'} "
          f"({sum(len(c) for c in ours.values())} grade cells compared)")
    for key, cell, nbg, kit in disagree[:10]:
        print(f"  {key[0]}/{key[1]} {cell}: nbgrader {nbg}, kit {kit}")
    for key in missing[:10]:
        print(f"  {key[0]}/{key[1]}: graded by only one of the two")
    print(f"kit with feedback pages and pictures: {kit_feedback_s:.1f} s, "
          f"ratio {nbgrader_s / kit_feedback_s:.1f}")
    print(f"student-side check() median {check_s * 1000:.0f} ms; "
          f"nbgrader validate median {validate * 1000:.0f} ms")
    summary = {"notebooks": len(handins), "nbgrader_s": nbgrader_s, "kit_s": kit_s,
               "kit_feedback_s": kit_feedback_s, "check_s": check_s, "validate_s": validate}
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
