"""``python -m autograder``: the kit's command line."""

import sys

from .cli import main

sys.exit(main())
