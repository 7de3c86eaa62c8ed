# What a person sees in the twelve labelled mOSD clouds (../shared/data/real/mosd, read from there):
# the dataset's kind of each scene and, per object (label / 10), the colour name written down by
# eye from the colour image (`groundcell evaluate-clouds DIR --out OUT` draws each object's number
# on it). `ambiguous`: no one palette name fits (a multi-coloured print, yellow-green), so the
# object's colour is not judged. docs/perception-eval.md uses it.
clouds:
  learn0:
    kind: boxes
    objects:
      - {object: 2, colour: ambiguous, what: "front box: red top, beige-yellow lower print"}
      - {object: 3, colour: ambiguous, what: "box behind: green, red and blue print"}
  learn5:
    kind: boxes
    objects:
      - {object: 2, colour: ambiguous, what: "tall box: green top, blue edge, beige print"}
      - {object: 3, colour: ambiguous, what: "Toffifee box: caramel, between orange and brown"}
  learn10:
    kind: boxes
    objects:
      - {object: 2, colour: ambiguous, what: "small yellow-green box"}
      - {object: 3, colour: red, what: "red cereal box with white print"}
  learn17:
    kind: stacked boxes
    objects:
      - {object: 2, colour: yellow, what: "lower box, yellow with a blue end"}
      - {object: 3, colour: white, what: "upper box, white"}
  learn20:
    kind: stacked boxes
    objects:
      - {object: 2, colour: yellow, what: "lying box, yellow"}
      - {object: 3, colour: ambiguous, what: "box standing on it: orange top, multi-coloured print"}
  learn25:
    kind: occluded objects
    objects:
      - {object: 2, colour: ambiguous, what: "box behind: white and red"}
      - {object: 3, colour: ambiguous, what: "Vitalis box in front: yellow and orange-red"}
  learn28:
    kind: occluded objects
    objects:
      - {object: 2, colour: yellow, what: "long yellow box in front"}
      - {object: 3, colour: ambiguous, what: "box behind, seen on both sides: white, red, blue print"}
  learn31:
    kind: occluded objects
    objects:
      - {object: 2, colour: ambiguous, what: "crisps can, yellow-orange with a white lid"}
      - {object: 3, colour: ambiguous, what: "box behind, seen on both sides: white and red"}
  learn34:
    kind: cylindrical objects
    objects:
      - {object: 2, colour: brown, what: "biscuit tin on its side"}
      - {object: 3, colour: yellow, what: "pale yellow container, upside down"}
      - {object: 4, colour: white, what: "open white bowl"}
  learn37:
    kind: cylindrical objects
    objects:
      - {object: 2, colour: brown, what: "biscuit tin on its side"}
      - {object: 3, colour: white, what: "white bowl, upside down"}
      - {object: 4, colour: yellow, what: "open pale yellow container"}
  learn41:
    kind: cylindrical objects
    objects:
      - {object: 2, colour: brown, what: "dark jar"}
      - {object: 3, colour: yellow, what: "pale yellow container standing on the jar"}
  learn44:
    kind: cylindrical objects
    objects:
      - {object: 2, colour: brown, what: "biscuit tin"}
      - {object: 3, colour: yellow, what: "crisps can, yellow with a white lid"}
      - {object: 4, colour: white, what: "white mug"}
