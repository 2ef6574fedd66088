name: bad
nodes:
  - id: a
    position: [.nan, 0]
    faces: ../_assets/good/{face}.png
