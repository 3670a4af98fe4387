# expect: the scenario is empty
# nothing here

   
# still nothing
