"""User-facing errors: the CLI prints their message as one line, no traceback."""


class LbcError(Exception):
    """An error caused by the user's input; its message says what was wrong and what to do."""


def choose(kind: str, name: str, valid: "list[str] | tuple[str, ...]") -> str:
    """Return ``name`` if it is one of ``valid`` (case-insensitive), else raise a clear LbcError."""
    for option in valid:
        if option.lower() == str(name).lower():
            return option
    raise LbcError(f"unknown {kind} {name!r}; valid choices: {', '.join(valid)}")
