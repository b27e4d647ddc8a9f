# Seed 002 (scapulothoracic rhythm and glenohumeral joint force): a virtual population of the
# default abduction with the paper's four inputs drawn uniformly over its Table II ranges.
#
#   girdle study plan examples/studies/seed002_population.yaml -o runs/seed002
#   girdle study run runs/seed002 --workers 2
#   girdle study merge runs/seed002
#   girdle study sensitivity runs/seed002 --output reactions_N.GH_f
name: seed002-popula