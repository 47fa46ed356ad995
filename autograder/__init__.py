"""The kit's grader: confined, rotation-aware grading of the four assignments.

Importing this package is cheap on purpose: the student bundle ships a few of its modules
(:mod:`autograder.compare`, :mod:`autograder.explain`, :mod:`autograder.plots` and
:mod:`autograder.student`), so nothing here may import the reference solutions or the hidden cases.
"""

ASSIGNMENTS = ("clipping", "euler", "arcball", "slerp")

__all__ = ["ASSIGNMENTS"]
