"""The exceptions of locoid: one hierarchy under locoid.Error, carrying the messages the
`locoid` command prints (cli/main.cpp). The extension raises them (python/errors.cpp)."""


class Error(Exception):
    """Any failure locoid reports: bad data, a bad file, a failed run (the command's exit code 1)."""


class DataError(Error, ValueError):
    """Bad values: data or options outside what the method accepts (C++ std::invalid_argument)."""


class FileError(Error):
    """A file that cannot be read or does not follow its contract (C++ io::FileError): the message
    names the file, where in it, what was expected and what was found."""


class InternalError(Error):
    """A bug in locoid (the command's exit code 3): "internal error: ... (please report)"."""


class TimeLimitExceeded(Error):
    """Raised inside a Python implementation that ran past the suite's per-run limit."""
