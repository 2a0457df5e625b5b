# FAST 50 m model: the paper's 1:10 field model of the feed support (the default configuration).
#
# Sources: "paper" = Duan, Qiu, Bao, Du 2014 (shared/reference), "DESIGN" = DESIGN.md §1–3;
# "estimate" marks a value neither gives, with how it was reached.
#
# Units: SI (m, kg, N, s); a key whose value is not in SI names its unit (_deg, _arcsec, _rpm,
# _hz). Frames (DESIGN §2): global frame on the axis of the tower circle at ground level, Z up,
# X towards tower 1; cabin frame at the centre of the cabin's bottom face, Z along its axis.
#
# Rules of the loader (core/config/ConfigLoader.cpp, ranges in ConfigSchema.cpp):
#  - Every key must be known: a misspelt key is refused with its line, not ignored.
#  - Required: every field of every section below, except the following which may be left out:
#      gravity_m_s2                    default 9.80665 (standard gravity)
#      planner.*                       defaults of core/config/Config.hpp (whole section optional)
#      supervision.*                   defaults of core/config/Config.hpp (whole section optional)
#      stewart.leg_min_m, leg_max_m    derived together when both are left out:
#                                      leg_min = actuator_basic_length + stroke,
#                                      leg_max = leg_min + stroke
#      devices.*                       defaults of core/config/Config.hpp (whole section optional)
#      site.x_axis_azimuth_deg         default 90 (global X east, Y north)
#      sky.*                           defaults of core/config/Config.hpp (whole section optional);
#                                      sky.weather optional, but all three of its fields or none
#      observing.*                     defaults of core/config/Config.hpp (whole section optional)
#      jog.*                           defaults of core/config/Config.hpp (whole section optional)
#      compensation.*                  defaults of core/config/Config.hpp (whole section optional)
#      winch.winding_diameter_m        derived: drum_diameter_m + 2 cable.radius_m
#      plant.*                         defaults of drivers/sim/plant/PlantSettings.hpp
#  - Each number has an allowed range (masses > 0, 0 < focal_ratio < 1, ...) and the file must
#    be consistent: min_tension < max_tension ≤ what the winch holds, moving mass < total mass,
#    anchors within the cabin, towers above and around the focal surface, theta_min < theta_max,
#    sky.wavelength_m > 100 µm (radio refraction only).
#  - Numbers must be plain (no quotes), finite; lists have exactly the stated length.
# Derived by the loader, never given: the tower tops (global frame), at azimuth
# first_azimuth_deg + 60 i, radius circle_diameter_m / 2, height height_m.
# The plant section and devices.faults describe the simulated world; the core's loader accepts
# them without reading them (the controller never sees them), drivers/sim/SimSettingsLoader
# reads them with the same rules.

name: fast50m
gravity_m_s2: 9.80665  # standard gravity

towers:
  circle_diameter_m: 50.0  # paper / DESIGN §1: six towers evenly on a 50 m circle
  height_m: 21.0           # paper / DESIGN §1: cable exit points 21 m above ground
  first_azimuth_deg: 0.0   # DESIGN §2: global X towards tower 1; towers every 60 deg CCW

cable:
  radius_m: 0.00521                # paper / DESIGN §1: multi-strand steel, radius 0.521 cm
  mass_per_length_kg_per_m: 0.14   # paper / DESIGN §1
  # estimate: rope modulus 100 GPa on the full section pi r^2 = 8.53e-5 m^2 gives 8.5e6 N;
  # DESIGN §3.10 (stretch about 3 mm at 1 kN over 25 m) gives about 8.3e6 N.
  axial_stiffness_N: 8.5e6
  min_tension_N: 200.0     # estimate: slack margin, about a fifth of the ~1 kN nominal tension
  # estimate: 23.8 N·m x 60 / 0.2 m = 7.1 kN at the drum, derated to 5 kN.
  max_tension_N: 5000.0

