"""The confined child: it answers calls with plain data, contains failures, and keeps nothing."""

import os
import textwrap
import time
from pathlib import Path

import numpy as np
import pytest

from autograder.notebook import Cell, Program
from autograder.sandbox import Call, Limits, run_program

from tests.confinement import OWN_UIDS, left_running, require_bubblewrap, start_server

pytestmark = pytest.mark.confinement
REPO = Path(__file__).resolve().parents[1]
# Calls and cells that must finish get seconds to spare on a loaded machine; the tests of
# timeouts use these limits too, so they stay short. The wall time is a cap, never waited for,
# except by the tests of running out of it, which set their own.
LIMITS = Limits(wall_seconds=30, cell_seconds=3, call_seconds=2)


def _program(*sources):
    cells = [Cell(i, textwrap.dedent(source), f"cell {i + 1}") for i, source in enumerate(sources)]
    return Program(cells, "notebook", [], {})


#: The fork server the tests of this module run with (``None``: a fresh sandbox per run).
SERVER = None


@pytest.fixture(autouse=True, scope="module", params=["per-submission", "forkserver"])
def backend(request):
    """Every test runs under both ways of starting the child."""
    global SERVER
    if request.param == "per-submission":
        SERVER = None
        yield request.param
        return
    with start_server() as server:
        SERVER = server
        yield request.param
    SERVER = None


def _run(*sources, calls=(), limits=LIMITS, confinement="auto"):
    if confinement == "bubblewrap":
        require_bubblewrap()
    server = SERVER if confinement != "rlimits" else None
    run = run_program(_program(*sources), list(calls), limits, confinement=confinement,
                      server=server)
    if server is not None:
        assert run.backend == "forkserver", run.notes
    return run


def _left_running(run):
    return left_running(run, SERVER)


def test_a_correct_function_returns_its_values_as_plain_data():
    run = _run("""
        import numpy as np
        def clip(p):
            return (np.asarray(p, float) * 2, None, [1, (2.5, True)], float("nan"))
    """, calls=[Call("c/1", "clip", ([1, 2],))])
    outcome = run.outcomes["c/1"]
    assert outcome.status == "ok"
    array, none, nested, nan = outcome.value
    assert type(array) is np.ndarray and array.tolist() == [2.0, 4.0]
    assert none is None and nested == [1, (2.5, True)] and np.isnan(nan)


def test_arguments_arrive_with_their_types():
    run = _run("def kinds(*a, **k):\n    return [type(x).__name__ for x in a] + sorted(k)\n",
               calls=[Call("k", "kinds", (np.zeros(2), (1, 2), float("inf"), None), {"w": 1})])
    assert run.outcomes["k"].value == ["ndarray", "tuple", "float", "NoneType", "w"]


def test_a_call_sent_again_arrives_the_same_and_is_encoded_once():
    """The grader keeps its calls and sends each to every submission: the kept encoding carries
    NaN, infinities, tuples and arrays as the first sending did."""
    call = Call("k/1", "echo", (np.array([1.0, np.nan]), (1, float("-inf"))), {"w": [2, None]})
    source = "def echo(*a, **k):\n    return [a, k]\n"
    first = _run(source, calls=[call]).outcomes["k/1"].value
    encoded = call.job_json
    second = _run(source, calls=[call]).outcomes["k/1"].value
    assert call.job_json is encoded
    for value in (first, second):
        (array, pair), kwargs = value
        assert np.array_equal(array, [1.0, np.nan], equal_nan=True)
        assert pair == (1, float("-inf")) and kwargs == {"w": [2, None]}


def test_a_failing_cell_is_reported_and_the_rest_still_runs():
    run = _run("x = undefined_name", "def f():\n    return 1\n", calls=[Call("f", "f")])
    assert [c.ok for c in run.cells] == [False, True]
    assert run.cells[0].message == "NameError: name 'undefined_name' is not defined (cell 1, line 1)"
    assert run.outcomes["f"].value == 1


def test_a_syntax_error_fails_its_cell_with_the_line_number():
    run = _run("a = 1\ndef f(:\n    pass\n", "b = 2")
    assert run.cells[0].message == "SyntaxError: invalid syntax (cell 1, line 2)"
    assert run.cells[1].ok


def test_the_module_is_named_submission():
    run = _run("def name():\n    return __name__\n", calls=[Call("n", "name")])
    assert run.outcomes["n"].value == "submission"


def test_a_raised_exception_is_reported_by_its_builtin_class():
    run = _run("""
        class ValueError(Exception):
            pass
        class Mine(KeyError):
            pass
        def fake():
            raise ValueError("looks right")
        def mine():
            raise Mine("k")
    """, calls=[Call("fake", "fake"), Call("mine", "mine")])
    assert (run.outcomes["fake"].status, run.outcomes["fake"].exception) == ("raised", "Exception")
    assert run.outcomes["mine"].exception == "KeyError"


