slammot_add_test(NAME test_tracking
  SOURCES
    ab3dmot_test.cpp
    confidence_test.cpp
    constant_velocity_test.cpp
    ctrv_test.cpp
    duplicate_tracks_test.cpp
    fixed_lag_output_test.cpp
    curved_motion_test.cpp
    hungarian_test.cpp
    object_window_test.cpp
    prediction_gate_test.cpp
    reacquisition_test.cpp
    tracker_test.cpp
  LIBS slammot)