cabin:
  diameter_m: 1.0            # paper / DESIGN §1: hemisphere 1.0 m across
  mass_kg: 120.0             # paper / DESIGN §1
  cog_m: [0.0, 0.0, 0.049]   # paper / DESIGN §1: 4.9 cm above the centre of the bottom face
  # Where cable k (k = 0..5, tower at azimuth 60k deg) joins the cabin, cabin frame.
  # Found by the workspace study `m3ctl workspace --search-anchors --zenith-step 20
  # --azimuth-step 60 --path-spacing 1.0` (852 layouts x 24 targets: focal surface to 40 deg
  # zenith, the paper's arc and line). Anchors on the 0.5 m hemisphere.
  # Chosen: the "threefold" family, neighbouring cables in pairs meeting the cabin one above
  # the other at azimuths 30, 150 and 270 deg, the even cable high (z = 0.45 m), the odd one
  # low (z = 0.05 m): with cabin_tilt_fraction 0.35 every target feasible (also on the finer
  # 5 deg x 7.5 deg grid of tests/core/workspace_test.cpp), worst cond(A) about 8.5. The best
  # layout mirror-symmetric about the XZ plane (towers at 30 + 60k deg) reaches only 74 of 108
  # targets with worst cond(A) near 1000; with a tower on the mirror plane every
  # mirror-symmetric layout is singular at theta = 0 (four symmetric unknowns against three
  # symmetric equations).
  anchors_m:
    - [0.188746, 0.108972, 0.450000]    # cable 0 (tower at 0 deg): azimuth 30 deg, high
    - [0.430842, 0.248747, 0.050000]    # cable 1 (tower at 60 deg): azimuth 30 deg, low
    - [-0.188746, 0.108972, 0.450000]    # cable 2 (tower at 120 deg): azimuth 150 deg, high
    - [-0.430842, 0.248747, 0.050000]    # cable 3 (tower at 180 deg): azimuth 150 deg, low
    - [0.000000, -0.217945, 0.450000]    # cable 4 (tower at 240 deg): azimuth 270 deg, high
    - [0.000000, -0.497494, 0.050000]    # cable 5 (tower at 300 deg): azimuth 270 deg, low

stewart:
  total_mass_kg: 37.3                     # paper / DESIGN §1: whole platform, carried by the cabin
  # estimate: of the 37.3 kg, six cylinders take 6 x 5.5 = 33 kg (paper); the rest is the
  # feed platform with the feed (2.5 kg, a 280 mm plate) and the base frame (1.8 kg).
  moving_mass_kg: 2.5
  moving_inertia_kg_m2: [0.015, 0.015, 0.025]  # estimate: plate of 2.5 kg, 0.14 m radius
  moving_cog_m: [0.0, 0.0, -0.02]         # estimate: platform frame, just below the joint plane
  leg_mass_kg: 5.5                        # paper: TN-series cylinder, total mass 5.5 kg
  # estimate: legs (their middle at about z = -0.40 m at home) and base frame (z = -0.16 m)
  fixed_cog_m: [0.0, 0.0, -0.39]
  base_joint_circle_diameter_m: 0.72      # paper / DESIGN §1: universal joints on 720 mm
  platform_joint_circle_diameter_m: 0.28  # paper / DESIGN §1: spherical joints on 280 mm
  base_pair_separation_deg: 33.0          # DESIGN §3.4 reading of the paper's 87 deg
  platform_pair_separation_deg: 31.0      # paper / DESIGN §3.4
  base_pair_azimuth_deg: 0.0              # estimate (Config.hpp): first base pair on base-frame X
  base_origin_in_cabin_m: [0.0, 0.0, 0.0] # estimate (Config.hpp): base frame = cabin frame
  # DESIGN §3.4: home at mid-stroke. Legs span 0.245355 m horizontally (joints 28 deg apart on
  # the 0.36 m and 0.14 m radii), mid-stroke 0.5271 m, so 0.466514 m vertically: -0.630 + 0.466514.
  base_joint_z_m: -0.163486
  platform_joint_z_m: 0.0                 # estimate (Config.hpp): joints in the platform's plane
  actuator_basic_length_m: 0.1461         # paper / DESIGN §1: basic length 146.1 mm
  stroke_m: 0.254                         # paper / DESIGN §1: stroke 254 mm
  # leg_min_m, leg_max_m: derived, 0.4001 m and 0.6541 m (joint to joint).
  home_position_m: [0.0, 0.0, -0.630]     # paper / DESIGN §3.4: 630 mm below the cabin frame
  home_rotation_deg: [0.0, 0.0, 0.0]      # DESIGN §3.4: the paper's 31 deg read as a frame offset
  task_sphere_radius_m: 0.075             # paper / DESIGN §1: task space, sphere of 75 mm
  leg_max_speed_m_per_s: 0.305            # paper / DESIGN §1
  leg_max_accel_m_per_s2: 7.7             # paper / DESIGN §1
  leg_max_force_N: 2670.0                 # paper / DESIGN §1
  max_joint_angle_deg: 40.0               # estimate (Config.hpp): joint cone half-angle
  encoder_counts_per_m: 1638400           # paper / DESIGN §1: 8192 counts per 5 mm
  repeatability_m: 1.3e-5                 # paper / DESIGN §1: +-0.013 mm

