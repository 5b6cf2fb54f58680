# expect: must be a mapping of sections (system:, simulation:, ...), not 42
42
