name: bad
nodes:
  - id: a
    position: here
    faces: ../_assets/good/{face}.png
