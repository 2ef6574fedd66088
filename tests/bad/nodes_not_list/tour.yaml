name: bad
nodes: {a: 1}
