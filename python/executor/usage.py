"""Bad input from the user: reported by the command line with exit code 2."""
from __future__ import annotations


class UsageError(ValueError):
    """A bad option, argument or input file; the message says what and what to do."""
