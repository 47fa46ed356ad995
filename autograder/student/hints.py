"""Escalating hints for every question: a nudge, then the formula, then a plan.

``hint(name)`` shows the next level for that question each time it is called; ``hint(name,
level=2)`` shows a given level. The texts follow the kit's conventions: radians, column vectors
(a matrix acts as ``R @ v``), right-handed axes, quaternions ``[x, y, z, w]`` with the scalar last.

Examples
--------
>>> hint("quat_from_axis_angle")            # doctest: +SKIP
Hint 1 of 3 for quat_from_axis_angle (a nudge) ...
"""

from __future__ import annotations

import html
import re

from ._env import grading, in_notebook

#: The names of the three levels, in the order they are shown.
LEVELS = ("a nudge", "the formula", "a plan")

#: Question name -> (nudge, formula, plan).
HINTS: dict[str, tuple[str, str, str]] = {
    # --- clipping ---------------------------------------------------------------------------
    "outcode": (
        "Each of the four bits answers one yes-or-no question about the point, independently of "
        "the others. A point on the boundary is inside, so no bit is set for it.",
        "With `(xmin, ymin, xmax, ymax) = window`: add `8` if `y > ymax` (TOP), `4` if "
        "`y < ymin` (BOTTOM), `2` if `x > xmax` (RIGHT) and `1` if `x < xmin` (LEFT). Strict "
        "comparisons keep the boundary inside. Top-left is `8 | 1 = 0b1001`.",
        "Unpack the point and the window; start from `code = 0`; OR in each of the four bits "
        "with its own `if`; return `int(code)`. Check `outcode((0, 0), (0, 0, 1, 1)) == 0`.",
    ),
    "clip_line": (
        "Two quick answers come first: both outcodes 0 means the segment is wholly visible; a "
        "common bit (`code0 & code1 != 0`) means both ends lie beyond the same edge, so nothing "
        "is visible. Otherwise move one outside end onto the edge it crosses and ask again.",
        "Crossing a vertical edge `x = xe`: `y = y0 + (y1 - y0) * (xe - x0) / (x1 - x0)`. "
        "Crossing a horizontal edge `y = ye`: `x = x0 + (x1 - x0) * (ye - y0) / (y1 - y0)`. "
        "Choose the edge from a bit that is set in the outside end's outcode (TOP -> `ye = ymax`, "
        "BOTTOM -> `ye = ymin`, RIGHT -> `xe = xmax`, LEFT -> `xe = xmin`).",
        "Loop: compute both outcodes; accept or reject as in the nudge; otherwise pick the end "
        "whose code is not 0, replace it by the crossing point, and recompute its code. Keep the "
        "two ends in their own variables so that `q0` stays the end nearer `p0` (the direction "
        "p0 -> p1 must survive). Return `None` or `(np.array(q0, float), np.array(q1, float))`.",
    ),
    "clip_polygon": (
        "Clip against one window edge at a time: the polygon that comes out of one edge is the "
        "polygon that goes into the next. Four edges, four passes.",
        "For each polygon edge from `s` (previous vertex) to `p`: both inside -> emit `p`; `s` "
        "inside, `p` outside -> emit the crossing point; `s` outside, `p` inside -> emit the "
        "crossing point, then `p`; both outside -> emit nothing. A point on the edge is inside.",
        "Write `inside(point, edge)` and `crossing(s, p, edge)` for the four edges (left, right, "
        "bottom, top); run the four cases over the vertex list with `s = vertices[i - 1]`; feed "
        "the result to the next edge; return `[]` as soon as a pass leaves nothing.",
    ),
    # --- euler -------------------------------------------------------------------------------
    "rotation_x": (
        "A turn about x leaves the x-coordinate alone and turns the y-z plane counter-clockwise "
        "as seen from +x looking back at the origin. The angle is in radians.",
        "`Rx(t) = [[1, 0, 0], [0, cos t, -sin t], [0, sin t, cos t]]` (column vectors: "
        "`Rx(t) @ v`).",
        "`c, s = np.cos(theta), np.sin(theta)`; build the (3, 3) float array; check that "
        "`rotation_x(np.pi / 2) @ [0, 1, 0]` is `[0, 0, 1]`.",
    ),
    "rotation_y": (
        "Of the three, this one's signs sit differently: the positive turn about y takes +z "
        "towards +x (z, x, y is the cyclic order), so the `-sin` is in the bottom row.",
        "`Ry(t) = [[cos t, 0, sin t], [0, 1, 0], [-sin t, 0, cos t]]`.",
        "Build it like `rotation_x`; check that `rotation_y(np.pi / 2) @ [0, 0, 1]` is "
        "`[1, 0, 0]` and `rotation_y(np.pi / 2) @ [1, 0, 0]` is `[0, 0, -1]`.",
    ),
    "rotation_z": (
        "A turn about z is the plane rotation of x and y you know from 2D, with z left alone.",
        "`Rz(t) = [[cos t, -sin t, 0], [sin t, cos t, 0], [0, 0, 1]]`.",
        "Build it; check that `rotation_z(np.pi / 2) @ [1, 0, 0]` is `[0, 1, 0]`.",
    ),
    "euler_to_matrix": (
        "`angles[i]` belongs to the axis `order[i]`, and the turns are applied in that order "
        "about the fixed world axes. With column vectors the turn applied first stands "
        "rightmost in the product.",
        "For `order = \"xyz\"`: `R = Rz(angles[2]) @ Ry(angles[1]) @ Rx(angles[0])`. In "
        "general `R = R_{order[2]} @ R_{order[1]} @ R_{order[0]}`, each with its own angle.",
        "Map each letter to its function (`{\"x\": rotation_x, ...}`); start from "
        "`R = np.eye(3)`; for each axis and angle in order, `R = R_axis(angle) @ R` (new turns "
        "multiply on the left). Check against a product written out by hand for one order.",
    ),
    "matrix_to_euler": (
        "Write out `Rz(c) @ Ry(b) @ Rx(a)` symbolically for `\"xyz\"`: one entry holds the middle "
        "angle alone, and two pairs of entries hold the first and the last angle as a sine and a "
        "cosine, to be read with `arctan2`. At gimbal lock those pairs are all zero.",
        "For `\"xyz\"`: `R[2, 0] = -sin b`, so `b = arcsin(clip(-R[2, 0], -1, 1))`; "
        "`a = arctan2(R[2, 1], R[2, 2])`; `c = arctan2(R[1, 0], R[0, 0])`. At lock "
        "(`cos b` about 0) only `a - c` or `a + c` is fixed: take `c = 0` and "
        "`a = arctan2(sin(b) * R[0, 1], R[1, 1])`.",
        "Handle `\"xyz\"` first and test it with `euler_to_matrix` on random angles and at "
        "`b = +-pi / 2`. For the other five orders either work out each product the same way, "
        "or relabel the axes so that the order becomes `\"xyz\"` and mind the sign flip that an "
        "odd permutation of the axes brings. Never return NaN: clip before `arcsin`.",
    ),
    "is_gimbal_lock": (
        "Only the middle angle decides: when it is a quarter turn, the first axis has been "
        "turned onto the third.",
        "Locked when the distance from `angles[1]` to the nearest odd multiple of `pi / 2` is "
        "at most `tol`: with `r = (angles[1] - pi / 2) % pi`, that distance is `min(r, pi - r)`.",
        "Compute `r` as above and return `bool(min(r, np.pi - r) <= tol)`; the `order` argument "
        "does not change the rule. Check `pi / 2`, `-pi / 2`, `3 pi / 2` (locked) and `1.0` "
        "(not).",
    ),
    "look_at": (
        "Build the camera's three axes in world coordinates (right, up, backwards); the view "
        "matrix turns the world so that those axes become x, y and z, after moving the eye to "
        "the origin. The camera looks down its own -z.",
        "`f = normalize(target - eye)`, `s = normalize(cross(f, up))`, `u = cross(s, f)`. Rows of "
        "the (4, 4) matrix: `[s, -s . eye]`, `[u, -u . eye]`, `[-f, f . eye]`, `[0, 0, 0, 1]`.",
        "First the `ValueError`s: `eye == target` (name `eye` or `target`) and `up` parallel to "
        "`f` (name `up`). Then fill the rows. Check: `M @ [*eye, 1]` is `[0, 0, 0, 1]` and "
        "`M @ [*target, 1]` has a negative z.",
    ),
    "orbit_eye": (
        "Turn the offset `eye - target`, not the eye itself, and add `target` back: the distance "
        "to the target is then kept for free.",
        "`d = eye - target`; first `d = rotate(d, normalize(up), yaw)`; then, with the camera's "
        "right axis after the yaw `r = normalize(cross(-d, up))`, `d = rotate(d, r, pitch)`; the "
        "result is `target + d`. `rotate` is Rodrigues' formula "
        "`v cos t + n (n . v)(1 - cos t) + (n x v) sin t`.",
        "Raise `ValueError` when `target - eye` is parallel to `up`. Write a small Rodrigues "
        "helper, apply yaw then pitch as above, return a (3,) float array. Check that a yaw of "
        "`2 pi` gives the eye back and that `|eye - target|` does not change.",
    ),
    "orthonormalize": (
        "Gram-Schmidt on the columns: the first column only gets normalised, the second loses "
        "its part along the first, and the third is then fixed by the other two.",
        "`c0 = R[:, 0] / |R[:, 0]|`; `c1 = R[:, 1] - (c0 . R[:, 1]) c0`, normalised; "
        "`c2 = cross(c0, c1)` (which makes the determinant +1).",
        "Compute the three columns, stack them with `np.column_stack`, and check that "
        "`Q.T @ Q` is the identity and `det(Q) = 1`.",
    ),
    # --- arcball -----------------------------------------------------------------------------
    "quat_multiply": (
        "Split each quaternion into its vector part and its scalar part; the scalar is the "
        "**last** entry: `q = [x, y, z, w]`.",
        "With `q1 = (v1, w1)`, `q2 = (v2, w2)`: `q1 q2 = (w1 v2 + w2 v1 + v1 x v2, "
        "w1 w2 - v1 . v2)`. The cross product is what makes the order matter.",
        "Slice `v1, w1 = q1[:3], q1[3]`; compute the vector and the scalar part; return "
        "`np.append(vector, scalar)`. Check `i j = k`: `[1, 0, 0, 0] * [0, 1, 0, 0]` is "
        "`[0, 0, 1, 0]`.",
    ),
    "quat_conjugate": (
        "The conjugate undoes the turn of a unit quaternion: same axis, opposite direction.",
        "`conj([x, y, z, w]) = [-x, -y, -z, w]`; for a unit quaternion this is also its "
        "inverse, so `q * conj(q) = [0, 0, 0, 1]`.",
        "Negate the first three entries of a float copy; leave `w` as it is.",
    ),
    "quat_from_axis_angle": (
        "A quaternion holds **half** the angle: the turn comes from using it twice, in "
        "`q v q*`.",
        "`q = [sin(t / 2) n, cos(t / 2)]` with `n = axis / |axis|`, the scalar last.",
        "Raise `ValueError` naming `axis` when its length is 0; normalise; return "
        "`np.append(np.sin(angle / 2) * n, np.cos(angle / 2))`.",
    ),
    "quat_to_axis_angle": (
        "The vector part's length is `sin(t / 2)` and the scalar is `cos(t / 2)`; together they "
        "give the half angle accurately, even when it is tiny. `q` and `-q` are the same turn.",
        "`angle = 2 * arctan2(|v|, w)` after making `w >= 0` (negate `q` if needed), so that the "
        "angle is in `[0, pi]`; `axis = v / |v|`.",
        "Flip the sign if `w < 0`; compute `|v|`; when it is 0 return any unit axis (e.g. "
        "`[1, 0, 0]`) with angle 0; else the axis and angle above. Avoid `arccos(w)`: it loses "
        "accuracy for small angles.",
    ),
    "quat_to_matrix": (
        "Each column of the matrix is where the quaternion sends one basis vector. The slides "
        "print the matrix for row vectors; the kit needs its transpose, for `R @ v`.",
        "For `q = [x, y, z, w]`: `R = [[1 - 2(y^2 + z^2), 2(xy - zw), 2(xz + yw)], "
        "[2(xy + zw), 1 - 2(x^2 + z^2), 2(yz - xw)], [2(xz - yw), 2(yz + xw), 1 - 2(x^2 + y^2)]]`.",
        "Unpack `x, y, z, w = q`; fill the nine entries; check that `quat_to_matrix(q) @ v` equals "
        "`quat_rotate(q, v)` for a random unit `q`, and that a quarter turn about z sends x to y.",
    ),
    "matrix_to_quat": (
        "The trace gives `w`, but dividing by a small `w` (turns near 180 degrees) ruins the "
        "result. Start from whichever of `w, x, y, z` is largest.",
        "`4 w^2 = 1 + trace`, `4 x^2 = 1 + R00 - R11 - R22`, `4 y^2 = 1 - R00 + R11 - R22`, "
        "`4 z^2 = 1 - R00 - R11 + R22`; and `4 wx = R21 - R12`, `4 wy = R02 - R20`, "
        "`4 wz = R10 - R01`, `4 xy = R01 + R10`, `4 xz = R02 + R20`, `4 yz = R12 + R21`.",
        "Compute the four diagonal sums; take the largest, its square root gives that component; "
        "the other three come from the off-diagonal sums divided by 4 times it; return "
        "`[x, y, z, w]` normalised. Test at 180-degree turns about x, y and z.",
    ),
    "quat_rotate": (
        "Write the vector as a pure quaternion `[v, 0]`, sandwich it, and keep the vector part.",
        "`quat_rotate(q, v) = vec(q [v, 0] q*)`; equivalently, with `u = q[:3]`, `w = q[3]`: "
        "`v + 2 w (u x v) + 2 u x (u x v)`.",
        "Use your `quat_multiply` and `quat_conjugate`, or the cross-product form; return a (3,) "
        "float array. Check that a quarter turn about z sends `[1, 0, 0]` to `[0, 1, 0]`.",
    ),
    "rotate_axis_angle": (
        "Split `v` into the part along the axis (which stays) and the part across it (which "
        "turns in the plane perpendicular to the axis). Normalise the axis first.",
        "Rodrigues: `v cos t + n (n . v)(1 - cos t) + (n x v) sin t`, with `n = axis / |axis|`.",
        "Normalise the axis (`ValueError` for a zero axis); evaluate the formula with "
        "`np.dot` and `np.cross`; compare with `quat_rotate(quat_from_axis_angle(axis, t), v)`.",
    ),
    "rotation_between": (
        "The axis is perpendicular to both directions, so `u x v`; the angle is the one between "
        "them. Lengths do not matter: normalise first.",
        "With unit `u`, `v`: `q = [u x v, 1 + u . v]`, normalised, is the turn from `u` to `v` "
        "(it has half the angle, without any trigonometry). When `1 + u . v` is about 0 (opposite "
        "directions) use `[n, 0]` with `n` any unit vector perpendicular to `u`.",
        "Normalise both; if they are opposite, build `n` as the cross product of `u` with the "
        "coordinate axis least aligned with it, normalised; otherwise the formula above. Check "
        "that `quat_rotate(q, u)` is `v / |v|`.",
    ),
    "arcball_point": (
        "Map the pixel to `[-1, 1]` across the shorter side of the viewport, with y flipped to "
        "point up (pixel y grows downwards), then lift the point onto the unit sphere.",
        "`m = min(width, height)`, `sx = (2 x - width) / m`, `sy = (height - 2 y) / m`; if "
        "`sx^2 + sy^2 <= 1` the point is `[sx, sy, sqrt(1 - sx^2 - sy^2)]`, else `[sx, sy, 0]` "
        "normalised.",
        "Compute `sx`, `sy` and `r2 = sx^2 + sy^2`; branch on `r2 <= 1`; return a (3,) float "
        "array. Check: the centre pixel gives `[0, 0, 1]`, the top edge's midpoint `[0, 1, 0]`.",
    ),
    "arcball_quat": (
        "No half angles here: Shoemake's arcball turns by **twice** the arc between the two "
        "points on the ball, which is exactly what the plain dot and cross products give.",
        "`q = [p0 x p1, p0 . p1]` (scalar last) for unit `p0`, `p1`.",
        "Return `np.append(np.cross(p0, p1), np.dot(p0, p1))` as floats. Check that "
        "`p0 = p1` gives the identity `[0, 0, 0, 1]`.",
    ),
    "arcball_update": (
        "The orientation at mouse-down is kept; the drag's turn is applied after it.",
        "`q = arcball_quat(arcball_point(*start, width, height), "
        "arcball_point(*current, width, height)) * q_down` (Hamilton product, drag on the left).",
        "Map both pixels with `arcball_point`, make the drag quaternion with `arcball_quat`, and "
        "multiply it on the left of `q_down` with `quat_multiply`. A drag that ends where it "
        "started must give `q_down` back.",
    ),
    # --- slerp -------------------------------------------------------------------------------
    "nlerp": (
        "Mix the two quaternions linearly, then push the result back onto the unit sphere. `q` "
        "and `-q` are the same orientation: choose the sign that is nearer.",
        "If `q0 . q1 < 0`, use `-q1`; then `q = ((1 - t) q0 + t q1) / |(1 - t) q0 + t q1|`.",
        "Convert to float arrays, flip `q1` when the dot product is negative, mix, normalise, "
        "return a (4,) array.",
    ),
    "slerp": (
        "Walk along the great arc between the two quaternions at constant speed: equal steps in "
        "`t` give equal angles. Take the shorter way round and guard the case where the two "
        "(nearly) coincide.",
        "`cos W = q0 . q1` (after flipping `q1` when it is negative); "
        "`slerp = (sin((1 - t) W) q0 + sin(t W) q1) / sin W`. When `sin W` is about 0 use nlerp "
        "instead: it is the same path there and does not divide by 0.",
        "Flip for the short way; `W = arccos(clip(dot, -1, 1))`; if `W` is tiny return nlerp; "
        "for an array `t` use `t[:, None]` so the result has shape `(len(t), 4)`. Check the "
        "ends `t = 0` and `t = 1` and that the angle to `q0` grows linearly in `t`.",
    ),
    # --- concept questions -------------------------------------------------------------------
    "gimbal_lock_axes": (
        "Set the middle angle to a quarter turn and watch where the first rotation's axis ends "
        "up after the middle rotation has moved it.",
        "For `\"xyz\"` with `b = pi / 2`: `Rz(c) Ry(pi / 2) Rx(a)` depends only on `a - c`, "
        "because `Ry(pi / 2)` turns the x axis onto the z axis.",
        "The first and the third axis (x and z for `\"xyz\"`) line up, so their two angles do "
        "one job and a degree of freedom is lost. Try it: change `a` and `c` by the same amount "
        "and the matrix does not change.",
    ),
    "slerp_q_to_minus_q": (
        "`q` and `-q` are the same orientation. What is the shortest way from an orientation "
        "to itself?",
        "`q . (-q) = -1 < 0`, so slerp negates the second key: it interpolates from `q` to "
        "`q`, and `W = 0`.",
        "So the model does not move at all: every `t` gives `q` (up to sign). Without the sign "
        "flip the path would go the long way, a full turn of 360 degrees.",
    ),
    "squad": (
        "Between more than two keys, slerp on each piece has corners at the keys. Squad (or a "
        "Shoemake-style spline) bends each piece with two extra control quaternions.",
        "`squad(q_i, q_{i+1}, s_i, s_{i+1}, t) = slerp(slerp(q_i, q_{i+1}, t), "
        "slerp(s_i, s_{i+1}, t), 2 t (1 - t))` with "
        "`s_i = q_i exp(-(log(q_i* q_{i+1}) + log(q_i* q_{i-1})) / 4)`.",
        "Make neighbouring keys agree in sign first (flip a key when its dot with the previous "
        "one is negative). Write `quat_log` and `quat_exp` for unit quaternions, build the `s_i`, "
        "and evaluate squad piece by piece; check that it passes through every key.",
    ),
    "euler_debugging": (
        "Make one small drag and ask only one question: did the view turn the way the mouse "
        "went? Then test each function on its own against a value you know.",
        "Known values: `rotation_y(pi / 2) @ [0, 0, 1] = [1, 0, 0]`; `euler_to_matrix([a, b, c], "
        "\"xyz\") = Rz(c) @ Ry(b) @ Rx(a)`; a view matrix's upper-left block is a rotation whose "
        "**rows** are the camera axes; angles are radians, so `np.deg2rad` is never needed inside "
        "the functions.",
        "Look for one bug of each kind: a degree conversion, a product in the wrong order, a "
        "transposed matrix, a flipped sign in one rotation. Fix one, replay the same drag, and "
        "see what changed before you go on to the next.",
    ),
}

