# expect: [system -> damping -> rayleigh -> alpah] unknown key 'alpah'; did you mean 'alpha'?
system:
  mass: [[1.0, 0], [0, 1.0]]
  stiffness: [[2, -1], [-1, 1]]
  damping: {rayleigh: {alpah: 0.1}}
simulation: {duration: 1.0, step: 0.01}
