# expect: could not determine a constructor for the tag 'tag:yaml.org,2002:python/object/apply:os.mkdir'
system: {mass: 1.0, stiffness: 4.0}
simulation: {duration: 1.0, step: 0.01}
initial: {displacement: !!python/object/apply:os.mkdir ["pwned-mkdir"]}
