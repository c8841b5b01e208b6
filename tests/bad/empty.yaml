# expect: the model file is empty
# nothing here
