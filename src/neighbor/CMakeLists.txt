# Cell grid, Verlet lists, ghosts, the slabs of the force sum.
granpipe_layer(neighbor)
