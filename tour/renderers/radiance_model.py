"""A model that is not a Radiance scene (OBJ+MTL, or IFC, DAE, FBX... through
``assimp export``) as one: ``obj2rad`` for the geometry, a material per MTL
material (``plastic`` from its diffuse colour, ``glass`` where it is see-through),
turned into our frame for y-up models, under a ``gensky`` sun and sky for a
site and date, so the radiance renderer can bake it with global illumination.
"""

from __future__ import annotations

import subprocess
from pathlib import Path

from ..errors import TourError

#: --option defaults of a converted model's sky: month day hour (local solar
#: time), latitude north, longitude and time-zone meridian in degrees *west*
#: (gensky's convention): a spring afternoon in Karlsruhe, the FZK-Haus's city
SKY = {"sky_date": "4 21 14", "latitude": 49.0, "longitude": -8.4, "meridian": -15.0,
       "ground": 0.2, "exposure": -4.0}
#: --option defaults of a converted model: its sky, and the parts left out
#: (opened doors: a name pattern, ``tour bake --open``)
MODEL = {**SKY, "open": ""}


def materials(mtl: Path | None) -> str:
    """Radiance materials for the MTL file's materials; ``white`` for meshes
    without one (obj2rad's default modifier)."""
    out = ["void plastic white 0 0 5 0.7 0.7 0.7 0 0"]
    if mtl is None or not mtl.exists():
        return "\n".join(out) + "\n"
    name, kd, opacity = None, (0.7, 0.7, 0.7), 1.0

    def close():
        if name is None:
            return
        r, g, b = (min(max(v, 0.0), 0.95) for v in kd)
        if opacity < 0.9 or "glas" in name.lower():
            # a window pane: glass transmits, take its tint lightly
            t = [min(0.9, 0.6 + 0.3 * v / max(max(kd), 1e-6)) for v in kd]
            out.append(f"void glass {name} 0 0 3 {t[0]:.3f} {t[1]:.3f} {t[2]:.3f}")
        else:
            out.append(f"void plastic {name} 0 0 5 {r:.4f} {g:.4f} {b:.4f} 0 0")

    for line in mtl.read_text(errors="replace").splitlines():
        words = line.split()
        if not words:
            continue
        if words[0] == "newmtl" and len(words) > 1:
            close()
            name, kd, opacity = words[1], (0.7, 0.7, 0.7), 1.0
        elif words[0] == "Kd" and len(words) >= 4:
            kd = tuple(float(v) for v in words[1:4])
        elif words[0] == "d" and len(words) > 1:
            opacity = float(words[1])
        elif words[0] == "Tr" and len(words) > 1:
            opacity = 1.0 - float(words[1])
    close()
    return "\n".join(out) + "\n"


def sky(settings: dict) -> str:
    """A gensky sun and sky (and the ground glow below the horizon)."""
    month, day, hour = settings["sky_date"].split()
    return (f"!gensky {month} {day} {hour} +s -a {settings['latitude']} "
            f"-o {settings['longitude']} -m {settings['meridian']} -g {settings['ground']}\n"
            "skyfunc glow sky_glow 0 0 4 0.95 0.98 1.05 0\n"
            "sky_glow source sky 0 0 4 0 0 1 180\n"
            "skyfunc glow ground_glow 0 0 4 1.2 1.1 0.9 0\n"
            "ground_glow source ground 0 0 4 0 0 -1 180\n")


