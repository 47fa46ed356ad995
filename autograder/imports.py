"""Keeping the grader's start-up short: what its processes need not import.

``nbformat`` (which the grader uses to read and write notebooks, and which nbgrader imports)
imports ``jsonschema``, and ``jsonschema`` imports ``rfc3987_syntax`` when it is installed
(Jupyter's ``jsonschema[format-nongpl]`` installs it). That module builds about forty Lark
parsers as it is imported, for the ``iri`` and ``iri-reference`` string formats: about 1.4 s of
one core, in every process that reads a notebook. No schema the grader or nbgrader validates
uses those formats.
"""

from __future__ import annotations

import sys

#: The module that builds IRI grammars on import (jsonschema's optional ``iri`` format check).
IRI_GRAMMARS = "rfc3987_syntax"


def without_iri_grammars() -> None:
    """Make ``jsonschema``, if it is not imported yet, leave out its ``iri`` format checks.

    Called first in the grader's own processes (``grade-class`` and ``grade``). With the module
    marked absent in ``sys.modules``, its import raises ``ImportError``, which ``jsonschema``
    expects of an optional backend: its format checker then has no ``iri`` and
    ``iri-reference`` formats and everything else is as before. A process that has already
    imported ``jsonschema`` (or the module itself) is left as it is.
    """
    if "jsonschema" not in sys.modules:
        sys.modules.setdefault(IRI_GRAMMARS, None)
