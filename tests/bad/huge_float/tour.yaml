name: bad
nodes:
  - id: a
    position: [1.0e+400, 0]
    faces: ../_assets/good/{face}.png
