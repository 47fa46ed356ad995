# base: vectorised
# expect: rotation_between not-normalized
"""The half-way trick [u × v, |u||v| + u · v] without the final normalisation."""


def rotation_between(u, v):
    u, v = _array(u, "u", (3,)), _array(v, "v", (3,))
    if not u.any() or not v.any():
        raise ValueError("u and v must not be zero")
    return np.append(np.cross(u, v), np.linalg.norm(u) * np.linalg.norm(v) + u @ v)
