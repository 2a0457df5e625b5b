# Full-scale FAST: the second configuration.
#
# "published" = figures quoted in DESIGN.md §1 (FAST's published design); every other value is
# marked "# estimate: ..." with how it was reached. The tower coordinates, cable size and
# stiffness and the anchor points of FAST are not published: they are estimates throughout.
#
# Units, frames and the loader's rules are those of fast50m.yaml (see its header): every key
# known, every field required except gravity_m_s2, planner.*, devices.*, plant.*, sky.*,
# observing.*, site.x_axis_azimuth_deg and the derived stewart.leg_min_m/leg_max_m; plain finite
# numbers within the allowed ranges.
#
# Geometry check behind the tower height: reflector centre of curvature C = (0, 0, 300) with
# the dish bottom at ground level, focal sphere radius R - F = 0.5389 x 300 = 161.7 m, so the
# feed is at z = 138.3 m at zenith and at z = 300 - 161.7 cos 40° = 176.2 m (rim radius
# 161.7 sin 40° = 103.9 m) at the 40° limit. The cabin frame sits 8.19 m above the feed (the
# Stewart home, scaled) and the high anchors 3.9 m above that: about 188.3 m.
#
# Checked against FAST's published figures (issue 11): cabin about 30 t (cabin.mass_kg +
# stewart.total_mass_kg = 23 + 7 t), six towers on a 600 m circle, focal ratio 0.4611 R with
# R = 300 m, cabin 13 m, cable-robot tilt 0-14° of the 40° (planner.cabin_tilt_fraction). The
# 500 m aperture has no key (the dish's rim does not enter the feed support). The A-B rotator
# (0-26.4°) is not modelled apart: the Stewart platform takes the feed's tilt beyond the
# cabin's, and its limits below are estimates (FAST's cabin Stewart figures are not at hand).

name: fast-full
gravity_m_s2: 9.80665  # standard gravity

towers:
  circle_diameter_m: 600.0  # published: six towers evenly on a 600 m circle
  # estimate: "over 100 m" is published; 220 m keeps the highest anchor (~189.4 m, see the
  # header) 30 m below the tower tops, i.e. a cable rise of ~0.16 over the ~190 m to the
  # nearest tower, as in the 50 m model (2.3 m over 14 m).
  height_m: 220.0
  first_azimuth_deg: 0.0    # convention (DESIGN §2): global X towards tower 1

cable:
  # estimate: FAST's support cables are reported as 46-48 mm steel ropes (issue 11's check
  # list; DESIGN §1 counts the cable size among the unpublished figures): the low end.
  radius_m: 0.023
  # estimate: 46 mm spiral strand, ~77 % metallic fill at 7850 kg/m^3 on pi r^2 = 1.66e-3 m^2.
  mass_per_length_kg_per_m: 10.0
  # estimate: same rule as the 50 m model, rope modulus 100 GPa on pi r^2.
  axial_stiffness_N: 1.66e8
  # estimate: nominal tension at zenith ~ 30 t x g / 6 / sin(rise angle ~13°) ~ 220 kN;
  # T_min ~ a fifth of it, as in the 50 m model (200 N of ~1 kN).
  min_tension_N: 40000.0
  # estimate: ~4.5x nominal as in the 50 m model, about half the ~2 MN breaking load of a
  # 46 mm spiral strand; the winch below holds 1.2 MN.
  max_tension_N: 1.0e6

cabin:
  diameter_m: 13.0       # published: cabin about 13 m across
  # published: cabin about 30 t with everything it carries; estimate: split as 23 t of cabin
  # and A-B rotator plus 7 t of Stewart platform (the 50 m model's 24 % share).
  mass_kg: 23000.0
  cog_m: [0.0, 0.0, 0.637]  # estimate: the 50 m model's 0.049 m scaled 13x
  # estimate: the 50 m model's layout (see fast50m.yaml) scaled 13x: hemisphere radius 6.5 m,
  # neighbouring cables in pairs at azimuths 30, 150, 270 deg, z = 5.85 m (even) / 0.65 m (odd).
  anchors_m:
    - [2.453696, 1.416642, 5.850000]    # cable 0 (tower at 0 deg): azimuth 30 deg, high
    - [5.600949, 3.233709, 0.650000]    # cable 1 (tower at 60 deg): azimuth 30 deg, low
    - [-2.453696, 1.416642, 5.850000]    # cable 2 (tower at 120 deg): azimuth 150 deg, high
    - [-5.600949, 3.233709, 0.650000]    # cable 3 (tower at 180 deg): azimuth 150 deg, low
    - [0.000000, -2.833284, 5.850000]    # cable 4 (tower at 240 deg): azimuth 270 deg, high
    - [0.000000, -6.467418, 0.650000]    # cable 5 (tower at 300 deg): azimuth 270 deg, low

