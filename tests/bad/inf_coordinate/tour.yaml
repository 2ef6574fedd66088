name: bad
nodes:
  - id: a
    position: [0, -.inf]
    faces: ../_assets/good/{face}.png
