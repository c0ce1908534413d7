"""Error types with messages a user can act on.

Every error that reaches the command line is one of these; the CLI prints
``str(error)`` on one line and exits with status 2, never a traceback.
"""

from __future__ import annotations


class GeneratorError(Exception):
    """Base class of all errors the toolchain reports to its user."""


class DescriptionError(GeneratorError):
    """A robot (or scenario) file is invalid.

    Args:
        source: the file name (as given by the user).
        key: dotted path of the offending key, e.g. ``joints[2].inertial.mass``.
        message: what is wrong, in plain words.
    """

    def __init__(self, source: str, key: str, message: str) -> None:
        self.source = source
        self.key = key
        self.message = message
        where = f"{source}: {key}" if key else source
        super().__init__(f"{where}: {message}")

    def __reduce__(self) -> tuple[type, tuple[str, str, str]]:  # crosses process boundaries (sim --jobs)
        return (type(self), (self.source, self.key, self.message))


class ModelCheckError(GeneratorError):
    """A derived model failed one or more named checks."""

    def __init__(self, robot: str, failures: list[str]) -> None:
        self.robot = robot
        self.failures = list(failures)
        super().__init__(f"{robot}: model checks failed: " + "; ".join(self.failures))

    def __reduce__(self) -> tuple[type, tuple[str, list[str]]]:
        return (type(self), (self.robot, self.failures))


class UsageError(GeneratorError):
    """The command line itself is wrong (bad option value, unknown quantity)."""