# estimate, the whole section: the 50 m model's platform with every length scaled 13x (the
# cabin-size ratio), so the kinematics (angles, conditioning, mid-stroke home) carry over;
# masses, forces and speeds chosen for a 7 t platform rather than scaled.
stewart:
  total_mass_kg: 7000.0                   # estimate: see cabin.mass_kg
  # estimate: the 50 m model's share of the platform's mass, 2.5 of 37.3 kg, x 187.5
  # (7000 / 37.3); was 2250 kg from that model's former 12 kg.
  moving_mass_kg: 469.0
  # estimate: the 50 m model's (0.015, 0.015, 0.025) scaled by mass x length^2 = 187.5 x 169.
  moving_inertia_kg_m2: [475.0, 475.0, 792.0]
  moving_cog_m: [0.0, 0.0, -0.65]         # estimate: 13x
  leg_mass_kg: 700.0                      # estimate: 6 legs + moving part within the 7 t
  fixed_cog_m: [0.0, 0.0, -1.3]           # estimate: 13x
  base_joint_circle_diameter_m: 9.36      # estimate: 13 x 0.72 m
  platform_joint_circle_diameter_m: 3.64  # estimate: 13 x 0.28 m
  base_pair_separation_deg: 33.0          # estimate: as the 50 m model (DESIGN §3.4)
  platform_pair_separation_deg: 31.0      # estimate: as the 50 m model
  base_pair_azimuth_deg: 0.0              # estimate: as the 50 m model
  base_origin_in_cabin_m: [0.0, 0.0, 0.0] # estimate: as the 50 m model
  base_joint_z_m: -2.125315               # estimate: 13 x the 50 m model's; home at mid-stroke
  platform_joint_z_m: 0.0                 # estimate: as the 50 m model
  actuator_basic_length_m: 1.8993         # estimate: 13 x 0.1461 m
  stroke_m: 3.302                         # estimate: 13 x 0.254 m
  # leg_min_m, leg_max_m: derived, 5.2013 m and 8.5033 m.
  home_position_m: [0.0, 0.0, -8.19]      # estimate: 13 x 0.630 m below the cabin frame
  home_rotation_deg: [0.0, 0.0, 0.0]      # as the 50 m model (DESIGN §3.4)
  # estimate: 13 x 75 mm; far more than the ~100 mm the cable system alone holds (published).
  task_sphere_radius_m: 0.975
  # estimate: the platform undoes ~0.1 m cabin errors at wind-gust rates (~0.1 Hz):
  # 2 pi x 0.1 Hz x 0.1 m ~ 0.06 m/s and 0.04 m/s^2, with margin; tracking is 11.7 mm/s.
  leg_max_speed_m_per_s: 0.15
  leg_max_accel_m_per_s2: 0.5
  # estimate: ~15x the static share of the moving part per leg (2250 kg x g / 6 ~ 3.7 kN).
  leg_max_force_N: 60000.0
  max_joint_angle_deg: 40.0               # estimate: as the 50 m model
  encoder_counts_per_m: 1638400           # estimate: as the 50 m model, 8192 counts per 5 mm
  repeatability_m: 5.0e-5                 # estimate: 0.05 mm for actuators this size