winch:
  drum_diameter_m: 0.4         # paper / DESIGN §1
  # winding_diameter_m: left out, derived: drum + rope diameter (0.41042 m), the rope's pitch
  # diameter, what one turn pays out (the paper's 0.4 m is the bare drum).
  gear_ratio: 60.0             # paper / DESIGN §1: cycloidal reducer 1:60
  encoder_pulses_per_rev: 2500 # paper / DESIGN §1
  max_motor_rpm: 2000.0        # paper / DESIGN §1
  rated_torque_Nm: 23.8        # paper / DESIGN §1
  rated_power_W: 5000.0        # paper / DESIGN §1
  max_drum_turns: 20.0         # paper / DESIGN §1: at most 20 turns (25 m of cable)

tracker:
  rate_hz: 330.0                    # paper / DESIGN §1
  position_accuracy_m: 5.0e-6       # paper / DESIGN §1: 5 µm
  orientation_accuracy_arcsec: 3.0  # paper / DESIGN §1: 3 arc-seconds

reflector:
  radius_m: 30.0                # FAST's R = 300 m scaled 1:10 (DESIGN §1)
  focal_ratio: 0.466            # DESIGN §1: F = 0.466 R, focal sphere radius 16.02 m
  centre_m: [0.0, 0.0, 30.0]    # estimate: dish bottom at ground level, centre of curvature R above
  max_zenith_deg: 40.0          # DESIGN §1: zenith-angle limit

# Where the 50 m model stands: the paper's experiment was made on Xidian University's field
# model in Xi'an, so the sky is computed for that site (not FAST's).
site:
  # estimate: Xidian University's South (Chang'an) campus, Xifeng Road, Chang'an District,
  # Xi'an, read from map coordinates of the campus centre as remembered (no survey at hand;
  # the model's exact spot on campus is not published): good to about 0.01 deg (1 km), which
  # moves a source's az/el by about as much -- far below the 40 deg limit's concern, but redo it
  # from a survey before pointing a real feed.
  latitude_deg: 34.1235
  longitude_deg: 108.8376
  height_m: 430.0               # estimate: the Chang'an plain south of Xi'an lies at 400-450 m
  source: "estimate: Xidian University South (Chang'an) campus, Xi'an, campus centre from map coordinates; about 1 km uncertain"
  x_axis_azimuth_deg: 90.0      # estimate (convention): global X points east, Y north

