"""Is what ships to students free of the reference, the hidden cases and heavy imports?

The student bundle and the grading sandbox both carry the modules named in
``autograder.student_files.STUDENT_SAFE``; these tests scan exactly what
``copy_student_package`` writes.
"""

import ast
import os
import re
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest

from autograder import ASSIGNMENTS
from autograder import cases as case_modules
from autograder.student_files import PACKAGE_DIR, copy_student_package

REPO = Path(__file__).resolve().parents[1]

#: Third-party packages a student-safe module may import.
ALLOWED_THIRD_PARTY = {"numpy", "matplotlib", "IPython", "ipywidgets", "anywidget", "traitlets",
                       "pyvista"}
#: Kit modules a student-safe module may import (besides the package itself).
ALLOWED_KIT = {"autograder", "autograder.compare", "autograder.diagnose", "autograder.explain",
               "autograder.plots", "autograder.report"}


def _student_files():
    files = []
    for path in sorted(PACKAGE_DIR.rglob("*")):
        relative = path.relative_to(PACKAGE_DIR)
        if "__pycache__" in relative.parts or not path.is_file():
            continue
        top = relative.parts[0]
        from autograder.student_files import STUDENT_SAFE

        if top in STUDENT_SAFE:
            files.append(relative)
    return files


PYTHON_FILES = [f for f in _student_files() if f.suffix == ".py"]


def _module_of(relative: Path) -> str:
    parts = ("autograder",) + relative.with_suffix("").parts
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def _is_module(dotted: str) -> bool:
    """Whether a dotted name under ``autograder`` is a module or package of the kit."""
    path = REPO.joinpath(*dotted.split("."))
    return path.with_suffix(".py").exists() or (path / "__init__.py").exists()


def _imports(relative: Path) -> set[str]:
    """Absolute names of every module the file imports, at any depth of the code."""
    tree = ast.parse((PACKAGE_DIR / relative).read_text(encoding="utf-8"))
    package = _module_of(relative)
    if relative.name != "__init__.py":
        package = package.rsplit(".", 1)[0]
    names = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            names.update(alias.name for alias in node.names)
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".")
                base = base[: len(base) - node.level + 1]
                module = ".".join(base + ([node.module] if node.module else []))
            else:
                module = node.module
            names.add(module)
            # "from . import cases" imports a module, "from .compare import compare" a name
            names.update(f"{module}.{alias.name}" for alias in node.names
                         if module.startswith("autograder")
                         and _is_module(f"{module}.{alias.name}"))
    return names


def _allowed(module: str) -> bool:
    top = module.split(".")[0]
    if top == "autograder":
        return module in ALLOWED_KIT or module.startswith("autograder.student")
    return top in ALLOWED_THIRD_PARTY or top in sys.stdlib_module_names


@pytest.mark.parametrize("relative", PYTHON_FILES, ids=[str(f) for f in PYTHON_FILES])
def test_a_student_safe_module_imports_only_allowed_modules(relative):
    forbidden = sorted(m for m in _imports(relative) if not _allowed(m))
    assert forbidden == []


def test_the_scan_sees_a_forbidden_import():
    sample = PACKAGE_DIR / "student" / "_scan_sample_for_test.py"
    try:
        sample.write_text("def f():\n    from solutions import arcball\n    from .. import cases\n")
        found = _imports(sample.relative_to(PACKAGE_DIR))
        assert "solutions" in found and "autograder.cases" in found
        assert not _allowed("solutions") and not _allowed("autograder.cases")
    finally:
        sample.unlink()


def _graded_names() -> set[str]:
    return {name for a in ASSIGNMENTS for name in case_modules.load(a).FUNCTIONS}


#: Lines that say nothing about a solution however long they are: argument plumbing.
_PLUMBING = ("except", "raise ", "try:", "else:", "return ", "if not ")


def _reference_code() -> list[list[str]]:
    """Per graded reference function, its body's lines of code (stripped, docstring left out)."""
    bodies = []
    graded = _graded_names()
    for path in sorted((REPO / "solutions").glob("*.py")):
        source = path.read_text(encoding="utf-8").splitlines()
        for node in ast.walk(ast.parse("\n".join(source))):
            if not (isinstance(node, ast.FunctionDef) and node.name in graded):
                continue
            body = node.body
            if body and isinstance(body[0], ast.Expr) and isinstance(body[0].value, ast.Constant):
                body = body[1:]
            if not body:
                continue
            lines = [line.strip() for line in source[body[0].lineno - 1:node.end_lineno]]
            bodies.append([line for line in lines if line and not line.startswith("#")])
    return bodies


def _telling_lines(bodies) -> set[str]:
    """Single lines specific enough that finding one means the code was copied."""
    return {line for body in bodies for line in body
            if len(line) >= 40 and not line.startswith(_PLUMBING)}


