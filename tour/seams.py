"""Do the six faces meet? Compare the pixels on either side of each of the
cube's 12 edges and, when they disagree, find the one turn, mirror or swap of
faces that makes them agree, so that ``tour validate`` can say what is wrong
and how to fix it. Pure numpy; only the border pixels of each face are read.

Across a correct edge the image continues: the step from the last pixel of
one face to the first of the next is about the step between neighbouring
pixels inside either face. So each edge is scored by how far that step is
from the mean of the two inner steps (a second difference, which is small on
gradients and large where unrelated content meets), in units of the cube's
own contrast. An edge disagrees when that residual is above its limit
(Seams.limit: two inner steps plus 3 % of the contrast) and it is not a real
edge of the scene lying exactly along the cube edge (a room's corner 45° from
an eye on a baked grid): a step steady along the edge, on at most three edges
and two of any face, on faces of 32 px or more (Seams.scene_edges). Every
cube with an edge that disagrees so is reported. A cube whose edges all agree
is still reported when one change makes the changed edges meet clearly
better (faint faces of small cubes, QUIET_IMPROVEMENT); `bench/seams.py
--sweep` counts both on every single mistake of real and synthetic cubes.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from . import geometry as g

SIDES = ("right", "left", "top", "bottom")

#: Dihedral transforms of a face image (row 0 at the top): what the face
#: looks like, and how to turn it back. All are numpy views, never copies.
TRANSFORMS = {
    "identity": lambda a: a,
    "cw90": lambda a: np.rot90(a, -1),
    "rot180": lambda a: np.rot90(a, 2),
    "ccw90": lambda a: np.rot90(a, 1),
    "fliplr": lambda a: a[:, ::-1],
    "flipud": lambda a: a[::-1],
    "transpose": lambda a: np.swapaxes(a, 0, 1),
    "antitranspose": lambda a: np.swapaxes(a[::-1, ::-1], 0, 1),
}
INVERSE = {"identity": "identity", "cw90": "ccw90", "ccw90": "cw90", "rot180": "rot180",
           "fliplr": "fliplr", "flipud": "flipud", "transpose": "transpose",
           "antitranspose": "antitranspose"}
LOOKS = {"cw90": "rotated by 90° clockwise", "ccw90": "rotated by 90° counter-clockwise",
         "rot180": "rotated by 180°", "fliplr": "mirrored left-right",
         "flipud": "mirrored top-bottom", "transpose": "mirrored across its main diagonal",
         "antitranspose": "mirrored across its anti-diagonal"}
#: What to do to a file to apply a transform, with the file's name for {}.
DO = {"cw90": "rotate {} 90° clockwise", "ccw90": "rotate {} 90° counter-clockwise",
      "rot180": "rotate {} 180°", "fliplr": "mirror {} left-right",
      "flipud": "mirror {} top-bottom", "transpose": "mirror {} across its main diagonal",
      "antitranspose": "mirror {} across its anti-diagonal"}

#: A face whose border pixels spread less than this (in 0..1) is uniform.
UNIFORM = 0.002

#: A change that moves a face's pixels less than this on average (in 0..1)
#: leaves it as it was: a symmetric face, turned, differs by its noise.
UNSEEN = 0.002

_PROBE = np.arange(9).reshape(3, 3)


def transform_of(function) -> str:
    """The name of the dihedral transform that ``function`` applies to a
    square image (a reorientation, or a composition of TRANSFORMS)."""
    out = np.asarray(function(_PROBE))
    return next(t for t, f in TRANSFORMS.items() if np.array_equal(f(_PROBE), out))


def then(first: str, second: str) -> str:
    """The transform ``first`` followed by ``second``."""
    return transform_of(lambda a: TRANSFORMS[second](TRANSFORMS[first](a)))


@dataclass(frozen=True)
class Problem:
    """One thing wrong with how the faces meet: the message, and the change it
    asks for as data, so that a caller (or a test) can do exactly that.

    ``kind`` is "turn" (apply ``transform`` to ``files[0]``), "exchange"
    (swap the contents of ``files[0]`` and ``files[1]``), "disagree" (the
    seams between each pair in ``files`` disagree and no single change
    explains it) or "unchecked": ``files`` are uniform, nothing to compare,
    or (with a ``transform``) ``files[0]`` would meet its neighbours as well
    changed by ``transform``, so its seams cannot show which way it lies.
    """

    message: str
    kind: str
    files: tuple = ()
    transform: str | None = None

    def apply(self, images: dict) -> dict:
        """``images`` (file label to image) after the change this asks for."""
        out = dict(images)
        if self.kind == "turn":
            out[self.files[0]] = TRANSFORMS[self.transform](images[self.files[0]])
        elif self.kind == "exchange":
            a, b = self.files
            out[a], out[b] = images[b], images[a]
        return out


#: Faces smaller than this are too coarse to tell a real edge of the scene
#: along a cube edge (a steady step) from a wrong face: none is forgiven.
SCENE_EDGE_SIZE = 32
#: ... and more disagreeing edges than a room's corner has are a broken cube.
MAX_SCENE_EDGES = 3
#: A candidate fix must lower the score of the edges it changes below this fraction.
IMPROVEMENT = 0.8
#: When no edge disagrees but one comes within this fraction of its limit ...
NEAR = 0.5
#: ... a change is still the fix if it lowers the cost of the edges it
#: changes below this fraction (faint faces, 16-32 px, turned or mirrored:
#: every edge agrees, yet the true arrangement meets better; on correct
#: cubes every change raises that cost, by 5 % or more on the ones measured).
QUIET_IMPROVEMENT = 0.98
#: A seam agrees when its score is at most this many inner steps ...
AGREE_STEPS = 2.0
#: ... plus this fraction of the cube's contrast.
AGREE_CONTRAST = 0.03


@dataclass(frozen=True)
class Edge:
    """An edge of the cube: side ``side_a`` of face ``a`` meets side
    ``side_b`` of face ``b``; ``reverse`` when their pixels run opposite ways."""

    a: str
    side_a: str
    b: str
    side_b: str
    reverse: bool


def _outward(face: str, side: str) -> np.ndarray:
    _, r, u = g.frame(face)
    return {"right": r, "left": -r, "top": u, "bottom": -u}[side]


def _along(face: str, side: str) -> np.ndarray:
    """World direction in which a side's pixels run (rows go down, columns right)."""
    _, r, u = g.frame(face)
    return -u if side in ("right", "left") else r


