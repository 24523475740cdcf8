"""htloops.Error: what the library refuses, with the CLI's classification."""


class Error(ValueError):
    """Bad input or a failed computation, as the C++ library reports it.

    ``str(e)`` is the library's one-line message (the CLI prints it after ``htloops: ``),
    ``e.kind`` the error class's name (``"boundary"``, ``"non-manifold"``, ``"usage"``, ...;
    ``htloops.ERROR_KINDS`` lists them) and ``e.exit_code`` the exit code ``htloops``, the
    command, gives for it. A ValueError: nearly every kind is about the input.
    """

    def __init__(self, message, kind="internal", exit_code=16):
        super().__init__(message)
        self.kind = kind
        self.exit_code = exit_code

    def __reduce__(self):  # picklable with its kind (Dask sends exceptions between processes)
        return (type(self), (str(self), self.kind, self.exit_code))
