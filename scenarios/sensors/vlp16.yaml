# Velodyne VLP-16 (Puck): 16 lasers, +-15 deg at 2 deg, 0.2 deg at 10 Hz, 100 m, +-3 cm
# (Velodyne VLP-16 data sheet).
name: vlp16
elevation_deg: [15.000, 13.000, 11.000, 9.000, 7.000, 5.000, 3.000, 1.000, -1.000, -3.000, -5.000, -7.000, -9.000, -11.000, -13.000, -15.000]
azimuth_steps: 1800
rotation_rate_hz: 10
min_range_m: 0.5
max_range_m: 100
range_noise_sigma_m: 0.03
dropout_probability: 0.02
mount_height_m: 1.73