def edges() -> list[Edge]:
    """The cube's 12 edges, worked out from geometry.FRAMES."""
    out = []
    for i, a in enumerate(g.FACES):
        for side_a in SIDES:
            o = _outward(a, side_a)
            b = next(f for f in g.FACES if np.array_equal(g.frame(f)[0], o))
            if g.FACES.index(b) < i:
                continue
            forward_a = g.frame(a)[0]
            side_b = next(s for s in SIDES if np.array_equal(_outward(b, s), forward_a))
            reverse = float(_along(a, side_a) @ _along(b, side_b)) < 0
            out.append(Edge(a, side_a, b, side_b, reverse))
    return out


EDGES = edges()


def _signal(a: np.ndarray) -> np.ndarray:
    """Border pixels as float32 in about 0..1 (HDR compressed as x/(1+x))."""
    a = np.asarray(a)
    if a.ndim == 2:
        a = a[..., None]
    a = a[..., :3]
    if np.issubdtype(a.dtype, np.floating):
        a = np.maximum(np.nan_to_num(a.astype(np.float32)), 0)
        return a / (1 + a)
    return a.astype(np.float32) / float(np.iinfo(a.dtype).max)


def lines(face: np.ndarray, side: str, depth: int = 2) -> np.ndarray:
    """The ``depth`` pixel lines along one side of a face, border first, in
    the order the side's pixels run: (depth, N[, C])."""
    n = face.shape[0]
    if side == "right":
        out = [face[:, n - 1 - d] for d in range(depth)]
    elif side == "left":
        out = [face[:, d] for d in range(depth)]
    elif side == "top":
        out = [face[d] for d in range(depth)]
    else:
        out = [face[n - 1 - d] for d in range(depth)]
    return np.stack(out)


