# expect: the top level must be a mapping.*got a list
- dt: 0.01
- duration: 10