winch:
  drum_diameter_m: 2.0          # estimate: ~43 rope diameters (D/d >= 40 for steel strand)
  # winding_diameter_m: left out, derived: drum + rope diameter (2.046 m), what one turn pays out.
  gear_ratio: 500.0             # estimate: with the torque below, 1.2 MN at the drum
  encoder_pulses_per_rev: 2500  # estimate: as the 50 m model
  max_motor_rpm: 1500.0         # estimate: 3 rpm at the drum, 0.31 m/s of cable
  rated_torque_Nm: 2400.0       # estimate: 2400 N·m x 500 / 1.0 m = 1.2 MN >= max_tension_N
  rated_power_W: 380000.0       # estimate: torque x speed, 2400 N·m x 157 rad/s
  # estimate: cable lengths range ~195-405 m over the workspace, 210 m / (pi x 2 m) = 33
  # turns; 50 with margin.
  max_drum_turns: 50.0

tracker:
  rate_hz: 330.0                     # estimate: as the 50 m model's laser tracker
  # estimate: a laser tracker at 150-300 m range, ~15 µm + 6 µm/m, about 1 mm.
  position_accuracy_m: 1.0e-3
  orientation_accuracy_arcsec: 10.0  # estimate: 6-DOF target at that range

reflector:
  radius_m: 300.0               # published: R = 300 m
  # published: focal length 0.4611 R = 138.3 m (FAST's focal ratio, as issue 11 quotes it;
  # Nan et al. 2011, IJMPD 20, 989); DESIGN §1 rounds it to 0.466.
  focal_ratio: 0.4611
  centre_m: [0.0, 0.0, 300.0]   # estimate: dish bottom at ground level, C at R above it
  max_zenith_deg: 40.0          # published: zenith-angle limit

site:
  latitude_deg: 25.65305556     # published: FAST, 25°39′11″ N (DESIGN §3.6; FAST's site page: 25.647 N)
  longitude_deg: 106.85666667   # published: FAST, 106°51′24″ E (fast.bao.ac.cn: 106.856 E)
  # estimate: the Dawodang depression's floor lies near 840 m and its rim near 1200 m; the
  # focal surface in between, about 1000 m (no surveyed height at hand).
  height_m: 1000.0
  source: "published: FAST, 25°39′11″ N 106°51′24″ E (DESIGN §3.6, fast.bao.ac.cn site page); height an estimate"
  x_axis_azimuth_deg: 90.0      # estimate (convention): global X points east, Y north

# Optional section: the defaults of Config.hpp, written out for the record.
planner:
  theta_min_deg: -30.0
  theta_max_deg: 30.0
  max_theta_step_deg: 2.0
  scan_step_deg: 1.0
  tolerance_deg: 1.0e-4
  enumeration_step_deg: 0.01
  max_condition_number: 1.0e4
  cabin_tilt_fraction: 0.35  # FAST's published split (14 deg of 40), as in fast50m.yaml

# Optional section: the supervisor's thresholds (see fast50m.yaml for the meaning of each).
supervision:
  winch_following_error_limit_m: 0.02  # estimate: the 50 m model's 5 mm, scaled for 1 mm tracking
  # estimate: 10 x the tracker's 1 mm accuracy, so that its noise never looks like a jump.
  tracker_jump_limit_m: 0.01
  cabin_max_accel_m_per_s2: 0.5     # estimate: a 30 t cabin on 600 m of cable
  # estimate: the full-scale cable robot places the cabin to a few decimetres, and the plant's
  # own machine (winding bias, bedding-in over 300 m of rope, towers leaning 0.13 m) puts it
  # about 1 m off at rest on some seeds (measured 1.03 m on seed 1 at bring-up); the platform's
  # 0.975 m task sphere takes out the rest. 1.5 m: the sphere plus the cable robot's decimetres.
  tracker_max_deviation_m: 1.5
  tracker_max_deviation_rad: 0.1
  # estimate: the wind moves the full-scale cabin against its encoder-predicted place by
  # decimetres (the cable system alone errs by about 100 mm, published): measured on the plant
  # over an hour's track of 3C 286 after a 27 m slew (seeds 1-3), the largest change within
  # 5 s is 11-13 mm in 4 m/s wind and 53-66 mm in 8 m/s (the site's maximum). 20 mm/s (100 mm
  # in 5 s) clears that; the 50 m model's 0.5 mm/s scaled by 10 (25 mm) stopped 8 m/s at once.
  tracker_max_deviation_rate_m_per_s: 0.02
  tracker_deviation_window_s: 5.0

