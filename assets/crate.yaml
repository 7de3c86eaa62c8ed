# A tall storage crate: an obstacle more than a part (nothing grasps or inserts it).
# Asset frame: origin at the centre of its underside, z up.
asset: crate
version: 1
category: crate
nouns: [crate, crates]
shape_words: []
geometry:
  - {box: [0.10, 0.08, 0.18], xyz: [0.0, 0.0, 0.09]}
parts:
  - {name: top, kind: support, xyz: [0.0, 0.0, 0.18]}
insertable_into: []