# Optional section: these are the defaults of Config.hpp, written out for the record.
planner:
  theta_min_deg: -30.0          # bracket the theta search never leaves
  theta_max_deg: 30.0
  max_theta_step_deg: 2.0       # continuity bound between consecutive via points
  scan_step_deg: 1.0            # coarse scan that brackets the optimum
  tolerance_deg: 1.0e-4         # NLopt x tolerance
  enumeration_step_deg: 0.01    # the paper's baseline grid (DESIGN §3.3)
  max_condition_number: 1.0e4   # cond(A) above this is refused as near-singular
  # Share of the feed's tilt taken by the cabin; the platform takes the rest. 0.35 is FAST's
  # published split (cable robot 0-14 deg, A-B rotator 0-26.4 deg at the 40 deg zenith limit).
  # The workspace study found the whole focal surface feasible at 0.35 (at 0.5 the rim at
  # 40 deg zenith needs tensions below T_min at some azimuths).
  cabin_tilt_fraction: 0.35

# Optional section: what the supervisor calls a fault beyond the devices' own alarms
# (core/runtime/SafetyLimits, DeviceMonitor, TrackerConsistency). Defaults of Config.hpp.
supervision:
  # estimate: a servo following pulses at the winches' few mm/s lags by a fraction of a
  # millimetre (no fault-free scenario of the test suite trips 5 mm); well inside the drive's
  # own 105 mm alarm, so a lying encoder (10 mm bias) or a winch that stops is seen.
  winch_following_error_limit_m: 0.005
  # estimate: after a run of outliers, a tracker sample is taken as the cabin's real motion only
  # within 2 mm of the prediction (400 x the tracker's 5 µm): larger steps are never followed,
  # and a smaller one costs the feed at most that, inside the 5 mm a single fault may cost.
  tracker_jump_limit_m: 0.002
  cabin_max_accel_m_per_s2: 1.0   # estimate: the cabin's vibration peaks far below (µm at Hz)
  # estimate: the paper's cabin erred by up to 5 cm from its plan (Fig. 6); the simulated
  # plant's own differences give 3-25 mm and 2.4 deg of twist. Bounds with margin over both.
  tracker_max_deviation_m: 0.08
  tracker_max_deviation_rad: 0.1
  # estimate: that deviation changes with the cabin's place on the path, 5 cm over the
  # 1257 s arc (0.04 mm/s), with the wind, and when the platform moves its own weight: measured
  # on the simulated plant, its largest change within 4 s is 0.05 mm with the preadjustment,
  # 0.19 mm in 8 m/s wind, 1.2 mm when the platform takes up the line's 11 mm initial error at
  # full speed (no preadjustment). 0.5 mm/s over 4 s (2 mm) clears all of them; a drift
  # faster than 0.5 mm/s is seen, a 1 mm/s drift after about 2 s.
  tracker_max_deviation_rate_m_per_s: 0.0005
  tracker_deviation_window_s: 4.0

# Optional section: the sky model (core/sky). Earth orientation from IERS Bulletin A when known;
# left at 0, DUT1 costs up to 0.9 s of hour angle (13.5″ cos δ), more than FAST's 8″ budget.
sky:
  dut1_s: 0.0                   # not set (IERS Bulletin A gives it weekly)
  polar_motion_x_arcsec: 0.0    # not set (IERS Bulletin A)
  polar_motion_y_arcsec: 0.0
  earth_orientation_source: "not set: DUT1 and polar motion taken as 0"
  wavelength_m: 0.21            # the HI line (21 cm); > 100 µm, so ERFA's radio refraction
  # estimate: no closer to the Sun than 10 deg; a spherical dish's far sidelobes and the
  # feed cabin's heating make closer pointing unwise (no published figure for the model).
  min_sun_separation_deg: 10.0
  # No weather: no refraction (about 1′ at 40 deg zenith), and every output says so. Give
  # the surface weather to apply the radio refraction, all three or none:
  #   weather:
  #     pressure_hpa: 960.0
  #     temperature_c: 15.0
  #     relative_humidity: 0.6

