"""Radiance bakes on local workers hand out one face per job (the workers
share one ambient file: two workers on two nodes of one room computed the
same indirect light twice), and the faces are the same as one worker's; and
a converted model's opened parts (--open) are left out of its OBJ."""

import numpy as np
import yaml

from scene_models import EYE, fidelity_rad
from tour.bake import _face_jobs, bake
from tour.bake.work import NodeJob
from tour.images import read_image


def test_jobs_become_one_face_each_and_keep_their_settings():
    jobs = [NodeJob("a", (0.0, 0.0, 1.6), ["px", "nx", "py"], 64, "room.rad", "radiance",
                    preset="good", shared="/tmp/x"),
            NodeJob("b", (1.0, 0.0, 1.6), ["pz"], 64, "room.rad", "radiance", preset="good")]
    split = _face_jobs(jobs)
    assert [(j.node, j.faces) for j in split] == [("a", ["px"]), ("a", ["nx"]), ("a", ["py"]),
                                                  ("b", ["pz"])]
    assert all(j.preset == "good" and j.size == 64 for j in split)
    assert split[0].shared == "/tmp/x" and split[0].eye == (0.0, 0.0, 1.6)


def test_two_workers_bake_the_faces_one_worker_bakes(tmp_path):
    scene = fidelity_rad(tmp_path / "room.rad")
    tour = tmp_path / "two.yaml"
    tour.write_text(yaml.safe_dump({"name": "two", "nodes": [
        {"id": f"n{k}", "position": [float(EYE[0] + 0.3 * k), float(EYE[1]), float(EYE[2])]}
        for k in range(2)]}))
    for workers in (1, 2):
        bake(scene, tmp_path / f"w{workers}", tour=tour, size=24, workers=workers,
             progress=False, depth=False)
    for node in ("n0", "n1"):
        for face in ("px", "nx", "py", "ny", "pz", "nz"):
            one, two = (read_image(tmp_path / f"w{w}" / "nodes" / node / f"{face}.hdr")
                        for w in (1, 2))
            assert np.array_equal(one, two), (node, face)


def test_without_parts_drops_the_material_runs_inside_a_box(tmp_path):
    from tour.renderers.radiance_model import without_parts

    obj = tmp_path / "two.obj"
    obj.write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl wall\nf 1 2 3\n"
                   "v 5 0 0\nv 5.5 0 0\nv 5 1 0\nusemtl door\nf -3 -2 -1\n")
    door = np.array([[4.9, -0.1, -0.1], [5.6, 1.1, 0.1]])
    kept = without_parts(obj, [door], tmp_path / "opened.obj").read_text().splitlines()
    assert "f 1 2 3" in kept and "f -3 -2 -1" not in kept
    assert sum(line.startswith("v ") for line in kept) == 6  # indices stay valid
    assert "f -3 -2 -1" in without_parts(obj, [door - 3], tmp_path / "b.obj").read_text()
