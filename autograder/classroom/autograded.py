"""The ``autograded/`` notebook: what ``nbgrader generate_feedback`` and formgrader read.

``nbgrader autograde`` writes ``autograded/<student>/<assignment>/<notebook>.ipynb``: the handed-in
notebook sanitised (outputs cleared, duplicate cell ids dropped, locked and test cells put back as
the instructor wrote them, from the gradebook's copy of the source) and then executed. The kit
does not execute the notebook there (student code runs only in its sandbox); it sanitises the
same way and puts the kit's verdict as the output of each test cell, so the feedback that nbgrader
renders shows, next to each score from the gradebook, what the kit found: cases passed, the
diagnosis and the failed visible cases. A notebook that cannot be read is replaced by the release
notebook, with a note at the top.
"""

from __future__ import annotations

import copy
import os
import re
from dataclasses import dataclass
from pathlib import Path

from ..notebook import MAX_CELLS, MAX_FILE_BYTES, count_cells, nbgrader_metadata
from ..student.report import AssignmentResult, FunctionResult
from ..text import encodable, markdown, printable
from .gradebook import function_for_cell

#: Failed visible cases listed per test cell; the rest are counted.
LISTED_FAILURES = 5


@dataclass(frozen=True)
class SourceCell:
    """The gradebook's record of one nbgrader cell of the source notebook."""

    name: str
    cell_type: str
    locked: bool
    source: str
    checksum: str | None
    grade: bool
    solution: bool
    points: float | None


def source_cells(gb, notebook: str, assignment: str) -> dict[str, SourceCell]:
    """The nbgrader cells of one source notebook, as ``nbgrader generate_assignment`` stored them."""
    nb = gb.find_notebook(notebook, assignment)
    grades = {c.name: float(c.max_score) for c in nb.grade_cells}
    solutions = {c.name for c in nb.solution_cells}
    return {
        c.name: SourceCell(c.name, c.cell_type, bool(c.locked), c.source or "", c.checksum,
                           c.name in grades, c.name in solutions, grades.get(c.name))
        for c in nb.source_cells
    }


def read_notebook(content: bytes | None):
    """The handed-in notebook, or ``None`` when it cannot be read as one.

    The grader's caps come first (size, then the number of cells, before nbformat validates
    anything), and every string in it is made encodable (a lone surrogate becomes U+FFFD), so
    that the autograded copy can always be written.
    """
    import json

    import nbformat

    if content is None or len(content) > MAX_FILE_BYTES:
        return None
    try:
        text = content.decode("utf-8")
        data = json.loads(text)
        if not isinstance(data, dict) or count_cells(data) > MAX_CELLS:
            return None
        # Only a \ud800-\udfff escape makes a lone surrogate (UTF-8 cannot hold one): without
        # one in the bytes, every string is encodable already and the text is read as it is.
        if _SURROGATE_ESCAPE.search(content):
            text = json.dumps(_encodable(data))
        invalid: dict = {}   # nbformat.reads validates once and only logs; this keeps the error
        nb = nbformat.reads(text, as_version=4, capture_validation_error=invalid)
    except Exception:  # noqa: BLE001 - any unreadable notebook is replaced, not fatal
        return None
    return None if invalid else nb


#: A JSON escape of a UTF-16 surrogate (a pair, or a lone one), in any case of hex digits.
_SURROGATE_ESCAPE = re.compile(rb"\\u[dD][89abcdefABCDEF]")


def _encodable(value):
    """Parsed JSON with every string encodable (keys included)."""
    if isinstance(value, str):
        return encodable(value)
    if isinstance(value, list):
        return [_encodable(item) for item in value]
    if isinstance(value, dict):
        return {encodable(key): _encodable(item) for key, item in value.items()}
    return value


def sanitize(nb, cells: dict[str, SourceCell], in_place: bool = False
             ) -> tuple[object, frozenset[str]]:
    """nbgrader's sanitising steps on a handed-in notebook.

    Parameters
    ----------
    nb : NotebookNode
    cells : dict
        :func:`source_cells` of the notebook.
    in_place : bool
        Change ``nb`` itself (a notebook the caller just read) instead of a copy.

    Returns
    -------
    (notebook, unchanged)
        The sanitised copy, and the solution cells the student left as released (their checksum
        equals the source's).
    """
    from nbgrader import utils

    if not in_place:
        nb = copy.deepcopy(nb)
    seen: set[str] = set()
    kept = []
    unchanged = set()
    for cell in nb.cells:
        if cell.cell_type == "code":
            cell.outputs = []
            cell.execution_count = None
        grade_id = nbgrader_metadata(cell).get("grade_id")
        if not isinstance(grade_id, str):   # nbgrader's ids are strings; anything else is not one
            cell.metadata.pop("nbgrader", None)
            kept.append(cell)
            continue
        if grade_id in seen or grade_id not in cells:
            # DeduplicateIds keeps the first; OverwriteCells drops ids the gradebook lacks.
            cell.metadata.pop("nbgrader", None)
            kept.append(cell)
            continue
        seen.add(grade_id)
        source = cells[grade_id]
        if cell.cell_type != source.cell_type:
            cell = _as_type(cell, source.cell_type)
        meta = cell.metadata.setdefault("nbgrader", {})
        meta["grade_id"] = grade_id
        meta["locked"] = source.locked
        meta["grade"] = source.grade
        meta["solution"] = source.solution
        if source.grade:
            meta["points"] = source.points
        if source.locked:
            cell.source = source.source
        if source.solution and source.checksum == utils.compute_checksum(cell):
            unchanged.add(grade_id)
        meta["checksum"] = source.checksum
        kept.append(cell)
    nb.cells = kept
    return nb, frozenset(unchanged)


