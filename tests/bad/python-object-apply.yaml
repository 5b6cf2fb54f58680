# expect: could not determine a constructor for the tag 'tag:yaml.org,2002:python/object/apply:builtins.open'
system: !!python/object/apply:builtins.open ["pwned-apply.txt", "w"]
simulation: {duration: 1.0, step: 0.01}
