# expect: is not valid YAML: the tag `!!python/name:os.system` at column
system: {mass: 1.0, stiffness: 4.0}
simulation: {duration: 1.0, step: 0.01}
title: !!python/name:os.system