# Optional section: how the platform cancels the cabin's motion (core/runtime/CabinEstimator.hpp,
# DeviationFilter.cpp: the analysis). Defaults of Config.hpp.
compensation:
  # The tracker filter's pole frequency: at 5 Hz it follows the cabin's swing (1 % lag at 1 Hz)
  # while its prediction's noise stays below the tracker's own (CabinEstimator.hpp).
  estimator_bandwidth_hz: 5.0
  # The compensation's bandwidth: the low-pass on the cabin's deviation from its plan. Bounded by
  # the platform's reaction on the cabin: near the corner the cabin's modes lose m w_c / 2 of
  # damping (m about 19 kg moving): 30 N s/m at 0.5 Hz, below the modes' tens of N s/m; with
  # no filter the cabin and legs ring up at 6.7 Hz within a second (measured). Below the corner
  # the feed keeps 2 f / f_c of a cabin motion at frequency f.
  deviation_filter_hz: 0.5
  # estimate: the legs' response delay, 2 zeta / w_n of a 30 Hz, zeta 0.7 position loop (the
  # motion controller's tuning is not published); the tracker's latency is the estimator's, from
  # the samples' time stamps.
  prediction_lead_s: 0.0074

# Optional section: the feed's slews between observations and the path check.
observing:
  # estimate: the paper tracks at 5 mm/s; a slew four times faster stays within what the
  # winches give (0.35 m/s of cable) with a wide margin for the sagging cables' dynamics.
  slew_speed_m_per_s: 0.02
  # estimate: 0.02 m/s reached in 4 s, gentle on the cabin's 1.1-12.7 Hz modes.
  slew_accel_m_per_s2: 0.005
  check_spacing_m: 0.05         # estimate: 5 cm, ten times the 5 mm coarse via-point step

# Optional section: commissioning jogs (the core's Jog*: each cable, each leg, the cabin and the
# platform in Cartesian axes, only in the homed state). Every key has a default (Config.hpp).
jog:
  # Increment steps offered per kind, mm, ascending; a request may ask any step up to the last.
  # 0.01 mm is about one winch pulse (8.4 µm of cable) and 16 leg counts (0.6 µm each).
  cable_steps_mm: [0.01, 0.1, 1, 10]
  leg_steps_mm: [0.01, 0.1, 1, 10]
  cabin_steps_mm: [0.1, 1, 10, 50]
  platform_steps_mm: [0.01, 0.1, 1, 10]
  # Fastest continuous jog per kind, m/s. A request's speed is a fraction (0, 1] of it, any
  # double: the console maps its control onto the fraction (e.g. squared, so the slow end is
  # fine); 0.001 of 10 mm/s is 10 µm/s. Far below the winches' 0.35 m/s and the legs' 0.305 m/s:
  # a commissioning engineer watches the machine, and the cabin's 1.1-12.7 Hz modes stay quiet.
  cable_max_speed_m_per_s: 0.01
  leg_max_speed_m_per_s: 0.01
  cabin_max_speed_m_per_s: 0.005     # the paper's tracking speed
  platform_max_speed_m_per_s: 0.01
  # Acceleration of the jogs' time laws, m/s^2 (speed ramps; peaks of the increments' min-jerk
  # law): full speed in about 0.5-1 s, no velocity step to ring the cabin.
  cable_accel_m_per_s2: 0.01
  leg_accel_m_per_s2: 0.02
  cabin_accel_m_per_s2: 0.005
  platform_accel_m_per_s2: 0.02
  # A continuous jog must be renewed by its client at least this often, s, or the core stops
  # it: a frozen console or a lost connection stops the motion (about 100 cycles at 330 Hz).
  deadman_s: 0.3
  # Soft limits, inside the hard ones the supervisor trips at: leg strokes less this (mm, on
  # top of the supervisor's 1 mm command margin), the 75 mm task sphere less this (mm), the
  # tension window [200, 5000] N narrowed by this at both ends (N).
  leg_margin_mm: 2
  platform_margin_mm: 2
  tension_margin_n: 50
  # A continuous cable or cabin jog is checked this far ahead (m) when pressed (statics and
  # planner along its way, between cycles); it stops there and is pressed again.
  continuous_range_m: 0.1
  # Spacing of the planner + statics checks along a continuous cabin jog (m).
  cabin_check_spacing_m: 0.005

