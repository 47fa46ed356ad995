"""Execute every lecture in a fresh kernel, then build the course site and the slides.

Usage::

    .venv/bin/python lectures/build.py --out build/lectures [--only 01-clipping ...]

The lectures are jupytext MyST markdown files (``lectures/NN-name.md``), ordered with the
assignments by ``lectures/course.toml``. Each is read into a notebook, executed top to bottom in
its own kernel (any error or timeout stops the build with the lecture's name and the failing
cell), and exported twice:

- ``OUT/<lecture>.html``: the page of the static site, with ``OUT/index.html`` listing lectures
  and assignments in the course's order;
- ``OUT/slides/<lecture>.slides.html``: reveal.js slides, one slide per ``#``/``##`` section and a
  sub-slide (reveal's "down") per ``###`` section, unless a cell sets its own ``slideshow``
  metadata.

Every page's ``<title>`` is the unit's title in ``course.toml``.

**Assignments.** ``OUT/assignments/<name>.html`` is rendered from the *release* notebook, the one
``nbgrader generate_assignment`` makes (stubs instead of solutions, no hidden tests), never from
the source notebook in ``assignments/``. The build makes the release itself in a temporary
course directory (:func:`autograder.authoring.release.generate_release`), or takes an existing
nbgrader ``release/`` folder with ``--release DIR``. A release notebook that still holds an nbgrader
solution or hidden-test marker stops the build.

**Figure code on the slides.** A code cell whose outputs are all pictures (at least one image and
no printed text, value or error) only draws a figure: the slides show the picture without the
code. The tag ``hide-input`` hides any cell's code on the slides, and ``show-input`` keeps a
figure cell's code. The pages always show every cell's code.

**Offline.** The site carries its own MathJax and reveal.js in ``OUT/_static/``, copied from the
npm packages ``mathjax`` and ``reveal.js`` that ``package.json`` pins (``npm ci``, run by the
Makefile, installs them into ``node_modules/``; ``--assets DIR`` names another folder holding
both packages). Nothing is loaded from a network: the pages and slides work opened from disk,
and the nbconvert template pieces that would fetch require.js, jQuery, mermaid or the
widget manager from a CDN are left out (the lectures use none of them; a widget shows its
static fallback).
"""

from __future__ import annotations

import argparse
import asyncio
import contextlib
import html
import json
import os
import re
import shutil
import sys
import tempfile
import time
import tomllib
from dataclasses import dataclass
from pathlib import Path

import jinja2
import jupytext
import nbformat
from autograder.authoring.headless import SlicedNotebookClient
from nbclient.exceptions import CellExecutionError, CellTimeoutError, DeadKernelError
from nbconvert import HTMLExporter, SlidesExporter

