"""The runner inside the confined child: run a submission's cells, then call its functions.

This file runs in a fresh interpreter (``python -I -S child.py JOB``) inside the sandbox, beside a
read-only copy of ``wire.py``, or in a child forked by the fork server (``zygote.py``), which
calls :func:`run_job` after it has confined the child. It imports only the standard library, NumPy and that copy, never
:mod:`autograder`. Nothing it writes is trusted: the parent treats every line as the submission's
own claim, validates it and decodes it as plain data.

Protocol
--------
The job file (JSON) holds ``cells`` (``index``, ``label``, ``source``), ``calls`` (``case_id``,
``function``, ``args`` and ``kwargs`` in the tagged format of ``wire.py``), ``cell_seconds``,
``call_seconds``, ``value_bytes``, ``strikes`` (timeouts or memory errors of one function after
which its other calls are not made), ``function_seconds`` (the time one function may use in all), ``sys_path``, ``results`` (the results file) and ``drop_to``
(``[uid, gid]`` or ``null``). The child appends one JSON line per event to the results file::

    {"kind": "ready"}
    {"kind": "cell", "index": 3, "ok": false, "message": "NameError: ..."}
    {"kind": "call", "case_id": "...", "status": "ok", "value": ..., "libraries": [...]}
    {"kind": "done"}

The cells run in order in one module namespace, the module ``submission`` (so ``__name__ ==
"submission"``, and a notebook's ``if __name__ == "__main__":`` demo block does not run), each under
its own timer; a failing cell is reported and the next one runs, as "Run All" would. Then each
call runs under its own timer. ``SystemExit`` and ``KeyboardInterrupt`` are caught like any
exception, so ``sys.exit()`` ends only its cell or call.

Libraries
---------
While a call runs (its answer's encoding included), a ``sys.settrace`` hook notes the module of
every Python function that starts; a call that ran functions of one of :data:`LIBRARIES` says
which in ``"libraries"`` (the key is left out when there are none), and one during which the hook
was removed or replaced says ``"untracked": true``. What ran is what counts: a library imported
but not used during the call is not reported, and one used only while the cells ran is not
either. The hook returns no local tracer, so no line events are made.
"""

import builtins
import json
import os
import signal
import sys
import traceback
import time
import types

MODULE_NAME = "submission"
MESSAGE_CHARS = 2000
#: After its first alarm, a cell or call that swallows the timeout gets another every so often.
ALARM_REPEAT_SECONDS = 0.25
#: Libraries whose use during a call is reported: (module name prefix, the name reported). A
#: module counts when its ``__name__`` is the prefix or starts with the prefix and a dot.
LIBRARIES = (
    ("scipy.spatial.transform", "scipy.spatial.transform"),
    ("transforms3d", "transforms3d"),
    ("pytransform3d", "pytransform3d"),
    ("quaternion", "quaternion"),
    ("shapely", "shapely"),
)


class Timeout(BaseException):
    """Raised in student code by the per-cell or per-call timer."""


def _drop_privileges(drop_to):
    """Become the unprivileged sandbox user before any student code runs (privileged bwrap)."""
    if not drop_to:
        return
    uid, gid = int(drop_to[0]), int(drop_to[1])
    os.setgroups([])
    os.setresgid(gid, gid, gid)
    os.setresuid(uid, uid, uid)
    if os.getresuid() != (uid, uid, uid) or os.getresgid() != (gid, gid, gid):
        raise SystemExit("could not drop privileges")


