name: bad
nodes:
	- id: a
