"""Argument checks shared by the reference solutions.

Every check turns an array-like into a float NumPy value of the expected shape, or raises a
``ValueError`` whose message starts with the argument's name, so that a caller reads at once which
argument was wrong: ``"axis must not be the zero vector"``.
"""

from __future__ import annotations

import math

import numpy as np

#: The six Tait–Bryan orders (three distinct axes), as the contract lists them.
EULER_ORDERS = ("xyz", "xzy", "yxz", "yzx", "zxy", "zyx")


def as_array(value, name: str, shape: tuple[int, ...] | None) -> np.ndarray:
    """``value`` as a new finite float array of exactly ``shape`` (any shape for ``None``).

    Parameters
    ----------
    value : array_like
        Numbers: a list, tuple, array, int or float.
    name : str
        The argument's name, for the error message.
    shape : tuple of int
        The shape required, e.g. ``(3,)`` or ``(3, 3)``; ``()`` for a single number; ``None`` for
        any.

    Returns
    -------
    numpy.ndarray
        A float64 copy of ``value`` (changing it never changes the caller's array).

    Raises
    ------
    ValueError
        ``value`` is not numeric, has another shape, or holds NaN or an infinity.
    """
    try:
        array = np.array(value, dtype=float)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be numbers, got {value!r}") from None
    if shape is not None and array.shape != tuple(shape):
        expected = "a single number" if shape == () else f"shape {tuple(shape)}"
        raise ValueError(f"{name} must have {expected}, got shape {array.shape}")
    if not np.all(np.isfinite(array)):
        raise ValueError(f"{name} must be finite, got {value!r}")
    return array


def as_number(value, name: str) -> float:
    """``value`` as a finite Python float; ``ValueError`` naming ``name`` otherwise."""
    return float(as_array(value, name, ()))


def as_unit(value, name: str, size: int) -> np.ndarray:
    """``value`` as a float vector of length ``size`` divided by its length.

    Raises
    ------
    ValueError
        Wrong shape, non-finite entries, or the zero vector (which has no direction).
    """
    vector = as_array(value, name, (size,))
    length = math.hypot(*vector)  # scaled internally: tiny vectors keep their direction
    if length == 0.0:
        raise ValueError(f"{name} must not be the zero vector")
    return vector / length


def as_polygon(value, name: str) -> np.ndarray:
    """``value`` as a finite float array of shape (n, 2) with n >= 3 (a polygon's vertices)."""
    try:
        polygon = np.array(value, dtype=float)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be an (n, 2) array of numbers, got {value!r}") from None
    if polygon.ndim != 2 or polygon.shape[1] != 2 or len(polygon) < 3:
        raise ValueError(f"{name} must have shape (n, 2) with n >= 3, got shape {polygon.shape}")
    return as_array(polygon, name, polygon.shape)


def as_window(window) -> tuple[float, float, float, float]:
    """A clipping window ``(xmin, ymin, xmax, ymax)`` as four floats, with ``xmin < xmax``, ``ymin < ymax``."""
    xmin, ymin, xmax, ymax = (float(bound) for bound in as_array(window, "window", (4,)))
    if not (xmin < xmax and ymin < ymax):
        raise ValueError(
            f"window must be (xmin, ymin, xmax, ymax) with xmin < xmax and ymin < ymax, got {window!r}"
        )
    return xmin, ymin, xmax, ymax


def as_order(order) -> str:
    """An Euler order: one of :data:`EULER_ORDERS` (lower case), else ``ValueError`` naming ``order``."""
    if not isinstance(order, str) or order not in EULER_ORDERS:
        raise ValueError(f"order must be one of {', '.join(EULER_ORDERS)}, got {order!r}")
    return order
