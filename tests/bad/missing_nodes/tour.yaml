name: bad