# Optional section: which implementation serves each device (simulator or hardware; the
# simulators are the default) and the devices' own parameters. Defaults of Config.hpp.
devices:
  cable_drives:              # pulse distribution card + six Panasonic MHDA drives (paper)
    implementation: simulator
    # estimate: the paper's own card (EISA) is not specified; 500 kHz is common for pulse
    # cards. The motor needs 2000 rpm x 2500 / 60 = 83.3 kHz at most.
    channel_max_frequency_hz: 500000
    # estimate: drive's position-deviation alarm, 5 motor turns = 105 mm of cable.
    following_error_limit_pulses: 12500
    overload_factor: 1.5     # estimate: alarm above 1.5 x 23.8 N·m (10.7 kN of cable) ...
    overload_time_s: 0.5     # estimate: ... sustained for 0.5 s
    watchdog_s: 0.01         # estimate: three 330 Hz cycles without an answer or fresh counts
  stewart_controller:        # MEI/SynqNet network motion controller (paper)
    implementation: simulator
    update_rate_hz: 1000.0            # estimate: paper: "update rate user programmable"
    following_error_limit_m: 0.002    # estimate: 150x the 0.013 mm repeatability
    overload_factor: 1.0              # estimate: alarm above leg_max_force_N (2670 N) ...
    overload_time_s: 0.1              # estimate: ... sustained for 0.1 s
    stream_timeout_s: 0.05            # estimate: 50 missed updates: hold and flag
    homing_speed_m_per_s: 0.02        # estimate: slow approach to the retracted end switch
    watchdog_s: 0.01                  # estimate: three 330 Hz cycles, as the cable drives
    address: "192.168.10.20"          # hardware only: placeholder
    port: 5001                        # hardware only: placeholder
  pose_tracker:              # API Tracker3 with 6-DOF target (paper); rate, accuracy: tracker:
    implementation: simulator
    latency_s: 0.004                  # estimate: "far smaller than 240 ms but not zero" (DESIGN)
    # estimate: 16 samples; shorter gaps (lost samples, a lock lost for a moment) are ridden
    # through on the estimator's prediction, longer ones hold the machine.
    watchdog_s: 0.05
    address: "192.168.10.30"          # hardware only: placeholder
    port: 700                         # hardware only: placeholder
  # Optional: faults the simulators inject (drivers/sim/FaultInjection.hpp), e.g.
  # faults:
  #   - {device: pose_tracker, mode: beam_break, start_s: 30.0, duration_s: 2.0}
  #   - {device: cable_drives, channel: 2, mode: stuck, start_s: 60.0}
  # Modes: off, stuck, garbage (garbage: nan | out_of_range), wrong (bias, drift_per_s),
  # delayed (delay_s), intermittent (drop_fraction), winch_fault, leg_overload (force_N),
  # beam_break. channel: 0-5 or left out for all; duration_s left out: until cleared.
  faults: []

