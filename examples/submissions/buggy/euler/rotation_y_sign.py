# base: vectorised
# expect: rotation_y inverse-rotation
"""Ry written like Rx and Rz, with −sin above the diagonal: it turns the wrong way."""


def rotation_y(theta):
    c, s = np.cos(theta), np.sin(theta)
    return np.array([[c, 0.0, -s], [0.0, 1.0, 0.0], [s, 0.0, c]])
