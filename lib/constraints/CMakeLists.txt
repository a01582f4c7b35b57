# Sources of the constraints part of libvigil.