# Optional section: the sky model (see fast50m.yaml for the meaning of each field).
sky:
  dut1_s: 0.0                   # not set (IERS Bulletin A)
  polar_motion_x_arcsec: 0.0    # not set (IERS Bulletin A)
  polar_motion_y_arcsec: 0.0
  earth_orientation_source: "not set: DUT1 and polar motion taken as 0"
  wavelength_m: 0.21            # the HI line (21 cm)
  min_sun_separation_deg: 10.0  # estimate: as fast50m.yaml
  # No weather: no refraction. See fast50m.yaml for the weather: block.

# Optional section: the compensation (core/runtime/DeviationFilter.cpp: the analysis).
compensation:
  estimator_bandwidth_hz: 5.0
  # The 50 m model's corner. It lies among this machine's lowest cabin modes (0.1-0.5 Hz),
  # where the cabin loses up to m w_c / 2 of damping through the 469 kg moving platform: the
  # hour does not complete (docs/full-scale.md). Measured on seed 1 in 4 m/s: 0.5 Hz rings at
  # 0.55 Hz in the slew, 2 Hz 72 s into tracking, 5 Hz within a second of preadjusting.
  # No low-pass corner both cancels these modes and keeps them damped; see docs/full-scale.md.
  deviation_filter_hz: 0.5
  # estimate: 2 zeta / w_n of the legs' 10 Hz, zeta 0.7 position loop (the plant's leg servo
  # is an estimate too). With the 0.5 Hz corner it changes nothing measurable (seed 1, 4 m/s:
  # the ringing faults at 731 s with it, at 730 s with the 50 m model's 7.4 ms).
  prediction_lead_s: 0.022

# Optional section: the feed's slews and the path check.
observing:
  # estimate: FAST's cabin moves at up to a few tens of cm/s between sources; 0.1 m/s keeps
  # well inside that for the 30 t cabin on 600 m cables.
  slew_speed_m_per_s: 0.1
  # estimate: 0.1 m/s reached in 10 s, slow against the cabin's 0.12-0.2 Hz modes' period.
  slew_accel_m_per_s2: 0.01
  check_spacing_m: 0.5          # estimate: the 50 m model's 5 cm scaled by 10

# Optional section: commissioning jogs (see fast50m.yaml for the meaning of each key).
jog:
  cable_steps_mm: [0.1, 1, 10, 100]     # estimate: the 50 m model's scaled by 10
  leg_steps_mm: [0.01, 0.1, 1, 10]
  cabin_steps_mm: [1, 10, 100, 500]     # estimate: the 50 m model's scaled by 10
  platform_steps_mm: [0.1, 1, 10, 100]
  cable_max_speed_m_per_s: 0.02         # estimate: far below the winches' 0.31 m/s
  leg_max_speed_m_per_s: 0.01
  cabin_max_speed_m_per_s: 0.0117       # FAST's sidereal tracking speed, 11.7 mm/s
  platform_max_speed_m_per_s: 0.01
  # estimate: gentle against the 0.12-0.2 Hz cabin modes (full speed in several seconds)
  cable_accel_m_per_s2: 0.002
  leg_accel_m_per_s2: 0.01
  cabin_accel_m_per_s2: 0.002
  platform_accel_m_per_s2: 0.01
  deadman_s: 0.3
  leg_margin_mm: 5
  platform_margin_mm: 20
  tension_margin_n: 10000               # estimate: 1 % of T_max, a quarter of T_min
  continuous_range_m: 1.0
  cabin_check_spacing_m: 0.05

