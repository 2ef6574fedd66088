"""The fly transition: the eye moves in a straight line from node A's eye to
node B's while both are drawn as depth-displaced meshes (depth_mesh.py), B
taking over from A as the eye approaches it.

A jump first turns toward a target more than TURN_OVER degrees off the view
(at most TURN_SECONDS), whatever the transition; then it flies (both nodes
have depth), fades (one has none) or cuts. A flight frame is drawn in one
depth buffer, front to back: the mesh of the node nearer the eye, then the
other's, both at their true depths, so the surface nearer the eye wins
whichever node sees it (an occluder only the farther node sees still hides
what is behind it), and where both show the same surface the nearer node's
wins (it is drawn OVER_BIAS nearer); then the cube, B's faces, where
neither drew. B is the nearer from half way. Front to back, llvmpipe rejects
the hidden fragments before it
textures them. (Not a cross-fade of the meshes: VTK draws translucent actors without
writing depth, so a mesh blended over another shows through itself, and a
depth-only pre-pass needs a colour mask that VTK's passes set back.) The
last frame is B's static cube: the meshes are hidden once the eye arrives.
"""

from __future__ import annotations

import math
import time
from collections import OrderedDict

import numpy as np
import vtk

from .. import geometry as g
from .camera import FAR, NEAR, Look
from .depth_mesh import FLAP_MARK, FaceGrid, tile_scale

#: Turn toward a target first when it lies more than this off the view, degrees.
TURN_OVER = 60.0
#: Longest turn, seconds (a half turn); shorter turns take their share.
TURN_SECONDS = 0.3
#: Flight time: BASE + PER_METRE · distance, at most LONGEST, seconds.
BASE, PER_METRE, LONGEST = 0.3, 0.15, 1.2
#: Depth meshes kept built (the node shown and its neighbours).
KEEP = 12

TRANSITIONS = ("fly", "fade", "none")


def ease(tau: float) -> float:
    """Smooth in and out: 0 at 0, 1 at 1, zero speed at both ends."""
    tau = min(1.0, max(0.0, tau))
    return tau * tau * (3 - 2 * tau)


def flight_seconds(distance: float) -> float:
    return min(LONGEST, BASE + PER_METRE * distance)


def turn_needed(look: Look, offset) -> Look | None:
    """The look facing along ``offset`` (A to B) if it lies more than
    TURN_OVER degrees off the view direction, else None."""
    offset = np.asarray(offset, np.float64)
    if np.linalg.norm(offset) < 1e-9:
        return None
    f = g.direction(look.yaw, look.pitch)
    cos = float(f @ offset) / float(np.linalg.norm(offset))
    if math.degrees(math.acos(max(-1.0, min(1.0, cos)))) <= TURN_OVER:
        return None
    yaw, pitch = g.yaw_pitch(offset)
    return look.changed(yaw=yaw, pitch=pitch)


#: Where the meshes' depths go in the one depth buffer of a flight frame (a
#: window-depth range): in front of the cube (at 500 m or more, window depth
#: > 0.9999), both meshes in the same range, so the surface nearer the eye
#: wins whichever node's mesh it is on.
MESH_DEPTHS = (0.0, 0.9)

#: The nearer node's mesh is drawn as if this fraction nearer than it is, so
#: it wins where both meshes show the same surface (their depths differ by
#: their tessellation there), while anything of the other node's more than
#: this much nearer still hides it: an occluder the nearer node cannot see.
OVER_BIAS = 0.02


#: The meshes' colour: the face texture where the pixel's ray (the model
#: point, relative to the node's eye in its faces' frame) meets the face
#: plane, so a triangle however large samples it as the cube would; the
#: flaps (coordinates marked by FLAP_MARK) take the colour given.
MESH_SHADER = f"""//VTK::System::Dec
in vec2 tcoordVCVSOutput;
in vec3 faceRayVSOutput;
uniform sampler2D actortexture;
uniform vec3 faceForward;
uniform vec3 faceRight;
uniform vec3 faceUp;
uniform float tileScale;
//VTK::Output::Dec
void main()
{{
  vec3 ray = faceRayVSOutput;
  vec2 through = 0.5 + tileScale * vec2(dot(ray, faceRight), dot(ray, faceUp)) / dot(ray, faceForward);
  float flap = step(0.5 * {FLAP_MARK:.1f}, tcoordVCVSOutput.x);
  vec2 tc = mix(through, tcoordVCVSOutput - {FLAP_MARK:.1f}, flap);
  gl_FragData[0] = vec4(texture(actortexture, tc).rgb, 1.0);
}}
"""


