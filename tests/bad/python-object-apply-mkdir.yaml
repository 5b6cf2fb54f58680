# expect: is not valid YAML: the tag `!!python/object/apply:os.mkdir` at column
system: {mass: 1.0, stiffness: 4.0}
simulation: {duration: 1.0, step: 0.01}
initial: {displacement: !!python/object/apply:os.mkdir ["pwned-mkdir"]}
