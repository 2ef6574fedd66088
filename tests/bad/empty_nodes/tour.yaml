name: bad
nodes: []
