slammot_add_test(NAME test_eval
  SOURCES
    clear_mot_test.cpp
    hota_test.cpp
    hungarian_test.cpp
    kitti_reference_test.cpp
    kitti_table_test.cpp
    object_errors_test.cpp
    tracking_file_test.cpp
    seqmap_check_test.cpp
    trajectory_error_test.cpp
  LIBS slammot_eval
  LABELS unit)