# The simulated world (drivers/sim): how the machine differs from the nominal model above,
# wind, damping, the drives' servo loops, the time step and the tracker's true behaviour.
# The controller never reads this section. Every field may be left out (defaults of
# drivers/sim/plant/PlantSettings.hpp and drivers/sim/SimSettings.hpp).
plant:
  seed: 1          # draws the machine's differences (0: exactly the nominal machine)
  errors:          # standard deviations (DESIGN §3.10 magnitudes)
    cable_weight_sigma_fraction: 0.03
    cable_stiffness_sigma_fraction: 0.05
    tower_top_sigma_m: 0.01              # survey error, per axis
    drum_radius_sigma_fraction: 0.001
    cabin_mass_sigma_fraction: 0.02
    cog_offset_sigma_m: 0.01
    winch_zero_offset_sigma_m: 0.01      # cable length at encoder zero (homing error)
    leg_zero_offset_sigma_m: 5.0e-5
    # --- the machine as built (drawn after the fields above; see PlantParameters::draw) ---
    stewart_joint_sigma_m: 1.0e-4        # estimate: machining and assembly of the joint seats, 0.1 mm per axis
    base_registration_sigma_m: 1.0e-4    # estimate: base frame in the cabin frame as surveyed, 0.1 mm
    base_registration_sigma_deg: 0.01    # estimate: 0.1 mm over the 0.72 m joint circle is ~0.01 deg
    target_registration_sigma_m: 1.0e-4  # estimate: the 6-DOF target's seat on the cabin, as the base
    target_registration_sigma_deg: 0.01
    # The rope winds on its centre line: bare drum radius 0.200 m plus the rope radius 0.00521 m
    # (cable.radius_m) = 0.2052 m, +2.6 % on the bare drum; the controller pays out on that pitch
    # diameter too (winch.winding_diameter_m, derived), so what it does not know is the bias and
    # the spread below. One grooved layer: at most 20 turns (winch.max_drum_turns),
    # so no layer steps. Tower-top pulley left out: with the tower top at the pulley's crown, the
    # rope's arc on the pulley and the shift of its tangent point cancel to first order; what remains
    # is r (beta - sin beta), 0.7 mm at r = 0.1 m (estimate: D/d ~ 20 for the 10.4 mm rope) and a
    # departure angle beta ~ 20 deg, varying by r (1 - cos beta) d beta ~ 0.3 mm over the arc's +-3 deg.
    winding_radius_offset_m: 0.00521
    # estimate: rope diameter tolerance +0..+5 % (EN 12385-4 class, 0.26 mm on the radius), groove
    # depth against where the 0.4 m is measured and flattening under tension (1-2 % of d): about
    # 0.6 mm on 0.205 m, shared by the six winches of one rope batch and one drum drawing.
    winding_radius_bias_sigma_fraction: 0.003
    # A rope's effective modulus is known to about +-20 % across constructions (DESIGN §3.10):
    # taken as 2 sigma of a bias shared by the six cables (one rope batch).
    rope_modulus_bias_sigma_fraction: 0.1
    # estimate: pre-stretched strand (loaded to ~45 % of its breaking strength at the works, which
    # removes the constructional elongation: Randers Reb, "Pre-stretching") against 0.1-0.25 % for
    # new strand that is not (DESIGN §3.10); the residual permanent strain since the lengths were
    # calibrated taken as 0.02 % +- 0.01 % per cable (7 mm on a 35 m cable).
    bedding_in_strain_mean: 2.0e-4
    bedding_in_strain_sigma: 1.0e-4
    # The commissioning 6-DOF target's seat on the feed platform, used only by the kinematic
    # calibration (m3ctl calibrate-platform), which takes the target's frame for the feed's.
    # estimate: a kinematic nest machined with the feed's mounting flange, half the joint seats'
    # 0.1 mm; 0.005 deg is 0.012 mm over the 0.28 m plate. What it leaves is the calibrated
    # platform's floor: about 0.3' per axis in orientation.
    feed_target_registration_sigma_m: 5.0e-5
    feed_target_registration_sigma_deg: 0.005
  wind:
    mean_speed_m_per_s: 1.2              # paper: "about 1.2 m/s" during the 50 m experiment
    towards_azimuth_deg: 0.0
    turbulence_intensity: 0.15
    integral_length_scale_m: 85.0        # estimate: IEC 61400-1 Kaimal at 15 m
    air_density_kg_per_m3: 1.225
    drag_coefficient: 1.0                # estimate: 0.7 N at 1.2 m/s on the 1 m hemisphere
    drag_area_m2: 0.0                    # 0: pi r^2 of the cabin
    centre_of_pressure_height_m: 0.212   # estimate: 4 r / (3 pi)
    # IEC 61400-1 Kaimal spectrum (f^-5/3) as a sum of 14 OU processes (GustSpectrum.hpp);
    # 0: one first-order process per component (f^-2). Same sigma and integral length.
    gust_spectrum: 1
  damping:
    cable_chord_Ns_per_m: 150.0          # estimate: ~1 % of critical in the slowest mode
    angular_Nms_per_rad: 2.0
  cables:          # transverse string modes on the catenaries (CableModes.hpp)
    modes: 2                             # first two per direction: 1.76 and 3.5 Hz at the zenith
    # estimate: steel spiral strand at small amplitude, 0.1-1 % of critical; the drag's
    # aerodynamic damping comes on top.
    structural_damping_ratio: 0.005
    # EN 1991-1-4 sec. 7.9.2, fig. 7.28: circular cylinder below Re = 2e5 (10 mm at 1-8 m/s:
    # Re 700-5600), c_f,0 = 1.2.
    drag_coefficient: 1.2
  towers:          # first bending mode of each tower top, horizontal (TowerCompliance.hpp)
    # estimate: a 21 m steel lattice mast of about 2 t for a 1-3 kN pulley load; cantilever
    # modal mass 33/140 of the shaft at the top, plus a ~100 kg pulley head: ~600 kg.
    modal_mass_kg: 600.0
    # estimate: 20-30 m lattice masts ring at 2-4 Hz: 3 Hz, k = 2.1e5 N/m, ~5 mm under ~1 kN.
    natural_frequency_hz: 3.0
    # EN 1991-1-4 Annex F, table F.2: lattice towers delta_s 0.05-0.08, zeta = delta / 2 pi.
    damping_ratio: 0.01
  winch_servo:
    natural_frequency_hz: 8.0            # estimate: position loop of a drive on a big drum
    damping_ratio: 0.8
    peak_torque_factor: 3.0              # AC servos: peak 3x rated
    inertia_at_motor_kg_m2: 0.012        # estimate: rotor + reducer + drum at the motor
  leg_servo:
    natural_frequency_hz: 30.0
    damping_ratio: 0.7
  timing:
    step_s: 0.001
    substeps: 2
    reference_extrapolation_s: 0.05
  tracker:         # the simulated laser tracker's true behaviour
    position_noise_m: 5.0e-6             # paper / DESIGN §1 accuracy taken as 1 sigma per axis
    orientation_noise_arcsec: 3.0        # paper / DESIGN §1, 1 sigma per axis
    latency_s: 0.004                     # estimate: as devices.pose_tracker.latency_s
    dropout_probability: 0.001           # estimate: one sample in a thousand lost
    beam_break_rate_per_s: 0.0           # random beam breaks (none: inject them as faults)
    beam_break_duration_s: 0.5
    reacquire_s: 1.0                     # estimate: searching after the beam returns
    # The instrument (SimPoseTracker): the controller believes tracker.position_accuracy_m and
    # devices.pose_tracker.latency_s; these are what the simulated one does.
    # Maximum permissible error of a laser tracker, U_xyz = 15 um + 6 um/m (Leica AT901 data
    # sheet), about 0.1 mm at the 14 m from the station to the cabin; its sigma taken as U / 2
    # per axis, varying slowly (estimate: thermal drift of the tracker head and the air's index
    # over minutes: 300 s).
    systematic_mpe_constant_m: 15.0e-6
    systematic_mpe_per_m: 6.0e-6
    systematic_time_constant_s: 300.0
    # 6-DOF orientation: the paper's instrument states 3 arcsec; taken as 1 sigma of the white
    # noise above and of a slow error of the same size (estimate; a Leica T-Mac states 0.01 deg,
    # 36 arcsec: 0.11 mm at the feed's 0.63 m lever arm against 9 um with the paper's 3 arcsec).
    orientation_systematic_arcsec: 3.0
    latency_jitter_s: 0.001              # estimate: uniform 0-1 ms on top of latency_s (Ethernet, host)
    clock_rate_sigma_ppm: 20.0           # estimate: an uncompensated crystal, 10-50 ppm
    clock_offset_s: 0.0005               # estimate: tracker clock against the controller's after sync
    timestamp_jitter_s: 2.0e-5           # estimate: time stamping in the tracker's firmware
    # estimate: the station near the dish bottom, off the focal axis (2.8 m) so that the beam
    # looks up at the target from the side away from the cables' mean direction.
    station_x_m: 2.0
    station_y_m: -2.0
    station_z_m: 0.3
    beam_clearance_m: 0.0102             # rope radius 5.2 mm + 5 mm (estimate: beam diameter ~5 mm)
