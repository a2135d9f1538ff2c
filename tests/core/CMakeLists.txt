slammot_add_test(NAME test_core
  SOURCES
    box3_test.cpp
    conversions_test.cpp
    iou_test.cpp
    se3_test.cpp
    purity_test.cpp
  LIBS slammot)