def _depth_range(low: float, high: float, nearer: float = 0.0) -> str:
    """Vertex shader lines squeezing window depth D into low + (high − low)·D
    (glDepthRange, which VTK does not wrap), for clip z in [−w, w]; with
    ``nearer``, depth as if every point were that fraction nearer the eye:
    clip z = −A·d + B becomes −A·d + B/(1 − nearer), B from NEAR and FAR."""
    s = high - low
    bias = 2.0 * FAR * NEAR / (NEAR - FAR) * (1.0 / (1.0 - nearer) - 1.0)
    return ("//VTK::PositionVC::Impl\n  faceRayVSOutput = vertexMC.xyz;\n"
            f"  gl_Position.z += {bias:.9f};\n"
            f"  gl_Position.z = {s:.6f} * gl_Position.z + {s + 2 * low - 1:.6f} * gl_Position.w;\n")


def _mesh_renderer(window, camera, sky_renderer):
    """The flight's renderer, drawn before the cube's: it clears the depth
    buffer, the cube's renderer then keeps it, so the cube is only shaded
    where neither mesh drew (llvmpipe tests depth before texturing)."""
    r = vtk.vtkRenderer()
    r.SetLayer(0)
    r.SetBackground(*sky_renderer.GetBackground())
    r.SetActiveCamera(camera)
    r.AutomaticLightCreationOff()
    r.InteractiveOff()
    r.SetUseOIT(False)
    r.SetDraw(False)
    window.AddRenderer(r)
    # Renderers of one layer draw in the order they were added.
    window.RemoveRenderer(sky_renderer)
    window.AddRenderer(sky_renderer)
    return r


def _outside(points, eye, basis, tx: float, ty: float) -> bool:
    """Whether the convex hull of ``points`` (world) lies wholly outside the
    view from ``eye`` (basis rows forward, right, up; tangents of the half
    angles tx, ty), a little margin kept."""
    z, x, y = basis @ (np.asarray(points) - eye).T
    tx, ty = 1.01 * tx, 1.01 * ty
    return bool((z <= 0).all() or (x > tx * z).all() or (x < -tx * z).all()
                or (y > ty * z).all() or (y < -ty * z).all())


def _actors(renderer, nearer: float = 0.0) -> list:
    """Six face actors (g.FACES order) drawing into MESH_DEPTHS of the depth
    range, as if ``nearer`` (a fraction) nearer the eye than they are."""
    out = []
    for face in g.FACES:
        a = vtk.vtkActor()
        mapper = vtk.vtkPolyDataMapper()
        # The shader needs the points as given: no shift and scale of the
        # vertex buffer (which VTK applies to large coordinates).
        mapper.SetVBOShiftScaleMethod(0)
        a.SetMapper(mapper)
        p = a.GetProperty()
        p.LightingOff()
        p.SetAmbient(1.0)
        p.SetDiffuse(0.0)
        shader = a.GetShaderProperty()
        shader.SetFragmentShaderCode(MESH_SHADER)
        shader.AddVertexShaderReplacement("//VTK::PositionVC::Dec", True,
                                          "//VTK::PositionVC::Dec\nout vec3 faceRayVSOutput;\n", False)
        shader.AddVertexShaderReplacement("//VTK::PositionVC::Impl", True, _depth_range(*MESH_DEPTHS, nearer), False)
        uniforms = shader.GetFragmentCustomUniforms()
        for name, axis in zip(("faceForward", "faceRight", "faceUp"), g.frame(face)):
            uniforms.SetUniform3f(name, [float(x) for x in axis])
        uniforms.SetUniformf("tileScale", 0.5)
        a.SetVisibility(False)
        renderer.AddActor(a)
        out.append(a)
    return out


