# expect: is not valid YAML: a tab at column 1; YAML indents with spaces only
system:
	mass: 1.0