class _Strips:
    """Border strips of every face under every transform, computed on demand."""

    def __init__(self, faces: dict[str, np.ndarray]):
        self.faces = faces
        self.cache: dict = {}
        self.edge_scores: dict = {}  # candidates share most of their edges
        self._contrast: float | None = None

    @property
    def contrast(self) -> float:
        """Spread of the border pixels: the unit seam scores are judged in."""
        if self._contrast is None:
            border = np.concatenate([self(f, "identity", s)[0].reshape(-1)
                                     for f in g.FACES for s in SIDES])
            self._contrast = float(border.std())
        return self._contrast

    def __call__(self, face: str, transform: str, side: str) -> np.ndarray:
        key = (face, transform, side)
        if key not in self.cache:
            s = _signal(lines(TRANSFORMS[transform](self.faces[face]), side))
            if s.shape[1] >= 9:  # smooth along the edge: noise is not a mismatch
                s = (s[:, :-2] + s[:, 1:-1] + s[:, 2:]) / 3
            self.cache[key] = s
        return self.cache[key]


def _edge_score(strips: _Strips, config: dict, e: Edge) -> tuple[float, float, float, float]:
    """(second-difference residual, mean inner step, residual with its slow
    variation along the edge removed, the median of that along the edge)
    across one edge. The last two forgive a real step that happens to run
    along the edge, such as a floor-tile line; the median also forgives the
    crossings of such a step (a railing in front of a room's corner)."""
    key = (e, config[e.a], config[e.b])
    if key in strips.edge_scores:
        return strips.edge_scores[key]
    fa, ta = config[e.a]
    fb, tb = config[e.b]
    a = strips(fa, ta, e.side_a)
    b = strips(fb, tb, e.side_b)
    if e.reverse:
        b = b[:, ::-1]
    inner_a, inner_b = a[0] - a[1], b[1] - b[0]
    residual = (b[0] - a[0]) - (inner_a + inner_b) / 2
    w = max(3, residual.shape[0] // 32)
    # the residual extended by its end values (np.pad's "edge", without its overhead)
    c = np.cumsum(np.concatenate([np.repeat(residual[:1], w // 2, axis=0), residual,
                                  np.repeat(residual[-1:], w - 1 - w // 2, axis=0)]), axis=0)
    slow = (c[w - 1:] - np.concatenate([np.zeros_like(c[:1]), c[:-w]])) / w
    local = np.abs(residual - slow)
    out = (float(np.abs(residual).mean()),
           float((np.abs(inner_a) + np.abs(inner_b)).mean() / 2),
           float(local.mean()),
           float(np.median(local.mean(axis=-1))))
    strips.edge_scores[key] = out
    return out


@dataclass
class Seams:
    """Scores of the 12 edges under one arrangement of the faces."""

    residual: dict[Edge, float]
    inner: dict[Edge, float]
    local: dict[Edge, float]
    contrast: float
    steady: dict[Edge, float] | None = None

    def mismatch(self, e: Edge) -> float:
        """How badly an edge disagrees, in inner steps (0 when it continues)."""
        return float(np.log1p(self.residual[e] / (self.inner[e] + 0.01 * self.contrast)))

    def cost(self, edges=None) -> float:
        return sum(self.mismatch(e) for e in (EDGES if edges is None else edges))

    def limit(self, e: Edge) -> float:
        """The largest residual at which an edge still agrees."""
        return AGREE_STEPS * self.inner[e] + AGREE_CONTRAST * self.contrast

    def agrees(self, e: Edge, lenient: bool = False) -> bool:
        """Whether the image continues across the edge; ``lenient`` also
        accepts a step that runs along the edge (a real edge in the scene)."""
        r = min(self.residual[e], self.local[e]) if lenient else self.residual[e]
        return r <= self.limit(e)

    def disagreeing(self) -> list[Edge]:
        return [e for e in EDGES if not self.agrees(e)]

    def scene_edges(self, edges: list[Edge]) -> list[Edge]:
        """Those of the disagreeing ``edges`` that a real edge of the scene
        lying along the cube's edge explains (a room's corner, a wall meeting
        the ceiling 45° from the eye, common on a baked grid): the step across
        is steady along most of the edge, at most two edges of each face
        disagree and at most three in all (a room's corner at a cube corner).
        A wrong face breaks most of its four edges, and more than three."""
        if len(edges) > MAX_SCENE_EDGES:
            return []
        count = {f: sum(f in (e.a, e.b) for e in edges) for f in g.FACES}
        return [e for e in edges if count[e.a] <= 2 and count[e.b] <= 2
                and self.steady[e] <= self.limit(e)]


def score(faces: dict[str, np.ndarray], config: dict | None = None,
          strips: _Strips | None = None) -> Seams:
    """Seam scores of the faces, optionally rearranged: ``config[slot] =
    (source face, transform)`` puts a transformed source face in a slot."""
    strips = strips or _Strips(faces)
    config = config or {f: (f, "identity") for f in g.FACES}
    residual, inner, local, steady = {}, {}, {}, {}
    for e in EDGES:
        residual[e], inner[e], local[e], steady[e] = _edge_score(strips, config, e)
    return Seams(residual, inner, local, strips.contrast, steady)


def _candidates(files: dict):
    """Every single change to the files: one file transformed, or two files'
    contents exchanged, as an arrangement of our faces and the Problem that
    describes it. ``files[face] = (label, r)``: our face is TRANSFORMS[r] of
    the file."""
    same = {f: (f, "identity") for f in g.FACES}
    for f in g.FACES:
        label, r = files[f]
        for t in TRANSFORMS:
            if t != "identity":
                # Our face after the file is changed: R(t(R⁻¹(face))).
                config = {**same, f: (f, then(then(INVERSE[r], t), r))}
                yield config, {f}, Problem(
                    f"{label} looks {LOOKS[INVERSE[t]]}: {DO[t].format(label)}",
                    "turn", (label,), t)
    for i, a in enumerate(g.FACES):
        for b in g.FACES[i + 1:]:
            (la, ra), (lb, rb) = files[a], files[b]
            config = {**same, a: (b, then(INVERSE[rb], ra)), b: (a, then(INVERSE[ra], rb))}
            yield config, {a, b}, Problem(
                f"{la} and {lb} look swapped: exchange {la} and {lb}", "exchange", (la, lb))


def problems(faces, files: dict | None = None, limit: int = 3) -> list[Problem]:
    """What looks wrong with how the faces meet, each with its fix in the
    files' own names and frames; [] when every seam agrees.

    ``faces`` is a CubeMap or a dict px..nz of N×N[×C] arrays; ``files[face]
    = (label, r)`` says which file each face came from and how it was
    turned on reading (our face = TRANSFORMS[r] of the file), by default
    "face px" … unturned. Up to ``limit`` single changes are found; seams
    that still disagree after them are reported too, and uniform faces,
    whose seams cannot be judged, are named as such.
    """
    faces = dict(getattr(faces, "faces", faces))
    files = files or {f: (f"face {f}", "identity") for f in g.FACES}
    if faces["px"].shape[0] < 4:
        return []
    strips = _Strips(faces)
    flat = [f for f in g.FACES if _spread(strips, f) < UNIFORM]
    if len(flat) == len(g.FACES) or strips.contrast < 1e-3:
        return [Problem("the faces are uniform: their seams cannot be checked",
                        "unchecked", tuple(files[f][0] for f in g.FACES))]
    found = []
    while len(found) < limit:
        fix = _best_fix(faces, files, flat)
        if fix is None:
            break
        config, problem = fix
        found.append(problem)
        faces = {slot: TRANSFORMS[t](faces[src]) for slot, (src, t) in config.items()}
    left, scene = _judged(score(faces), flat, faces["px"].shape[0])
    left = [e for e in left if e not in scene]
    if left:
        pairs = [(files[e.a][0], files[e.b][0]) for e in left]
        found.append(Problem(
            "the seams between " + ", ".join(f"{a} and {b}" for a, b in pairs)
            + " disagree, and no single turn, mirror or exchange of a file explains it: "
            "check that the six files are one cube, in the convention the node names",
            "disagree", tuple(pairs)))
    if not found:
        found = _blind(faces, files, flat)
    if flat:
        names = [files[f][0] for f in flat]
        found.append(Problem(
            f"{' and '.join(names)} {'is' if len(names) == 1 else 'are'} uniform: "
            f"{'its' if len(names) == 1 else 'their'} seams cannot be checked",
            "unchecked", tuple(names)))
    return found


def diagnose(faces, files: dict | None = None, limit: int = 3) -> list[str]:
    """The messages of problems(): one line per problem, with its fix."""
    return [p.message for p in problems(faces, files, limit)]


def _spread(strips: _Strips, face: str) -> float:
    return float(np.concatenate([strips(face, "identity", s)[0].reshape(-1)
                                 for s in SIDES]).std())


def _judged(s: Seams, flat, n: int) -> tuple[list[Edge], list[Edge]]:
    """The edges of ``s`` that disagree between faces that are not uniform
    (``flat``), and those of them a real edge of the scene explains (none on
    faces of ``n`` < SCENE_EDGE_SIZE px)."""
    edges = [e for e in s.disagreeing() if e.a not in flat and e.b not in flat]
    return edges, (s.scene_edges(edges) if n >= SCENE_EDGE_SIZE else [])


def _blind(faces, files, flat) -> list[Problem]:
    """The faces of a cube whose seams all agree that could be turned or
    mirrored with no seam showing it: a face faint at its edges (a nearly
    black ground), or one whose only disagreeing edges are a real edge of
    the scene, reads as well one way as the other. Each is named, with the
    change it would hide, as "unchecked": the seams do not say it is right.
    A change that leaves the face as it is (a symmetric face) hides nothing."""
    strips = _Strips(faces)
    given = score(faces, strips=strips)
    n = faces["px"].shape[0]
    same = {f: (f, "identity") for f in g.FACES}
    out = []
    for f in g.FACES:
        if f in flat:
            continue
        label, r = files[f]
        touched = [e for e in EDGES if f in (e.a, e.b) and e.a not in flat and e.b not in flat]
        for t in TRANSFORMS:
            ours = then(then(INVERSE[r], t), r)  # the file changed by t, as our face
            if t == "identity":
                continue
            s = score(faces, {**same, f: (f, ours)}, strips)
            loud, scene = _judged(s, flat, n)
            if [e for e in loud if e not in scene]:
                continue  # the change would break a seam: it shows
            if (max(s.residual[e] / s.limit(e) for e in EDGES) >= NEAR
                    and given.cost(touched) < QUIET_IMPROVEMENT * s.cost(touched)):
                continue  # the faces as they are would meet clearly better: it shows
            if float(np.abs(_signal(TRANSFORMS[ours](faces[f])) - _signal(faces[f])).mean()) < UNSEEN:
                continue  # a symmetric face: the change leaves it as it is
            out.append(Problem(
                f"{label} would meet its neighbours as well {LOOKS[t]}: its seams cannot "
                f"show which way it lies, so check it by eye", "unchecked", (label,), t))
            break
    return out


def _best_fix(faces, files, flat=()):
    """(arrangement, Problem) of the single change that explains the
    disagreeing edges (or, none disagreeing, makes the edges it changes meet
    clearly better: QUIET_IMPROVEMENT), or None."""
    strips = _Strips(faces)
    given = score(faces, strips=strips)
    # A real edge of the scene is no mistake to fix, but a quiet mistake may
    # lie beside it (the demo's floor0-22, its ceiling mirrored).
    loud, scene = _judged(given, flat, faces["px"].shape[0])
    loud = [e for e in loud if e not in scene]
    if not loud and max(given.residual[e] / given.limit(e) for e in EDGES) < NEAR:
        return None
    best = None
    for config, changed, problem in _candidates(files):
        s = score(faces, config, strips)
        if best is None or s.cost() < best[0].cost():
            best = (s, config, changed, problem)
    s, config, changed, problem = best
    # The edges the change moves, less those that join a uniform face it
    # leaves in place: a plain face meets nothing, so they disagree however
    # the face beside it is turned (a uniform face moved is judged: its new
    # neighbours show whether it belongs there).
    plain = set(flat) - set(changed)
    touched = [e for e in EDGES if (e.a in changed or e.b in changed)
               and e.a not in plain and e.b not in plain]
    if loud:
        if (s.cost(touched) < IMPROVEMENT * given.cost(touched)
                and all(s.agrees(e, lenient=True) for e in touched)):
            return config, problem
    elif s.cost(touched) < QUIET_IMPROVEMENT * given.cost(touched):
        # A touched edge may disagree after the change where a scene edge
        # explains it, before the change or after it (the change may bring
        # a room's edge back onto the cube edge it lies along).
        after = _judged(s, flat, faces["px"].shape[0])[1]
        if all(s.agrees(e) or e in scene or e in after for e in touched):
            return config, problem
    return None
