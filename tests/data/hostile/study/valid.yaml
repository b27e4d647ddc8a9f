# Seed 002 (scapulothoracic rhythm and glenohumeral joint force): a virtual population of the
# default abduction with the paper's four inputs drawn uniformly over its Table II ranges.
#
#   girdle study plan examples/studies/seed002_population.yaml -o runs/seed002
#   girdle study run runs/seed002 --workers 2
#   girdle study merge runs/seed002
#   girdle study sensitivity runs/seed002 --output reactions_N.GH_f
name: seed002-population
model: quental2012
motion: abduction            # 13° -> 109° in 7 s at 20 Hz
settings:
  body_mass_kg: 79           # the paper's base subject (its patients' average)
sampling:
  method: latin-hypercube    # the paper drew uniformly; a Latin hypercube covers the ranges evenly
  count: 3
  seed: 2
inputs:
  height_m: {uniform: [1.4, 2.0]}         # Table II: 1.4 m to 2 m
  # 0 = no scapular rotation; 1 = de Groot & Brand; seed 002's upper bound 1:2 is about 1.26
  # (docs/variants.md §3)
  rhythm_scale: {uniform: [0.0, 1.26]}
  head_radius_mm: {uniform: [20, 37]}     # Table II: 20 mm to 37 mm
  ahi_mm: {uniform: [0, 25]}              # Table II: 0 mm to 25 mm
outputs:
  curves: [reactions_N.GH_f, reactions_BW.GH_f, forces.DLTa, forces.DLTs, forces.SUPR, gh_stability.margin]
  at_elevation_deg: [30, 50, 70, 90]      # the elevations of seed 002's Fig. 4
timeout_s: 300
