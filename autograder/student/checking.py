"""``check(func)``: run a function's visible cases in the student's kernel and show the result.

The comparisons are the grader's own (:func:`autograder.student.compare.compare`), the misconception is
named the grader's way (:mod:`autograder.student.diagnose`, against the models' answers precomputed on
the visible cases), and the picture is the grader's feedback picture
(:func:`autograder.student.plots.figure_for`). Only the visible cases are run: the hidden ones are graded
later, by the grader, and passing here does not mean full marks.

Nothing a student's function does makes ``check`` raise: an exception, a NaN, a wrong shape or a
hang (past ``time_limit``) is a failed row with a message.
"""

from __future__ import annotations

import base64
import html
import re
import math
import warnings
from dataclasses import dataclass, field
from typing import Any, Callable

from ._env import grading, in_notebook
from .conventions import DEFAULT_TIME_LIMIT

__all__ = ["CheckSummary", "check", "VISIBLE_ONLY"]

VISIBLE_ONLY = ("These are the visible cases only; passing them does not mean full marks — "
                "hidden cases are graded later.")


@dataclass
class CheckSummary:
    """What ``check`` found, in short; its repr is one line.

    Attributes
    ----------
    function : str
    passed, total : int
        Visible cases passed, and run.
    diagnosis : str or None
        The misconception id the answers match, if one is recognised.
    explanation : str or None
        The diagnosis as a sentence.
    result : autograder.student.report.FunctionResult or None
        The full record (cases, messages), as the pictures read it.
    note : str
        Why nothing was run, when nothing was (an unknown name, a value that is not a function).
    """

    function: str
    passed: int
    total: int
    diagnosis: str | None = None
    explanation: str | None = None
    result: Any = field(default=None, repr=False)
    note: str = ""
    #: The notebook cell (its execution count) whose output already shows this check in full.
    shown_in: int | None = field(default=None, repr=False, compare=False)

    @property
    def all_passed(self) -> bool:
        return self.total > 0 and self.passed == self.total

    def __repr__(self) -> str:
        if self.note:
            return f"check({self.function}): {self.note}"
        text = f"check({self.function}): {self.passed}/{self.total} visible cases passed"
        if self.diagnosis:
            ids = self.result.diagnoses if self.result is not None else ()
            text += f"; looks like {' and '.join(ids or (self.diagnosis,))}"
        return text + " (visible cases only; hidden cases are graded later)"

    def _ipython_display_(self) -> None:
        """In a notebook, the one-line summary; nothing more in the cell whose output already
        holds the whole check (``check(f)`` as a cell's last line), where it would repeat the
        table's first line and last line."""
        from IPython import get_ipython
        from IPython.display import display

        shell = get_ipython()
        if self.shown_in is not None and shell is not None \
                and shell.execution_count == self.shown_in:
            return
        display({"text/plain": repr(self)}, raw=True)


def run_visible(func: Callable, name: str, time_limit: float = DEFAULT_TIME_LIMIT):
    """Run the visible cases of ``name`` on ``func`` and judge them with the one judge.

    Returns
    -------
    (FunctionResult, dict) or None
        The verdict, and each case's raw answer by case id (a
        :class:`autograder.student.compare.Raised` where the call raised or hung); ``None`` when
        ``name`` has no visible cases.
    """
    from .compare import Raised
    from .judge import call, judge_function
    from .visible import find

    function_cases = find(name)
    if function_cases is None:
        return None
    outcomes = [call(func, case, time_limit) for case in function_cases.cases]
    result = judge_function(function_cases.question, function_cases.cases,
                            function_cases.expected, outcomes, function_cases.models)
    answers = {case.case_id: (outcome.value if outcome.status == "ok"
                              else Raised(outcome.exception or outcome.status, outcome.message))
               for case, outcome in zip(function_cases.cases, outcomes)}
    return result, answers


def _number(value: float) -> str:
    """A float in at most 4 significant digits, with tiny rounding noise shown as 0."""
    return "0" if abs(value) < 5e-13 else f"{value:.4g}"


