# Sources of the objective part of libvigil.