def without_parts(obj: Path, boxes, out: Path) -> Path:
    """``obj`` written to ``out`` without the faces of the material runs (the
    faces between two ``usemtl`` lines, which VTK's importer makes one actor
    each) that lie inside one of ``boxes`` (model frame): the parts ``--open``
    leaves out, as the vtk renderer leaves out their actors."""
    import numpy as np

    from .model_parts import inside_any

    lines = obj.read_text(errors="replace").splitlines()
    vertices, runs, run = [], [], []  # runs: face line numbers, split at usemtl
    faces = {}  # face line number -> its vertices' indices (negative: relative)
    for k, line in enumerate(lines):
        if line.startswith("v "):
            vertices.append(tuple(float(v) for v in line.split()[1:4]))
        elif line.startswith("usemtl"):
            runs.append(run)
            run = []
        elif line.startswith("f "):
            run.append(k)
            ids = (int(w.split("/")[0]) for w in line.split()[1:])
            faces[k] = [i - 1 if i > 0 else len(vertices) + i for i in ids]
    runs.append(run)
    dropped = set()
    for run in runs:
        if not run:
            continue
        p = np.array([vertices[i] for k in run for i in faces[k]])
        lo, hi = p.min(axis=0), p.max(axis=0)
        if inside_any((lo[0], hi[0], lo[1], hi[1], lo[2], hi[2]), [(None, b) for b in boxes]):
            dropped.update(run)
    out.write_text("\n".join(line for k, line in enumerate(lines) if k not in dropped) + "\n")
    return out


def convert(model: Path, up: str, folder: Path, settings: dict, tool) -> Path:
    """Write ``folder/scene.rad`` for ``model`` (materials, geometry, sky) and
    return it; ``tool(name)`` finds a Radiance program."""
    from .vtk_scene import ASSIMP, _assimp_to_obj

    obj = _assimp_to_obj(model, folder) if model.suffix.lower() in ASSIMP else model
    if obj.suffix.lower() != ".obj":
        raise TourError(f"{model}: the radiance renderer converts OBJ models and those assimp "
                        "reads (IFC, DAE, FBX...); export this one to OBJ first")
    mtl = next((obj.with_suffix(".mtl") for _ in [0] if obj.with_suffix(".mtl").exists()), None)
    if settings.get("open"):
        from .model_parts import part_boxes

        if model.suffix.lower() not in ASSIMP:
            raise TourError(f"{model}: --open finds parts by name in models assimp reads "
                            f"({' '.join(sorted(ASSIMP))}); a {model.suffix.lower()} file keeps "
                            "no part names")

        obj = without_parts(obj, [b for _, b in part_boxes(model, settings["open"])],
                            folder / "opened.obj")
    geometry = folder / "geometry.rad"
    with open(geometry, "wb") as f:
        run = subprocess.run([tool("obj2rad"), str(obj)], stdout=f, stderr=subprocess.PIPE)
    if run.returncode != 0:
        raise TourError(f"{model}: obj2rad could not convert it "
                        f"({run.stderr.decode(errors='replace').strip()[-200:] or 'no output'})")
    (folder / "materials.rad").write_text(materials(mtl))
    # gensky and xform run here, from our own file: no scene command runs
    sky_text = sky(settings).replace("!gensky", tool("gensky"), 1)
    with open(folder / "sky.rad", "wb") as f:
        run = subprocess.run(sky_text.splitlines()[0].split(), stdout=f, stderr=subprocess.PIPE)
    if run.returncode != 0:
        raise TourError(f"{model}: gensky failed ({run.stderr.decode(errors='replace').strip()}); "
                        "check --option sky_date=, latitude=, longitude=, meridian=")
    with open(folder / "sky.rad", "a") as f:
        f.write("\n".join(sky_text.splitlines()[1:]) + "\n")
    placed = geometry
    if up == "y":  # our (x, y, z) is the model's (x, -z, y): a quarter turn about x
        placed = folder / "placed.rad"
        with open(placed, "wb") as f:
            run = subprocess.run([tool("xform"), "-rx", "90", str(geometry)], stdout=f,
                                 stderr=subprocess.PIPE)
        if run.returncode != 0:
            raise TourError(f"{model}: xform failed ({run.stderr.decode(errors='replace')[-200:]})")
    scene = folder / "scene.rad"
    scene.write_text("".join(f"{p.read_text(errors='replace')}\n" for p in
                             (folder / "materials.rad", folder / "sky.rad", placed)))
    return scene