LECTURES = Path(__file__).resolve().parent
REPO = LECTURES.parent
MANIFEST = LECTURES / "course.toml"
KERNEL = "python3"
#: Where ``npm ci`` installs the packages of ``package.json``: ``mathjax`` and ``reveal.js``.
ASSETS = REPO / "node_modules"
#: The site's folder for the browser libraries, next to ``index.html``.
STATIC = "_static"
#: What the site needs of each package, as paths inside it. MathJax's combined TeX component
#: loads nothing else but its fonts (looked up next to it, under ``output/``); the "white"
#: theme is reveal's one whose fonts ship with it (others import web fonts from a CDN).
REVEAL_THEME = "white"
ASSET_FILES = {
    "mathjax": ("LICENSE", "package.json", "es5/tex-chtml-full.js",
                "es5/output/chtml/fonts/woff-v2"),
    "reveal.js": ("LICENSE", "package.json", "dist/reveal.js", "dist/reveal.css",
                  f"dist/theme/{REVEAL_THEME}.css", "dist/theme/fonts/source-sans-pro",
                  "plugin/notes/notes.js"),
}
#: What nbgrader leaves in a notebook that still holds a solution or a hidden test.
NBGRADER_MARKERS = ("BEGIN SOLUTION", "END SOLUTION", "BEGIN HIDDEN TESTS", "END HIDDEN TESTS")
#: Where the index says an assignment's notebook is, in a clone of the kit.
NOTEBOOK_PATH = "assignments/{name}/{name}.ipynb"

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
    client = SlicedNotebookClient(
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


# --- figure cells -----------------------------------------------------------------------------

#: Output types that are pictures; a cell showing only these only draws a figure.
PICTURES = ("image/png", "image/jpeg", "image/svg+xml", "image/gif")


def is_figure_cell(cell: nbformat.NotebookNode) -> bool:
    """Whether the slides show this code cell's output without its code.

    A code cell tagged ``hide-input`` is; one tagged ``show-input`` is not; otherwise it is when
    it has outputs and every one of them is a picture (no printed text, no value, no error).
    """
    if cell.cell_type != "code":
        return False
    tags = set(cell.metadata.get("tags", ()))
    if "show-input" in tags:
        return False
    if "hide-input" in tags:
        return True
    outputs = cell.get("outputs", [])
    return bool(outputs) and all(
        o.output_type in ("display_data", "execute_result") and any(m in o.data for m in PICTURES)
        for o in outputs
    )


def hide_figure_code(nb: nbformat.NotebookNode) -> nbformat.NotebookNode:
    """A copy of ``nb`` in which every figure cell's source is left out of the export."""
    nb = nbformat.from_dict(nb)
    for cell in nb.cells:
        if is_figure_cell(cell):
            # nbconvert's templates skip the input of a cell marked so (as its tag filter does).
            cell.metadata["transient"] = {"remove_source": True}
    return nb


# --- what is exported -------------------------------------------------------------------------


def for_export(nb: nbformat.NotebookNode, title: str, to_root: str) -> nbformat.NotebookNode:
    """A copy of ``nb`` ready to export: links into the site, its title, no widget state.

    The widget state would make nbconvert load the widget manager from a CDN; without it, a
    widget's output shows its static fallback.
    """
    nb = relink(nb, to_root)
    nb.metadata["title"] = title
    nb.metadata.pop("widgets", None)
    return nb


def check_released(nb: nbformat.NotebookNode, path: Path) -> None:
    """Refuse a notebook that still holds an nbgrader solution or hidden-test marker.

    Raises
    ------
    LectureError
        Naming the notebook, the cell and the marker.
    """
    for number, cell in enumerate(nb.cells, start=1):
        found = [m for m in NBGRADER_MARKERS if m in cell.source]
        if found:
            raise LectureError(
                f"{path}: cell {number} holds {found[0]!r}; the site shows release notebooks only"
            )


@contextlib.contextmanager
def release_notebooks(release: Path | None):
    """Yield a folder of nbgrader release notebooks (``NAME/NAME.ipynb``).

    ``release`` itself when given; otherwise the release is generated from the kit's source
    notebooks by the release command's own function, in a temporary course directory removed
    afterwards.
    """
    if release is not None:
        yield Path(release)
        return
    # Imported here: the release is the one part of the build that needs the kit's package.
    from autograder.authoring.course import make_course
    from autograder.authoring.release import generate_release

    with tempfile.TemporaryDirectory(prefix="lectures-release-") as tmp:
        course = make_course(Path(tmp) / "course")
        start = time.perf_counter()
        generate_release(course)
        print(f"  generated the release notebooks in {time.perf_counter() - start:.1f} s",
              flush=True)
        yield course / "release"


# --- the browser libraries and the templates --------------------------------------------------


def asset_versions(source: Path) -> dict[str, str]:
    """The version of each package in ``source`` (from its ``package.json``)."""
    return {package: json.loads((source / package / "package.json").read_bytes())["version"]
            for package in ASSET_FILES}


def require_assets(source: Path) -> None:
    """Check that ``source`` holds every file :data:`ASSET_FILES` names.

    Raises
    ------
    SystemExit
        Naming what is missing and how to install it.
    """
    missing = [f"{package}/{part}" for package, parts in ASSET_FILES.items() for part in parts
               if not (source / package / part).exists()]
    if missing:
        raise SystemExit(
            f"{source} lacks {', '.join(missing)}: install the site's MathJax and reveal.js with "
            f"`npm ci` in {REPO} (`make lectures` does), or name their folder with --assets"
        )


def copy_assets(source: Path, out: Path) -> dict[str, str]:
    """Copy what the site needs of MathJax and reveal.js into ``out/_static``; return versions.

    ``es5/`` is dropped from MathJax's paths so that its script and its fonts keep the layout it
    expects (fonts under ``output/`` next to the script).
    """
    require_assets(source)
    static = out / STATIC
    if static.exists():
        shutil.rmtree(static)
    for package, parts in ASSET_FILES.items():
        for part in parts:
            source_path = source / package / part
            target = static / package / part.removeprefix("es5/")
            target.parent.mkdir(parents=True, exist_ok=True)
            if source_path.is_dir():
                shutil.copytree(source_path, target)
            else:
                shutil.copy2(source_path, target)
    return asset_versions(source)


# MathJax 3 reads its settings from window.MathJax before it loads; these are the ones
# nbconvert's own (MathJax 2) configuration sets: $...$ and \(...\) inline, $$...$$ and \[...\]
# displayed, \$ for a dollar sign, AMS equation numbers. The menu is off: its accessibility
# items would load modules the site does not carry.
MATHJAX_HEAD = r"""
<script>
window.MathJax = {
  tex: {
    inlineMath: [["$", "$"], ["\\(", "\\)"]],
    displayMath: [["$$", "$$"], ["\\[", "\\]"]],
    processEscapes: true,
    processEnvironments: true,
    tags: "ams"
  },
  options: {enableMenu: false}
};
</script>
<script defer src="{{ resources.mathjax_url }}"></script>
"""

# The page: nbconvert's "lab" page without what it loads from CDNs (require.js, mermaid and the
# widget manager) and with the local MathJax.
PAGE_TEMPLATE = """{%- extends 'index.html.j2' -%}
{%- block html_head_js -%}{%- endblock html_head_js -%}
{%- block jupyter_widgets -%}{%- endblock jupyter_widgets -%}
{%- block html_head_js_mermaidjs -%}{%- endblock html_head_js_mermaidjs -%}
{%- block html_head_js_mathjax -%}""" + MATHJAX_HEAD + """{%- endblock html_head_js_mathjax -%}
"""

# The slides: nbconvert's "reveal" deck without require.js, jQuery and mermaid. reveal.js and
# its notes plugin are plain scripts (with require.js on the page they would register as AMD
# modules instead of globals), and tall slides scroll, as nbconvert's jQuery code makes them.
SLIDES_TEMPLATE = """{%- extends 'index.html.j2' -%}
{%- block html_head_js -%}{%- endblock html_head_js -%}
{%- block jupyter_widgets -%}{%- endblock jupyter_widgets -%}
{%- block html_head_js_mathjax -%}""" + MATHJAX_HEAD + """{%- endblock html_head_js_mathjax -%}
{%- block footer_js -%}
{%- set reveal = resources.reveal -%}
<script src="{{ reveal.url_prefix }}/dist/reveal.js"></script>
<script src="{{ reveal.url_prefix }}/plugin/notes/notes.js"></script>
<script>
Reveal.initialize({
  controls: true,
  progress: true,
  history: true,
  transition: {{ reveal.transition | default('slide', true) | json_dumps }},
  slideNumber: {{ reveal.number | default('', true) | json_dumps }},
  width: {{ reveal.width | default('960', true) }},
  height: {{ reveal.height | default('700', true) }},
  plugins: [RevealNotes]
});
{%- if reveal.scroll %}
function scrollTallSlides() {
  var limit = document.querySelector(".reveal").offsetHeight * 0.95;
  document.querySelectorAll("section.present section").forEach(function (slide) {
    if (slide.offsetHeight > limit) {
      slide.style.height = "95vh";
      slide.style.overflowY = "auto";
      slide.style.marginTop = "20px";
    }
  });
}
Reveal.on("ready", scrollTallSlides);
Reveal.on("slidechanged", scrollTallSlides);
{%- endif %}
</script>
{%- endblock footer_js -%}
"""

TEMPLATES = jinja2.DictLoader({
    "offline-page.html.j2": PAGE_TEMPLATE,
    "offline-slides.html.j2": SLIDES_TEMPLATE,
})


def page_exporter(to_root: str) -> HTMLExporter:
    """The exporter of a page ``to_root`` (``""`` or ``"../"``) below the site's top."""
    return HTMLExporter(
        template_name="lab",
        template_file="offline-page.html.j2",
        extra_loaders=[TEMPLATES],
        mathjax_url=f"{to_root}{STATIC}/mathjax/tex-chtml-full.js",
    )


def slides_exporter() -> SlidesExporter:
    """The exporter of a deck in ``slides/``, one folder below the site's top."""
    return SlidesExporter(
        template_name="reveal",
        template_file="offline-slides.html.j2",
        extra_loaders=[TEMPLATES],
        mathjax_url=f"../{STATIC}/mathjax/tex-chtml-full.js",
        reveal_url_prefix=f"../{STATIC}/reveal.js",
        reveal_theme=REVEAL_THEME,
        reveal_scroll=True,
    )


# --- the index --------------------------------------------------------------------------------

# Each row is a wrapping flex line of two parts, the title and the aside (the slides link or the
# notebook's path): the aside keeps to the right while it fits and moves under the title when it
# does not, instead of floating over the next row; a long path may break anywhere rather than
# stick out of the page.
INDEX_CSS = """
body { font-family: system-ui, sans-serif; max-width: 46rem; margin: 2rem auto; padding: 0 1rem;
       line-height: 1.5; color: #222; }
ol { list-style: none; padding: 0; }
li { display: flex; flex-wrap: wrap; align-items: baseline; column-gap: 0.75rem;
     padding: 0.45rem 0.6rem; border-bottom: 1px solid #ddd; }
li.assignment { background: #f3f7fb; }
li.assignment .title::before { content: "✎ "; }
.title { flex: 1 1 auto; min-width: 0; }
.num { display: inline-block; width: 1.6rem; color: #666; }
.aside { margin-left: auto; font-size: 0.85rem; color: #555; min-width: 0;
         overflow-wrap: anywhere; }
.note { font-size: 0.9rem; color: #555; }
"""


def index_row(unit: Unit, number: int, built_assignments: set[str], notebook_path: str) -> str:
    """One row of the index: a lecture (``number`` counts lectures only) or an assignment."""
    title = html.escape(unit.title)
    if unit.kind == "lecture":
        return (f'<li class="lecture"><span class="title"><span class="num">{number}</span>'
                f'<a href="{unit.name}.html">{title}</a></span> '
                f'<a class="aside" href="slides/{unit.name}.slides.html">slides</a></li>')
    notebook = html.escape(notebook_path.format(name=unit.name))
    if unit.name in built_assignments:
        return (f'<li class="assignment"><span class="title">'
                f'<a href="assignments/{unit.name}.html">{title}</a></span> '
                f'<span class="aside">notebook: <code>{notebook}</code></span></li>')
    return (f'<li class="assignment"><span class="title">{title}</span> '
            f'<span class="aside">(not built: <code>{notebook}</code>)</span></li>')


def index_page(course: Course, built_assignments: set[str], note: str,
               notebook_path: str = NOTEBOOK_PATH) -> str:
    """The site's front page: every unit in course order, with its title and links.

    ``notebook_path`` says where an assignment's notebook is (``{name}`` is its name).
    """
    rows, number = [], 0
    for unit in course.units:
        number += unit.kind == "lecture"
        rows.append(index_row(unit, number, built_assignments, notebook_path))
    items = "\n".join(rows)
    title = html.escape(course.title)
    return f"""<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<meta name="viewport" content="width=device-width, initial-scale=1">
<title>{title}</title>
<style>{INDEX_CSS}</style>
</head>
<body>
<h1>{title}</h1>
<p>The lectures and assignments in the order the course takes them. Each lecture is a page and
a slide deck (arrow keys move through it; <kbd>s</kbd> opens the speaker view).
Run the lectures yourself with <code>jupyter lab lectures/</code> from a clone of the kit.</p>
<ol>
{items}
</ol>
<p class="note">{html.escape(note)}</p>
</body>
</html>
"""


# --- the build --------------------------------------------------------------------------------


def select_lectures(course: Course, only: list[str] | None) -> list[Unit]:
    """The lectures to build, in course order: all of them, or those named in ``only``."""
    lectures = [u for u in course.lectures if not only or u.name in only]
    unknown = set(only or ()) - {u.name for u in lectures}
    if unknown:
        raise SystemExit(f"not lectures of the course: {', '.join(sorted(unknown))}")
    missing = [str(u.path) for u in lectures if not u.path.exists()]
    if missing:
        raise SystemExit(f"lecture files missing: {', '.join(missing)}")
    return lectures


def write_lectures(out: Path, lectures: list[Unit], executed: dict) -> None:
    """Write each executed lecture's page and slide deck."""
    page, slides = page_exporter(""), slides_exporter()
    for unit in lectures:
        nb = executed[unit.name]
        body, _ = page.from_notebook_node(for_export(nb, unit.title, ""))
        (out / f"{unit.name}.html").write_text(body, encoding="utf-8")
        deck, _ = slides.from_notebook_node(hide_figure_code(for_export(nb, unit.title, "../")))
        (out / "slides" / f"{unit.name}.slides.html").write_text(deck, encoding="utf-8")


def write_assignments(out: Path, course: Course, release: Path) -> set[str]:
    """Write the page of each assignment's release notebook in ``release``; return their names."""
    page = page_exporter("../")
    built = set()
    for unit in course.assignments:
        path = release / unit.name / f"{unit.name}.ipynb"
        if not path.is_file():
            print(f"  warning: no release notebook for {unit.name} at {path}", file=sys.stderr)
            continue
        nb = nbformat.read(path, as_version=4)
        check_released(nb, path)
        body, _ = page.from_notebook_node(for_export(nb, unit.title, "../"))
        (out / "assignments" / f"{unit.name}.html").write_text(body, encoding="utf-8")
        built.add(unit.name)
    return built


def build(out: Path, only: list[str] | None = None, timeout: int = 180, jobs: int = 1,
          assets: Path = ASSETS, release: Path | None = None,
          notebook_path: str = NOTEBOOK_PATH) -> Path:
    """Execute the lectures and write the site and slides under ``out``; returns ``out``.

    Parameters
    ----------
    out : Path
        The site's folder.
    only : list of str, optional
        Build only these lectures (the index still lists every unit).
    timeout : int
        Seconds allowed per cell.
    jobs : int
        Lectures executed at once.
    assets : Path
        The folder holding the npm packages ``mathjax`` and ``reveal.js``.
    release : Path, optional
        An nbgrader ``release/`` folder to take the assignment notebooks from; generated from the
        kit's source notebooks when not given.
    notebook_path : str
        Where the index says an assignment's notebook is (``{name}`` is its name).

    Raises
    ------
    LectureError
        When any lecture fails to execute (nothing is exported then), or a release notebook
        still holds a solution or hidden-test marker.
    """
    course = load_course(check_files=not only)
    lectures = select_lectures(course, only)
    out, assets = Path(out), Path(assets)
    require_assets(assets)  # before the lectures run, not after

    start = time.perf_counter()
    print(f"executing {len(lectures)} lectures, {jobs} at a time", flush=True)
    executed = asyncio.run(execute_all(lectures, timeout, jobs))

    for folder in (out, out / "slides", out / "assignments"):
        folder.mkdir(parents=True, exist_ok=True)
    versions = copy_assets(assets, out)
    write_lectures(out, lectures, executed)
    with release_notebooks(release) as notebooks:
        built = write_assignments(out, course, notebooks)

    note = (f"This site carries its own MathJax {versions['mathjax']} and reveal.js "
            f"{versions['reveal.js']} (in {STATIC}/): it works opened from disk, with no network.")
    (out / "index.html").write_text(index_page(course, built, note, notebook_path),
                                    encoding="utf-8")
    print(f"built {out} in {time.perf_counter() - start:.1f} s", flush=True)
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
    parser.add_argument("--assets", type=Path, default=ASSETS,
                        help="folder with the npm packages mathjax and reveal.js "
                             "(default: node_modules, installed by npm ci)")
    parser.add_argument("--release", type=Path,
                        help="an nbgrader release/ folder with the assignment notebooks "
                             "(default: generate it)")
    parser.add_argument("--notebook-path", default=NOTEBOOK_PATH,
                        help="where the index says an assignment's notebook is; {name} is its "
                             f"name (default: {NOTEBOOK_PATH})")
    args = parser.parse_args(argv)
    try:
        build(args.out, args.only, args.timeout, args.jobs, args.assets, args.release,
              args.notebook_path)
    except LectureError as error:
        print(f"lecture build failed:\n{error}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
