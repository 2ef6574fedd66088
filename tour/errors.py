"""The one exception type users meet."""


class TourError(Exception):
    """A problem with the user's input: the message names the file, the node
    and the fix. The command line prints it as one line and exits 2."""
