# The core stages, one library each, in data-flow order: scene -> plan -> trace -> bench.
# Nothing here draws; viz/ reads what these produce. They are what `cmake --install` installs.
set(FDIT_INSTALL ON)
add_subdirectory(fdit/common)    # errors with file:line, output files, RNG, YAML access
add_subdirectory(fdit/process)   # own path, child processes (time-outs, a pool), shell quoting
add_subdirectory(fdit/plan_protocol)  # `fdit plan` as a child: its command line, its result line
if(NOT FDIT_WEB)  # the web page reads traces; it never plans
  add_subdirectory(fdit/nn)      # exact k-NN / r-NN under Euclidean and ellipsoidal metrics
  add_subdirectory(fdit/force)   # Coulomb force, ellipsoid shaping, k(q) and r(q)
endif()
add_subdirectory(fdit/validity)  # the StateChecker seam, box worlds, motion checks
add_subdirectory(fdit/robot)     # URDF model, forward kinematics, FCL collision checks
add_subdirectory(fdit/scene)     # scene files: model, generators, reading, writing, checkers
add_subdirectory(fdit/trace)     # trace records (records/: types, observer seam, schema); trace files
if(NOT FDIT_WEB)  # (the web page reads traces; it never plans)
  add_subdirectory(fdit/planners)  # the EIT*-style core, FDIT*, OMPL baselines, registry
  add_subdirectory(fdit/run)     # one planning run: scene -> OMPL problem -> planner -> result
  add_subdirectory(fdit/bench)   # benchmark records, medians, intervals, tables
endif()
