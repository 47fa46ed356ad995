"""``python -m autograder bench`` (``make bench``): the kit's grading against stock nbgrader.

Builds N submitted notebooks (default 200, spread over the four assignments, of the example
class's kinds: full marks, each misconception, partly right, blank), grades them with stock
``nbgrader autograde`` (its command line, in a copy of the course) and with ``grade-class`` in the
same run, checks that the gradebooks agree cell by cell, and prints the times. Also the kit's time
with feedback pages and pictures, and on a local Dask cluster of two single-threaded worker
processes (``dask.distributed.LocalCluster``, started before the clock starts, as a cluster
already running is used), against the same nbgrader run. The memory part grades 1,000
submissions in one worker process and prints its peak resident set size and how much it grew once
warm. Then the student's side: the median latency of ``check()`` in a
warm kernel, with its comparison picture and without (``picture=False``), beside ``nbgrader
validate`` on the same notebook; and the frames per second the arcball and the camera viewer
draw while a mouse drags over them in JupyterLab (Debian's Chromium driven by Playwright, as the
browser tests do). The last line of the class part is::

    kit vs nbgrader autograde: N notebooks, nbgrader S1 s, kit S2 s, ratio R

``--only check,widgets`` measures the student's side alone, without the long class part.

Hostile and corrupt hand-ins are left out here: stock nbgrader is fooled or stopped by them (that
is what the kit's confinement is for), so their scores cannot agree.
"""

from __future__ import annotations

import contextlib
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

#: What the benchmark can measure (``--only``): stock nbgrader against ``grade-class`` (local
#: workers and a local Dask cluster), a worker's memory over many submissions, the student-side
#: ``check()``, the widgets' frames per second in a browser.
PARTS = ("class", "memory", "check", "widgets")


def _parts(text: str) -> tuple[str, ...]:
    parts = tuple(part.strip() for part in text.split(",") if part.strip())
    unknown = [part for part in parts if part not in PARTS]
    if unknown or not parts:
        import argparse

        raise argparse.ArgumentTypeError(
            f"{', '.join(unknown) or 'nothing'}: choose from {', '.join(PARTS)}")
    return parts


def add_arguments(parser) -> None:
    parser.add_argument("--notebooks", type=int, default=200, metavar="N",
                        help="submitted notebooks to grade (default 200)")
    parser.add_argument("--workers", type=int, default=None,
                        help="the kit's local worker processes (default: the cores available)")
    parser.add_argument("--keep", type=Path, default=None,
                        help="build the courses here and keep them (default: a temporary folder)")
    parser.add_argument("--checks", type=int, default=25,
                        help="repetitions of check() for its medians (default 25: one check "
                             "takes tens of milliseconds, and the machine's hiccups are of "
                             "that size); nbgrader validate is run a fifth as often, at most 3 "
                             "times")
    parser.add_argument("--only", type=_parts, default=PARTS, metavar="PARTS",
                        help="what to measure, comma-separated: class (nbgrader autograde "
                             "against grade-class, the long part), memory (one worker's "
                             "resident set over --memory-submissions submissions), check "
                             "(check() in a kernel, with and without its picture), widgets "
                             "(frames per second of a drag in JupyterLab); default all four")
    parser.add_argument("--dask-workers", type=int, default=2, metavar="N",
                        help="worker processes of the local Dask cluster (default 2; 0 to skip "
                             "the Dask run)")
    parser.add_argument("--memory-submissions", type=int, default=1000, metavar="N",
                        help="submissions one worker grades for the memory part (default 1000)")
    parser.add_argument("--drag-seconds", type=float, default=3.0, metavar="S",
                        help="how long each timed drag over a widget lasts (default 3)")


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


