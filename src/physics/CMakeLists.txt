# Header-only: the contact law as pure functions.
granpipe_layer(physics)
