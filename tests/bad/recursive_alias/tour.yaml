name: bad
loop: &n [1, *n]
nodes:
  - id: a
    position: [0, 0]
    faces: ../_assets/good/{face}.png
