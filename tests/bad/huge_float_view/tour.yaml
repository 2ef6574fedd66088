name: bad
nodes:
  - id: a
    position: [0, 0]
    faces: ../_assets/good/{face}.png
    view: {yaw: 1e999}
