# Box barge, 100 m x 20 m x 10 m deep at 5 m draft: a shape whose hydrostatics are exact.
#   volume L B T = 10 000 m3, KB = T/2 = 2.5 m, BM_T = B^2/(12 T) = 6.667 m, BM_L = L^2/(12 T) = 166.667 m,
#   waterplane area L B = 2000 m2, LCB = LCF = 50 m from the aft end, Cb = Cm = Cw = Cp = 1.
# Two identical sections close the barge with flat transom and bow faces.
# Axes (docs/reference/HULL_FORMAT.md): x [m] from the aft end, forward; y half-breadth [m]; z [m] above the base line.
hull:
  name: box barge
  length_between_perpendiculars: 100
  draft: 5
  sections:
    - {x: 0, y: [0, 10, 10], z: [0, 0, 10]}
    - {x: 100, y: [0, 10, 10], z: [0, 0, 10]}
mass:
  # displacement omitted: rho V = 1025 kg/m3 x 10 000 m3 = 1.025e7 kg
  lcg: 50.0                  # m from the aft end
  kg: 5.0                    # m above the base line: GM_T = 2.5 + 6.667 - 5 = 4.167 m
  radii_of_gyration: {roll: 7.0, pitch: 25.0, yaw: 26.0}   # m, about G (0.35 B, 0.25 L, 0.26 L)
water:
  density: 1025.0
  gravity: 9.81
model:                       # model options (docs/reference/MODEL_OPTIONS.md); the rest are the defaults
  formulation:
    roll_damping: {model: fraction_of_critical, fraction_of_critical: 0.05}   # docs/theory/ROLL_DAMPING.md
points:                      # docs/reference/HULL_FORMAT.md "points": x from the AP, y to port, z above base [m]
  # Deck at the 10 m depth of the box; a deckhouse top 8 m above it at 0.1 L assumed.
  - {name: bridge, x: 10.0, y: 0.0, z: 18.0, assumed: true}
  - {name: bow, x: 100.0, y: 0.0, z: 10.0, assumed: true}        # FP, deck
  - {name: stern, x: 0.0, y: 0.0, z: 10.0, assumed: true}  # AP, deck
  - {name: forefoot, x: 90.0, y: 0.0, z: 0.0, assumed: true}  # keel 0.1 L aft of the FP: slamming
criteria: nordforsk_1987       # NORDFORSK (1987) merchant-ship set (seakeeping_criteria.hpp)
operability:
  service_speed: 2.0   # m/s (a towed barge, assumed)