# How far each question has got: question -> the level shown last (1-based).
_shown: dict[str, int] = {}


def hint_text(name: str, level: int) -> str:
    """The text of one hint level.

    Parameters
    ----------
    name : str
        A key of :data:`HINTS` (a graded function's name or a concept question's).
    level : int
        1 (a nudge), 2 (the formula) or 3 (a plan).

    Returns
    -------
    str

    Raises
    ------
    KeyError
        For a name without hints. ``ValueError`` for a level outside 1..3.
    """
    if name not in HINTS:
        raise KeyError(name)
    if not 1 <= level <= len(LEVELS):
        raise ValueError(f"level must be 1, 2 or 3, not {level!r}")
    return HINTS[name][level - 1]


def _as_html(name: str, level: int, text: str, last: bool) -> str:
    # Backticks in the texts mark code; show them as <code> in the notebook.
    body = re.sub(r"`([^`]+)`", r"<code>\1</code>", html.escape(text, quote=False))
    body = re.sub(r"\*\*([^*]+)\*\*", r"<strong>\1</strong>", body)
    more = ("This was the last hint." if last
            else f'Call <code>hint("{html.escape(name)}")</code> again for the next one.')
    return (f'<div class="rotkit-hint" data-question="{html.escape(name)}" data-level="{level}" '
            'style="border-left:4px solid #d08c00;padding:4px 10px;margin:4px 0">'
            f"<strong>Hint {level} of {len(LEVELS)} for <code>{html.escape(name)}</code> "
            f"({LEVELS[level - 1]})</strong><p>{body}</p>"
            f'<p style="color:#666;font-size:90%">{more}</p></div>')