class NodeMesh:
    """A node's six face grids and their polydata by colour face size, each
    built when first asked for (so idle work can build them a face at a time)."""

    def __init__(self, depth_cube):
        self.depth = depth_cube
        self.grids: list = [None] * 6
        self._polys: dict = {}

    def grid(self, face: int) -> FaceGrid:
        if self.grids[face] is None:
            name = g.FACES[face]
            self.grids[face] = FaceGrid(name, self.depth.faces[name])
        return self.grids[face]

    def polydata(self, face: int, n: int):
        key = (face, n)
        if key not in self._polys:
            self._polys[key] = self.grid(face).polydata(n)
        return self._polys[key]

    @property
    def nearest(self) -> float:
        """The distance from the node's eye to its nearest mesh point, metres."""
        return min(self.grid(face).nearest for face in range(6))

    def build_one(self, sizes) -> bool:
        """Build the next face grid or polydata (at colour face ``sizes``)
        missing; False if none is."""
        for face in range(6):
            if self.grids[face] is None:
                self.grid(face)
                return True
            for n in sizes:
                if (face, n) not in self._polys:
                    self.polydata(face, n)
                    return True
        return False


class Flight:
    """The jump animation of one scene: a turn, then a flight or a fade."""

    def __init__(self, scene, tour, mode: str = "fly"):
        if mode not in TRANSITIONS:
            raise ValueError(f"transition must be one of {', '.join(TRANSITIONS)}, not {mode!r}")
        self.scene, self.tour, self.mode = scene, tour, mode
        self.camera = vtk.vtkCamera()
        win = scene.window
        self.renderer = _mesh_renderer(win, self.camera, scene.sky_renderer)
        # Drawn in this order: the nearer node's mesh first, so the other's
        # fragments behind it are rejected before they are textured.
        self.over = _actors(self.renderer, OVER_BIAS)
        self.under = _actors(self.renderer)
        self.meshes: OrderedDict = OrderedDict()
        self._t0: float | None = None
        self.turn: tuple[Look, Look, float] | None = None
        self.seconds = 0.0
        self.flying = False
        self.paused: float | None = None
        self.hold: float | None = None
        self.turns = False        # the next jump turns toward a target far off the view
        self.offset = np.zeros(3)
        self.skies = None

    # --- meshes --------------------------------------------------------------

    def mesh(self, node_id: str) -> NodeMesh | None:
        """The node's depth mesh (built once, kept for KEEP nodes), or None
        without depth; a depth that cannot be read counts as none."""
        from ..errors import TourError

        if node_id in self.meshes:
            self.meshes.move_to_end(node_id)
            return self.meshes[node_id]
        try:
            cube = self.tour.nodes[node_id].load_depth()
        except (TourError, OSError):
            cube = None
        mesh = None if cube is None else NodeMesh(cube)
        self.meshes[node_id] = mesh
        while len(self.meshes) > KEEP:
            self.meshes.popitem(last=False)
        return mesh

    def prepare(self, node_id: str, pyramid=None) -> bool:
        """Build a node's mesh ahead of a jump (idle work), with its polydata
        for the pyramid levels a jump would draw now (the level the fov
        needs and the preloaded one below it), one piece a call (reading
        the depth, a face's grid, a polydata: a few ms each) so that no
        idle tick holds up a turn; True if it built one."""
        if self.mode != "fly":
            return False
        if node_id not in self.meshes:
            self.mesh(node_id)
            return True
        mesh = self.meshes[node_id]
        if mesh is None:
            return False
        sizes = []
        if pyramid is not None:
            level = pyramid.level_for(self.scene.look.fov, self.scene.size[1])
            sizes = [pyramid.levels[i][0] for i in sorted({level, min(level + 1, len(pyramid.levels) - 1)})]
        return mesh.build_one(sizes)

    # --- a jump ---------------------------------------------------------------

    @property
    def active(self) -> bool:
        """Whether frames are still owed (a turn or a flight under way)."""
        return self._t0 is not None

    def jump(self, a: str | None, b: str, pyramid) -> None:
        """Show node b, coming from a (None: no animation), as the mode says;
        with ``hold`` set, the flight stays at that fraction of the way
        (without a turn first: a snapshot's angles are given)."""
        scene = self.scene
        self.finish()
        at, turn = self.hold, self.hold is None and self.turns
        mode = self.mode if a is not None else "none"
        offset = np.subtract(self.tour.eye(b), self.tour.eye(a)) if a is not None else np.zeros(3)
        meshes = None
        if mode == "fly":
            meshes = (self.mesh(a), self.mesh(b))
            if None in meshes:
                mode, meshes = "fade", None
        look0 = scene.look
        target = turn_needed(look0, offset) if (turn and mode != "none") else None
        turn_s = 0.0
        if target is not None:
            angle = math.degrees(math.acos(float(np.clip(
                g.direction(look0.yaw, look0.pitch) @ g.direction(target.yaw, target.pitch), -1, 1))))
            turn_s = TURN_SECONDS * angle / 180.0
            self.turn = (look0, target, turn_s)
        old = scene.sky
        scene.show_node(b, pyramid, fade=(mode == "fade"))
        scene.fade.delay(turn_s)              # a fade begins once the turn is done
        self.flying = mode == "fly"
        self.offset = offset
        if self.flying:
            self.skies = (old, scene.sky, meshes)
            self.seconds = flight_seconds(float(np.linalg.norm(offset)))
            scene.overlay.SetDraw(False)
            self._layered(True)
        if self.flying or self.turn is not None:
            self._t0 = time.perf_counter()
            self._turn_s = turn_s
            self.paused = at
            self.step()

    def step(self) -> bool:
        """Set up the next frame (called before each render); True while
        frames after it are owed."""
        if self._t0 is None:
            return False
        now = time.perf_counter() - self._t0
        if self.paused is not None:
            if self.turn is not None:
                self.scene.set_look(self.turn[1])
                self.turn = None
            self._pose(self.paused)
            return True
        if self.turn is not None:
            look0, look1, secs = self.turn
            if now < secs:
                s = ease(now / secs)
                dyaw = (look1.yaw - look0.yaw + 180.0) % 360.0 - 180.0
                self.scene.set_look(look0.changed(yaw=look0.yaw + s * dyaw,
                                                  pitch=look0.pitch + s * (look1.pitch - look0.pitch)))
                if self.flying:
                    self._pose(0.0)
                return True
            self.scene.set_look(look1)
            self.turn = None
        if not self.flying:
            self._t0 = None
            return False
        tau = (now - self._turn_s) / self.seconds
        if tau >= 1.0:
            self.finish()
            return False
        self._pose(ease(tau))
        return True

    def finish(self) -> None:
        """End the jump now: the view turned, the eye at B, its static cube."""
        if self._t0 is None:
            return
        if self.turn is not None:
            self.scene.set_look(self.turn[1])
            self.turn = None
            if self.scene.fade.active:
                self.scene.fade.start()
        self._t0, self.paused = None, None
        if self.flying:
            self.flying = False
            self._layered(False)
            for a in self.under + self.over:
                a.SetVisibility(False)
            self.scene.overlay.SetDraw(True)
            self.skies = None

    def _layered(self, on: bool) -> None:
        """Draw the meshes, then the cube where they left the depth buffer clear (on);
        or the cube alone, clearing the window itself (off)."""
        self.renderer.SetDraw(on)
        self.scene.sky_renderer.SetPreserveColorBuffer(on)
        self.scene.sky_renderer.SetPreserveDepthBuffer(on)

    # --- a frame of the flight -------------------------------------------------

    def _pose(self, at: float) -> None:
        """Eye at A + at·(B − A); the nearer node's mesh over the other's."""
        old, new, (mesh_a, mesh_b) = self.skies
        a, b = (old, mesh_a, (0.0, 0.0, 0.0)), (new, mesh_b, self.offset)
        under, over = (b, a) if at < 0.5 else (a, b)
        look = self.scene.look
        f, right, u = g.view_basis(look.yaw, look.pitch, look.roll)
        eye = self.offset * float(at)
        w, h = self.scene.size
        ty = math.tan(math.radians(look.fov) / 2)
        view = (eye, np.array([f, right, u]), ty * w / max(h, 1), ty)
        self._dress(self.over, *over, view)
        # An eye (all but) at the nearer node's own eye sees its mesh whole:
        # parallax there opens gaps of at most a hundredth of a pixel, and
        # the other mesh would only be drawn to be hidden (a flight's first
        # frames, and every frame of the turn before it).
        pixel = math.radians(look.fov) / max(h, 1)
        if np.linalg.norm(eye - np.asarray(over[2])) <= 0.01 * pixel * over[1].nearest:
            for actor in self.under:
                actor.SetVisibility(False)
        else:
            self._dress(self.under, *under, view)
        cam = self.camera
        cam.SetPosition(*eye)
        cam.SetFocalPoint(*(eye + f))
        cam.SetViewUp(*u)
        cam.SetViewAngle(look.fov)
        cam.SetClippingRange(NEAR, FAR)

    @staticmethod
    def _dress(actors, sky, mesh: NodeMesh, position, view) -> None:
        """Face actors drawing ``mesh`` with the textures ``sky`` draws now;
        faces wholly outside the view are not drawn."""
        turn = math.radians(-sky.yaw_offset)
        c, s = math.cos(turn), math.sin(turn)
        rotation = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
        for face, actor in enumerate(actors):
            drawn = sky.drawn[face]
            texture = sky.actors[face].GetTexture()
            if (drawn is None or texture is None
                    or _outside(mesh.grid(face).corners @ rotation.T + position, *view)):
                actor.SetVisibility(False)
                continue
            n = drawn[0].levels[drawn[1]][0]
            poly = mesh.polydata(face, n)
            if actor.GetMapper().GetInput() is not poly:
                actor.GetMapper().SetInputData(poly)
                actor.GetShaderProperty().GetFragmentCustomUniforms().SetUniformf("tileScale", tile_scale(n))
            actor.SetTexture(texture)
            actor.SetOrientation(0.0, 0.0, -sky.yaw_offset)
            actor.SetPosition(*position)
            actor.SetVisibility(True)

    def holes(self) -> np.ndarray:
        """Where neither node's mesh covers the flight's frame now (H×W bool):
        the frame drawn once more with the cube behind the meshes hidden and
        a marker colour (pure magenta) behind them."""
        scene = self.scene
        renderer, sky = scene.sky_renderer, scene.sky
        background = renderer.GetBackground()
        renderer.SetBackground(1.0, 0.0, 1.0)
        self.renderer.SetBackground(1.0, 0.0, 1.0)
        sky.set_visible(False)
        chrome = scene.hud_renderer.GetDraw()
        scene.set_chrome(False)
        try:
            # The window drawn as it is: scene.render() would step the
            # transition first (and end a flight that is held).
            scene.window.Render()
            image = scene.screenshot()
        finally:
            scene.set_chrome(chrome)
            sky.set_visible(True)
            renderer.SetBackground(*background)
            self.renderer.SetBackground(*background)
        return np.all(image == (255, 0, 255), axis=-1)

    def close(self) -> None:
        self.finish()
        for a in self.under + self.over:
            a.SetTexture(None)
        self.meshes.clear()


def frame_toward(viewer, target: str, at: float, stay: bool = False):
    """The frame (H×W×3 uint8) of the flight from the node shown toward
    ``target`` with the eye at ``at`` of the way (0…1, linear in position),
    at the view angles shown; the static views at 0 and 1, and the fade's
    blend at ``at`` where a node has no depth. The viewer is left at the
    node it was at, or held in the flight if ``stay``."""
    start = viewer.node
    if at <= 0.0 or target == start:
        viewer.settle()
        return viewer.screenshot()
    look = viewer.scene.look
    viewer.settle()
    before = viewer.screenshot()
    viewer.flight.hold = None if at >= 1.0 else float(at)
    try:
        if not viewer.goto(target):
            return None
    finally:
        viewer.flight.hold = None
    viewer.settle()
    viewer.scene.set_look(look)
    out = viewer.screenshot()
    if at < 1.0 and not viewer.flight.flying:      # no depth at one end: the fade's blend
        out = np.rint(before * (1.0 - at) + out.astype(np.float64) * at).astype(np.uint8)
    if stay:
        return out
    viewer.flight.finish()
    viewer.goto(start)
    viewer.settle()
    viewer.scene.set_look(look)
    return out
