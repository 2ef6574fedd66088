name: bad
nodes:
  - id: "a\udc80"
    position: [0, 0]
    faces: ../_assets/good/{face}.png
