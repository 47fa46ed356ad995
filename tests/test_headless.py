"""The headless notebook runner's wait for a cell's reply: in slices, up to the same deadline."""

import asyncio
import time
from queue import Empty

import pytest

from autograder.authoring.headless import SlicedNotebookClient, sliced


class MissedWakeup:
    """A channel whose reply is queued at ``ready_at`` but whose waiting poll is never woken for
    it: only a poll that starts after ``ready_at`` finds it (what nbclient meets after widgets)."""

    def __init__(self, ready_at: float):
        self.ready_at = ready_at
        self.waits = []

    async def get_msg(self, timeout=None):
        self.waits.append(timeout)
        if time.monotonic() >= self.ready_at:
            return {"msg_type": "execute_reply"}
        await asyncio.sleep(timeout)
        raise Empty


def test_a_reply_the_poll_missed_is_read_within_a_slice():
    channel = MissedWakeup(time.monotonic() + 0.05)
    started = time.monotonic()
    reply = asyncio.run(sliced(channel.get_msg, slice_seconds=0.02)(timeout=30))
    assert reply["msg_type"] == "execute_reply"
    assert time.monotonic() - started < 5  # far below the 30 s timeout a single poll waits
    assert len(channel.waits) > 1 and max(channel.waits) <= 0.02


def test_no_reply_still_times_out_at_the_deadline():
    channel = MissedWakeup(float("inf"))
    started = time.monotonic()
    with pytest.raises(Empty):
        asyncio.run(sliced(channel.get_msg, slice_seconds=0.02)(timeout=0.1))
    assert 0.1 <= time.monotonic() - started < 5


def test_without_a_timeout_it_waits_in_slices_until_the_reply():
    channel = MissedWakeup(time.monotonic() + 0.05)
    assert asyncio.run(sliced(channel.get_msg, slice_seconds=0.02)())["msg_type"] == "execute_reply"
    assert set(channel.waits) == {0.02}


@pytest.mark.slow
def test_the_sliced_client_runs_a_notebook_with_sliders():
    nbformat = pytest.importorskip("nbformat")
    pytest.importorskip("ipywidgets")
    cells = [nbformat.v4.new_code_cell(
        "from autograder.student.sliders import interactive\n"
        "widget = interactive(lambda turn: print(turn), turn=('turn', 0.0, 1.0, 0.5, 0.5))"),
        nbformat.v4.new_code_cell("print(type(widget).__name__)")]
    notebook = nbformat.v4.new_notebook(cells=cells)
    SlicedNotebookClient(notebook, timeout=60, kernel_name="python3").execute()
    assert "interactive" in notebook.cells[1].outputs[0]["text"]
