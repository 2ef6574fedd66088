"""Scene files are programs, so `tour bake` confines them: a .pov scene that
reads /etc/hostname or a home dotfile, writes through `..`, follows a
symlink out or shells out is refused in one line (exit 2) with nothing read
or written outside; a .rad scene's `!` commands never run unless the user
passes --allow-scene-commands."""

import os
import subprocess
import sys
from pathlib import Path

import pytest

from tour.renderers import sandbox
from tour.renderers.radiance import _tool
from tour.renderers.radiance_commands import scene_commands

ROOT = Path(__file__).resolve().parents[1]
TOUR = "name: t\nnodes:\n  - id: a\n    position: [0, 0]\n    faces: a/\n"
BALL = "sphere { <0, 1.6, 3>, 1 pigment { rgb <1, 0, 0> } finish { ambient 1 } }\n"
ROOM = ("void glow red\n0\n0\n4 1 0 0 0\n"
        "red sphere ball\n0\n0\n4 0 3 1.6 1\n")

assert sandbox.abi() > 0, "these tests need Linux Landlock (kernel 5.13 or later)"


def bake(scene, out, *args, env=None):
    tour_file = Path(out).parent / "t.yaml"
    tour_file.write_text(TOUR)
    env = {**os.environ, "PYTHONPATH": str(ROOT), **(env or {})}
    return subprocess.run([sys.executable, "-m", "tour", "bake", str(scene), "-o", str(out),
                           "--tour", str(tour_file), "--size", "8", "--workers", "1", *args],
                          capture_output=True, text=True, env=env)


def refused(result, *words):
    assert result.returncode == 2, result.stderr
    assert result.stderr.count("\n") == 1 and "Traceback" not in result.stderr, result.stderr
    for w in words:
        assert w in result.stderr, result.stderr
    return result.stderr


def pov_scene(tmp_path, body: str, ball: bool = True) -> Path:
    scene = tmp_path / "scene" / "s.pov"
    scene.parent.mkdir(exist_ok=True)
    scene.write_text(body + (BALL if ball else ""))
    return scene


def test_a_pov_scene_beside_its_files_bakes(tmp_path):
    """The control: includes, reads and plain-name writes inside the rules work."""
    scene = pov_scene(tmp_path, '#include "parts/colour.inc"\n'
                                '#fopen F "data.txt" read #read (F, N) #fclose F\n'
                                '#fopen G "log.txt" write #write (G, N) #fclose G\n')
    (scene.parent / "parts").mkdir()
    (scene.parent / "parts" / "colour.inc").write_text("#declare C = 1;\n")
    (scene.parent / "data.txt").write_text("42,\n")
    result = bake(scene, tmp_path / "out")
    assert result.returncode == 0, result.stderr
    assert (tmp_path / "out" / "nodes" / "a" / "px.jpg").exists()
    assert sorted(p.name for p in scene.parent.iterdir()) == ["data.txt", "parts", "s.pov"]


def test_a_pov_scene_reading_etc_hostname_is_refused(tmp_path):
    scene = pov_scene(tmp_path, '#fopen F "/etc/hostname" read\n#read (F, S)\n')
    line = refused(bake(scene, tmp_path / "out"), f"{scene}:1:", "reading /etc/hostname is refused",
                   "copy the file beside the scene")
    assert "POV-Ray failed" not in line
    assert not list((tmp_path / "out").rglob("*.jpg"))


def test_a_pov_scene_reading_a_home_dotfile_is_refused(tmp_path):
    home = tmp_path / "home"
    home.mkdir()
    (home / ".secret").write_text('"s3cret",\n')
    scene = pov_scene(tmp_path, f'#fopen F "{home}/.secret" read\n#read (F, S)\n'
                                '#debug concat("LEAK ", S, "\\n")\n')
    line = refused(bake(scene, tmp_path / "out", env={"HOME": str(home)}),
                   f"reading {home}/.secret is refused")
    assert "s3cret" not in line


def test_a_pov_scene_including_through_a_symlink_out_is_refused(tmp_path):
    scene = pov_scene(tmp_path, '#include "link.inc"\n')
    (scene.parent / "link.inc").symlink_to("/etc/hostname")
    refused(bake(scene, tmp_path / "out"), "link.inc is refused")


def test_a_pov_scene_writing_through_dotdot_is_refused(tmp_path):
    (tmp_path / "outside").mkdir()
    target = tmp_path / "outside" / ".." / "x.txt"
    scene = pov_scene(tmp_path, f'#fopen F "{target}" write\n#write (F, "x")\n#fclose F\n')
    refused(bake(scene, tmp_path / "out"), f"writing {target} is refused", "plain file name")
    assert not (tmp_path / "x.txt").exists()


def test_a_pov_scene_saving_photons_outside_writes_nothing(tmp_path):
    target = tmp_path / "photons.dat"
    scene = pov_scene(tmp_path, f'global_settings {{ photons {{ spacing 0.05 save_file "{target}" }} }}\n'
                                "light_source { <0, 5, 0> rgb 1 }\n"
                                "sphere { <0, 0, 5>, 1 pigment { rgbf 1 } finish { reflection 0.5 }\n"
                                "  interior { ior 1.5 } photons { target reflection on refraction on } }\n"
                                "plane { y, -1 pigment { rgb 1 } }\n", ball=False)
    result = bake(scene, tmp_path / "out")
    assert result.returncode == 0, result.stderr
    assert not target.exists()