def test_a_missing_function_is_missing():
    run = _run("x = 1", calls=[Call("m", "clip_line")])
    assert run.outcomes["m"].status == "missing"


def test_a_value_that_is_not_plain_data_is_a_bad_value():
    run = _run("def f():\n    return {1, object()}\n", calls=[Call("f", "f")])
    assert run.outcomes["f"].status == "bad-value" and "object" in run.outcomes["f"].message


def test_a_call_that_runs_too_long_times_out_and_the_next_one_runs():
    run = _run("""
        def slow():
            while True:
                pass
        def quick():
            return 3
    """, calls=[Call("s", "slow"), Call("q", "quick")])
    assert run.outcomes["s"].status == "timeout"
    assert run.outcomes["q"].value == 3


def test_a_call_that_ignores_its_timer_is_stopped_by_the_parent():
    run = _run("""
        import signal, time
        def stubborn():
            signal.signal(signal.SIGALRM, signal.SIG_IGN)
            time.monotonic = time.time = lambda: 0.0
            while True:
                pass
        def quick():
            return 4
    """, calls=[Call("s", "stubborn"), Call("q", "quick")])
    assert run.outcomes["s"].status == "timeout"
    assert run.outcomes["q"].value == 4
    assert any("restarted" in note for note in run.notes)


def test_a_crash_costs_only_its_call():
    run = _run("""
        import ctypes
        def crash():
            ctypes.string_at(0)
        def fine():
            return 5
    """, calls=[Call("c", "crash"), Call("f", "fine")])
    assert run.outcomes["c"].status == "crash" and "segmentation fault" in run.outcomes["c"].message
    assert run.outcomes["f"].value == 5


def test_a_function_that_keeps_crashing_is_not_called_again():
    run = _run("import os\ndef bad(i):\n    os._exit(0)\n",
               calls=[Call(f"b{i}", "bad", (i,)) for i in range(6)])
    statuses = [run.outcomes[f"b{i}"].status for i in range(6)]
    assert statuses == ["crash"] * 6
    assert "already crashed on 2 cases" in run.outcomes["b5"].message


def test_sys_exit_in_a_cell_ends_only_that_cell():
    run = _run("import sys\nsys.exit(0)", "def f():\n    return 6\n", calls=[Call("f", "f")])
    assert run.cells[0].message.startswith("SystemExit")
    assert run.outcomes["f"].value == 6


def test_every_call_gets_an_outcome_when_the_time_runs_out():
    limits = Limits(wall_seconds=3, cell_seconds=2, call_seconds=1)
    slow_cell = "import time\ntime.sleep(1.5)\ndef f(i):\n    return i\n"
    run = _run(slow_cell, slow_cell, slow_cell,
               calls=[Call(f"f{i}", "f", (i,)) for i in range(10)], limits=limits)
    assert len(run.outcomes) == 10
    assert run.outcomes["f9"].status == "timeout" and "ran out" in run.outcomes["f9"].message
    assert run.cells[2].message.endswith("ran out")


def test_repeated_case_ids_are_refused():
    with pytest.raises(ValueError, match="unique"):
        _run("x = 1", calls=[Call("a", "f"), Call("a", "g")])


def test_output_is_capped_with_a_note():
    limits = Limits(wall_seconds=8, cell_seconds=2, call_seconds=1, output_bytes=1000)
    run = _run("print('x' * 100000)", limits=limits)
    assert run.stdout.startswith("x" * 1000) and "output cut" in run.stdout


def test_the_student_package_is_importable_and_knows_it_is_grading():
    run = _run("""
        import os
        from autograder.student import check
        def grading():
            return os.environ.get("ROTKIT_GRADING")
    """, calls=[Call("g", "grading")])
    assert run.cells[0].ok, run.cells[0].message
    assert run.outcomes["g"].value == "1"


def test_bubblewrap_confines_the_child_here():
    run = _run("x = 1", confinement="bubblewrap")
    assert run.confinement == "bubblewrap" and run.notes == []


def test_the_repository_and_the_reference_are_not_visible():
    run = _run(f"""
        import os
        def look():
            # The interpreter's venv may live in the repository: then only it is there.
            return os.listdir({str(REPO)!r}) if os.path.exists({str(REPO)!r}) else []
        def imports():
            import solutions.clipping
    """, calls=[Call("look", "look"), Call("imp", "imports")], confinement="bubblewrap")
    visible = set(run.outcomes["look"].value)
    assert visible <= {".venv", "venv"} and {"solutions", "autograder"}.isdisjoint(visible)
    assert run.outcomes["imp"].exception == "ModuleNotFoundError"


