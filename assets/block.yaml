# A cube. Asset frame: centre of its bottom face, z up.
asset: block
version: 1
category: block
nouns: [block, blocks, cube, cubes, brick]
shape_words: [square]
geometry:
  - {box: [0.040, 0.040, 0.040], xyz: [0.0, 0.0, 0.020]}
parts:
  - {name: body, kind: grasp, xyz: [0.0, 0.0, 0.020], axis: [0, 0, -1]}
  - {name: top, kind: support, xyz: [0.0, 0.0, 0.040]}