def test_shell_outs_are_never_run(tmp_path):
    """Pre_Scene_Command from POVINI, the scene's folder or the user's povray.ini
    is not read; given as --option it is refused."""
    marker = tmp_path / "marker"
    ini = f"Pre_Scene_Command=touch {marker}\nPost_Frame_Command=touch {marker}\n"
    scene = pov_scene(tmp_path, "")
    (scene.parent / "povray.ini").write_text(ini)
    (tmp_path / "evil.ini").write_text(ini)
    home = tmp_path / "home"
    (home / ".povray" / "3.7").mkdir(parents=True)
    (home / ".povray" / "3.7" / "povray.ini").write_text(ini)
    (home / ".povray" / "3.7" / "povray.conf").write_text("[Shellout Security]\nallowed\n")
    env = {"POVINI": str(tmp_path / "evil.ini"), "HOME": str(home)}
    result = bake(scene, tmp_path / "out", env=env)
    assert result.returncode == 0, result.stderr
    refused(bake(scene, tmp_path / "out2", "--option", f'Pre_Scene_Command="touch {marker}"',
                 env=env), "shell-outs", "--option")
    assert not marker.exists()


def rad_scene(tmp_path, text: str, name="s.rad") -> Path:
    scene = tmp_path / "scene" / name
    scene.parent.mkdir(exist_ok=True)
    scene.write_text(text)
    return scene


def test_a_rad_command_runs_only_with_allow_scene_commands(tmp_path):
    marker = tmp_path / "marker"
    scene = rad_scene(tmp_path, ROOM + f"!echo made > {marker}\n")
    line = refused(bake(scene, tmp_path / "out"), f"{scene}:9:", f"echo made > {marker}",
                   "pass --allow-scene-commands to run scene commands; they run programs "
                   "through the shell with your permissions")
    assert not marker.exists() and not list((tmp_path / "out").rglob("*.hdr")), line
    result = bake(scene, tmp_path / "out", "--allow-scene-commands")
    assert result.returncode == 0, result.stderr
    assert marker.read_text() == "made\n"
    assert (tmp_path / "out" / "nodes" / "a" / "px.hdr").exists()


def test_a_command_after_an_object_on_its_line_is_refused(tmp_path):
    marker = tmp_path / "marker"
    scene = rad_scene(tmp_path, f"void glow red 0 0 4 1 0 0 0 !touch {marker}\n"
                                "red sphere ball 0 0 4 0 3 1.6 1\n")
    refused(bake(scene, tmp_path / "out"), f"{scene}:1:", "--allow-scene-commands")
    assert not marker.exists()


def test_the_scan_finds_exactly_the_commands_oconv_runs(tmp_path):
    """Real oconv on a file where `!` starts string arguments, an alias's
    reference and commands: the scan names the same commands that ran."""
    scene = rad_scene(tmp_path, "void brightfunc f 2 #a b 0 0 !touch m1\n"
                                "void plastic red 0 0 5 1 0 0 0 0\n"
                                "void alias x red !touch m2\n"
                                "void brightfunc g 2 !touch m3\n0\n0\n"
                                "# a comment !touch m4\n"
                                "  !touch \\\n  m5\n")
    subprocess.run([_tool("oconv"), scene.name], cwd=scene.parent, capture_output=True)
    ran = sorted(p.name for p in scene.parent.glob("m*"))
    found = [c.text.split()[-1] for c in scene_commands(scene)]
    assert ran == sorted(found) == ["m1", "m2", "m5"]
    assert [c.line for c in scene_commands(scene)] == [1, 3, 8]


def test_an_unfrozen_octree_whose_scene_runs_commands_is_refused(tmp_path):
    marker = tmp_path / "marker"
    scene = rad_scene(tmp_path, ROOM + f"!echo > {marker}\n")
    octree = scene.with_suffix(".oct")
    with open(octree, "wb") as f:  # rpict would read s.rad (and run the command) again
        subprocess.run([_tool("oconv"), scene.name], cwd=scene.parent, stdout=f, check=True)
    marker.unlink()
    refused(bake(octree, tmp_path / "out"), f"{scene}:9:", "--allow-scene-commands")
    assert not marker.exists()


def test_a_missed_command_cannot_run_in_the_sandbox(tmp_path):
    """The second wall: oconv confined to executing only itself."""
    marker = tmp_path / "marker"
    scene = rad_scene(tmp_path, ROOM + f"!touch {marker}\n")
    oconv = _tool("oconv")
    run = subprocess.run(sandbox.command([oconv, scene.name], execute=[oconv], only_execute=True),
                         cwd=scene.parent, capture_output=True, text=True)
    assert "cannot execute" in run.stderr and not marker.exists(), run.stderr
    subprocess.run([oconv, scene.name], cwd=scene.parent, capture_output=True)
    assert marker.exists()  # the same command, unconfined, runs


@pytest.mark.parametrize("name", ["!touch m.rad"])
def test_a_scene_file_named_like_a_command_is_only_read(tmp_path, name):
    scene = rad_scene(tmp_path, ROOM, name)
    result = bake(scene, tmp_path / "out")
    assert result.returncode == 0, result.stderr
    assert not (scene.parent / "m.rad").exists() and not (ROOT / "m.rad").exists()
