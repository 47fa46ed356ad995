"""Execute every lecture in a fresh kernel, then build the course site and the slides.

Usage::

    .venv/bin/python lectures/build.py --out build/lectures

The lectures are jupytext MyST markdown files (``lectures/NN-name.md``), ordered with the
assignments by ``lectures/course.toml``. Each is read into a notebook, executed top to bottom in
its own kernel (any error or timeout stops the build with the lecture's name and the failing
cell), and exported twice:

- ``OUT/<lecture>.html``: the page of the static site, with ``OUT/index.html`` listing lectures
  and assignments in the course's order, and ``OUT/assignments/<name>.html`` for each assignment;
- ``OUT/slides/<lecture>.slides.html``: reveal.js slides, one slide per ``#``/``##`` section and a
  sub-slide (reveal's "down") per ``###`` section, unless a cell sets its own ``slideshow``
  metadata.

reveal.js is linked from its CDN unless a local copy is found (``--reveal-prefix``, the
``REVEAL_JS_DIR`` variable, ``node_modules/reveal.js`` or ``/usr/share/javascript/reveal.js``),
in which case it is copied next to the slides so that they work offline.
"""

from __future__ import annotations

import argparse
import asyncio
import html
import os
import re
import shutil
import sys
import time
import tomllib
from dataclasses import dataclass
from pathlib import Path

import jupytext
import nbformat
from nbclient import NotebookClient
from nbclient.exceptions import CellExecutionError, CellTimeoutError, DeadKernelError
from nbconvert import HTMLExporter, SlidesExporter

LECTURES = Path(__file__).resolve().parent
REPO = LECTURES.parent
MANIFEST = LECTURES / "course.toml"
CDN_REVEAL = "https://unpkg.com/reveal.js@4.0.2"
KERNEL = "python3"

# The kernel draws with matplotlib's inline backend (Agg underneath) even when the caller's
# environment selects plain Agg (the Makefile exports MPLBACKEND=Agg, under which plt.show()
# would display nothing), and renders PyVista scenes off-screen through EGL.
KERNEL_ENV = {
    "MPLBACKEND": "module://matplotlib_inline.backend_inline",
    "PYVISTA_OFF_SCREEN": "true",
    "VTK_DEFAULT_OPENGL_WINDOW": "vtkEGLRenderWindow",
    "PYDEVD_DISABLE_FILE_VALIDATION": "1",
}


@dataclass(frozen=True)
class Unit:
    """One entry of the course: a lecture or an assignment, in course order."""

    kind: str  # "lecture" or "assignment"
    name: str
    title: str
    assignment: str | None = None  # for a lecture: the assignment its last cell links to

    @property
    def path(self) -> Path:
        """The source file: ``lectures/<name>.md`` or ``assignments/<name>/<name>.ipynb``."""
        if self.kind == "lecture":
            return LECTURES / f"{self.name}.md"
        return REPO / "assignments" / self.name / f"{self.name}.ipynb"


@dataclass(frozen=True)
class Course:
    title: str
    units: tuple[Unit, ...]

    @property
    def lectures(self) -> tuple[Unit, ...]:
        return tuple(u for u in self.units if u.kind == "lecture")

    @property
    def assignments(self) -> tuple[Unit, ...]:
        return tuple(u for u in self.units if u.kind == "assignment")


class LectureError(RuntimeError):
    """A lecture that did not execute: its name, the failing cell and the error."""


