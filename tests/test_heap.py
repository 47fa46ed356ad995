"""What the grader keeps out of the cyclic collector, and for how long (autograder.heap)."""

from __future__ import annotations

import subprocess
import sys
import textwrap


def _run(code: str) -> str:
    return subprocess.run([sys.executable, "-c", textwrap.dedent(code)], check=True,
                          capture_output=True, text=True, timeout=120).stdout.split()


def test_a_pool_worker_keeps_its_imports_frozen_after_its_warm_up():
    out = _run("""
        import gc, os
        from autograder.classroom.runner import _worker_start
        from autograder.sandbox import stop_fork_server
        _worker_start(os.getppid())
        try:
            print(gc.get_freeze_count() > 10000)
        finally:
            stop_fork_server()
        """)
    assert out == ["True"]


def test_a_one_worker_run_leaves_the_caller_s_heap_as_it_was():
    out = _run("""
        import gc
        from autograder.classroom.runner import LocalPool
        from autograder.sandbox import stop_fork_server
        with LocalPool(1) as pool:
            list(pool.run([]))         # warms up in this process
        stop_fork_server()
        print(gc.get_freeze_count())
        """)
    assert out == ["0"]
