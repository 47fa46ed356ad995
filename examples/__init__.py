"""Example submissions: the corpus of correct, buggy and hostile hand-ins (see :mod:`examples.corpus`)."""
