# Physics verification: every test compares the engine with an oracle computed
# independently of it (analytic results, a fine RK4 integration, a brute-force
# neighbour search). See docs/verification.md for each oracle, tolerance and the
# numbers measured. Helpers: support/*.hpp (header-only).
set(physics_unit_tests free_fall collision rolling contact_law conservation
    integrator_order neighbor_oracle geometry determinism slab_partition
    displacement_bounds step_sweep wavefront share_balancer counting_sort grain_order
    huge_pages contact_models linear_law oblique_impact rolling_resistance contact_history)
granpipe_test(physics_lammps_laws_test SOURCES lammps_laws_test.cpp LIBS granpipe_engine fmt::fmt
              LABELS integration)
foreach(t ${physics_unit_tests})
  granpipe_test(physics_${t}_test SOURCES ${t}_test.cpp LIBS granpipe_setup granpipe_observe fmt::fmt
                LABELS unit)
endforeach()
granpipe_test(physics_paper_small_test SOURCES paper_small_test.cpp
              LIBS granpipe_setup granpipe_observe fmt::fmt
              LABELS integration)
