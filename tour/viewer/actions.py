"""What each key, click and menu item does to a Viewer.

Kept apart from viewer.py so that the table of actions reads in one place;
every function takes the viewer and changes its state through its methods.
"""

from __future__ import annotations

from .. import geometry as g
from .camera import pixel_direction
from .keys import typed_char
from .viewer import ZOOM

FINE_STEP = 1.0


#: The turning actions: (yaw, pitch) directions, in steps.
TURNS = {"turn_left": (-1, 0), "turn_right": (1, 0), "turn_up": (0, 1), "turn_down": (0, -1)}


def _turn(v, dyaw: float = 0.0, dpitch: float = 0.0, shift: bool = False) -> None:
    step = FINE_STEP if shift else v.step_deg
    look = v.scene.look
    v.look(yaw=look.yaw + dyaw * step, pitch=look.pitch + dpitch * step)


def turn(v, action: str, steps: float, shift: bool = False) -> None:
    """Turn as the key of ``action`` does, by ``steps`` steps (a fraction
    while a key is held: see held.py); at an object node a step is a frame."""
    dyaw, dpitch = TURNS[action]
    if v.scene.objects.active:
        v.scene.objects.step(*v.scene.objects.toward(dyaw * steps, dpitch * steps))
        v.scene.set_look(v.scene.look)
        return
    _turn(v, dyaw * steps, dpitch * steps, shift)


def _object_key(v, action: str) -> bool:
    """The keys that act on an object node: arrows step a frame (Right: pan
    grows; Up: tilt grows, seen more from above), + and - zoom by cropping,
    Space spins; True if the key was taken."""
    objects = v.scene.objects
    if not objects.active:
        if action == "spin":
            v.scene.hud.say("Space spins object nodes; this node is a cube")
            return True
        return False
    if action in TURNS:
        dc, dr = objects.toward(*TURNS[action])
        objects.go(objects.column + int(dc), objects.row + int(dr))
    elif action in ("narrow", "widen"):
        objects.zoom_by(1 if action == "narrow" else -1, v.size)
    elif action == "spin":
        objects.spin()
    else:
        return False
    v.scene.set_look(v.scene.look)
    return True


def _toggle(v, name: str) -> bool:
    on = not v._toggles[name]
    v._toggles[name] = on
    return on


def _floor_step(v, direction: int) -> None:
    floors = sorted(v.tour.floors.values(), key=lambda f: f.z)
    if len(floors) < 2:
        v.scene.hud.say("this tour has one floor")
        return
    ids = [f.id for f in floors]
    i = ids.index(v.floor) if v.floor in ids else 0
    i = max(0, min(len(ids) - 1, i + direction))
    show_floor(v, ids[i])


def show_floor(v, floor: str) -> None:
    """Show another floor's plan in the inset (the node stays)."""
    v.floor = floor
    v.scene.show_floor(floor)


def _link(v, keysym: str) -> None:
    links = v.tour.neighbours(v.node)
    k = int(keysym) - 1
    if k < len(links):
        v.goto(links[k], turn=True)
    else:
        v.scene.hud.say(f"{v.tour.nodes[v.node].label()} has {len(links)} links")


def _fullscreen(v) -> None:
    # Not vtkRenderWindow.SetFullScreen: on X11 it recreates the window and the
    # interactor stops receiving events. Cover the screen instead, and restore.
    on = _toggle(v, "fullscreen")
    if v.offscreen:
        return
    win = v.scene.window
    if on:
        v._windowed = (tuple(win.GetPosition()), tuple(win.GetSize()))
        win.SetPosition(0, 0)
        win.SetSize(*win.GetScreenSize())
    elif getattr(v, "_windowed", None):
        (x, y), size = v._windowed
        win.SetPosition(x, y)
        win.SetSize(*size)
    if v.interactor is not None:
        from .interaction import relayout

        relayout(v)


def quit_viewer(v) -> None:
    """Mark the viewer closed and end its window's event loop, if one runs
    (VTK's X interactor crashes on TerminateApp before Initialize)."""
    v.closed = True
    if v.interactor is not None and v.interactor.GetInitialized():
        v.interactor.TerminateApp()


def _help(v) -> None:
    v.scene.hud.help.SetVisibility(_toggle(v, "help"))


def _fps(v) -> None:
    v.scene.hud.fps.SetVisibility(_toggle(v, "fps"))
    v.scene.hud.set_fps(0.0)
    v.scene.set_look(v.scene.look)     # hotspot labels keep clear of the readout


def _plan(v) -> None:
    v.scene.plan.set_visible(_toggle(v, "plan"))
    v.scene.set_look(v.scene.look)


def _construction(v) -> None:
    v.scene.set_construction(_toggle(v, "construction"))


def _snapshot(v) -> None:
    from ..errors import TourError

    try:
        v.save_snapshot()
    except (TourError, OSError) as e:   # the viewer goes on; the HUD says why
        v.scene.hud.say(f"snapshot not saved: {e}")


def _type_view(v) -> None:
    v._prompt = ""
    v.scene.hud.set_prompt("")


