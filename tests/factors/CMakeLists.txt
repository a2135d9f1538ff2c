# The cost functions of slammot/factors: GradientChecker against the analytic Jacobians.
slammot_add_test(NAME test_factors
  SOURCES
    max_mixture_factor_test.cpp
    motion_factors_test.cpp
    se3_factors_test.cpp
  LIBS slammot)
