"""lbc: Learning by Cheating on an embedded SUMO urban world."""

__version__ = "0.1.0"
