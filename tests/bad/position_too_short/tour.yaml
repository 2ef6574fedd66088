name: bad
nodes:
  - id: a
    position: [3]
    faces: ../_assets/good/{face}.png