def _short(value: Any, limit: int = 60) -> str:
    """A value as a short line: arrays rounded to 4 digits, long text cut."""
    import numpy as np

    if value is None:
        return "None"
    try:
        if isinstance(value, np.ndarray) or (
                isinstance(value, (list, tuple)) and value
                and all(isinstance(v, (int, float, np.number, list, tuple, np.ndarray))
                        and not isinstance(v, bool) for v in value)):
            array = np.asarray(value, dtype=float)
            text = np.array2string(array, separator=", ", max_line_width=10_000,
                                   formatter={"float_kind": _number}).replace("\n", "")
            if isinstance(value, tuple):
                text = f"({text[1:-1]})" if text.startswith("[") else text
            return text if len(text) <= limit else text[:limit - 1] + "…"
    except (TypeError, ValueError):
        pass
    if isinstance(value, tuple):
        text = "(" + ", ".join(_short(v, limit) for v in value) + ")"
    elif isinstance(value, float):
        text = _number(value)
    else:
        text = repr(value)
    return text if len(text) <= limit else text[:limit - 1] + "…"


def _inputs_text(inputs: dict) -> str:
    return ", ".join(f"{name}={_short(value, 40)}" for name, value in inputs.items())


def _error_text(error) -> str:
    if error is None or (isinstance(error, float) and math.isnan(error)):
        return ""
    return f"{error:.2g}"


def _expected_text(case) -> str:
    return f"raises {case.raises}" if case.raises else _short(case.expected)


def _returned_text(case, answer) -> str:
    from .compare import Raised

    if isinstance(answer, Raised):
        if answer.name in ("timeout", "bad-value"):
            return "(no answer)"
        return f"raised {answer.name}"
    return _short(answer)


def _picture(result) -> bytes | None:
    """The comparison picture as PNG, or ``None`` when there is none (or it could not be drawn)."""
    try:
        from .plots import figure_for, png_bytes

        figure = figure_for(result, visible_only=True)
        return None if figure is None else png_bytes(figure)
    except Exception as exc:  # a picture is a help; never let it hide the table
        warnings.warn(f"the comparison picture could not be drawn: {exc}")
        return None


#: Comparisons whose answers are right or wrong with no size of error: bit codes, yes or no.
_UNSIZED = ("int", "bool", "raises", "choice", "axes")


def _sized(result, cases_by_id) -> bool:
    """Whether the error column means anything: some case compares numbers by how far off."""
    return any(cases_by_id[case.case_id].comparison not in _UNSIZED for case in result.cases)


def _encodable(text: str) -> str:
    """``text`` with lone surrogates (from a returned string or a message) as U+FFFD, so that
    Jupyter can send it."""
    return re.sub("[\ud800-\udfff]", "\ufffd", text)


def _lecture_links(diagnoses) -> str:
    """Links to the lecture sections that explain ``diagnoses``, in the lecture site beside the
    assignment folders (``../lectures/`` from a notebook of the student bundle)."""
    from .lectures import section_url

    links = []
    for misconception in dict.fromkeys(diagnoses):
        try:
            url = f"../{section_url(misconception)}"
        except (KeyError, ValueError, IndexError):   # an id without a lecture section
            continue
        links.append(f'<a class="rotkit-lecture" href="{html.escape(url)}" target="_blank">'
                     "read the lecture section</a>")
    return f" ({', '.join(links)})" if links else ""


