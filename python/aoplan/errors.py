"""The errors of aoplan's library, as Python exceptions (raised by the module's functions)."""


class InputError(ValueError):
    """Bad input: a malformed model, resources or state, an unknown part, a bad argument.

    ``file`` names the input ("arguments" for a function's argument), ``place`` the place in it
    (a JSON pointer, line:column, or the argument's name), ``message`` the whole message: what
    the command line prints after "error: ", and exits 2 for.
    """

    def __init__(self, message, file="", place=""):
        super().__init__(message)
        self.message = message
        self.file = file
        self.place = place


class LimitExceeded(RuntimeError):
    """A limit (``max_nodes``, ``time_limit``, ``max_memory`` or the memory estimate) was reached
    before the answer was known: what the command line exits 3 for. ``kind`` is "nodes",
    "time" or "memory"; ``nodes``, ``hyperarcs`` and ``seconds`` say how far it got; ``file``
    is "arguments" and ``place`` the argument that would have let it go on.
    """

    _places = {"nodes": "max_nodes", "time": "time_limit", "memory": "max_memory"}

    def __init__(self, message, kind="", nodes=0, hyperarcs=0, seconds=0.0):
        super().__init__(message)
        self.message = message
        self.kind = kind
        self.nodes = nodes
        self.hyperarcs = hyperarcs
        self.seconds = seconds
        self.file = "arguments"
        self.place = self._places.get(kind, "")