def load_course(path: Path = MANIFEST, check_files: bool = True) -> Course:
    """Read and check the course manifest.

    Parameters
    ----------
    path : Path
        The manifest, ``lectures/course.toml`` by default.
    check_files : bool
        Also require every lecture's file to exist.

    Raises
    ------
    ValueError
        For an unknown kind, a repeated name, a lecture whose file is missing or a lecture
        pointing at an assignment the manifest does not list.
    """
    data = tomllib.loads(Path(path).read_text(encoding="utf-8"))
    units = []
    for entry in data["unit"]:
        kind = entry["kind"]
        if kind not in ("lecture", "assignment"):
            raise ValueError(f"{path}: unknown kind {kind!r} for {entry.get('name')!r}")
        units.append(Unit(kind, entry["name"], entry["title"], entry.get("assignment")))
    names = [(u.kind, u.name) for u in units]
    if len(set(names)) != len(names):
        raise ValueError(f"{path}: a name is listed twice")
    assignment_names = {u.name for u in units if u.kind == "assignment"}
    for unit in units:
        if unit.kind == "lecture":
            if check_files and not unit.path.exists():
                raise ValueError(f"{path}: lecture {unit.name!r} has no file {unit.path}")
            if unit.assignment not in assignment_names:
                raise ValueError(
                    f"{path}: lecture {unit.name!r} links to unlisted assignment "
                    f"{unit.assignment!r}"
                )
    return Course(data["title"], tuple(units))


def mark_slides(nb: nbformat.NotebookNode) -> nbformat.NotebookNode:
    """Give every cell reveal.js slide metadata from the section it opens.

    A markdown cell starting with ``#`` or ``##`` opens a slide, one starting with ``###`` a
    sub-slide; every other cell continues the current one. Metadata already on a cell wins.
    """
    for cell in nb.cells:
        if "slideshow" in cell.metadata:
            continue
        kind = "-"
        if cell.cell_type == "markdown":
            first = cell.source.lstrip().split("\n", 1)[0]
            if re.match(r"#{1,2}\s", first):
                kind = "slide"
            elif first.startswith("### "):
                kind = "subslide"
        cell.metadata["slideshow"] = {"slide_type": kind}
    return nb


def read_lecture(unit: Unit) -> nbformat.NotebookNode:
    """The lecture as a notebook with a kernelspec and slide metadata, not yet executed."""
    nb = jupytext.read(unit.path)
    nb.metadata["kernelspec"] = {"name": KERNEL, "display_name": "Python 3", "language": "python"}
    return mark_slides(nb)


def _failing_cell(nb: nbformat.NotebookNode) -> int:
    """The number (counting from 1) of the first cell whose output is an error.

    nbclient's own message carries the cell's source and the traceback; this adds where the
    cell is in the lecture.
    """
    for number, cell in enumerate(nb.cells, start=1):
        if cell.cell_type == "code" and any(o.output_type == "error" for o in cell.outputs):
            return number
    return 0


async def execute(unit: Unit, nb: nbformat.NotebookNode, timeout: int) -> nbformat.NotebookNode:
    """Run ``nb`` top to bottom in a fresh kernel started in ``lectures/``.

    Raises
    ------
    LectureError
        Naming the lecture and the cell, on an exception in a cell, a cell that runs longer than
        ``timeout`` seconds or a kernel that dies.
    """
    client = NotebookClient(
        nb,
        timeout=timeout,
        kernel_name=KERNEL,
        resources={"metadata": {"path": str(LECTURES)}},
    )
    env = {**os.environ, **KERNEL_ENV}
    try:
        await client.async_execute(env=env)
    except CellExecutionError as error:
        number = _failing_cell(nb)
        raise LectureError(
            f"lecture {unit.name} ({unit.path.name}): cell {number} raised\n{error}"
        ) from error
    except (CellTimeoutError, DeadKernelError) as error:
        running = next(
            (i for i, c in enumerate(nb.cells, 1) if c.cell_type == "code" and not c.outputs
             and c.get("execution_count") is None), 0
        )
        raise LectureError(
            f"lecture {unit.name} ({unit.path.name}): {type(error).__name__} near cell "
            f"{running}: {error}"
        ) from error
    return nb


async def execute_all(units, timeout: int, jobs: int) -> dict[str, nbformat.NotebookNode]:
    """Execute the lectures, ``jobs`` at a time; collect every failure before giving up."""
    gate = asyncio.Semaphore(jobs)

    async def one(unit):
        async with gate:
            start = time.perf_counter()
            nb = await execute(unit, read_lecture(unit), timeout)
            print(f"  executed {unit.name} in {time.perf_counter() - start:.1f} s", flush=True)
            return nb

    results = await asyncio.gather(*(one(u) for u in units), return_exceptions=True)
    failures = [r for r in results if isinstance(r, BaseException)]
    if failures:
        for failure in failures:
            if not isinstance(failure, LectureError):
                raise failure
        raise LectureError("\n\n".join(str(f) for f in failures))
    return {unit.name: nb for unit, nb in zip(units, results)}


