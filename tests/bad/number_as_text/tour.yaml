name: bad
nodes:
  - id: a
    position: [1e3, 0]
    faces: ../_assets/good/{face}.png
