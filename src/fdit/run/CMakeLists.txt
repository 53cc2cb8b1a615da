fdit_add_library(run FOLDER fdit/run SOURCES ompl_problem.cpp plan_run.cpp
  PUBLIC fdit_ompl fdit::scene)
