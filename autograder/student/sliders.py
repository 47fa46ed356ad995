"""Sliders for a figure, in a running kernel; a plain-text stand-in everywhere else.

A lecture page or a notebook first draws its figure statically, then offers sliders that redraw
it: in JupyterLab with ipywidgets the sliders work; a built page or a front end without widgets
shows the stand-in text, which points at the static picture above it.
"""

from __future__ import annotations

from typing import Callable

__all__ = ["figure_sliders", "interactive"]


def interactive(function: Callable, **sliders):
    """Show ``function`` with one slider per keyword, in a running kernel.

    Parameters
    ----------
    function : callable
        Draws (and displays) the figure for the sliders' values, given as keywords.
    **sliders : tuple
        Each keyword names an argument of ``function`` and gives
        ``(description, minimum, maximum, step, value)``. The figure is redrawn when a slider is
        released.

    Returns
    -------
    ipywidgets.interactive or None
        The widget (already displayed); None without ipywidgets, and while nbgrader autogrades
        or validates the notebook.
    """
    from ._env import nbgrader_running

    if nbgrader_running():
        # No one can drag a slider there, and after a cell opens widgets nbgrader's executor
        # (nbclient) sometimes misses the cell's reply and waits out its whole cell timeout.
        return None
    try:
        import ipywidgets
        from IPython.display import display
    except ImportError:
        print("ipywidgets is not installed: the static picture above shows the same thing.")
        return None
    controls = {
        name: ipywidgets.FloatSlider(value=value, min=low, max=high, step=step,
                                     description=description, continuous_update=False,
                                     style={"description_width": "initial"})
        for name, (description, low, high, step, value) in sliders.items()
    }
    widget = ipywidgets.interactive(function, **controls)
    names = ", ".join(description for description, *_ in sliders.values())
    display({"application/vnd.jupyter.widget-view+json":
             {"version_major": 2, "version_minor": 0, "model_id": widget.model_id},
             "text/plain": f"[sliders for {names}: open this in JupyterLab with a running "
                           "kernel to drag them; the picture above shows the same figure]"},
            raw=True)
    return widget


def figure_sliders(make_figure: Callable, **sliders):
    """Sliders that redraw the figure ``make_figure`` returns; nothing while grading.

    Parameters
    ----------
    make_figure : callable
        ``make_figure(**values) -> matplotlib.figure.Figure``, one keyword per slider.
    **sliders : tuple
        As for :func:`interactive`.

    Returns
    -------
    ipywidgets.interactive or None
        The widget (already displayed); None without ipywidgets, while grading and while
        nbgrader autogrades or validates.
    """
    from ._env import grading

    if grading():
        return None

    def draw(**values):
        from IPython.display import display

        display(make_figure(**values))

    return interactive(draw, **sliders)
