"""The viewer soak (bench/soak_viewer.py) at CI size: hundreds of random keys,
clicks, drags, wheel clicks, jumps and narrow views on a tour of large faces,
at small cache sizes; nothing raises and every node reaches full resolution."""

import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "bench"))

import soak_viewer  # noqa: E402


@pytest.fixture(scope="module")
def big_tour(tmp_path_factory):
    return soak_viewer.write_tour(tmp_path_factory.mktemp("soak"), n=1024, nodes=6)


@pytest.mark.parametrize("cache_mb", [16, 128])
def test_random_events_with_narrow_views_raise_nothing_and_end_at_full_resolution(
        big_tour, cache_mb, tmp_path):
    out = soak_viewer.soak(big_tour, cache_mb, events=300, seed=cache_mb, size=(640, 360),
                           every=100, snapshots=tmp_path, log=lambda *a, **k: None)
    assert out["jumps"] >= 10
    assert 1024 in out["levels"]           # the narrow views drew the full-resolution level
    assert {"key", "hotspot", "plan", "menu", "drag", "wheel", "view", "click"} <= set(out["kinds"])


@pytest.mark.slow
def test_a_longer_soak_of_2048_faces_at_every_cache_size(tmp_path):
    tour = soak_viewer.write_tour(tmp_path / "tour", n=2048, nodes=6)
    for cache_mb in (16, 128, 1024):
        out = soak_viewer.soak(tour, cache_mb, events=600, seed=cache_mb, every=200,
                               snapshots=tmp_path / "shots", log=lambda *a, **k: None)
        assert 2048 in out["levels"], out