class Runner:
    """One job: the results file, the timer, and the submission's module."""

    def __init__(self, job, wire):
        import numpy  # noqa: F401  (imported before student code, so a failure here is ours)

        self.job = job
        self.wire = wire
        self.dumps = json.dumps
        self.write = os.write
        self.setitimer = signal.setitimer
        self.clock = time.monotonic
        self.signal = signal.signal
        self.sigmask = signal.pthread_sigmask
        self.format_exception_only = traceback.format_exception_only
        self.extract_tb = traceback.extract_tb
        self.settrace = sys.settrace
        self.gettrace = sys.gettrace
        self.dict_get = dict.get
        #: module name -> the library it belongs to, or "" (filled as modules are met)
        self.library_of = {}
        #: the libraries seen during the current call
        self.seen = set()
        self.trace = self.make_trace()
        self.builtin_names = {
            name for name, obj in vars(builtins).items()
            if isinstance(obj, type) and issubclass(obj, BaseException)
        }
        self.builtin_exceptions = frozenset(
            obj for obj in vars(builtins).values()
            if isinstance(obj, type) and issubclass(obj, BaseException)
        )
        self.results = os.open(job["results"], os.O_WRONLY | os.O_APPEND)
        module = types.ModuleType(MODULE_NAME)
        module.__file__ = "<submission>"
        sys.modules[MODULE_NAME] = module
        self.namespace = module.__dict__

    # -- reporting ---------------------------------------------------------------------------
    def emit(self, record):
        try:
            line = self.dumps(record, allow_nan=False, separators=(",", ":")) + "\n"
        except (TypeError, ValueError):
            line = self.dumps({"kind": record.get("kind"), "case_id": record.get("case_id"),
                               "index": record.get("index"), "status": "bad-value",
                               "message": "the answer could not be written"}) + "\n"
        data = line.encode("utf-8", "replace")
        while data:
            written = self.write(self.results, data)
            data = data[written:]

    # -- timer ---------------------------------------------------------------------------------
    def _alarm(self, signum, frame):
        raise Timeout()

    def arm(self, seconds):
        self.signal(signal.SIGALRM, self._alarm)
        self.sigmask(signal.SIG_UNBLOCK, [signal.SIGALRM])
        self.setitimer(signal.ITIMER_REAL, max(float(seconds), 0.001), ALARM_REPEAT_SECONDS)

    def disarm(self):
        self.setitimer(signal.ITIMER_REAL, 0, 0)
        self.signal(signal.SIGALRM, signal.SIG_IGN)

    # -- libraries -----------------------------------------------------------------------------
    def make_trace(self):
        """The global trace function: note the library of each Python frame that starts.

        It runs at every Python call while a graded call runs, so it does as little as it can:
        one dictionary lookup per frame once the module has been met, on names bound in the
        closure (an attribute lookup per frame costs a few percent of a call). ``dict.get`` is
        called as the unbound method, so a globals mapping the submission made cannot run code
        here.
        """
        library_of, dict_get, runner = self.library_of, self.dict_get, self

        def trace(frame, event, arg):
            name = dict_get(frame.f_globals, "__name__")
            if type(name) is str:
                library = library_of.get(name)
                if library is None:
                    library = ""
                    for prefix, reported in LIBRARIES:
                        if name == prefix or name.startswith(prefix + "."):
                            library = reported
                            break
                    library_of[name] = library
                if library:
                    runner.seen.add(library)
            return None

        return trace

    def track(self):
        """Start noting libraries for one call; returns the trace function it had before."""
        previous = self.gettrace()
        self.seen = set()
        self.settrace(self.trace)
        return previous

    def untrack(self, previous, record):
        """Stop noting libraries; put what was seen (and whether the hook held) in ``record``."""
        held = self.gettrace() is self.trace
        self.settrace(previous)
        if self.seen:
            record["libraries"] = sorted(self.seen)
        if not held:
            record["untracked"] = True

    # -- messages ------------------------------------------------------------------------------
    def builtin_exception_name(self, exc):
        for cls in type(exc).__mro__:
            if cls in self.builtin_exceptions:
                return cls.__name__
        return "BaseException"

    def describe(self, exc):
        """``"NameError: name 'x' is not defined (cell 3, line 2)"``, capped."""
        where = ""
        try:
            if isinstance(exc, SyntaxError):
                text = f"SyntaxError: {exc.msg}"
                if exc.lineno:
                    where = f" ({str(exc.filename).strip('<>')}, line {exc.lineno})"
            else:
                text = self.format_exception_only(type(exc), exc)[-1].strip()
                frames = [f for f in self.extract_tb(exc.__traceback__)
                          if f.filename.startswith("<")]
                if frames:
                    last = frames[-1]
                    inside = "" if last.name == "<module>" else f", in {last.name}"
                    where = f" ({last.filename.strip('<>')}, line {last.lineno}{inside})"
        except BaseException:  # a student exception whose __str__ fails or lies badly
            text = self.builtin_exception_name(exc)
        return (str(text) + where)[:MESSAGE_CHARS]

    # -- the work ------------------------------------------------------------------------------
    def run_cell(self, cell):
        try:
            self.arm(self.job["cell_seconds"])
            try:
                code = compile(cell["source"], f"<{cell['label']}>", "exec", dont_inherit=True)
                exec(code, self.namespace)
            finally:
                self.disarm()
        except Timeout:
            self.disarm()
            return False, f"timed out after {self.job['cell_seconds']:g} s"
        except BaseException as exc:
            self.disarm()
            return False, self.describe(exc)
        return True, ""

    def run_call(self, call):
        record = {"kind": "call", "case_id": call["case_id"]}
        try:
            args = self.wire.decode(call["args"])
            kwargs = self.wire.decode(call["kwargs"])
        except Exception as exc:
            record.update(status="bad-value", message=f"the grader's arguments: {exc}")
            return record
        if call["function"] not in self.namespace:
            record.update(status="missing", message=f"{call['function']} is not defined")
            return record
        function = self.namespace[call["function"]]
        if call.get("variable"):
            # A concept answer: the variable's value itself; encoding it may run student code
            # (a hostile __iter__), so it is timed like a call.
            function = (lambda value: lambda: value)(function)
        elif not callable(function):
            record.update(status="missing",
                          message=f"{call['function']} is not a function")
            return record
        previous = None
        try:
            self.arm(self.job["call_seconds"])
            previous = self.track()
            try:
                value = function(*args, **kwargs)
                try:
                    record.update(status="ok", value=self.wire.encode(value))
                    size = len(self.dumps(record["value"], allow_nan=False))
                    if size > self.job["value_bytes"]:
                        raise self.wire.WireError(f"the answer is too large ({size} bytes)")
                except self.wire.WireError as exc:
                    record.pop("value", None)
                    record.update(status="bad-value", message=f"returned {exc}"[:MESSAGE_CHARS])
            finally:
                self.untrack(previous, record)
                self.disarm()
        except Timeout:
            self.disarm()
            record.pop("value", None)
            record.update(status="timeout",
                          message=f"timed out after {self.job['call_seconds']:g} s")
        except BaseException as exc:
            self.disarm()
            record.pop("value", None)
            record.update(status="raised", exception=self.builtin_exception_name(exc),
                          message=self.describe(exc))
        return record

    def run(self):
        self.emit({"kind": "ready"})
        for cell in self.job["cells"]:
            ok, message = self.run_cell(cell)
            self.emit({"kind": "cell", "index": cell["index"], "ok": ok, "message": message})
        strikes = int(self.job.get("strikes", 2))
        budget = float(self.job.get("function_seconds", float("inf")))
        timeouts, spent = {}, {}
        for call in self.job["calls"]:
            name = call["function"]
            # A function that keeps timing out, running out of memory or running slowly must
            # not use up the other functions' time.
            if timeouts.get(name, 0) >= strikes:
                skip = f"not run: {name} already timed out or ran out of memory on {strikes} cases"
            elif spent.get(name, 0.0) >= budget:
                skip = f"not run: {name} used up its {budget:g} s"
            else:
                skip = None
            if skip:
                self.emit({"kind": "call", "case_id": call["case_id"], "status": "timeout",
                           "message": skip})
                continue
            started = self.clock()
            record = self.run_call(call)
            spent[name] = spent.get(name, 0.0) + self.clock() - started
            if record.get("status") == "timeout" or record.get("exception") == "MemoryError":
                timeouts[name] = timeouts.get(name, 0) + 1
            self.emit(record)
        self.emit({"kind": "done"})


