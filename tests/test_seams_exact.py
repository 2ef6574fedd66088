"""seams.edges() worked out again at test time (EDGES is built at import, which
the mutation run cannot reach), against the table checked in test_seams.py."""

from tour import geometry as g
from tour import seams


def test_edges_are_worked_out_the_same_at_any_time():
    assert seams.edges() == seams.EDGES
    # a few by hand from DESIGN.md's table: px's right (-y) meets ny's left (+x);
    # py's top meets pz's top, their pixels running +x and -x; ny's top meets pz's bottom
    assert seams.Edge("px", "right", "ny", "left", False) in seams.EDGES
    assert seams.Edge("py", "top", "pz", "top", True) in seams.EDGES
    assert seams.Edge("ny", "top", "pz", "bottom", False) in seams.EDGES


def test_outward_and_along_of_each_side():
    _, r, u = g.frame("nz")
    assert (seams._outward("nz", "right") == r).all() and (seams._outward("nz", "left") == -r).all()
    assert (seams._outward("nz", "top") == u).all() and (seams._outward("nz", "bottom") == -u).all()
    assert (seams._along("nz", "left") == -u).all() and (seams._along("nz", "top") == r).all()