def _line_pairs(bodies) -> set[tuple[str, str]]:
    """Two consecutive lines of a reference function (a copied block shows as such a pair)."""
    return {(a, b) for body in bodies for a, b in zip(body, body[1:])
            if min(len(a), len(b)) >= 16}


@pytest.fixture(scope="module")
def bundle(tmp_path_factory):
    return copy_student_package(tmp_path_factory.mktemp("bundle"))


def _bundle_texts(bundle: Path):
    for path in sorted(bundle.rglob("*")):
        if path.is_file() and path.suffix in (".py", ".js", ".json", ".css", ".md", ".html"):
            yield path, path.read_text(encoding="utf-8")


def test_the_copied_package_holds_the_student_package(bundle):
    assert (bundle / "student" / "checking.py").exists()
    assert (bundle / "student" / "drag_widget.js").exists()
    assert sorted(p.name for p in (bundle / "student" / "data").glob("*.json")) == sorted(
        f"{a}.json" for a in ASSIGNMENTS)
    assert not (bundle / "cases").exists() and not (bundle / "misconceptions").exists()
    assert not (bundle / "student_data.py").exists()


def test_the_copied_package_holds_no_line_of_reference_code(bundle):
    bodies = _reference_code()
    telling, pairs = _telling_lines(bodies), _line_pairs(bodies)
    assert len(bodies) >= len(_graded_names()) and len(telling) > 30 and len(pairs) > 100
    leaks = []
    for path, text in _bundle_texts(bundle):
        lines = [line.strip() for line in text.splitlines() if line.strip()]
        leaks += [(str(path.relative_to(bundle)), line) for line in lines if line in telling]
        leaks += [(str(path.relative_to(bundle)), f"{a} / {b}") for a, b in zip(lines, lines[1:])
                  if (a, b) in pairs]
    assert leaks == []


def test_the_reference_scan_finds_a_copied_function(tmp_path):
    bodies = _reference_code()
    copied = "\n".join(max(bodies, key=len))
    lines = [line.strip() for line in copied.splitlines() if line.strip()]
    pairs = _line_pairs(bodies)
    assert any((a, b) in pairs for a, b in zip(lines, lines[1:])) or any(
        line in _telling_lines(bodies) for line in lines)


def test_the_copied_package_holds_no_hidden_case_id(bundle):
    hidden = [case.case_id for a in ASSIGNMENTS for case in case_modules.load(a).cases()
              if not case.visible]
    pattern = re.compile("|".join(rf"(?<![\w/-]){re.escape(i)}(?![\w-])" for i in hidden))
    leaks = [(str(path.relative_to(bundle)), match.group(0))
             for path, text in _bundle_texts(bundle) for match in pattern.finditer(text)]
    assert leaks == []


def _run_python(code: str, env_extra: dict, cwd: Path, path_first: Path | None = None):
    env = {**os.environ, **env_extra}
    if path_first is not None:
        env["PYTHONPATH"] = str(path_first)
    return subprocess.run([sys.executable, "-c", textwrap.dedent(code)], capture_output=True,
                          text=True, env=env, cwd=cwd, timeout=120)


def test_importing_the_student_package_loads_nothing_heavy(tmp_path):
    done = _run_python("""
        import sys
        import autograder.student
        from autograder.student import check, hint
        heavy = sorted(m for m in ("numpy", "matplotlib", "IPython", "anywidget", "ipywidgets",
                                   "pyvista", "solutions", "autograder.cases")
                       if m in sys.modules)
        print(heavy)
    """, {"ROTKIT_GRADING": "1"}, tmp_path)
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip() == "[]"


def test_while_grading_check_and_hint_return_at_once_and_import_nothing(tmp_path):
    done = _run_python("""
        import sys
        from autograder.student import check, hint
        def clip_line(p0, p1, window):
            raise RuntimeError("should not run")
        print(check(clip_line), hint("clip_line"), "numpy" in sys.modules)
    """, {"ROTKIT_GRADING": "1"}, tmp_path)
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip() == "None None False"


def test_the_copied_package_checks_without_the_rest_of_the_kit(bundle, tmp_path):
    done = _run_python("""
        import sys
        import autograder
        assert autograder.__file__.startswith(sys.argv[0] if False else %r), autograder.__file__
        import numpy as np
        from autograder.student import check
        def quat_conjugate(q):
            q = np.asarray(q, dtype=float)
            return np.array([-q[0], -q[1], -q[2], q[3]])
        summary = check(quat_conjugate, show=False)
        print(summary.passed == summary.total > 0,
              any(m == "solutions" or m.startswith(("solutions.", "autograder.cases",
                                                    "autograder.misconceptions"))
                  for m in sys.modules))
    """ % str(bundle), {"ROTKIT_GRADING": ""}, tmp_path, path_first=bundle.parent)
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip() == "True False"
