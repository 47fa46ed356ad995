"""Run a program's cells and calls in the confined child, and read back what it answered.

The parent owns the clock. Each launch of the child runs the cells in order, then the calls;
the parent watches the results file and gives each item its own deadline (the child's own timer
plus a grace period). A child that dies or hangs — signals ignored, clocks patched,
``os._exit``, a segfault, a resource limit — is killed with everything it started, the item it
was on is recorded as a crash or a timeout, and a new child runs what is left (without the cell
that hung or crashed), all within ``Limits.wall_seconds``. A function that crashes or hangs on
:data:`STRIKES` cases (counting the timeouts the child's own timer catches, and memory errors),
or that uses up its share of the wall time, is not called again, so one bad function costs that
function only.

Nothing from the child is trusted: the results file is read with a size cap, each line parsed as
JSON and validated (unknown case ids and malformed lines are ignored with a note, the first answer
for a case wins), and values are decoded by :mod:`autograder.student.wire` with NumPy.
"""

from __future__ import annotations

import builtins
import json
import os
import select
import shutil
import signal
import stat
import tempfile
import time
from collections import Counter
from dataclasses import dataclass, field
from pathlib import Path
from typing import Sequence

from ..student import wire
from .launch import Backend, Bubblewrap, choose_backend, site_packages
from .limits import Limits
from .records import (CALL_STATUSES, LIBRARIES, UNTRACKED, Call, CallOutcome, CellReport,
                      SandboxRun)

#: Time the child may take to start Python and NumPy before its first cell.
STARTUP_SECONDS = 15.0
#: Added to a cell's or call's limit before the parent steps in (the child's timer goes first).
GRACE_SECONDS = 1.0
#: Crashes or hangs of one function after which its other cases are not run.
STRIKES = 2
#: Longest message kept from the child.
MESSAGE_CHARS = 2000
#: How often the parent looks at the results file: at first, and again after each new line,
#: every ``POLL_FIRST`` seconds, backing off by ``POLL_GROWTH`` while nothing comes, to at most
#: ``POLL_LAST``. The child's results come as a file, not a pipe, so nothing wakes the parent:
#: a fixed 50 ms would add a good part of that to each of a run's few steps (ready, cells,
#: calls, done) although a warm child answers a whole submission in a few milliseconds, and a
#: short fixed interval would spin during a long call.
POLL_FIRST = 0.001
POLL_GROWTH = 1.5
POLL_LAST = 0.05

_BUILTIN_EXCEPTIONS = frozenset(
    name for name, obj in vars(builtins).items()
    if isinstance(obj, type) and issubclass(obj, BaseException)
)
_SIGNAL_WORDS = {
    signal.SIGSEGV: "a segmentation fault",
    signal.SIGBUS: "a bus error",
    signal.SIGILL: "an illegal instruction",
    signal.SIGFPE: "a floating-point exception",
    signal.SIGABRT: "an abort",
    signal.SIGXCPU: "the CPU-time limit",
    signal.SIGXFSZ: "the file-size limit",
    signal.SIGKILL: "SIGKILL (the CPU-time limit or the memory limit)",
}


def run_program(program, calls: Sequence[Call], limits: Limits = Limits(), *,
                confinement: str = "auto", server=None) -> SandboxRun:
    """Run ``program`` in a confined child and make each of ``calls`` there.

    Parameters
    ----------
    program : autograder.notebook.Program
        The submission's code cells, in order.
    calls : sequence of Call
        Case ids must be unique.
    limits : Limits
    confinement : {"auto", "bubblewrap", "rlimits"}
        ``"auto"`` uses bubblewrap where it works and otherwise falls back to resource limits
        with a loud note; ``"bubblewrap"`` raises ``RuntimeError`` where it does not work;
        ``"rlimits"`` forces the fallback (for tests). With ``"auto"``, the process's fork
        server (:func:`autograder.sandbox.start_fork_server`) is used while one runs.
    server : ForkServer, optional
        Fork the child from this fork server (with ``"auto"`` or ``"bubblewrap"``). Should the
        server die or stop answering, the run goes on with a fresh server and, failing that,
        with a per-submission sandbox; a note says so.

    Returns
    -------
    SandboxRun
        An outcome for every call and a report for every cell, whatever the child did.
    """
    started = time.monotonic()
    calls = list(calls)
    ids = [call.case_id for call in calls]
    if len(set(ids)) != len(ids):
        duplicated = sorted({i for i in ids if ids.count(i) > 1})
        raise ValueError(f"case ids must be unique; repeated: {duplicated[:5]}")
    backend, notes = _backend(confinement, limits, server)
    state = _State(program, calls, limits, started + limits.wall_seconds)
    state.notes.extend(backend.notes() + notes)
    try:
        backend = state.run(backend)
    finally:
        backend.release()
    return SandboxRun(
        outcomes={cid: state.outcomes[cid] for cid in ids},
        cells=[state.cells.get(cell.index) or CellReport(cell.label, False, "not run")
               for cell in program.cells],
        stdout=state.output.text(),
        confinement=backend.confinement,
        notes=state.notes,
        uid=backend.uid,
        seconds=time.monotonic() - started,
        backend=backend.name,
    )