def _html(result, answers, cases_by_id, with_picture: bool = True) -> str:
    sized = _sized(result, cases_by_id)
    passed = sum(case.passed for case in result.cases)
    total = len(result.cases)
    colour = "#1a7f37" if passed == total else "#b3261e"
    rows = []
    cell = '<td style="text-align:left;vertical-align:top">'
    for case in result.cases:
        source = cases_by_id[case.case_id]
        mark = "✓" if case.passed else "✗"
        rows.append(
            f'<tr class="rotkit-{case.status}" data-case="{html.escape(case.case_id)}">'
            f"{cell}<code>{html.escape(source.label)}</code><br>"
            f'<span style="color:#666">{html.escape(source.about)}</span></td>'
            f"{cell}<code>{html.escape(_inputs_text(case.inputs))}</code></td>"
            f"{cell}<code>{html.escape(_expected_text(case))}</code></td>"
            f"{cell}<code>{html.escape(_returned_text(case, answers[case.case_id]))}</code></td>"
            f'<td style="text-align:left;vertical-align:top;white-space:nowrap;font-weight:bold;'
            f'color:{"#1a7f37" if case.passed else "#b3261e"}">{mark} {case.status}</td>'
            + (f"{cell}{html.escape(_error_text(case.error))}</td>" if sized else "")
            + f"{cell}{html.escape(case.message)}</td></tr>")
    diagnosis = ""
    if result.diagnosis:
        ids = " ".join(result.diagnoses or (result.diagnosis,))
        diagnosis = (f'<p class="rotkit-diagnosis" data-diagnosis="{html.escape(ids)}"'
                     ' style="border-left:4px solid #b3261e;padding:4px 8px">'
                     f"<strong>What your answers look like:</strong> "
                     f"{html.escape(result.explanation or result.diagnosis)}"
                     f"{_lecture_links(result.diagnoses or (result.diagnosis,))}</p>")
    png = _picture(result) if with_picture else None
    picture = ""
    if png:
        picture = ('<img class="rotkit-picture" alt="expected (blue) against returned (orange)" '
                   f'src="data:image/png;base64,{base64.b64encode(png).decode("ascii")}">')
    return (
        f'<div class="rotkit-check" data-function="{html.escape(result.function)}" '
        f'data-passed="{passed}" data-total="{total}">'
        f'<p style="font-weight:bold;color:{colour}">check({html.escape(result.function)}): '
        f"{passed} of {total} visible cases passed</p>"
        '<table class="rotkit-table" style="font-size:90%">'
        "<thead><tr>" + "".join(f'<th style="text-align:left">{name}</th>' for name in (
            "case", "inputs", "expected", "returned", "result", *(("error",) if sized else ()),
            "message"))
        + "</tr></thead>"
        f"<tbody>{''.join(rows)}</tbody></table>{diagnosis}{picture}"
        f'<p class="rotkit-visible-only" style="color:#555"><em>{html.escape(VISIBLE_ONLY)}'
        "</em></p></div>")


def function_html(result) -> str:
    """The check table, diagnosis and picture of a judged function, from its record alone.

    What ``check()`` shows in a notebook, for a :class:`~autograder.student.report.FunctionResult`
    judged elsewhere (``python -m autograder.student grade`` writes a page of these).
    """
    from .compare import Raised
    from .visible import find

    answers = {c.case_id: c.returned if c.status in ("pass", "fail")
               else Raised(c.message.removeprefix("raised ").split(":", 1)[0].strip()
                           if c.status == "error" else c.status)
               for c in result.cases}
    return _html(result, answers, {case.case_id: case for case in find(result.function).cases})


def _text(result, answers, cases_by_id) -> str:
    passed = sum(case.passed for case in result.cases)
    lines = [f"check({result.function}): {passed} of {len(result.cases)} visible cases passed"]
    sized = _sized(result, cases_by_id)
    header = ("case", "inputs", "expected", "returned", "result", *(("error",) if sized else ()),
              "message")
    table = [header]
    for case in result.cases:
        source = cases_by_id[case.case_id]
        table.append((source.label, _inputs_text(case.inputs), _expected_text(case),
                      _returned_text(case, answers[case.case_id]),
                      ("ok " if case.passed else "NO ") + case.status,
                      *((_error_text(case.error),) if sized else ()), case.message))
    widths = [min(40, max(len(row[i]) for row in table)) for i in range(len(header))]
    for row in table:
        cells = [cell if len(cell) <= widths[i] or i == len(header) - 1
                 else cell[:widths[i] - 1] + "…" for i, cell in enumerate(row)]
        lines.append("  ".join(cell.ljust(widths[i]) for i, cell in enumerate(cells)).rstrip())
    if result.diagnosis:
        lines.append(f"What your answers look like: {result.explanation or result.diagnosis}")
    lines.append(VISIBLE_ONLY)
    return "\n".join(lines)


