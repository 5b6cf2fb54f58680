"""The tolerance of the implicit nonlinear steps' Newton iterations, shared by the smooth
step (:mod:`.steps`) and the stick-slip step of friction (:mod:`.friction_step`)."""

#: Most Newton iterations per step, and their relative tolerance on the unknown.
NEWTON_ITERATIONS = 30
NEWTON_RTOL = 1e-13
