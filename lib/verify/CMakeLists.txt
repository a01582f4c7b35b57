# Sources of the verify part of libvigil.
