"""polyview's two error classes, as the CLI's exit codes tell them apart.

InputError: the input is wrong (the CLI's exit 2). ``str(e)`` is the CLI's one-line diagnostic
``FILE: PLACE: what is wrong; what was expected``; ``file``, ``place`` and ``message`` are its
parts (``place`` a JSON pointer, a line and column, or an argument such as ``aovs``).

RuntimeFailure: not the input's fault (the CLI's exit 1): no GL context, a full disk; retryable.
"""


class PolyviewError(Exception):
    """Base class of polyview's errors."""


class InputError(PolyviewError, ValueError):
    """Bad input: a scene, mesh, image or argument. Attributes: file, place, message."""

    def __init__(self, line: str, file: str = "", place: str = "", message: str = ""):
        super().__init__(line)
        self.file = file
        self.place = place
        self.message = message or line


class RuntimeFailure(PolyviewError, RuntimeError):
    """A failure that is not the input's fault (no GL context, disk full): retryable."""
