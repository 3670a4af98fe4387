# expect: the scenario is empty
