name: bad
nodes:
  - id: a
    position: ['1.5', 0]
    faces: ../_assets/good/{face}.png