ACTIONS = {
    "turn_left": lambda v, k, s: _turn(v, dyaw=-1, shift=s),
    "turn_right": lambda v, k, s: _turn(v, dyaw=1, shift=s),
    "turn_up": lambda v, k, s: _turn(v, dpitch=1, shift=s),
    "turn_down": lambda v, k, s: _turn(v, dpitch=-1, shift=s),
    "widen": lambda v, k, s: v.look(fov=v.scene.look.fov * ZOOM),
    "narrow": lambda v, k, s: v.look(fov=v.scene.look.fov / ZOOM),
    "reset": lambda v, k, s: v.reset(),
    "type_view": lambda v, k, s: _type_view(v),
    "toggle_construction": lambda v, k, s: _construction(v),
    "toggle_plan": lambda v, k, s: _plan(v),
    "floor_up": lambda v, k, s: _floor_step(v, 1),
    "floor_down": lambda v, k, s: _floor_step(v, -1),
    "link": lambda v, k, s: _link(v, k),
    "back": lambda v, k, s: v.back(),
    "toggle_help": lambda v, k, s: _help(v),
    "toggle_fps": lambda v, k, s: _fps(v),
    "snapshot": lambda v, k, s: _snapshot(v),
    "measure": lambda v, k, s: v.measuring.start(),
    "toggle_fullscreen": lambda v, k, s: _fullscreen(v),
    "quit": lambda v, k, s: quit_viewer(v),
    "spin": lambda v, k, s: None,   # object nodes only: see _object_key
}


def run_action(v, action: str, keysym: str = "", shift: bool = False) -> None:
    if _object_key(v, action):
        return
    ACTIONS[action](v, keysym, shift)


def menu_items(v) -> list[tuple[str, str]]:
    """The right-click menu: links first, numbered as the keys 1-9 take them,
    then toggles, snapshot, quit."""
    items = [(f"{f'{i}  ' if i <= 9 else '   '}Go to {v.tour.nodes[n].label()}", f"goto:{n}")
             for i, n in enumerate(v.tour.neighbours(v.node), 1)]
    if v.history:
        items.append(("Back", "back"))
    mark = lambda on: "[x]" if on else "[ ]"  # noqa: E731
    t = v._toggles
    items += [(f"{mark(t['construction'])} Construction lines", "toggle_construction"),
              (f"{mark(t['plan'])} Plan", "toggle_plan"),
              (f"{mark(t['help'])} Help", "toggle_help"),
              (f"{mark(t['fps'])} Frames per second", "toggle_fps"),
              (f"{mark(t['fullscreen'])} Fullscreen", "toggle_fullscreen"),
              ("Measure", "measure"),
              ("Save snapshot", "snapshot"),
              ("Quit", "quit")]
    return items


def click(v, x: float, y: float, button: str = "left") -> None:
    """A click at window pixel (x, y), top-left origin."""
    scene = v.scene
    v.flight.finish()
    if button == "right":
        scene.menu.show(menu_items(v), int(x), int(y), v.size)
        return
    if button != "left":
        return
    if scene.menu.open:
        i = scene.menu.item_at(x, y)
        action = None if i is None else scene.menu.items[i][1]
        scene.menu.close()
        if action is None:
            return
        if action.startswith("goto:"):
            v.goto(action[5:], turn=True)
        else:
            run_action(v, action)
        return
    floor = scene.plan.tab_at(x, y)
    if floor is not None:
        return show_floor(v, floor)
    if scene.plan.contains(x, y):
        node_id = scene.plan.node_at(x, y)
        if node_id is not None:
            v.goto(node_id, turn=True)
        return
    if v.measuring.active:
        return v.measuring.click(x, y)
    w, h = v.size
    if scene.objects.active:
        target = scene.objects.hit(v.size, x, y)
        if target is not None:
            v.goto(target)
        return
    hit = scene.hotspots.pick(pixel_direction(scene.look, w, h, x, y))
    if hit is not None:
        v.goto(hit.target, turn=True)


def look_toward(v, node_id: str) -> None:
    """Turn to face a node (keeps pitch and fov)."""
    (ax, ay, _), (bx, by, _) = v.tour.eye(v.node), v.tour.eye(node_id)
    v.look(yaw=g.yaw_pitch((bx - ax, by - ay, 0.0))[0])


def type_key(v, keysym: str) -> None:
    """A key while the view prompt (``v``) is open: edit, Enter applies, Esc cancels."""
    if keysym == "Escape":
        v._prompt = None
    elif keysym in ("Return", "KP_Enter"):
        text, v._prompt = v._prompt, None
        look_typed(v, text)
    elif keysym == "BackSpace":
        v._prompt = v._prompt[:-1]
    elif (ch := typed_char(keysym)) is not None:
        v._prompt += ch
    v.scene.hud.set_prompt(v._prompt)


def look_typed(v, text: str) -> bool:
    """Look along "x y z" (a vector) or "yaw pitch"; a HUD message if neither."""
    try:
        values = [float(x) for x in text.replace(",", " ").split()]
        if len(values) == 3:
            yaw, pitch = g.yaw_pitch(values)
        elif len(values) == 2:
            yaw, pitch = values
        else:
            raise ValueError
    except ValueError:
        v.scene.hud.say(f"not a view: {text!r}; type x y z, or yaw pitch")
        return False
    v.look(yaw=yaw, pitch=pitch)
    return True
