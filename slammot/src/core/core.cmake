target_sources(slammot PRIVATE
  src/core/angles.cpp
  src/core/box3.cpp
  src/core/conversions.cpp
  src/core/iou.cpp
  src/core/object_class.cpp
  src/core/point_cloud.cpp
  src/core/se3.cpp
)
