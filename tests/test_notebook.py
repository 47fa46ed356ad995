"""Reading submissions: notebooks and modules to ordered code cells, or a clear one-line refusal."""

import json

import nbformat
import pytest

from autograder.notebook import MAX_CODE_BYTES, MAX_FILE_BYTES, SubmissionError, load_program, plain_python


def _notebook(tmp_path, *sources, name="submission.ipynb", **cell_metadata):
    notebook = nbformat.v4.new_notebook()
    notebook.cells = [nbformat.v4.new_markdown_cell("# Clipping")]
    notebook.cells += [nbformat.v4.new_code_cell(source) for source in sources]
    path = tmp_path / name
    nbformat.write(notebook, path)
    return path


def _refusal(path):
    with pytest.raises(SubmissionError) as caught:
        load_program(path)
    message = str(caught.value)
    assert "\n" not in message and message
    return message


def test_code_cells_are_taken_in_order_with_labels_counting_every_cell(tmp_path):
    program = load_program(_notebook(tmp_path, "a = 1", "b = a + 1"))
    assert program.kind == "notebook"
    assert [(c.index, c.label, c.source) for c in program.cells] == [
        (1, "cell 2", "a = 1"), (2, "cell 3", "b = a + 1")]


def test_the_nbgrader_grade_id_is_part_of_the_label(tmp_path):
    notebook = nbformat.v4.new_notebook()
    cell = nbformat.v4.new_code_cell("x = 1")
    cell.metadata["nbgrader"] = {"grade_id": "clip-line", "solution": True, "grade": False,
                                 "locked": False, "schema_version": 3}
    notebook.cells = [cell]
    path = tmp_path / "graded.ipynb"
    nbformat.write(notebook, path)
    assert load_program(path).cells[0].label == "cell 1 (clip-line)"


def test_empty_code_cells_are_left_out(tmp_path):
    program = load_program(_notebook(tmp_path, "", "  \n", "x = 1"))
    assert [c.source for c in program.cells] == ["x = 1"]


def test_a_module_is_one_cell(tmp_path):
    path = tmp_path / "clipping.py"
    path.write_text("def outcode(point, window):\n    return 0\n")
    program = load_program(path)
    assert program.kind == "module" and program.metadata == {}
    assert [(c.index, c.label) for c in program.cells] == [(0, "module")]


def test_a_module_with_a_syntax_error_still_loads_for_the_sandbox_to_report(tmp_path):
    path = tmp_path / "broken.py"
    path.write_text("def outcode(point, window)\n    return 0\n")
    assert load_program(path).cells[0].source.startswith("def outcode")


def test_a_syntax_error_in_one_notebook_cell_leaves_the_others(tmp_path):
    program = load_program(_notebook(tmp_path, "def f(:\n  pass", "y = 2"))
    assert [c.source for c in program.cells] == ["def f(:\n  pass", "y = 2"]


def test_malformed_json_is_refused_with_its_position(tmp_path):
    path = tmp_path / "broken.ipynb"
    path.write_text('{"cells": [}')
    assert "not valid JSON (line 1" in _refusal(path)


@pytest.mark.parametrize("content", ['[1, 2, 3]', '{"cells": []}', '{"name": "x"}'],
                         ids=["json-list", "no-nbformat", "unrelated-object"])
def test_json_that_is_not_a_notebook_is_refused(tmp_path, content):
    path = tmp_path / "data.ipynb"
    path.write_text(content)
    assert "not a Jupyter notebook" in _refusal(path)


def test_an_old_format_3_notebook_is_upgraded(tmp_path):
    v3 = {
        "nbformat": 3, "nbformat_minor": 0, "metadata": {"name": "old"},
        "worksheets": [{"cells": [
            {"cell_type": "code", "input": "x = 41 + 1", "language": "python",
             "outputs": [{"output_type": "pyout", "text": "42", "prompt_number": 1,
                          "metadata": {}}],
             "prompt_number": 1, "metadata": {}, "collapsed": False},
        ], "metadata": {}}],
    }
    path = tmp_path / "old.ipynb"
    path.write_text(json.dumps(v3))
    program = load_program(path)
    assert [c.source for c in program.cells] == ["x = 41 + 1"]
    assert any("upgraded" in note for note in program.notes)


@pytest.mark.parametrize("version", [1, 2, 9, "4"], ids=["v1", "v2", "future", "string"])
def test_a_format_version_that_cannot_be_read_is_refused(tmp_path, version):
    path = tmp_path / "old.ipynb"
    path.write_text(json.dumps({"nbformat": version, "nbformat_minor": 0, "cells": []}))
    assert "format version" in _refusal(path)


def test_a_notebook_that_breaks_the_schema_but_keeps_readable_cells_is_read_with_a_note(tmp_path):
    path = _notebook(tmp_path, "x = 1")
    data = json.loads(path.read_text())
    data["cells"][1]["unexpected"] = True
    path.write_text(json.dumps(data))
    program = load_program(path)
    assert [c.source for c in program.cells] == ["x = 1"]
    assert any("notebook format" in note for note in program.notes)


