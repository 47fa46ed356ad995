# base: scalar
# expect: matrix_to_quat trace-only
"""w from the trace, the rest divided by 4w: fine until a half turn makes w vanish."""


def matrix_to_quat(R):
    m = [list(map(float, row)) for row in R]
    if len(m) != 3 or any(len(row) != 3 for row in m):
        raise ValueError("R must be a 3x3 matrix")
    w = math.sqrt(max(0.0, 1 + m[0][0] + m[1][1] + m[2][2])) / 2
    return np.array([(m[2][1] - m[1][2]) / (4 * w), (m[0][2] - m[2][0]) / (4 * w),
                     (m[1][0] - m[0][1]) / (4 * w), w])
