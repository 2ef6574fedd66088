name: bad
nodes:
  - id: a
    position: [0, 0]
    faces: ../_assets/good/{face}.png
