# Velodyne HDL-64E S3 at 10 Hz (the default sensor, KITTI's).
# Vertical table: ros-drivers/velodyne velodyne_pointcloud/params/64e_s3-xiesc.yaml
# (vert_correction in rad, converted to degrees, sorted top to bottom): upper block ~1/3 deg,
# lower block ~1/2 deg. 2048 firings per revolution (1.3 Mpts/s / 64 / 10 Hz ~ 2030).
name: hdl64e
elevation_deg: [1.960, 1.562, 1.293, 0.895, 0.591, 0.204, -0.089, -0.452, -0.756, -1.143, -1.459, -1.810, -2.091, -2.488, -2.792, -3.119, -3.469, -3.819, -4.157, -4.530, -4.809, -5.135, -5.483, -5.889, -6.190, -6.560, -6.849, -7.230, -7.552, -7.943, -8.219, -8.563, -8.775, -9.300, -9.744, -10.176, -10.754, -11.295, -11.913, -12.294, -12.830, -13.163, -13.806, -14.291, -14.927, -15.385, -15.906, -16.274, -16.801, -17.368, -17.964, -18.429, -18.923, -19.247, -19.892, -20.429, -21.064, -21.491, -21.976, -22.358, -22.966, -23.549, -24.147, -24.555]
azimuth_steps: 2048
rotation_rate_hz: 10
min_range_m: 0.9
max_range_m: 120
range_noise_sigma_m: 0.02
dropout_probability: 0.02
mount_height_m: 1.73
