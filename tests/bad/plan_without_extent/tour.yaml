name: bad
floors:
  g:
    plan: plan.png
nodes:
  - id: a
    position: [0, 0]
    faces: ../_assets/good/{face}.png
