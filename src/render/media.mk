# POV-Ray's media integrator (owner: integrator).
