# expect: the case file is empty
# nothing here
