"""Where the student-side package is running: in the grader's sandbox, in a notebook, or a shell.

Every entry point (:func:`autograder.student.check`, :func:`autograder.student.hint`, the
widgets) asks these questions first, so that the grader, which imports the package in every
sandboxed submission, pays nothing for it and sees no output.
"""

from __future__ import annotations

import os

#: Set to ``"1"`` by the grader inside its sandbox.
GRADING_VARIABLE = "ROTKIT_GRADING"


def grading() -> bool:
    """Whether the code runs inside the grader's sandbox (``ROTKIT_GRADING=1``)."""
    return os.environ.get(GRADING_VARIABLE, "") == "1"


#: Set by nbgrader while it autogrades or validates a notebook (to ``"autograde"`` or
#: ``"validate"``), so that a notebook can leave out what only a person at the screen uses.
NBGRADER_VARIABLE = "NBGRADER_EXECUTION"


def nbgrader_running() -> bool:
    """Whether nbgrader is executing the notebook (``nbgrader autograde`` or ``validate``)."""
    return os.environ.get(NBGRADER_VARIABLE, "") in ("autograde", "validate")


def in_notebook() -> bool:
    """Whether the code runs in a Jupyter kernel that can show HTML (a ZMQ shell).

    A plain ``python`` process, ``pytest`` and an IPython terminal answer ``False``; they get text.
    """
    import sys

    if "IPython" not in sys.modules:
        return False
    from IPython import get_ipython

    shell = get_ipython()
    return shell is not None and type(shell).__name__ == "ZMQInteractiveShell"
