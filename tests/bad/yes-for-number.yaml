# expect: [simulation -> step] must be a number, not the string 'yes'
system: {mass: 1.0, stiffness: 4.0}
simulation: {duration: 1.0, step: yes}
