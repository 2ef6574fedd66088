name: bad
floors:
  g:
    extent: [5, 0, 1, 4]
nodes:
  - id: a
    position: [0, 0]
    faces: ../_assets/good/{face}.png
