name: bad
nodes:
  - id: a
    position: [0, 0]
    faces: nothere/{face}.png
