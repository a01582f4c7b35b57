# Sources of the render part of libvigil.
