# The two halves of a step: Gear predictor-corrector, velocity Verlet.
granpipe_layer(integrate)
