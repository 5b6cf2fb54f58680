# expect: could not determine a constructor for the tag 'tag:yaml.org,2002:python/module:os'
system: !!python/module:os ""
simulation: {duration: 1.0, step: 0.01}
