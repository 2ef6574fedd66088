"""The one exception type users meet, and how its text reaches a terminal."""

import unicodedata


class TourError(Exception):
    """A problem with the user's input: the message names the file, the node
    and the fix. The command line prints it as one line and exits 2."""


def printable(text: str) -> str:
    """``text`` safe to print on one terminal line: control characters (newline,
    ESC, CR, NUL), bidirectional overrides, other format characters and lone
    surrogates are shown as escapes (``\\n``, ``\\x1b``, ``\\u202e``, ``\\udc80``)
    instead of reaching the terminal raw."""
    out = []
    for ch in str(text):
        if unicodedata.category(ch) in ("Cc", "Cf", "Cs", "Zl", "Zp", "Co", "Cn") and ch != " ":
            out.append(ch.encode("unicode_escape", "backslashreplace").decode("ascii")
                       if ord(ch) < 0xD800 or ord(ch) > 0xDFFF else f"\\u{ord(ch):04x}")
        else:
            out.append(ch)
    return "".join(out)
