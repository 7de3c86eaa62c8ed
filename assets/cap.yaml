# A round cap. Asset frame: centre of its bottom face, z up.
asset: cap
version: 1
category: cap
nouns: [cap, caps, lid, lids]
shape_words: [round]
geometry:
  - {cylinder: {radius_m: 0.015, length_m: 0.012}, xyz: [0.0, 0.0, 0.006]}
parts:
  - {name: rim, kind: grasp, xyz: [0.0, 0.0, 0.008], axis: [0, 0, -1]}
  - {name: top, kind: support, xyz: [0.0, 0.0, 0.012]}
