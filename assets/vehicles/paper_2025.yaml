# The wave glider of Li, Gu & Zhu (2025), J. Mar. Sci. Eng. 13, 2272, Table 2
# (geometry and hydrodynamic coefficients, after Kraus and Wen), plus the
# choices documented in docs/model.md where the paper gives no number.
# SI units; angles in degrees. Added masses are positive (= -X_udot ...).
# These values must equal gs_vehicle_paper() in sim/vehicle.c: the test
# test_scene_vehicle compares the two field by field.
# Every field may be overridden from a scene's vehicle: section with the same
# name, e.g. vehicle: {glider: {foil_stop_deg: 20}}.

float:                          # surface float (SF)
  mass_kg: 60
  izz_kg_m2: 16.2
  added_mass_surge_kg: 3
  added_mass_sway_kg: 120
  added_mass_heave_kg: 84
  added_inertia_yaw_kg_m2: 48
  drag_surge_kg_m: 34.3
  drag_sway_kg_m: 238
  drag_heave_kg_m: 0
  drag_yaw_kg_m2: 110
  length_m: 2.1
  beam_m: 0.6
  waterplane_area_m2: 1.166
  hull_depth_m: 0.16            # T_F of Table 2: hull depth, not the draft
  heave_damping_n_s_m: 0        # the paper has none

glider:                         # submerged glider (SG)
  mass_kg: 41
  izz_kg_m2: 11.75
  added_mass_surge_kg: 4.1
  added_mass_sway_kg: 49.1
  added_mass_heave_kg: 86.1
  added_inertia_yaw_kg_m2: 1.175
  drag_surge_kg_m: 85.2
  drag_sway_kg_m: 370
  drag_heave_kg_m: 2550
  drag_yaw_kg_m2: 180
  length_m: 1.9
  beam_m: 0.4
  wet_weight_n: 239             # printed "kg" in Table 2; read as newtons
  foil_count: 12                # six pairs
  foil_area_m2: 0.113           # per foil
  foil_stop_deg: 29             # not in the paper; calibrated at condition A (docs/model.md)
  foil_polar_file: ../polars/naca0012_sheldahl_klimas.csv
  rudder_area_m2: 0.035
  rudder_arm_m: 0.9
  rudder_lift_slope_per_rad: 7.8  # not in the paper; calibrated at condition A
  rudder_cd0: 0.02
  rudder_cd_k: 0.05

umbilical:
  model: spring                 # the paper's tension-only spring
  stiffness_n_m: 5.0e5
  length_m: 7
  arm_sf_m: 0.16
  arm_sg_m: 0.27
  wet_weight_n_m: 0
