"""Running a notebook headless (the lecture site's build, the tests): nbclient, waiting in slices.

nbclient waits for a cell's execute reply with one poll of the shell socket lasting the whole
cell timeout. After a cell that opens widgets (the notebooks' sliders), that poll is sometimes
not woken although the reply is already queued, and the cell appears to run for the whole
timeout before the reply is read (nbclient issue 312, open upstream). A fresh poll finds a
queued reply at once, so :class:`SlicedNotebookClient` waits in slices of
:data:`POLL_SLICE_SECONDS` up to the same deadline: the timeout means what it says, and a
finished cell is noticed within a slice.
"""

from __future__ import annotations

from queue import Empty
from time import monotonic

from nbclient import NotebookClient

#: Longest single wait for a shell reply; a reply the poll missed is read within this.
POLL_SLICE_SECONDS = 0.5


def sliced(get_msg, slice_seconds: float = POLL_SLICE_SECONDS):
    """``get_msg`` (an async channel's) waiting in slices of ``slice_seconds`` up to ``timeout``.

    Raises ``queue.Empty`` once ``timeout`` has passed with no message, as ``get_msg`` does.
    """

    async def get(timeout: float | None = None):
        deadline = None if timeout is None else monotonic() + timeout
        while True:
            left = None if deadline is None else max(0.0, deadline - monotonic())
            try:
                return await get_msg(timeout=slice_seconds if left is None
                                     else min(slice_seconds, left))
            except Empty:
                if left is not None and left <= slice_seconds:
                    raise

    return get


class SlicedNotebookClient(NotebookClient):
    """:class:`nbclient.NotebookClient` whose shell replies are waited for in slices."""

    async def async_start_new_kernel_client(self):
        client = await super().async_start_new_kernel_client()
        client.shell_channel.get_msg = sliced(client.shell_channel.get_msg)
        return client
