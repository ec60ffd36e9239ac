# Quantities computed from a state: energies, the density field.
granpipe_layer(observe)
