# expect: is not valid YAML: the tag `!!python/object/new:pathlib.Path` at column
system: {mass: 1.0, stiffness: 4.0}
simulation: {duration: 1.0, step: 0.01}
title: !!python/object/new:pathlib.Path ["pwned-new"]
