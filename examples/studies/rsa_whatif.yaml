# A what-if study in the list form: the intact shoulder, a Grammont-style reverse arthroplasty
# and a supraspinatus tear, on the default abduction (model variants: docs/variants.md).
#
#   girdle study plan examples/studies/rsa_whatif.yaml -o runs/rsa
#   girdle study run runs/rsa --workers 2 && girdle study merge runs/rsa
name: rsa-what-if
model: quental2012
motion: abduction
subjects:
  - {id: intact}
  - {id: rsa_grammont, rsa: grammont}
  - {id: supraspinatus_tear, weaken.SUPR: 0}
outputs:
  curves: [reactions_N.GH_f, forces.DLTa, forces.DLTs, forces.DLTc, gh_stability.margin]
  at_elevation_deg: [30, 60, 90]