# Optional section: the devices (see fast50m.yaml for the meaning of each key).
devices:
  cable_drives:
    implementation: simulator
    channel_max_frequency_hz: 500000  # estimate: as the 50 m model; the motor needs 62.5 kHz
    following_error_limit_pulses: 12500  # estimate: 5 motor turns, 63 mm of cable
    overload_factor: 1.5              # estimate: as the 50 m model
    overload_time_s: 0.5
  stewart_controller:
    implementation: simulator
    update_rate_hz: 1000.0
    following_error_limit_m: 0.005    # estimate: 100x the 0.05 mm repeatability
    overload_factor: 1.0
    overload_time_s: 0.1
    stream_timeout_s: 0.05
    # estimate: measured on the plant (seeds 1-3): a leg whose zero offset puts it on the hard
    # stop stops there within a servo step, and the 2250 kg platform's reaction on it reached
    # 70 kN at 0.02 m/s (above leg_max_force_N, the leg trips), 40 kN at 0.01 m/s and 20 kN at
    # 0.005 m/s, no more than the legs carry otherwise. Homing from mid-stroke takes 330 s.
    homing_speed_m_per_s: 0.005
    address: "192.168.10.20"          # hardware only: placeholder
    port: 5001                        # hardware only: placeholder
  pose_tracker:
    implementation: simulator
    latency_s: 0.01                   # estimate: laser tracker (FAST's total station: 240 ms)
    address: "192.168.10.30"          # hardware only: placeholder
    port: 700                         # hardware only: placeholder
  faults: []