def _as_type(cell, cell_type: str):
    import nbformat

    maker = nbformat.v4.new_code_cell if cell_type == "code" else nbformat.v4.new_markdown_cell
    new = maker(source=cell.source)
    new.metadata = cell.metadata
    return new


def verdict_text(function: FunctionResult) -> str:
    """What the kit found on one function, as the test cell's output."""
    passed = sum(case.passed for case in function.cases)
    lines = [f"Kit grader: {function.score:g} of {function.points:g} points "
             f"({passed} of {len(function.cases)} cases passed)."]
    if function.diagnosis:
        ids = ", ".join(function.diagnoses or (function.diagnosis,))
        lines.append(f"Diagnosis: {ids}. {function.explanation or ''}".rstrip())
    failed = [case for case in function.cases if not case.passed]
    shown = [case for case in failed if case.visible][:LISTED_FAILURES]
    for case in shown:
        lines.append(f"  ✗ {case.case_id} [{case.status}] {printable(case.message, True)}"
                     .rstrip())
    if len(failed) > len(shown):
        lines.append(f"  … and {len(failed) - len(shown)} more failed cases "
                     "(hidden ones are not shown).")
    return "\n".join(lines) + "\n"


def annotate(nb, result: AssignmentResult, notes: list[str]) -> None:
    """Put the kit's verdict into each test cell's output and the notes at the top."""
    import nbformat

    by_function = {f.function: f for f in result.functions}
    for cell in nb.cells:
        meta = nbgrader_metadata(cell)
        if cell.cell_type != "code" or not meta.get("grade"):
            continue
        grade_id = meta.get("grade_id")
        name = function_for_cell(grade_id, set(by_function)) if isinstance(grade_id, str) else None
        if name is not None:
            # The stream output ``nbformat.v4.new_output`` makes, without its validation of
            # each one (a few ms a notebook): the test cells' outputs are the kit's own text.
            cell.outputs = [nbformat.from_dict({"output_type": "stream", "name": "stdout",
                                                "text": verdict_text(by_function[name])})]
    if notes:
        # The notes quote the hand-in (exception messages, cell labels): each is escaped so that
        # nbgrader's feedback and the formgrader show it as text, never as HTML or a link.
        text = "**Notes from the kit's grader**\n\n" + "\n".join(f"- {markdown(n)}"
                                                                    for n in notes)
        nb.cells.insert(0, nbformat.v4.new_markdown_cell(text))


def build(
    content: bytes | None,
    release: Path,
    cells: dict[str, SourceCell],
    result: AssignmentResult,
):
    """The autograded notebook for one submission.

    Parameters
    ----------
    content : bytes or None
        The handed-in notebook's bytes.
    release : Path
        The release notebook, used when the handed-in one cannot be read.
    cells : dict
        :func:`source_cells` of the notebook.
    result : AssignmentResult

    Returns
    -------
    (notebook, unchanged) : (NotebookNode, frozenset of str)
    """
    import nbformat

    notes = list(result.notes)
    nb = read_notebook(content)
    if nb is None:
        nb = nbformat.read(str(release), as_version=4)
        notes.insert(0, "The handed-in notebook could not be read; this is the released "
                        "notebook, shown with the scores it earned.")
    nb, unchanged = sanitize(nb, cells, in_place=True)
    annotate(nb, result, notes)
    return nb, unchanged


def write(nb, path: Path, timestamp: str | None = None) -> None:
    """Write the notebook atomically, and nbgrader's ``timestamp.txt`` beside it.

    ``timestamp`` is the hand-in's timestamp text as :func:`.discover.read_timestamp_text` read
    it (a parsed, bounded line, never a copied file), or ``None`` for none.
    """
    import nbformat

    path.parent.mkdir(parents=True, exist_ok=True)
    scratch = path.with_name(f".{path.name}.tmp")
    # Written as nbformat writes, without validating a third time: the notebook was validated
    # when it was read (or is the release notebook), and sanitising and the verdicts keep it so.
    scratch.write_text(nbformat.v4.writes(nb) + "\n", encoding="utf-8")
    os.replace(scratch, path)
    if timestamp is not None:
        stamp = path.parent / "timestamp.txt"
        scratch = stamp.with_name(f".{stamp.name}.tmp")
        scratch.write_text(printable(timestamp, one_line=True) + "\n", encoding="utf-8")
        os.replace(scratch, stamp)
