name: bad
nodes:
  - id: a
    position: [0, 0]
    faces: ../_assets/good/{face}.png
    title: "\ud83d"
