# base: scalar
# expect: rotation_z inverse-rotation
"""Rz copied from a row-vector text: the transpose of the column-vector matrix."""


def rotation_z(theta):
    c, s = math.cos(float(theta)), math.sin(float(theta))
    return np.array([[c, s, 0.0], [-s, c, 0.0], [0.0, 0.0, 1.0]])
