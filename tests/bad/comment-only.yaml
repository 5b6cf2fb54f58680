# expect: is empty; a scenario needs a `system:` section
# nothing but comments
