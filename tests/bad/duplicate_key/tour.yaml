name: bad
nodes:
  - id: a
    position: [0, 0]
    position: [1, 1]
    faces: ../_assets/good/{face}.png
