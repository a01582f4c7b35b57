# Sources of the solver part of libvigil.
