"""The exceptions the extension raises (defined here so they are ordinary Python classes)."""


class ValidationError(ValueError):
    """A file, scene or emitter breaks a rule. ``str(e)`` reads like the CLI's messages, one a line
    (``scene.json:12:7: emitters[0].emitter.physics.collider.radius.value: must be > 0, got -1``);
    ``e.problems`` holds each as a :class:`mote.Problem` with ``path``, ``rule``, ``value``, ``file``,
    ``line`` and ``column``."""

    def __init__(self, message, problems=()):
        super().__init__(message)
        self.problems = list(problems)


class UsageError(RuntimeError):
    """Misuse of the API: a dead or unknown emitter, a bad argument. Never a crash."""