# The simulated world (see fast50m.yaml); the controller never reads it. estimate throughout:
# the 50 m model's values scaled where the size matters, as noted.
plant:
  seed: 1
  errors:
    cable_weight_sigma_fraction: 0.03
    cable_stiffness_sigma_fraction: 0.05
    tower_top_sigma_m: 0.02              # estimate: total-station survey of 100 m towers
    drum_radius_sigma_fraction: 0.001
    cabin_mass_sigma_fraction: 0.02
    cog_offset_sigma_m: 0.1              # estimate: ~13x the 50 m model's
    winch_zero_offset_sigma_m: 0.05      # estimate: homing of km-scale cables
    leg_zero_offset_sigma_m: 1.0e-4
    # --- the machine as built (drawn after the fields above; see PlantParameters::draw) ---
    stewart_joint_sigma_m: 1.0e-3        # estimate: the 50 m model's 0.1 mm scaled ~10x (a 7 t platform)
    base_registration_sigma_m: 1.0e-3    # estimate: as the joints
    base_registration_sigma_deg: 0.01    # estimate: 1 mm over a ~7 m joint circle
    target_registration_sigma_m: 1.0e-3  # estimate: as the base
    target_registration_sigma_deg: 0.01
    # The rope winds on its centre line: drum radius 1.0 m plus the rope radius 0.023 m
    # (cable.radius_m), +2.3 %. One layer: 50 turns of a 46 mm rope on a drum ~2.5 m long (estimate).
    # Tower-top pulley left out as on the 50 m model: with the tower top at the pulley's crown the
    # first-order wrap term cancels; r (beta - sin beta) ~ 1 m x 0.007 = 7 mm at beta ~ 20 deg,
    # varying by r (1 - cos beta) d beta ~ 3 mm over a 3 deg change of departure angle, slowly
    # (estimate: pulley radius ~1 m, D/d ~ 40): absorbed by the outer loop, below the wind's 0.1 m.
    winding_radius_offset_m: 0.023
    winding_radius_bias_sigma_fraction: 0.003   # estimate: as the 50 m model (relative)
    rope_modulus_bias_sigma_fraction: 0.1       # DESIGN §3.10: +-20 % across constructions, 2 sigma
    bedding_in_strain_mean: 2.0e-4              # estimate: pre-stretched strand, as the 50 m model
    bedding_in_strain_sigma: 1.0e-4
    # The commissioning 6-DOF target's seat on the feed platform, used only by the kinematic
    # calibration (m3ctl calibrate-platform), which takes the target's frame for the feed's.
    # estimate: a kinematic nest machined with the feed's mounting flange, half the joint seats'
    # 0.1 mm; 0.005 deg is 0.012 mm over the 0.28 m plate. What it leaves is the calibrated
    # platform's floor: about 0.3' per axis in orientation.
    feed_target_registration_sigma_m: 5.0e-5
    feed_target_registration_sigma_deg: 0.005
  wind:
    mean_speed_m_per_s: 4.0              # DESIGN §3.10: 4-8 m/s at the site
    towards_azimuth_deg: 0.0
    turbulence_intensity: 0.15
    integral_length_scale_m: 340.0       # estimate: IEC 61400-1 Kaimal, 8.1 x 42 m above 60 m
    air_density_kg_per_m3: 1.2
    drag_coefficient: 1.0
    drag_area_m2: 0.0                    # 0: pi r^2 of the 13 m cabin
    centre_of_pressure_height_m: 2.76    # estimate: 4 r / (3 pi) at r = 6.5 m
    # IEC 61400-1 Kaimal spectrum (f^-5/3) as a sum of 14 OU processes (GustSpectrum.hpp);
    # 0: one first-order process per component (f^-2). Same sigma and integral length.
    gust_spectrum: 1
  damping:
    # estimate: the 50 m model's scaled with the critical damping 2 sqrt(k m) of the slowest
    # mode, ~10 kN/m x 30 t against ~250 N/m x 157 kg: 87x.
    cable_chord_Ns_per_m: 13000.0
    angular_Nms_per_rad: 50000.0
  cables:
    modes: 2                             # ~0.25 and 0.5 Hz: 220 kN on 10 kg/m over ~300 m
    structural_damping_ratio: 0.005      # estimate: as the 50 m model's strand
    # EN 1991-1-4 sec. 7.9.2, fig. 7.28: 46 mm at 4-8 m/s is Re 1.2e4-2.5e4 < 2e5: 1.2.
    drag_coefficient: 1.2
  towers:
    # estimate: steel lattice towers of 100-170 m (published) carrying ~200 kN of horizontal
    # cable pull: ~600 t of steel each; 33/140 of it at the top plus a ~20 t pulley house.
    modal_mass_kg: 1.6e5
    # estimate: lattice towers of 100-170 m ring at 0.5-1 Hz in first bending: 0.6 Hz,
    # k = 2.3e6 N/m, ~9 cm at the top under ~200 kN.
    natural_frequency_hz: 0.6
    damping_ratio: 0.01                  # EN 1991-1-4 Annex F, table F.2, as the 50 m model
  winch_servo:
    natural_frequency_hz: 3.0            # estimate: slower loop of a 380 kW drive
    damping_ratio: 0.8
    peak_torque_factor: 2.0              # estimate: large drives have less peak reserve
    inertia_at_motor_kg_m2: 3.0          # estimate: rotor of a 380 kW motor plus the drum
  leg_servo:
    natural_frequency_hz: 10.0           # estimate: 7 t platform
    damping_ratio: 0.7
  timing:
    step_s: 0.001
    substeps: 2
    reference_extrapolation_s: 0.05
  tracker:
    position_noise_m: 1.0e-3             # as tracker.position_accuracy_m
    orientation_noise_arcsec: 10.0       # as tracker.orientation_accuracy_arcsec
    latency_s: 0.01                      # as devices.pose_tracker.latency_s
    dropout_probability: 0.001
    beam_break_rate_per_s: 0.0
    beam_break_duration_s: 0.5
    reacquire_s: 1.0
    # Maximum permissible error U_xyz = 15 um + 6 um/m (Leica AT901 data sheet), ~1 mm at the
    # ~150 m from the dish bottom to the cabin; sigma U / 2 per axis, slow (estimate: 300 s).
    systematic_mpe_constant_m: 15.0e-6
    systematic_mpe_per_m: 6.0e-6
    systematic_time_constant_s: 300.0
    orientation_systematic_arcsec: 10.0  # estimate: as orientation_noise_arcsec
    latency_jitter_s: 0.002              # estimate: uniform 0-2 ms on top of latency_s
    clock_rate_sigma_ppm: 20.0           # estimate: an uncompensated crystal
    clock_offset_s: 0.0005               # estimate: after synchronisation
    timestamp_jitter_s: 2.0e-5
    station_x_m: 10.0                    # estimate: near the dish bottom, off the focal axis
    station_y_m: -10.0
    station_z_m: 1.0
    beam_clearance_m: 0.028              # rope radius 23 mm + 5 mm (estimate)