def _tell(message: str) -> None:
    if in_notebook():
        from IPython.display import HTML, display

        display(HTML(f'<p class="rotkit-check-note">{html.escape(message)}</p>'))
    else:
        print(message)


def _is_concept(name) -> bool:
    from .visible import concept_form

    try:
        concept_form(str(name))
    except KeyError:
        return False
    return True


def _answer_note(name: str, value) -> str:
    """Whether a concept answer is set and readable, in one line; never whether it is right."""
    from .validation import validate_answer

    try:
        validate_answer(name, value)
    except AssertionError as problem:
        return str(problem)
    return (f"{name} = {_short(value)} reads as an answer; whether it is right is graded with "
            "the hidden cases")


def check(func: Callable, name: str | None = None, *, time_limit: float = DEFAULT_TIME_LIMIT,
          show: bool = True, picture: bool = True) -> CheckSummary | None:
    """Run the visible cases of one graded function and show a table, a diagnosis and a picture.

    Parameters
    ----------
    func : callable
        The student's function.
    name : str, optional
        The contract's name of the function, when ``func`` is called something else; by default
        ``func.__name__``.
    time_limit : float
        Seconds one call may take before it counts as a hang (0 for no limit).
    show : bool
        Display the result (HTML in a notebook, a text table elsewhere).
    picture : bool
        In a notebook, show the comparison picture under the table (drawing it is most of the
        time ``check`` takes; ``picture=False`` for the table and diagnosis alone).

    Returns
    -------
    CheckSummary or None
        Passed and total visible cases and the diagnosis, with the full record in ``result``;
        ``None`` while grading (``ROTKIT_GRADING=1``), when nothing is run or shown. In a
        notebook, ``check(f)`` as a cell's last line shows the table alone: the summary is not
        repeated under it (shown in a later cell, it is its one line).

    Examples
    --------
    >>> check(clip_line)                            # doctest: +SKIP
    check(clip_line): 3/3 visible cases passed (visible cases only; hidden cases are graded later)
    """
    if grading():
        return None
    name = name if name is not None else getattr(func, "__name__", type(func).__name__)
    from .visible import find, known_functions

    if _is_concept(name):
        summary = CheckSummary(str(name), 0, 0, note=_answer_note(str(name), func))
    elif not callable(func):
        summary = CheckSummary(str(name), 0, 0, note=(
            f"{_short(func)} is not a function; pass the function itself, e.g. check(clip_line), "
            "or a concept answer with its name, e.g. check(GIMBAL_LOCK_AXES, "
            "name=\"GIMBAL_LOCK_AXES\")"))
    elif name is None or find(name) is None:
        summary = CheckSummary(str(name), 0, 0, note=(
            f"there are no visible cases for {name!r}; if the function has been renamed, say "
            f"which one it is: check(func, name=...), one of {', '.join(known_functions())}"))
    else:
        summary = None
    if summary is not None:
        if show:
            _tell(repr(summary))
        return summary
    result, answers = run_visible(func, name, time_limit=time_limit)
    cases_by_id = {case.case_id: case for case in find(name).cases}
    passed = sum(case.passed for case in result.cases)
    summary = CheckSummary(name, passed, len(result.cases), result.diagnosis, result.explanation,
                           result)
    if show:
        if in_notebook():
            from IPython import get_ipython
            from IPython.display import HTML, display

            display(HTML(_encodable(_html(result, answers, cases_by_id, picture))))
            summary.shown_in = get_ipython().execution_count
        else:
            print(_encodable(_text(result, answers, cases_by_id)))
    return summary

