# expect: is not valid YAML: the tag `!!python/module:os` at column
system: !!python/module:os ""
simulation: {duration: 1.0, step: 0.01}