def _backend(confinement: str, limits: Limits, server) -> tuple[Backend, list[str]]:
    """The fork server's backend when one is given or runs (see :func:`run_program`)."""
    from .forkserver import ForkServerUnavailable, ZygoteLost, current_fork_server

    if server is not None and confinement not in ("auto", "bubblewrap"):
        raise ValueError(f"a fork server confines with bubblewrap, not {confinement!r}")
    if server is None and confinement == "auto":
        server = current_fork_server()
    if server is not None:
        try:
            return server.backend(), []
        except (ForkServerUnavailable, ZygoteLost) as exc:
            # With confinement="bubblewrap", this raises where bubblewrap does not work at all.
            backend, notes = choose_backend(confinement, limits)
            return backend, notes + [f"The fork server could not start ({exc}); the submission "
                                     "ran in a sandbox of its own."]
    return choose_backend(confinement, limits)


class _Output:
    """Stdout and stderr of all launches: the first ``cap`` bytes kept, the rest counted."""

    def __init__(self, cap: int):
        self.cap = cap
        self.kept = bytearray()
        self.dropped = 0

    def add(self, chunk: bytes) -> None:
        room = self.cap - len(self.kept)
        if room > 0:
            self.kept += chunk[:room]
        self.dropped += max(0, len(chunk) - max(room, 0))

    def text(self) -> str:
        text = self.kept.decode("utf-8", "replace")
        if self.dropped:
            text += f"\n[output cut: {self.dropped} more bytes were dropped]\n"
        return text


@dataclass
class _Launch:
    """What one launch of the child did."""

    cells: list
    calls: list[Call]
    items: list[tuple[str, object]] = field(default_factory=list)
    seen: set = field(default_factory=set)
    ready: bool = False
    done: bool = False
    reason: str = ""           # "exit", "hung", "wall", "startup"
    returncode: int | None = None

    def culprit(self):
        for item in self.items:
            if item not in self.seen:
                return item
        return None


