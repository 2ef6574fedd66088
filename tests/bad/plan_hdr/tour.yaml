name: bad
floors:
  g:
    plan: plan.hdr
    extent: [-1, -1, 1, 1]
nodes:
  - id: a
    position: [0, 0]
    faces: ../_assets/good/{face}.png
