name: bad
nodes:
  - id: a
    position: [0, 0]
    faces: [../_assets/good/px.png, ../_assets/good/nx.png, ../_assets/good/py.png, ../_assets/good/ny.png, ../_assets/good/pz.png]
