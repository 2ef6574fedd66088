name: bad
nodes:
  - id: a
    position: [0, 0]
    faces: "good\ud800/{face}.png"
