# expect: is not valid YAML: the tag `!!python/object/apply:builtins.open` at column
system: !!python/object/apply:builtins.open ["pwned-apply.txt", "w"]
simulation: {duration: 1.0, step: 0.01}
