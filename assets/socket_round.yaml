# The round socket fixture of the cell (sockets A, B, C). Asset frame: centre of its bottom face
# on the table, z up; the bore opens upwards and its axis is the insertion axis.
asset: socket_round
version: 1
category: socket
fixture: true
nouns: [socket, sockets, hole, holes, receptacle, fixture, position, spot, location]
shape_words: [round]
geometry:
  - {cylinder: {radius_m: 0.025, length_m: 0.030}, xyz: [0.0, 0.0, 0.015]}
parts:
  - {name: bore, kind: opening, xyz: [0.0, 0.0, 0.030], axis: [0, 0, -1], diameter_m: 0.022}
