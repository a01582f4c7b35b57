# Sources of the io part of libvigil.
