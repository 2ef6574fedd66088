name: café
nodes: []