class _State:
    """The outcomes so far, across launches."""

    def __init__(self, program, calls: list[Call], limits: Limits, deadline: float):
        self.program = program
        self.calls = calls
        self.by_id = {call.case_id: call for call in calls}
        self.limits = limits
        self.deadline = deadline
        self.outcomes: dict[str, CallOutcome] = {}
        self.cells: dict[int, CellReport] = {}
        self.labels = {cell.index: cell.label for cell in program.cells}
        self.skipped: set[int] = set()
        self.strikes: Counter = Counter()
        self.notes: list[str] = []
        self.output = _Output(limits.output_bytes)
        self.ignored = Counter()
        self.replacements = 0
        functions = {call.function for call in calls}
        #: The time one function may use in all: a share of the wall time, at least two calls' worth.
        self.function_seconds = max(limits.call_seconds * STRIKES,
                                    limits.wall_seconds / (len(functions) + 1))

    # -- the loop over launches -------------------------------------------------------------
    def run(self, backend: Backend) -> Backend:
        """Launch until every cell and call has its outcome; the backend the run ended with."""
        while True:
            todo = [call for call in self.calls if call.case_id not in self.outcomes]
            cells = [c for c in self.program.cells if c.index not in self.skipped]
            unreported = [c for c in cells if c.index not in self.cells]
            if not todo and not unreported:
                break
            if time.monotonic() >= self.deadline:
                self._out_of_time(todo)
                break
            launch = _Launch(cells, todo)
            self._launch(backend, launch)
            if launch.reason == "lost":
                backend = self._replace(backend)
                continue
            if launch.reason == "startup":
                self._could_not_start(todo)
                break
            culprit = launch.culprit()
            if culprit is None:
                break
            if launch.reason == "wall":
                self._blame(culprit, "timeout", "the submission used up its "
                            f"{self.limits.wall_seconds:g} s")
                self._out_of_time([c for c in self.calls if c.case_id not in self.outcomes])
                break
            self._blame_launch(culprit, launch)
        self._report_ignored()
        return backend

    def _replace(self, backend: Backend) -> Backend:
        """The fork server died: a fresh one, or failing that a sandbox of the run's own.

        What the lost launch reported stays; what it had not yet done runs again.
        """
        from .forkserver import ForkServerUnavailable, ZygoteLost

        server = getattr(backend, "server", None)
        self.replacements += 1
        if server is not None and self.replacements == 1:
            try:
                server.start()
                self.notes.append("The grader's fork server stopped during the run; the rest "
                                  "of the submission ran in a fresh one.")
                return type(backend)(server, backend.uid, backend.lock)
            except (ForkServerUnavailable, ZygoteLost):
                pass
        self.notes.append("The grader's fork server stopped during the run; the rest of the "
                          "submission ran in a sandbox of its own.")
        # The sandbox the server's was built like: privileged for root, else unprivileged.
        return Bubblewrap(backend.uid, backend.lock, privileged=backend.uid is not None)

    def _blame_launch(self, culprit, launch: _Launch) -> None:
        kind, key = culprit
        limit = self.limits.cell_seconds if kind == "cell" else self.limits.call_seconds
        if launch.reason == "hung":
            status = "timeout"
            message = (f"did not stop after {limit:g} s, even when interrupted; "
                       "the submission was restarted without it")
        else:
            status = "crash"
            message = (f"the submission's process ended during it ({_exit_words(launch.returncode)}); "
                       "the submission was restarted without it")
        self._blame(culprit, status, message)
        where = self.labels[key] if kind == "cell" else key
        self.notes.append(f"{where}: {message}")

    def _blame(self, culprit, status: str, message: str) -> None:
        kind, key = culprit
        if kind == "cell":
            self.skipped.add(key)
            self.cells.setdefault(key, CellReport(self.labels[key], False, message))
            return
        call = self.by_id[key]
        self.outcomes.setdefault(key, CallOutcome(key, status, message=message))
        self.strikes[call.function] += 1
        if self.strikes[call.function] >= STRIKES:
            word = "hung" if status == "timeout" else "crashed"
            for other in self.calls:
                if other.function == call.function and other.case_id not in self.outcomes:
                    self.outcomes[other.case_id] = CallOutcome(
                        other.case_id, status,
                        message=f"not run: {call.function} already {word} on {STRIKES} cases")

    def _out_of_time(self, todo: list[Call]) -> None:
        message = f"not run: the submission's time ({self.limits.wall_seconds:g} s) ran out"
        for call in todo:
            self.outcomes.setdefault(call.case_id, CallOutcome(call.case_id, "timeout",
                                                               message=message))
        for cell in self.program.cells:
            self.cells.setdefault(cell.index, CellReport(cell.label, False, message))
        self.notes.append(f"The submission's time limit of {self.limits.wall_seconds:g} s ran out.")

    def _could_not_start(self, todo: list[Call]) -> None:
        tail = self.output.text().strip().splitlines()[-3:]
        message = "not run: the sandbox could not start"
        for call in todo:
            self.outcomes.setdefault(call.case_id, CallOutcome(call.case_id, "crash",
                                                               message=message))
        for cell in self.program.cells:
            self.cells.setdefault(cell.index, CellReport(cell.label, False, message))
        self.notes.append("The grader's sandbox could not start: " + (" / ".join(tail) or "?"))

    def _report_ignored(self) -> None:
        words = {"malformed": "malformed lines", "unknown": "lines about unknown cases or cells",
                 "duplicate": "repeated answers (the first was kept)",
                 "overflow": "bytes beyond the results size limit"}
        for key, count in self.ignored.items():
            self.notes.append(f"The results of the submission's process held {count} {words[key]}, "
                              "which were ignored.")

    # -- one launch -------------------------------------------------------------------------
    def _launch(self, backend: Backend, launch: _Launch) -> None:
        job_dir = Path(tempfile.mkdtemp(prefix="rotkit-job-", dir=backend.job_parent()))
        try:
            os.chmod(job_dir, 0o755)
            results = job_dir / "results.jsonl"
            results.touch(mode=0o600)
            spec = backend.build(job_dir, self.limits)
            if backend.uid is not None:
                os.chown(results, backend.uid, backend.uid)
            self._write_job(job_dir / "job.json", spec, launch)
            fd = os.open(results, os.O_RDONLY | os.O_NOFOLLOW | os.O_NONBLOCK)
            try:
                if not stat.S_ISREG(os.fstat(fd).st_mode):
                    raise RuntimeError("the results file is not a regular file")
                self._watch(backend, spec, launch, fd, job_dir)
            finally:
                os.close(fd)
        finally:
            shutil.rmtree(job_dir, ignore_errors=True)

    def _write_job(self, path: Path, spec, launch: _Launch) -> None:
        launch.items = [("cell", c.index) for c in launch.cells] + \
                       [("call", call.case_id) for call in launch.calls]
        job = {
            "version": 1,
            "cells": [{"index": c.index, "label": c.label, "source": c.source}
                      for c in launch.cells],
            "cell_seconds": self.limits.cell_seconds,
            "call_seconds": self.limits.call_seconds,
            "value_bytes": self.limits.value_bytes,
            "strikes": STRIKES,
            "function_seconds": self.function_seconds,
            "results": spec.results_in_child,
            "sys_path": site_packages(),
            "front_path": [spec.kit_dir_in_child],
            "drop_to": spec.drop_to,
            "cwd": spec.child_cwd,
        }
        # The calls go in as each one's JSON text, made once per call (Call.job_json).
        text = json.dumps(job, allow_nan=False)
        text = f'{text[:-1]}, "calls": [{", ".join(call.job_json for call in launch.calls)}]}}'
        path.write_text(text, encoding="utf-8")
        os.chmod(path, 0o644)

    def _watch(self, backend: Backend, spec, launch: _Launch, results_fd: int,
               job_dir: Path) -> None:
        from .forkserver import ZygoteLost

        try:
            proc = backend.start(spec, job_dir, self.limits)
        except ZygoteLost:
            launch.reason = "lost"
            return
        reader = _ResultsReader(results_fd, self.limits)
        out_fd = proc.stdout.fileno()
        os.set_blocking(out_fd, False)
        stdout_open = True
        phase_start = time.monotonic()
        position = 0
        poll = POLL_FIRST
        try:
            while True:
                now = time.monotonic()
                if not launch.ready:
                    item_deadline = phase_start + STARTUP_SECONDS
                elif position < len(launch.items):
                    kind = launch.items[position][0]
                    limit = self.limits.cell_seconds if kind == "cell" else self.limits.call_seconds
                    item_deadline = phase_start + limit + GRACE_SECONDS
                else:
                    item_deadline = phase_start + GRACE_SECONDS
                if now >= min(item_deadline, self.deadline):
                    launch.reason = ("wall" if self.deadline <= item_deadline
                                     else ("hung" if launch.ready else "startup"))
                    break
                timeout = min(item_deadline, self.deadline) - now
                if stdout_open:
                    ready, _, _ = select.select([out_fd], [], [], min(timeout, poll))
                    if ready:
                        stdout_open = self._drain(out_fd)
                else:
                    time.sleep(min(timeout, poll))
                was_ready, before = launch.ready, position
                lines = reader.lines()
                for line in lines:
                    self._take(line, launch)
                while position < len(launch.items) and launch.items[position] in launch.seen:
                    position += 1
                if position != before or launch.ready != was_ready:
                    phase_start = time.monotonic()
                # Something came: more is likely soon. Nothing: look again a little later. After
                # "done" the child only exits, which takes a few milliseconds: no backing off.
                poll = (POLL_FIRST if lines or launch.done
                        else min(poll * POLL_GROWTH, POLL_LAST))
                try:
                    ended = proc.poll() is not None
                except ZygoteLost:
                    launch.reason = "lost"
                    break
                if ended:
                    for line in reader.lines(final=True):
                        self._take(line, launch)
                    launch.returncode = proc.returncode
                    launch.reason = "exit" if launch.ready else "startup"
                    break
        finally:
            backend.stop(proc, self.notes)
            if stdout_open:
                self._drain(out_fd, until_eof=True)
            proc.stdout.close()
            if reader.overflow:
                self.ignored["overflow"] += reader.overflow

    def _drain(self, fd: int, until_eof: bool = False) -> bool:
        """Read what the child printed; ``False`` at end of file."""
        deadline = time.monotonic() + 0.5
        budget = 8 << 20  # then back to the watchdog, however fast the child prints
        while True:
            try:
                chunk = os.read(fd, 1 << 16)
            except BlockingIOError:
                if not until_eof or time.monotonic() > deadline:
                    return True
                time.sleep(0.005)
                continue
            except OSError:
                return False
            if not chunk:
                return False
            self.output.add(chunk)
            budget -= len(chunk)
            if not until_eof and (len(chunk) < (1 << 16) or budget <= 0):
                return True

    # -- one line of results ----------------------------------------------------------------
    def _take(self, line: bytes, launch: _Launch) -> bool:
        """Validate and record one line; ``True`` when it was a valid event of this launch."""
        try:
            record = json.loads(line.decode("utf-8"), parse_constant=_refuse)
        except (ValueError, UnicodeDecodeError, RecursionError):
            self.ignored["malformed"] += 1
            return False
        if not isinstance(record, dict) or not isinstance(record.get("kind"), str):
            self.ignored["malformed"] += 1
            return False
        kind = record["kind"]
        if kind == "ready":
            launch.ready = True
            return True
        if kind == "done":
            launch.done = True
            return True
        if kind == "cell":
            return self._take_cell(record, launch)
        if kind == "call":
            return self._take_call(record, launch)
        self.ignored["malformed"] += 1
        return False

    def _take_cell(self, record: dict, launch: _Launch) -> bool:
        index, ok, message = record.get("index"), record.get("ok"), record.get("message", "")
        if not (isinstance(index, int) and isinstance(ok, bool) and isinstance(message, str)):
            self.ignored["malformed"] += 1
            return False
        if ("cell", index) not in launch.items:
            self.ignored["unknown"] += 1
            return False
        if ("cell", index) in launch.seen:
            self.ignored["duplicate"] += 1
            return False
        launch.seen.add(("cell", index))
        self.cells.setdefault(index, CellReport(self.labels[index], ok, message[:MESSAGE_CHARS]))
        return True

    def _take_call(self, record: dict, launch: _Launch) -> bool:
        case_id, status = record.get("case_id"), record.get("status")
        message = record.get("message", "")
        exception = record.get("exception")
        if not (isinstance(case_id, str) and status in CALL_STATUSES and status != "crash"
                and isinstance(message, str) and (exception is None or isinstance(exception, str))):
            self.ignored["malformed"] += 1
            return False
        if ("call", case_id) not in launch.items:
            self.ignored["unknown"] += 1
            return False
        if ("call", case_id) in launch.seen or case_id in self.outcomes:
            self.ignored["duplicate"] += 1
            return False
        launch.seen.add(("call", case_id))
        value = None
        if status == "ok":
            try:
                value = wire.decode(record.get("value"))
            except wire.WireError as exc:
                status, message = "bad-value", f"the answer could not be read: {exc}"
        if status == "raised":
            exception = exception if exception in _BUILTIN_EXCEPTIONS else "BaseException"
        else:
            exception = None
        self.outcomes[case_id] = CallOutcome(case_id, status, value, exception,
                                             message[:MESSAGE_CHARS],
                                             libraries=_libraries(record))
        return True


