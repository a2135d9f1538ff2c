# Velodyne HDL-32E: 32 lasers, +10.67 to -30.67 deg at 1.33 deg, ~695k pts/s single return
# (32 x 2172 at 10 Hz), 100 m, +-2 cm (Velodyne HDL-32E data sheet).
name: hdl32e
elevation_deg: [10.670, 9.336, 8.003, 6.669, 5.336, 4.002, 2.669, 1.335, 0.002, -1.332, -2.665, -3.999, -5.333, -6.666, -8.000, -9.333, -10.667, -12.000, -13.334, -14.667, -16.001, -17.335, -18.668, -20.002, -21.335, -22.669, -24.002, -25.336, -26.669, -28.003, -29.336, -30.670]
azimuth_steps: 2172
rotation_rate_hz: 10
min_range_m: 1.0
max_range_m: 100
range_noise_sigma_m: 0.02
dropout_probability: 0.02
mount_height_m: 1.73
