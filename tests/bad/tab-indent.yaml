# expect: is not valid YAML (line 3, column 1)
system:
	mass: 1.0
