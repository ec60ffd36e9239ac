# Simulation (the step loop), the force sum, the wavefront.
granpipe_layer(engine)
