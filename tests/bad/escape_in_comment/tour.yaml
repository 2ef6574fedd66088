name: bad  # [31mred[0m
nodes:
  - id: a
    position: [0, 0]
    faces: ../_assets/good/{face}.png
