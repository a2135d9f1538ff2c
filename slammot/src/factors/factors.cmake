# Factors area of the core: the Ceres cost functions (pose_graph_3d idiom, derivations in the
# headers), the ego pose block and the SE(3) pose error they share.
target_sources(slammot PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/ego_pose_block.cpp
  ${CMAKE_CURRENT_LIST_DIR}/marginal_prior_factor.cpp
  ${CMAKE_CURRENT_LIST_DIR}/max_mixture_perception_factor.cpp
  ${CMAKE_CURRENT_LIST_DIR}/pose_error.cpp
)