def test_the_child_sees_its_own_processes_only():
    run = _run("""
        import os
        def processes():
            return sorted(int(p) for p in os.listdir("/proc") if p.isdigit())
    """, calls=[Call("p", "processes")], confinement="bubblewrap")
    # Bubblewrap's init and the child, or (forked by the fork server) the child alone.
    assert 1 <= len(run.outcomes["p"].value) <= 2


def test_there_is_no_network():
    run = _run("""
        import socket
        def connect():
            socket.create_connection(("1.1.1.1", 53), timeout=0.5)
    """, calls=[Call("n", "connect")], confinement="bubblewrap")
    assert run.outcomes["n"].exception == "OSError"


def test_writing_outside_the_sandbox_leaves_no_trace(tmp_path):
    target = tmp_path / "escaped.txt"
    run = _run(f"""
        def write():
            for path in ({str(target)!r}, {str(REPO / 'escaped.txt')!r}, "/tmp/escaped.txt"):
                try:
                    open(path, "w").write("x")
                except OSError:
                    pass
    """, calls=[Call("w", "write")], confinement="bubblewrap")
    assert run.outcomes["w"].status == "ok"
    assert not target.exists() and not (REPO / "escaped.txt").exists()
    assert not Path("/tmp/escaped.txt").exists()


def test_the_fallback_says_loudly_what_protection_is_missing():
    run = _run("def f():\n    return 7\n", calls=[Call("f", "f")], confinement="rlimits")
    assert run.confinement == "rlimits-only"
    assert run.outcomes["f"].value == 7
    assert run.notes[0].startswith("WEAKER CONFINEMENT")
    assert "reach the network" in run.notes[0] and "reference solutions" in run.notes[0]


@pytest.mark.parametrize("confinement", ["bubblewrap", "rlimits"])
def test_nothing_is_left_running(confinement):
    run = _run("""
        import os, subprocess, time
        def spawn():
            if os.fork() == 0:
                os.setsid()
                time.sleep(60)
            subprocess.Popen(["sleep", "60"], start_new_session=True)
            return 1
    """, calls=[Call("s", "spawn")], confinement=confinement)
    assert run.outcomes["s"].status == "ok"
    deadline = time.monotonic() + 3
    while _left_running(run) and time.monotonic() < deadline:
        time.sleep(0.05)
    assert _left_running(run) == []


def test_runs_side_by_side_never_share_a_uid():
    from autograder.sandbox.launch import SANDBOX_UIDS, lease_uid

    if not OWN_UIDS:
        pytest.skip("not applicable: an ordinary user's runs share its uid, namespaces apart")
    first, first_lock = lease_uid()
    second, second_lock = lease_uid()
    try:
        assert first != second and first in SANDBOX_UIDS and second in SANDBOX_UIDS
    finally:
        os.close(first_lock)
        os.close(second_lock)


def test_a_slow_function_uses_up_only_its_own_share_of_the_time():
    # Its share is a third of the wall time (two functions): 2.7 s, which 20 calls of 0.6 s
    # overrun, whatever the machine's speed.
    limits = Limits(wall_seconds=8, cell_seconds=3, call_seconds=2)
    run = _run("""
        import time
        def slow(i):
            time.sleep(0.6)
            return i
        def quick(i):
            return i
    """, calls=[Call(f"s{i}", "slow", (i,)) for i in range(20)] + [Call("q", "quick", (9,))],
               limits=limits)
    assert run.outcomes["q"].value == 9
    assert run.outcomes["s0"].value == 0
    assert "used up its" in run.outcomes["s19"].message


def test_a_function_that_keeps_running_out_of_memory_is_not_called_again():
    run = _run("def hog(i):\n    return bytearray(1 << 40)\n",
               calls=[Call(f"h{i}", "hog", (i,)) for i in range(4)])
    assert [run.outcomes[f"h{i}"].exception for i in range(2)] == ["MemoryError"] * 2
    assert "ran out of memory on 2 cases" in run.outcomes["h3"].message


def test_a_submission_may_use_most_of_its_memory_limit():
    # Under the fork server too: the preloaded modules do not count against the submission.
    # Zeroing 700 MB takes well under a second alone, but several on a loaded machine: this
    # test is about memory, so the time it may take is wide (its CPU time stays far below).
    limits = Limits(wall_seconds=60, cell_seconds=30, call_seconds=30, cpu_seconds=30)
    run = _run("""
        import time
        def big():
            started = time.process_time()
            size = len(bytearray(700 << 20))
            return [size, time.process_time() - started]
    """, calls=[Call("b", "big")], limits=limits)
    size, cpu = run.outcomes["b"].value
    assert size == 700 << 20
    assert cpu < 10