def check_latency(notebook: Path, function: str, repetitions: int, env: dict
                  ) -> tuple[float, float]:
    """Median seconds of one student-side ``check(function)`` in a warm Jupyter kernel, with its
    picture and without it.

    The kernel runs the notebook's code cells first, as a student who pressed "Run All" (so the
    imports and the first check are paid for); then ``check`` of a right answer is executed
    ``repetitions`` times each way, ``check(function)`` and ``check(function, picture=False)``
    taking turns, each timed from the request to the kernel going idle, table included.

    Returns
    -------
    (float, float)
        The medians with the picture and without it.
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
        times = {True: [], False: []}
        for _ in range(repetitions):
            for picture in (True, False):
                code = f"check({function})" if picture else f"check({function}, picture=False)"
                started = time.perf_counter()
                reply = client.execute_interactive(code, timeout=60, output_hook=_drop)
                times[picture].append(time.perf_counter() - started)
                if reply["content"]["status"] != "ok":
                    raise RuntimeError(f"{code} failed in the kernel: "
                                       f"{reply['content'].get('evalue')}")
        return statistics.median(times[True]), statistics.median(times[False])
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
    parts = args.only
    work = Path(args.keep) if args.keep else Path(tempfile.mkdtemp(prefix="rotkit-bench-"))
    work.mkdir(parents=True, exist_ok=True)
    summary: dict = {"parts": list(parts)}
    lines: list[str] = []
    ok = True
    if "class" in parts:
        ok = run_class(args, work, summary, lines)
    if "memory" in parts:
        run_memory(args, work, summary, lines)
    if "check" in parts:
        run_check(args, work, summary, lines)
    if "widgets" in parts:
        run_widgets(args, work, summary, lines)
    print(f"machine: {platform.machine()}, {_cores()} cores, Python {platform.python_version()}, "
          f"load average {os.getloadavg()[0]:.1f} at the end, {time.strftime('%Y-%m-%d')}")
    print("\n".join(lines))
    (work / "bench.json").write_text(json.dumps(summary, indent=1) + "\n")
    if not args.keep:
        shutil.rmtree(work, ignore_errors=True)
    return 0 if ok else 1


def run_class(args, work: Path, summary: dict, lines: list[str]) -> bool:
    """Stock ``nbgrader autograde`` against ``grade-class`` on the same hand-ins; whether the
    gradebooks agree. The course it builds is kept in ``work / "course"`` for :func:`run_check`."""
    from .classroom.cli import grade_class
    from .classroom.gradebook import read_scores
    from .classroom.layout import load_layout
    from .classroom.runner import default_workers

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
    names = ("nbgrader", "kit", "kit-feedback") + (("kit-dask",) if args.dask_workers else ())
    for name in names:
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

    dask_s = None
    if args.dask_workers > 0:
        print(f"kit grade-class on a local Dask cluster, {args.dask_workers} worker processes "
              "(scores) ...", flush=True)
        with local_dask_cluster(args.dask_workers) as address:
            started = time.perf_counter()
            dask_run = grade_class(copies["kit-dask"], scheduler=address, feedback=False,
                                   stream=_Quiet())
            dask_s = time.perf_counter() - started
        print(f"  {dask_s:.1f} s", flush=True)
        print("\n".join(profile_lines(dask_run.phases, len(handins), dask_s,
                                      args.dask_workers)), flush=True)

    theirs = read_scores(*_db(load_layout(copies["nbgrader"])))
    ours = read_scores(*_db(load_layout(copies["kit"])))
    disagree, missing = compare_gradebooks(theirs, ours)
    if dask_s is not None:
        # The Dask run must give the same gradebook as nbgrader too.
        on_dask = compare_gradebooks(theirs, read_scores(*_db(load_layout(copies["kit-dask"]))))
        disagree += on_dask[0]
        missing += on_dask[1]

    lines.append(f"scores agree: {'yes' if not disagree and not missing else 'NO'} "
                 f"({sum(len(c) for c in ours.values())} grade cells compared)")
    for key, cell, nbg, kit in disagree[:10]:
        lines.append(f"  {key[0]}/{key[1]} {cell}: nbgrader {nbg}, kit {kit}")
    for key in missing[:10]:
        lines.append(f"  {key[0]}/{key[1]}: graded by only one of the two")
    lines.append(f"kit with feedback pages and pictures ({len(pages_run.pages)} pages, "
                 f"{pictures} pictures): {kit_feedback_s:.1f} s, "
                 f"ratio {nbgrader_s / kit_feedback_s:.1f}")
    if dask_s is not None:
        lines.append(f"kit on a local Dask cluster ({args.dask_workers} worker processes, one "
                     f"thread each; scores): {dask_s:.1f} s, ratio {nbgrader_s / dask_s:.1f}")
    lines.append(f"kit vs nbgrader autograde: {len(handins)} notebooks, nbgrader "
                 f"{nbgrader_s:.1f} s, kit {kit_s:.1f} s, ratio {nbgrader_s / kit_s:.1f}")
    summary.update({"notebooks": len(handins), "workers": workers, "nbgrader_s": nbgrader_s,
                    "kit_s": kit_s, "kit_feedback_s": kit_feedback_s, "dask_s": dask_s,
                    "dask_workers": args.dask_workers,
                    "phases_scores": scores_run.phases, "phases_feedback": pages_run.phases,
                    "agree": not disagree and not missing})
    return not disagree and not missing


@contextlib.contextmanager
def local_dask_cluster(workers: int):
    """A ``dask.distributed.LocalCluster`` of ``workers`` worker processes with one thread each
    (as ``dask worker --nthreads 1``), on 127.0.0.1, no dashboard; yields the scheduler's
    address."""
    from distributed import LocalCluster

    with LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                      host="127.0.0.1", dashboard_address=None) as cluster:
        yield cluster.scheduler_address


def run_memory(args, work: Path, summary: dict, lines: list[str]) -> None:
    """One worker grades ``--memory-submissions`` submissions of the bench's class (with their
    pictures, as for feedback pages); its peak resident set size and its growth once warm."""
    from .bench_memory import WARM_FRACTION, submission_tasks, worker_memory

    base = work / "course"
    if not base.exists():
        make_class, handins = bench_handins(min(args.notebooks, 40))
        print(f"building the course and {len(handins)} notebooks in {work} ...", flush=True)
        make_class.build_course(base)
        for handin in handins:
            make_class.write_handin(base, handin)
    tasks = submission_tasks(base, figures=True)
    count = args.memory_submissions
    print(f"one worker grading {count} submissions (of {len(tasks)} notebooks, pictures "
          "drawn) for its memory ...", flush=True)
    report = worker_memory(tasks, count)
    mb = 1 << 20
    lines.append(
        f"worker memory over {report.submissions} submissions: peak RSS "
        f"{report.peak / mb:.0f} MB; {report.warm / mb:.0f} MB once warm (after "
        f"{int(report.submissions * WARM_FRACTION)}), {report.final / mb:.0f} MB after the last: "
        f"growth {report.growth / mb:+.1f} MB"
        + (f"; {report.failures} grader failures" if report.failures else ""))
    summary.update({"memory_submissions": report.submissions, "worker_peak_rss": report.peak,
                    "worker_warm_rss": report.warm, "worker_final_rss": report.final,
                    "memory_failures": report.failures})


def run_check(args, work: Path, summary: dict, lines: list[str]) -> None:
    """``check(clip_line)`` in a warm kernel, with and without its picture, beside ``nbgrader
    validate``, on a right answer in the released clipping notebook."""
    from .demo import example_class_module

    make_class = example_class_module()
    env = make_class.nbgrader_env()
    base = work / "course"
    release = base / "release" / "clipping" / "clipping.ipynb"
    if not release.exists():
        print(f"building the clipping release in {work} ...", flush=True)
        base = work / "check-course"
        if base.exists():
            shutil.rmtree(base)
        make_class.build_course(base, assignments=("clipping",))
        release = base / "release" / "clipping" / "clipping.ipynb"
    print("student-side check() and nbgrader validate ...", flush=True)
    notebook = work / "check" / "clipping.ipynb"
    notebook.parent.mkdir(exist_ok=True)
    notebook.write_bytes(make_class.handin_bytes(
        make_class.Handin("check", "clipping", "correct", None), release))
    validate = statistics.median(
        _timed([sys.executable, "-m", "nbgrader", "validate", str(notebook)], work, env)
        for _ in range(max(1, min(3, args.checks // 5))))
    with_picture, without_picture = check_latency(notebook, "clip_line", args.checks, env)
    lines.append(f"student-side check() median {with_picture * 1000:.0f} ms with its picture, "
                 f"{without_picture * 1000:.0f} ms without (picture=False); "
                 f"nbgrader validate median {validate * 1000:.0f} ms (same notebook)")
    summary.update({"check_s": with_picture, "check_without_picture_s": without_picture,
                    "validate_s": validate})


def run_widgets(args, work: Path, summary: dict, lines: list[str]) -> None:
    """Frames per second the arcball and the camera viewer draw under a dragging mouse, in
    JupyterLab and Debian's Chromium, with the browser tests' harness (a clone's ``tests/``)."""
    from .demo import REPO

    if str(REPO) not in sys.path:
        sys.path.insert(0, str(REPO))
    try:
        from tests.browser import frame_rate
        from tests.browser.harness import CHROMIUM, chromium_page, running_jupyterlab
    except ImportError as problem:   # Playwright missing, or not a clone of the kit
        lines.append(f"widgets: not measured ({problem})")
        return
    if not CHROMIUM.exists():
        lines.append(f"widgets: not measured ({CHROMIUM} is not installed)")
        return
    from .authoring.release import release

    print("the student bundle, JupyterLab and Chromium for the widgets ...", flush=True)
    bundle = release(work / "bundle", course=work / "bundle-course", lectures=False)
    seconds = args.drag_seconds
    rates = {}
    for widget in ("arcball", "camera"):
        # A JupyterLab of its own for each notebook: the server remembers open tabs.
        student = work / f"student-{widget}"
        if student.exists():
            shutil.rmtree(student)
        shutil.copytree(bundle, student)
        with running_jupyterlab(student, env={"PYTHONPATH": str(student)}) as lab, \
                chromium_page(work / f"profile-{widget}") as page:
            if widget == "arcball":
                _, root = frame_rate.open_arcball(page, lab, student)
            else:
                _, root = frame_rate.open_camera(page, lab)
            frame_rate.timed_drag(page, root, seconds=0.5)     # warms the kernel's code up
            for mouse in ("device", "playwright"):
                rates[widget, mouse] = frame_rate.timed_drag(page, root, seconds=seconds,
                                                             mouse=mouse)
    for widget in ("arcball", "camera"):
        device, driven = rates[widget, "device"], rates[widget, "playwright"]
        lines.append(
            f"{widget} widget: {device.per_second:.0f} frames per second of mouse movement "
            f"({device.frames} frames in {device.seconds:.1f} s, a {frame_rate.MOUSE_HZ} Hz "
            f"mouse sent {device.moves} positions); {driven.per_second:.0f} with Playwright's "
            f"mouse ({driven.moves} positions, {driven.moves / driven.seconds:.0f} a second)")
        summary[f"{widget}_frames_per_second"] = device.per_second
        summary[f"{widget}_frames_per_second_playwright_mouse"] = driven.per_second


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
