name: bad
eye_height: 1.0e+999
nodes:
  - id: a
    position: [0, 0]
    faces: ../_assets/good/{face}.png