def relink(nb: nbformat.NotebookNode, to_root: str) -> nbformat.NotebookNode:
    """A copy of ``nb`` whose markdown links point into the built site instead of the sources.

    ``../assignments/NAME/NAME.ipynb`` becomes ``assignments/NAME.html`` and ``NN-name.md``
    becomes ``NN-name.html``, both prefixed with ``to_root`` (``""`` for a page at the site's
    top, ``"../"`` for a slide deck).
    """
    nb = nbformat.from_dict(nb)

    def target(match):
        link = match.group(1)
        assignment = re.fullmatch(r"\.\./assignments/([\w-]+)/\1\.ipynb(#.*)?", link)
        lecture = re.fullmatch(r"(\d\d-[\w-]+)\.md(#.*)?", link)
        if assignment:
            link = f"{to_root}assignments/{assignment.group(1)}.html{assignment.group(2) or ''}"
        elif lecture:
            link = f"{to_root}{lecture.group(1)}.html{lecture.group(2) or ''}"
        return f"]({link})"

    for cell in nb.cells:
        if cell.cell_type == "markdown":
            cell.source = re.sub(r"\]\(([^)\s]+)\)", target, cell.source)
    return nb


def find_reveal(explicit: str | None) -> Path | str | None:
    """A local reveal.js (a folder with ``dist/reveal.js``), an explicit URL, or None."""
    if explicit and re.match(r"https?://", explicit):
        return explicit
    candidates = [explicit, os.environ.get("REVEAL_JS_DIR"), REPO / "node_modules" / "reveal.js",
                  "/usr/share/javascript/reveal.js", "/usr/share/nodejs/reveal.js"]
    for candidate in candidates:
        if candidate and (Path(candidate) / "dist" / "reveal.js").is_file():
            return Path(candidate)
    if explicit:
        raise SystemExit(f"--reveal-prefix {explicit}: no dist/reveal.js there")
    return None


def index_page(course: Course, built_assignments: set[str], reveal_note: str) -> str:
    """The site's front page: every unit in course order, with its title and links."""
    rows = []
    lecture_number = 0
    for unit in course.units:
        title = html.escape(unit.title)
        if unit.kind == "lecture":
            lecture_number += 1
            rows.append(
                f'<li class="lecture"><span class="num">{lecture_number}</span> '
                f'<a href="{unit.name}.html">{title}</a> '
                f'<a class="aside" href="slides/{unit.name}.slides.html">slides</a></li>'
            )
        elif unit.name in built_assignments:
            rows.append(
                f'<li class="assignment"><a href="assignments/{unit.name}.html">{title}</a> '
                f'<span class="aside">notebook: <code>assignments/{unit.name}/{unit.name}.ipynb'
                f"</code></span></li>"
            )
        else:
            rows.append(
                f'<li class="assignment">{title} <span class="aside">(not in this checkout: '
                f"<code>assignments/{unit.name}/{unit.name}.ipynb</code>)</span></li>"
            )
    items = "\n".join(rows)
    return f"""<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<meta name="viewport" content="width=device-width, initial-scale=1">
<title>{html.escape(course.title)}</title>
<style>
body {{ font-family: system-ui, sans-serif; max-width: 46rem; margin: 2rem auto; padding: 0 1rem;
       line-height: 1.5; color: #222; }}
ol {{ list-style: none; padding: 0; }}
li {{ padding: 0.45rem 0.6rem; border-bottom: 1px solid #ddd; }}
li.assignment {{ background: #f3f7fb; }}
li.assignment::before {{ content: "✎ "; }}
.num {{ display: inline-block; width: 1.6rem; color: #666; }}
.aside {{ float: right; font-size: 0.85rem; color: #555; }}
</style>
</head>
<body>
<h1>{html.escape(course.title)}</h1>
<p>The lectures and assignments in the order the course takes them. Each lecture is a page and
a slide deck (arrow keys move through it; <kbd>s</kbd> opens the speaker view).
Run the lectures yourself with <code>jupyter lab lectures/</code> from a clone of the kit.</p>
<ol>
{items}
</ol>
<p class="note">{html.escape(reveal_note)}</p>
</body>
</html>
"""


