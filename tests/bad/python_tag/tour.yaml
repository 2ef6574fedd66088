name: !!python/object/apply:os.system ['echo owned > owned']
nodes:
  - id: a
    position: [0, 0]
    faces: ../_assets/good/{face}.png
