"""A learner alone with a notebook opens the hints one at a time: each click shows the next one."""

from __future__ import annotations

import re

from .harness import kit_console_errors, screenshot
from .notebook_ui import Notebook

HINT_CELL_START = "<details><summary>Hint 1"


def test_a_hint_cell_opens_on_a_click_and_shows_its_next_hint(student_lab):
    lab, page = student_lab
    notebook = Notebook.open(page, lab, "clipping/clipping.ipynb")
    index = notebook.index(startswith=HINT_CELL_START)
    summaries = re.findall(r"<summary>(.*?)</summary>", notebook.cells[index].source)
    assert len(summaries) >= 2, "a hint cell has a nudge and at least one more hint"
    cell = notebook.cell(index)
    cell.evaluate("el => el.scrollIntoView({block: 'center'})")
    first = cell.locator(".jp-RenderedMarkdown details").first
    second = first.locator("details").first
    first_text = first.locator(":scope > p").first
    second_text = second.locator(":scope > p").first

    assert first.locator(":scope > summary").inner_text() == summaries[0]
    assert not first_text.is_visible() and not second.is_visible()

    first.locator(":scope > summary").click()
    assert first.get_attribute("open") is not None
    assert first_text.is_visible() and first_text.inner_text().strip()
    assert second.locator(":scope > summary").inner_text() == summaries[1]
    assert second.is_visible() and not second_text.is_visible()

    second.locator(":scope > summary").click()
    assert second_text.is_visible() and second_text.inner_text().strip()
    screenshot(page, "self-study-hints")
    assert kit_console_errors(page) == []
