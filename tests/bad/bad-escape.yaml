# expect: a bad escape `\x4` at column 9 in a double-quoted text
system: {mass: 1.0, stiffness: 4.0}
title: "\x4"
simulation: {duration: 1.0, step: 0.01}