def test_a_notebook_whose_cells_are_unreadable_is_refused(tmp_path):
    path = _notebook(tmp_path, "x = 1")
    data = json.loads(path.read_text())
    data["cells"][1]["source"] = 42
    path.write_text(json.dumps(data))
    assert "notebook format" in _refusal(path)


@pytest.mark.parametrize("suffix", [".ipynb", ".py"])
def test_text_that_is_not_utf8_is_refused(tmp_path, suffix):
    path = tmp_path / f"latin1{suffix}"
    path.write_bytes("# café\nx = 1\n".encode("latin-1"))
    assert "not UTF-8" in _refusal(path)


@pytest.mark.parametrize("content", [b"", b"  \n\n"], ids=["empty", "blank"])
def test_an_empty_file_is_refused(tmp_path, content):
    path = tmp_path / "empty.ipynb"
    path.write_bytes(content)
    assert _refusal(path) == "the file is empty"


def test_a_missing_file_is_refused(tmp_path):
    assert "no file" in _refusal(tmp_path / "nowhere.ipynb")


def test_a_50_mb_notebook_of_pictures_is_graded_on_its_code(tmp_path):
    path = _notebook(tmp_path, "def outcode(point, window):\n    return 0")
    data = json.loads(path.read_text())
    picture = "A" * (50 << 20)
    data["cells"][1]["outputs"] = [{"output_type": "display_data", "metadata": {},
                                    "data": {"image/png": picture}}]
    path.write_text(json.dumps(data))
    assert path.stat().st_size > 50 << 20
    program = load_program(path)
    assert [c.source for c in program.cells] == ["def outcode(point, window):\n    return 0"]


def test_a_notebook_with_more_code_than_the_cap_is_refused(tmp_path):
    path = _notebook(tmp_path, "x = 1\n" * ((MAX_CODE_BYTES // 6) + 1))
    assert "MB of code" in _refusal(path)


def test_a_file_over_the_read_cap_is_refused_without_reading_it(tmp_path):
    path = tmp_path / "huge.ipynb"
    with open(path, "wb") as handle:
        handle.truncate(MAX_FILE_BYTES + 1)
    assert "more than the 64 MB" in _refusal(path)


MAGICS = {
    "matplotlib-dropped": ("%matplotlib inline\nx = 1", "pass\nx = 1", "dropped"),
    "timeit-kept": ("%timeit -n 10 -r 2 f(x)", "f(x)\n", "plain Python"),
    "time-kept": ("y = 2\n%time z = y + 1", "y = 2\nz = y + 1\n", "plain Python"),
    "shell-refused": ("!pip install shapely\nimport math", "pass\nimport math", "shell escape"),
    "run-refused": ("%run helpers.py\nx = 1", "pass\nx = 1", "refused"),
    "help-dropped": ("import math\nmath.sin?", "import math\npass\n", "dropped"),
    "indented": ("if True:\n    %matplotlib inline\n    x = 1", "if True:\n    pass\n    x = 1",
                 "dropped"),
    "cell-bash-refused": ("%%bash\necho hi", "pass\n", "was not run"),
    "cell-time-body": ("%%time\nx = 1\ny = 2", "\nx = 1\ny = 2", "body runs once"),
}


@pytest.mark.parametrize("source, python, note", MAGICS.values(), ids=MAGICS.keys())
def test_magics_become_plain_python_or_are_refused_with_a_note(source, python, note):
    result, notes = plain_python(source, "cell 4")
    assert result.rstrip("\n") == python.rstrip("\n")
    assert len(notes) == 1 and notes[0].startswith("cell 4: ") and note in notes[0]


def test_a_magic_inside_an_expression_is_left_to_fail_with_a_note():
    result, notes = plain_python("files = !ls", "cell 2")
    assert "get_ipython()" in result
    assert any("NameError" in note for note in notes)


def test_an_explicit_get_ipython_call_is_left_as_code_with_a_note():
    source = "get_ipython().input_transformers_cleanup.append(lambda lines: ['pass\\n'])"
    result, notes = plain_python(source, "cell 3")
    assert result == source
    assert notes == ["cell 3: calls get_ipython(), which does not exist while grading; the cell "
                     "fails with NameError there"]


def test_percent_signs_inside_strings_are_not_magics():
    source = 's = """\n%timeit not a magic\n!nor this\n"""\nr = 10 % 3'
    assert plain_python(source, "cell 1") == (source, [])


def test_the_notes_of_a_notebook_name_their_cells(tmp_path):
    program = load_program(_notebook(tmp_path, "x = 1", "%matplotlib inline", "!ls"))
    assert [note.split(":")[0] for note in program.notes] == ["cell 3", "cell 4"]
