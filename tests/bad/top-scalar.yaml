# expect: must be a mapping of sections (system:, simulation:, ...), not the string
just some words