def enter(job, here):
    """Put the job's folders on ``sys.path`` and import the runner's ``wire``; idempotent.

    Returns the runner's copy of the wire module, kept as ``_rotkit_wire`` (not ``wire``): it
    is not the submission's business. The fork server calls this once before it forks, so that
    its children find everything already imported.
    """
    for folder in job.get("sys_path", []):
        if folder not in sys.path:
            sys.path.append(folder)
    wire = sys.modules.get("_rotkit_wire")
    if wire is None:
        sys.path[:0] = [here]
        try:
            import wire
        finally:
            sys.path.remove(here)
        sys.modules["_rotkit_wire"] = sys.modules.pop("wire")
    for folder in reversed(job.get("front_path", [])):
        if folder not in sys.path:
            sys.path.insert(0, folder)
    return wire


def run_job(job, here):
    """Run one job (cells, then calls) as the current, already unprivileged process; never returns.

    Shared by both entry points: :func:`main` (a fresh interpreter per submission) and the fork
    server's children (``zygote.py``), which become the run's uid before they read the job.
    """
    wire = enter(job, here)
    os.chdir(job.get("cwd", "/tmp"))
    runner = Runner(job, wire)
    sys.argv = [MODULE_NAME]
    runner.run()
    try:
        sys.stdout.flush()
        sys.stderr.flush()
    except BaseException:
        pass
    # Skip atexit handlers and non-daemon threads the submission may have left behind.
    os._exit(0)


def main(argv):
    with open(argv[1], encoding="utf-8") as handle:
        job = json.load(handle)
    _drop_privileges(job.get("drop_to"))
    run_job(job, os.path.dirname(os.path.abspath(__file__)))


if __name__ == "__main__":
    main(sys.argv)
