name: bad
nodes:
  - id: [a, b]
    position: [0, 0]
    faces: ../_assets/good/{face}.png
