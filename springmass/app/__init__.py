"""The commands' orchestration, one module each: run, sweep, compare, batch (its pool and
--check), and the discovery of input files."""