def _as_text(name: str, level: int, text: str, last: bool) -> str:
    more = "This was the last hint." if last else f'Call hint("{name}") again for the next one.'
    return f"Hint {level} of {len(LEVELS)} for {name} ({LEVELS[level - 1]}):\n{text}\n{more}"


def hint(name: str, level: int | None = None) -> None:
    """Show a hint for one question: the next one each call, or a given level.

    Parameters
    ----------
    name : str
        The question: a graded function's name (``"clip_line"``) or a concept question's
        (``"gimbal_lock_axes"``, ``"slerp_q_to_minus_q"``, ``"squad"``, ``"euler_debugging"``).
    level : int, optional
        1 (a nudge), 2 (the formula) or 3 (a plan). Without it, the level after the one shown
        last for this question (the plan stays once reached).

    Notes
    -----
    Shows HTML in a notebook and prints text elsewhere; shows nothing while grading. An unknown
    name shows the list of names that have hints instead of raising.
    """
    if grading():
        return
    if name not in HINTS:
        known = ", ".join(sorted(HINTS))
        _show_plain(f"There are no hints for {name!r}. Hints exist for: {known}.")
        return
    if level is None:
        level = min(_shown.get(name, 0) + 1, len(LEVELS))
    elif level not in range(1, len(LEVELS) + 1):
        _show_plain(f"level must be 1, 2 or 3, not {level!r}.")
        return
    _shown[name] = max(_shown.get(name, 0), level)
    text = hint_text(name, level)
    last = level == len(LEVELS)
    if in_notebook():
        from IPython.display import HTML, display

        display(HTML(_as_html(name, level, text, last)))
    else:
        print(_as_text(name, level, text, last))


def _show_plain(message: str) -> None:
    if in_notebook():
        from IPython.display import HTML, display

        display(HTML(f'<div class="rotkit-hint">{html.escape(message)}</div>'))
    else:
        print(message)


def reset_hints() -> None:
    """Start every question's hints again from the nudge."""
    _shown.clear()