def build(out: Path, only: list[str] | None = None, timeout: int = 180, jobs: int = 1,
          reveal_prefix: str | None = None) -> Path:
    """Execute the lectures and write the site and slides under ``out``; returns ``out``.

    Raises
    ------
    LectureError
        When any lecture fails to execute; nothing is exported then.
    """
    course = load_course(check_files=not only)
    lectures = [u for u in course.lectures if not only or u.name in only]
    unknown = set(only or ()) - {u.name for u in lectures}
    if unknown:
        raise SystemExit(f"not lectures of the course: {', '.join(sorted(unknown))}")
    missing = [str(u.path) for u in lectures if not u.path.exists()]
    if missing:
        raise SystemExit(f"lecture files missing: {', '.join(missing)}")

    start = time.perf_counter()
    print(f"executing {len(lectures)} lectures, {jobs} at a time", flush=True)
    executed = asyncio.run(execute_all(lectures, timeout, jobs))

    out.mkdir(parents=True, exist_ok=True)
    (out / "slides").mkdir(exist_ok=True)
    (out / "assignments").mkdir(exist_ok=True)

    reveal = find_reveal(reveal_prefix)
    if isinstance(reveal, Path):
        local = out / "slides" / "reveal.js"
        if local.exists():
            shutil.rmtree(local)
        for part in ("dist", "plugin"):
            if (reveal / part).exists():
                shutil.copytree(reveal / part, local / part)
        prefix, note = "reveal.js", f"The slides use the local copy of reveal.js from {reveal}."
    else:
        prefix = reveal or CDN_REVEAL
        note = (f"The slides load reveal.js from {prefix}; presenting offline needs a local "
                f"copy (build with --reveal-prefix PATH).")

    page = HTMLExporter(template_name="lab")
    slides = SlidesExporter(reveal_url_prefix=prefix, reveal_scroll=True, reveal_theme="simple")
    for unit in lectures:
        body, _ = page.from_notebook_node(relink(executed[unit.name], ""))
        (out / f"{unit.name}.html").write_text(body, encoding="utf-8")
        deck, _ = slides.from_notebook_node(relink(executed[unit.name], "../"))
        (out / "slides" / f"{unit.name}.slides.html").write_text(deck, encoding="utf-8")

    built = set()
    for unit in course.assignments:
        if not unit.path.exists():
            print(f"  warning: assignment {unit.name} not found at {unit.path}", file=sys.stderr)
            continue
        body, _ = page.from_notebook_node(nbformat.read(unit.path, as_version=4))
        (out / "assignments" / f"{unit.name}.html").write_text(body, encoding="utf-8")
        built.add(unit.name)

    (out / "index.html").write_text(index_page(course, built, note), encoding="utf-8")
    print(f"built {out} in {time.perf_counter() - start:.1f} s; {note}", flush=True)
    return out


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n", 1)[0])
    parser.add_argument("--out", type=Path, required=True, help="folder for the site and slides")
    parser.add_argument("--only", nargs="+", metavar="LECTURE",
                        help="build only these lectures (names as in course.toml)")
    parser.add_argument("--timeout", type=int, default=180, help="seconds allowed per cell")
    # One at a time by default: kernels started at the same moment over TCP can race for a port
    # and leave the build waiting on a kernel that never answers (seen once in a clean clone).
    parser.add_argument("--jobs", type=int, default=1, help="lectures executed at once")
    parser.add_argument("--reveal-prefix", help="a local reveal.js folder or a URL to one")
    args = parser.parse_args(argv)
    try:
        build(args.out, args.only, args.timeout, args.jobs, args.reveal_prefix)
    except LectureError as error:
        print(f"lecture build failed:\n{error}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
