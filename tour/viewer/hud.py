"""The HUD: node title and floor, the help overlay, an fps readout, a prompt
for typed views, and short messages (a refused jump, a saved snapshot)."""

from __future__ import annotations

import time

import vtk

from .keys import help_text

#: Seconds a message stays on screen.
MESSAGE_SECONDS = 4.0


def _text(size: int, corner: str) -> vtk.vtkTextActor:
    a = vtk.vtkTextActor()
    tp = a.GetTextProperty()
    tp.SetFontSize(size)
    tp.SetColor(1, 1, 1)
    tp.SetBackgroundColor(0, 0, 0)
    tp.SetBackgroundOpacity(0.55)
    tp.SetFontFamilyToCourier() if corner == "left" else tp.SetFontFamilyToArial()
    a.GetPositionCoordinate().SetCoordinateSystemToNormalizedViewport()
    x, y, hj, vj = {"top-left": (0.01, 0.985, 0, 2), "top-right": (0.99, 0.985, 2, 2),
                    "bottom-left": (0.01, 0.015, 0, 0), "left": (0.01, 0.5, 0, 1),
                    "bottom-centre": (0.5, 0.08, 1, 0)}[corner]
    a.SetPosition(x, y)
    tp.SetJustification(hj)
    tp.SetVerticalJustification(vj)
    return a


class Hud:
    """Text actors in the top layer; ``update`` refreshes what changes."""

    def __init__(self, renderer: vtk.vtkRenderer):
        self.renderer = renderer
        self.title = _text(20, "top-left")
        self.fps = _text(16, "top-right")
        self.message = _text(18, "bottom-left")
        self.help = _text(15, "left")  # clear of the plan inset (bottom right)
        self.prompt = _text(20, "bottom-centre")
        self.help.SetInput(help_text())
        for a in self.actors:
            renderer.AddViewProp(a)
        self.help.SetVisibility(False)
        self.fps.SetVisibility(False)
        self.prompt.SetVisibility(False)
        self._message_until = 0.0

    @property
    def actors(self):
        return (self.title, self.fps, self.message, self.help, self.prompt)

    def boxes(self) -> list[tuple[float, float, float, float]]:
        """Window rectangles (x0, y0, x1, y1, top-left origin) of the lasting
        text shown (title, fps, prompt): hotspot labels keep clear of them."""
        h = self.renderer.GetRenderWindow().GetSize()[1]
        out = []
        for a in (self.title, self.fps, self.prompt):
            if not a.GetVisibility() or not a.GetInput():
                continue
            x, y = a.GetPositionCoordinate().GetComputedDisplayValue(self.renderer)
            b = [0.0] * 4
            a.GetBoundingBox(self.renderer, b)
            out.append((x + b[0], h - (y + b[3]), x + b[1], h - (y + b[2])))
        return out

    def set_title(self, title: str, floor: str | None) -> None:
        self.title.SetInput(f"{title}  ·  {floor}" if floor else title)

    def say(self, text: str) -> None:
        """Show a message for a few seconds."""
        self.message.SetInput(text)
        self.message.SetVisibility(True)
        self._message_until = time.monotonic() + MESSAGE_SECONDS

    @property
    def said(self) -> str:
        """The message on screen now ('' if none)."""
        return (self.message.GetInput() or "") if self.message.GetVisibility() else ""

    def set_prompt(self, text: str | None) -> None:
        self.prompt.SetVisibility(text is not None)
        if text is not None:
            self.prompt.SetInput(f"view (x y z, or yaw pitch): {text}_")

    def set_fps(self, fps: float) -> None:
        self.fps.SetInput(f"{fps:5.1f} fps")

    def tick(self) -> bool:
        """Expire an old message; True if something changed."""
        if self.message.GetVisibility() and time.monotonic() > self._message_until:
            self.message.SetVisibility(False)
            return True
        return False
