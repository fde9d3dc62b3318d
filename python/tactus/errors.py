"""The exceptions of tactus (docs/python.md)."""


class ScheduleError(Exception):
    """Bad input: a schedule, an override, an input file or an argument is wrong.

    What ``tactus run`` reports with exit code 2. ``str(e)`` is the whole message as the command
    line prints it ("file:line:column: message"); ``file``, ``line`` and ``column`` give the
    place (``""``/``0`` when unknown, as for a wrong argument) and ``message`` the text after
    it.
    """

    def __init__(self, text, file="", line=0, column=0, message=None):
        super().__init__(text)
        self.file = file
        self.line = line
        self.column = column
        self.message = text if message is None else message


class RunError(RuntimeError):
    """A fault while running (a device fault, a journal that ends early): exit code 3."""
