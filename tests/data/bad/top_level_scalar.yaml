# expect: the top level must be a mapping
hello world
