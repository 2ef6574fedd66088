"""The right-click menu, drawn in the window itself (no GUI toolkit): a
column of items at the cursor; a click on one runs it, anywhere else closes."""

from __future__ import annotations

import vtk

ROW, WIDTH, FONT = 26, 300, 17


class Menu:
    """Items (label, action) shown at a window position, top-left origin."""

    def __init__(self, renderer: vtk.vtkRenderer):
        self.renderer = renderer
        self.items: list[tuple[str, str]] = []
        self.origin = (0, 0)
        self._actors: list = []
        self.hovered: int | None = None

    @property
    def open(self) -> bool:
        return bool(self.items)

    def show(self, items: list[tuple[str, str]], x: int, y: int, size: tuple[int, int]) -> None:
        """Open at pixel (x, y), kept inside a window of this size."""
        self.close()
        w, h = size
        x = max(0, min(x, w - WIDTH))
        y = max(0, min(y, h - ROW * len(items)))
        self.items, self.origin = list(items), (x, y)
        self._background(w, h)
        for i, (label, _) in enumerate(self.items):
            t = vtk.vtkTextActor()
            t.SetInput(label)
            tp = t.GetTextProperty()
            tp.SetFontSize(FONT)
            tp.SetColor(1, 1, 1)
            tp.SetVerticalJustificationToCentered()
            t.SetDisplayPosition(x + 10, h - (y + i * ROW + ROW // 2))
            self.renderer.AddViewProp(t)
            self._actors.append(t)

    def _background(self, w: int, h: int) -> None:
        x, y = self.origin
        pts = vtk.vtkPoints()
        top, bottom = h - y, h - (y + ROW * len(self.items))
        for px, py in ((x, bottom), (x + WIDTH, bottom), (x + WIDTH, top), (x, top)):
            pts.InsertNextPoint(px, py, 0)
        cells = vtk.vtkCellArray()
        cells.InsertNextCell(4, [0, 1, 2, 3])
        poly = vtk.vtkPolyData()
        poly.SetPoints(pts)
        poly.SetPolys(cells)
        mapper = vtk.vtkPolyDataMapper2D()
        mapper.SetInputData(poly)
        actor = vtk.vtkActor2D()
        actor.SetMapper(mapper)
        actor.GetProperty().SetColor(0.12, 0.12, 0.16)
        actor.GetProperty().SetOpacity(0.88)
        self.renderer.AddViewProp(actor)
        self._actors.append(actor)

    def item_at(self, x: float, y: float) -> int | None:
        """Index of the item under window pixel (x, y), or None."""
        ox, oy = self.origin
        if not self.open or not (ox <= x < ox + WIDTH) or not (oy <= y < oy + ROW * len(self.items)):
            return None
        return int((y - oy) // ROW)

    def item_centre(self, index: int) -> tuple[int, int]:
        """Window pixel at the middle of an item (for tests and scripts)."""
        ox, oy = self.origin
        return ox + WIDTH // 2, oy + index * ROW + ROW // 2

    def hover(self, x: float, y: float) -> bool:
        i = self.item_at(x, y)
        if i == self.hovered:
            return False
        for k, t in enumerate(a for a in self._actors if isinstance(a, vtk.vtkTextActor)):
            t.GetTextProperty().SetColor(*((1, 0.85, 0.2) if k == i else (1, 1, 1)))
        self.hovered = i
        return True

    def close(self) -> None:
        for a in self._actors:
            self.renderer.RemoveViewProp(a)
        self._actors, self.items, self.hovered = [], [], None
