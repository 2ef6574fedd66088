"""The scene of one view: what the viewer draws, without the interaction.

A Scene holds the render window and its layers: the node's cube (two
skyboxes, so a jump can fade), the construction lines and hotspots over it,
the plan inset, and the HUD on top. The viewer drives one; ``tour snapshot``
can build one headless, so an exported view is exactly what the viewer shows.
"""

from __future__ import annotations

import numpy as np
import vtk

from .. import geometry as g
from ..render_window import render_window, window_pixels
from .camera import Look, apply
from .construction import cube_edges
from .hotspots import Hotspots
from .hud import Hud
from .menu import Menu
from .object_node import ObjectView
from .plan_inset import PlanInset
from .skybox import UPLOAD_BYTES, Pyramid, Skybox, TexturePool
from .transition import Fade

GL_BLEND = 0x0BE2


class Scene:
    """Layers: 0 the cube; 1 construction lines, hotspots, plan inset; 2 HUD."""

    def __init__(self, tour, size=(1280, 720), offscreen: bool = True,
                 transition: str = "none", texture_mb: int = 256):
        self.tour = tour
        self.window = render_window(offscreen)
        self.window.SetNumberOfLayers(3)
        self.window.SetSize(*size)
        self.window.SetWindowName(f"tour: {tour.name}")
        self.sky_renderer = vtk.vtkRenderer()
        self.sky_renderer.SetBackground(0, 0, 0)
        self.overlay = vtk.vtkRenderer()
        self.overlay.SetLayer(1)
        self.hud_renderer = vtk.vtkRenderer()
        self.hud_renderer.SetLayer(2)
        self.hud_renderer.InteractiveOff()
        for r in (self.sky_renderer, self.overlay):
            r.SetActiveCamera(self.sky_renderer.GetActiveCamera())
            r.AutomaticLightCreationOff()
        self.window.AddRenderer(self.sky_renderer)
        self.window.AddRenderer(self.overlay)
        self.textures = TexturePool(texture_mb * 2**20)
        self.skies = [Skybox(self.textures), Skybox(self.textures)]
        for s in self.skies:
            s.add_to(self.sky_renderer)
            s.set_visible(False)
        self.current_sky = 0
        self.edges = cube_edges()
        self.overlay.AddActor(self.edges)
        self.hotspots = Hotspots(self.overlay)
        self.plan = PlanInset(self.window, tour, self.hud_renderer)
        self.window.AddRenderer(self.hud_renderer)
        # Order-independent translucency (VTK's default) renders full-window
        # framebuffers per frame: far too slow on llvmpipe for a fade and labels.
        for r in (self.sky_renderer, self.overlay, self.plan.renderer, self.hud_renderer):
            r.SetUseOIT(False)
        self.hud = Hud(self.hud_renderer)
        self.menu = Menu(self.hud_renderer)
        self.fade = Fade(transition)
        # The cube is opaque except while a fade runs: drawn without blending,
        # a frame costs llvmpipe ~7% less (measured single-threaded, same pixels).
        state = self.window.GetState()
        self._blend = False             # whether the incoming cube is drawn translucent now
        self.sky_renderer.AddObserver(
            "StartEvent", lambda *_: None if self._blend else state.vtkglDisable(GL_BLEND))
        self.sky_renderer.AddObserver("EndEvent", lambda *_: state.vtkglEnable(GL_BLEND))
        self.look = Look()
        self.moving = False             # turning by hand: see set_moving
        self.node: str | None = None
        self.yaw_offset = 0.0
        self.objects = ObjectView(self.sky_renderer)
        self._construction = False

    @property
    def size(self) -> tuple[int, int]:
        w, h = self.window.GetSize()
        return int(w), int(h)

    @property
    def sky(self) -> Skybox:
        return self.skies[self.current_sky]

    @property
    def full_resolution(self) -> bool:
        """Whether the node shown is drawn from its full decode (not the quick
        preview) at the pyramid level the current fov needs."""
        if self.objects.active:
            return True
        sky = self.sky
        return (sky.pyramid is not None and not sky.pyramid.preview and not sky.pending
                and not sky.drafted and sky.level == sky.pyramid.level_for(self.look.fov, self.size[1]))

    # --- state --------------------------------------------------------------

    def set_look(self, look: Look) -> None:
        """Point the camera; draws the pyramid level this fov needs."""
        self.look = look
        apply(self.sky_renderer.GetActiveCamera(), look)
        w, h = self.size
        for s in self.skies:
            if s.visible or (s is self.sky and not self.objects.active):
                s.relevel(look.fov, h)
        if self.node is not None and self.objects.active:
            x, y, yaw = self.objects.camera_on_plan(self.plan.extent(self.plan.floor))
            self.plan.set_cone(self.node, yaw, self.objects.horizontal_fov(self.size), at=(x, y))
        elif self.node is not None:
            self.plan.set_cone(self.node, look.yaw, g.horizontal_fov(look.fov, w, h))
        self.hotspots.place(look, (w, h), self.hud.boxes() + self.plan.keepouts())

    def show_node(self, node_id: str, pyramid: Pyramid, fade: bool = False) -> None:
        """Show a node's cube (fading in over the last one if asked), its
        hotspots, its floor's plan and its title. Faces not uploaded yet are
        drawn from a smaller level at first (see Skybox; ``upgrade``)."""
        node = self.tour.nodes[node_id]
        if self.objects.active:  # from an object node: no cube to fade from
            self.objects.hide()
            self.edges.SetVisibility(self._construction)
            fade = False
        old, new = self.sky, self.skies[1 - self.current_sky]
        self.moving = False        # the new cube starts at the level needed
        old.draft(False)
        fading = fade and self.fade.mode == "fade" and old.pyramid is not None
        new.show(pyramid, self.look.fov, self.size[1], node.yaw_offset, uploads=0)
        new.set_visible(True)
        # The incoming cube is drawn smaller, so in front of the outgoing one.
        new.set_scale(0.5)
        old.set_scale(1.0)
        new.set_opacity(0.0 if fading else 1.0)
        old.set_visible(fading)
        if fading:
            self.fade.start()
        self.current_sky = 1 - self.current_sky
        self.node, self.yaw_offset = node_id, node.yaw_offset
        self.edges.SetOrientation(0.0, 0.0, -node.yaw_offset)
        self.hotspots.show(self.tour, node_id)
        self._arrive(node_id)

    def _arrive(self, node_id: str) -> None:
        """What every node shown updates: the plan, the title, the window's
        name, the view."""
        node = self.tour.nodes[node_id]
        self.plan.current = node_id
        self.plan.show(node.floor if self.tour.floors else None, self.size)
        floor = self.tour.floors.get(node.floor) if node.floor else None
        self.hud.set_title(node.label(), (floor.name or floor.id) if floor else None)
        # The title names the node too: window managers, and scripts driving
        # the window (xdotool search --name), can tell where the viewer is.
        self.window.SetWindowName(f"tour: {self.tour.name} - {node_id}")
        self.set_look(self.look)

    def show_object(self, node_id: str) -> None:
        """Show an object node (see object_node.py): its frame as the
        background, no cube, its camera in the plan inset; TourError (and
        nothing changed) if its initial frame cannot be read."""
        node = self.tour.nodes[node_id]
        titles = {h.target: h.title or self.tour.nodes[h.target].label()
                  for h in node.object.hotspots if h.target in self.tour.nodes}
        self.objects.show(node, titles)
        self.finish_fade()
        for s in self.skies:
            s.set_visible(False)
        self.edges.SetVisibility(False)
        self.hotspots.hide_all()
        self.node, self.yaw_offset = node_id, 0.0
        self._arrive(node_id)

    def refine(self, pyramid: Pyramid) -> None:
        """Swap in a better pyramid of the node shown (no fade), a few faces
        at a time: the others keep what they drew until ``upgrade``."""
        self.sky.show(pyramid, self.look.fov, self.size[1], self.yaw_offset,
                      uploads=UPLOAD_BYTES, keep=True)

    def upgrade(self, complete: bool = False) -> bool:
        """Upload the next faces of the level needed (all of them if
        ``complete``, which also ends a turn's draft); True if the picture
        changed. Nothing is uploaded while turning by hand."""
        if complete:
            self.set_moving(False)
        elif self.moving:
            return False
        return self.sky.upgrade(None if complete else UPLOAD_BYTES)

    def set_moving(self, on: bool) -> bool:
        """Whether the view is being turned by hand (a held key, a drag):
        meanwhile the cube is drawn from the level below where it is on the
        GPU and nothing is uploaded, so every frame is quick; the first frame
        after is the level needed again. True if the picture changed."""
        if on == self.moving:
            return False
        self.moving = on
        return self.sky.draft(on)

    def preload(self, pyramid: Pyramid) -> bool:
        """Upload one face of a node's pyramid, at the level below the one the
        current fov needs (True if that took an upload): a later jump to it
        is a swap, then the level needed comes a few faces a frame. A quarter
        of the bytes of the full level, for every neighbour kept ready.
        Nothing is uploaded that would push another preload out of the pool."""
        level = min(pyramid.level_for(self.look.fov, self.size[1]) + 1, len(pyramid.levels) - 1)
        if self.textures.has(pyramid, level) or not self.textures.fits(pyramid, level):
            return False
        return self.textures.preload(pyramid, level, self.sky_renderer)

    def show_floor(self, floor: str | None) -> None:
        self.plan.show(floor, self.size)
        if self.node is not None:
            self.set_look(self.look)

    def step(self) -> bool:
        """Set up the fade's next frame; True while frames after it are owed.
        The fade's last frame (its time is up) is the destination alone."""
        opacity = self.fade.opacity()
        if opacity >= 1.0:
            self.finish_fade()
            return False
        # At opacity 0 (the fade's first frame) the incoming cube would change
        # no pixel: not drawing it makes that frame a plain one.
        self.sky.set_visible(opacity > 0.0)
        self.sky.set_opacity(opacity)
        self._blend = opacity > 0.0
        return True

    def finish_fade(self) -> None:
        """End a running fade now: the outgoing cube hidden, the new one opaque."""
        self.fade.finish()
        self.skies[1 - self.current_sky].set_visible(False)
        self.sky.set_visible(not self.objects.active)  # an object node shows no cube
        self.sky.set_opacity(1.0)
        self._blend = False

    # --- toggles ------------------------------------------------------------

    def set_construction(self, on: bool) -> None:
        self._construction = on
        self.edges.SetVisibility(on and not self.objects.active)

    def set_chrome(self, on: bool) -> None:
        """Show or hide the HUD layer (title, help, fps, messages, menu)."""
        self.hud_renderer.SetDraw(on)

    # --- frames -------------------------------------------------------------

    def render(self) -> None:
        self.step()
        if self.objects.active:
            self.objects.draw(self.size)
        self.window.Render()

    def screenshot(self) -> np.ndarray:
        """The last frame rendered, H×W×3 uint8, row 0 at the top."""
        return window_pixels(self.window)

    def capture(self, chrome: bool = False) -> np.ndarray:
        """Render now and return the frame; without the HUD unless ``chrome``."""
        was = self.hud_renderer.GetDraw()
        self.set_chrome(chrome)
        self.render()
        out = self.screenshot()
        self.set_chrome(was)
        return out

    def close(self) -> None:
        """Release every texture while the window's context exists, then
        finalize the window: no GL object outlives it into interpreter exit."""
        self.hotspots.clear()
        for s in self.skies:
            s.clear()
        self.textures.release(self.window)
        self.window.Finalize()
