"""Exceptions for the status codes of the sedem C API.

Every call that returns a status other than ``SEDEM_OK`` raises the subclass of
:class:`SedemError` for that status. The exception carries the status code, its C name
(``sedem_status_name``) and the library's message (``sedem_last_error``), which names the
function and the argument that was wrong. A failed call leaves the simulator as it was.

Each subclass also derives from the built-in exception closest in meaning, so
``except ValueError`` catches invalid arguments whether Python or sedem found them.
"""

__all__ = [
    "SedemError", "NullArgumentError", "InvalidArgumentError", "UnknownIdError",
    "BufferTooSmallError", "WrongOrderError", "UnstableTimeStepError", "EffectOffError",
    "OutOfMemoryError", "InternalError", "InstabilityError", "CancelledError", "error_from_status",
]


class SedemError(Exception):
    """A sedem call failed.

    Attributes:
        status: the ``sedem_status`` code (int).
        status_name: its C name, e.g. ``"SEDEM_ERR_UNKNOWN_ID"``.
        message: ``sedem_last_error`` after the failed call.
    """

    status = None

    def __init__(self, message, status=None, status_name=None):
        super().__init__(message)
        if status is not None:
            self.status = status
        self.status_name = status_name or _NAMES.get(self.status, "SEDEM_STATUS_UNKNOWN")
        self.message = message

    def __str__(self):
        return f"{self.status_name}: {self.message}"


class NullArgumentError(SedemError, ValueError):
    """SEDEM_ERR_NULL_ARGUMENT: a required argument (or the handle) was missing."""
    status = 1


class InvalidArgumentError(SedemError, ValueError):
    """SEDEM_ERR_INVALID_ARGUMENT: NaN/Inf, out of range, or a bad scene file."""
    status = 2


class UnknownIdError(SedemError, LookupError):
    """SEDEM_ERR_UNKNOWN_ID: a material, body or disc id that does not exist."""
    status = 3


class BufferTooSmallError(SedemError, ValueError):
    """SEDEM_ERR_BUFFER_TOO_SMALL: an output buffer was shorter than needed."""
    status = 4


class WrongOrderError(SedemError, RuntimeError):
    """SEDEM_ERR_WRONG_ORDER: the call is not allowed in the simulator's current state."""
    status = 5


class UnstableTimeStepError(SedemError, ValueError):
    """SEDEM_ERR_UNSTABLE_TIME_STEP: a time step above the stability limit."""
    status = 6


class EffectOffError(SedemError, RuntimeError):
    """SEDEM_ERR_EFFECT_OFF: the quantity belongs to an effect this simulator does not run."""
    status = 7


class OutOfMemoryError(SedemError, MemoryError):
    """SEDEM_ERR_OUT_OF_MEMORY."""
    status = 8


class InternalError(SedemError, RuntimeError):
    """SEDEM_ERR_INTERNAL: a bug in sedem; please report it with the message."""
    status = 9


class InstabilityError(SedemError, RuntimeError):
    """SEDEM_ERR_INSTABILITY: the run went unstable and was put back to the last good state."""
    status = 10


class CancelledError(SedemError, RuntimeError):
    """SEDEM_ERR_CANCELLED: the host's cancel callback stopped the call at a whole step."""
    status = 11


_CLASSES = {cls.status: cls for cls in (
    NullArgumentError, InvalidArgumentError, UnknownIdError, BufferTooSmallError,
    WrongOrderError, UnstableTimeStepError, EffectOffError, OutOfMemoryError, InternalError,
    InstabilityError, CancelledError)}
_NAMES = {
    1: "SEDEM_ERR_NULL_ARGUMENT", 2: "SEDEM_ERR_INVALID_ARGUMENT", 3: "SEDEM_ERR_UNKNOWN_ID",
    4: "SEDEM_ERR_BUFFER_TOO_SMALL", 5: "SEDEM_ERR_WRONG_ORDER",
    6: "SEDEM_ERR_UNSTABLE_TIME_STEP", 7: "SEDEM_ERR_EFFECT_OFF", 8: "SEDEM_ERR_OUT_OF_MEMORY",
    9: "SEDEM_ERR_INTERNAL", 10: "SEDEM_ERR_INSTABILITY", 11: "SEDEM_ERR_CANCELLED",
}


def error_from_status(status, status_name, message):
    """The exception for a failed call: status code (int), its C name and the message.

    Called by the extension module; a status this version does not know gives a plain
    :class:`SedemError` with that code.
    """
    cls = _CLASSES.get(status, SedemError)
    return cls(message, status=status, status_name=status_name)
