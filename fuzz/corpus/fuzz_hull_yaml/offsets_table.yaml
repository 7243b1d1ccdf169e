# Seed in the deprecated layout (mass.roll_damping, still read: deprecatedHullFileKeys).
hull:
  name: table barge
  length_between_perpendiculars: 40
  draft: 2
  offsets_table:
    stations_x: [0, 20, 40]
    waterlines_z: [0, 1, 2, 3]
    half_breadths:
      - [~, 2, 3, 3]
      - [1, 3, 4, 4]
      - [~, 2, 3, 3]
mass:
  lcg: 20
  kg: 2
  radii_of_gyration: {roll: 2.5, pitch: 10, yaw: 10}
  roll_damping: {model: none}
