"""Key bindings: VTK keysyms to viewer actions, and the help text made from them.

One table serves the window, the ``press`` API and the help overlay, so the
help always lists exactly what the keys do.
"""

from __future__ import annotations

#: (keysyms, label, action, help text) in the order the help lists them.
BINDINGS = [
    (("Left",), "Left", "turn_left", "turn left by the step, on while held (Shift: 1°)"),
    (("Right",), "Right", "turn_right", "turn right by the step, on while held (Shift: 1°)"),
    (("Up",), "Up", "turn_up", "look up by the step, on while held (Shift: 1°)"),
    (("Down",), "Down", "turn_down", "look down by the step, on while held (Shift: 1°)"),
    # As the report's viewer: < decreases the aperture, > increases it; + and -
    # zoom in and out, as in image viewers.
    (("less", "plus", "equal", "KP_Add"), "< +", "narrow", "narrow the aperture (zoom in)"),
    (("greater", "minus", "KP_Subtract"), "> -", "widen", "widen the aperture (zoom out)"),
    (("r",), "r", "reset", "reset to the node's initial view"),
    (("v",), "v", "type_view", "type a view: x y z, or yaw pitch; Enter"),
    (("c",), "c", "toggle_construction", "construction lines (cube edges)"),
    (("p",), "p", "toggle_plan", "plan inset"),
    (("Prior",), "PageUp", "floor_up", "plan of the floor above"),
    (("Next",), "PageDown", "floor_down", "plan of the floor below"),
    (tuple("123456789"), "1-9", "link", "jump along the n-th link"),
    (("BackSpace",), "Backspace", "back", "back through the history"),
    (("space",), "Space", "spin", "spin an object node (on and off)"),
    (("h", "question"), "h ?", "toggle_help", "this help"),
    (("F",), "F", "toggle_fps", "frames per second"),
    (("s",), "s", "snapshot", "save a PNG of the view"),
    (("m",), "m", "measure", "measure: click two points (Esc ends)"),
    (("f",), "f", "toggle_fullscreen", "fullscreen"),
    (("q", "Escape"), "q Esc", "quit", "quit"),
]

MOUSE_HELP = [
    ("left-drag", "turn (grab the picture; at an object node, turn and tilt it)"),
    ("middle-drag", "roll"),
    ("wheel", "aperture"),
    ("click a hotspot", "jump to that node"),
    ("click the plan", "jump to a node, or change floor on a tab"),
    ("right-click", "menu: links, toggles, measure, snapshot, quit"),
]

ACTIONS = {k: action for keys, _, action, _ in BINDINGS for k in keys}

#: Characters that keysyms type in the view prompt (``v``).
TYPED = {"space": " ", "minus": "-", "period": ".", "comma": ",", "plus": "+",
         "KP_Subtract": "-", "KP_Decimal": ".", "KP_Add": "+"}


def action_of(keysym: str, shift: bool = False) -> str | None:
    """The action a key performs; Shift+f is F."""
    if shift and len(keysym) == 1 and keysym.isalpha():
        keysym = keysym.upper()
    if keysym in ACTIONS:
        return ACTIONS[keysym]
    return ACTIONS.get(keysym.lower()) if len(keysym) == 1 else None


def typed_char(keysym: str) -> str | None:
    """The character a keysym types, for the view prompt."""
    if len(keysym) == 1:
        return keysym
    if keysym.startswith("KP_") and keysym[3:].isdigit():
        return keysym[3:]
    return TYPED.get(keysym)


def help_text() -> str:
    """Every key and mouse action, one a line."""
    rows = [(label, text) for _, label, _, text in BINDINGS]
    width = max(len(label) for label, _ in rows + MOUSE_HELP)  # one column for both
    lines = ["Keys"] + [f"  {label:<{width}}  {text}" for label, text in rows]
    lines += ["Mouse"] + [f"  {what:<{width}}  {text}" for what, text in MOUSE_HELP]
    return "\n".join(lines)
