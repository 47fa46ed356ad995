"""The kit's reference solutions, one module per assignment.

- :mod:`solutions.clipping` — outcodes, Cohen–Sutherland lines, Sutherland–Hodgman polygons;
- :mod:`solutions.euler` — axis rotations, Euler angles in six orders, gimbal lock, the camera;
- :mod:`solutions.arcball` — quaternions, axis–angle, matrices and the arcball;
- :mod:`solutions.slerp` — nlerp and slerp.

Every function has the name, signature and conventions that the assignment contract fixes. The
body of each public function is what the instructors' notebooks show as the solution.
"""

from . import arcball, clipping, euler, slerp

__all__ = ["arcball", "clipping", "euler", "slerp"]
