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