class _ResultsReader:
    """Reads complete lines from the results file as they come, within a size cap."""

    def __init__(self, fd: int, limits: Limits):
        self.fd = fd
        self.cap = limits.results_bytes
        self.line_cap = limits.value_bytes + (64 << 10)
        self.total = 0
        self.buffer = b""
        self.overflow = 0

    def lines(self, final: bool = False) -> list[bytes]:
        while self.total < self.cap:
            try:
                chunk = os.read(self.fd, min(1 << 20, self.cap - self.total))
            except BlockingIOError:
                break
            if not chunk:
                break
            self.total += len(chunk)
            self.buffer += chunk
        if self.total >= self.cap:
            size = os.fstat(self.fd).st_size
            self.overflow = max(self.overflow, size - self.cap)
        *complete, self.buffer = self.buffer.split(b"\n")
        if final and self.buffer:
            complete.append(self.buffer)
            self.buffer = b""
        if len(self.buffer) > self.line_cap:
            complete.append(b"\x00")  # counted as one malformed line
            self.buffer = b""
        return [line for line in complete if line.strip()] if complete else []


def _libraries(record: dict) -> tuple[str, ...]:
    """The libraries a call record says ran, as known names only, sorted.

    The record is the submission's claim: anything but a list of the known names reads as none,
    and ``"untracked": true`` (the child's hook was removed during the call) reads as
    :data:`~autograder.sandbox.records.UNTRACKED`.
    """
    claimed = record.get("libraries", [])
    names = set()
    if isinstance(claimed, list):
        names = {name for name in claimed if isinstance(name, str) and name in LIBRARIES}
    if record.get("untracked") is True:
        names.add(UNTRACKED)
    return tuple(sorted(names))


def _refuse(name):
    raise ValueError(f"bare constant {name}")


def _exit_words(code: int | None) -> str:
    if code is None:
        return "it was stopped"
    if code < 0 or code > 128:
        number = -code if code < 0 else code - 128
        try:
            name = signal.Signals(number).name
        except ValueError:
            name = f"signal {number}"
        words = _SIGNAL_WORDS.get(number)
        return f"{words}, {name}" if words else f"killed by {name}"
    if code == 0:
        return "it exited early, e.g. by os._exit"
    return f"exit status {code}"
