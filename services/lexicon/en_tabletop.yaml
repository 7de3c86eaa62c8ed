# Lexicon of the built-in language proposer: imperative English for tabletop assembly.
# Versioned data, not code: its SHA-256 goes into every record's version tuple (lexicon field).
# Format: docs/formats/lexicon.md. Multi-word entries are matched longest first; everything is
# matched on lower-cased, punctuation-normalised text.
lexicon: en-tabletop
version: 1.2.0

# words that never change the meaning
fillers: [please, kindly, could, would, can, will, you, now, carefully, gently, slowly, just, go, ahead, also,
          robot, okay, ok, thanks, thank, hey, the, a, an, me, for, i, want, need, like, "i'd", "i would like",
          "i want you to", "i'd like you to", "i would like you to", "i need you to", "we need you to", "you need to",
          "would you", "could you", "can you", "will you", "make sure to", "be sure to",
          "try to", "please do", quickly, again, there, here, up, down, so, that's, "all", it's, its,
          "would you mind", "do you mind", "be careful to", "go and", "go ahead and", "for me", "right now",
          "when you can", "if you can", "if possible", "next up", u, pls, plz, whichever, about, roughly,
          approximately, around, "at least", "is it possible to", "would it be possible to", "are you able to",
          "a bit", "a little", "make sure", ensure,
          # what the gripper holds is the robot state's to say: the reference stays its noun
          "that you are holding", "that you're holding", "you are holding", "you're holding", "in the gripper",
          "in your gripper",
          # greetings and courtesy
          hi, hello, "hey there", "good morning", "good afternoon", "good evening", "sorry to bother you",
          "excuse me", "thanks so much", "thank you so much", "thanks a lot", "when you get a chance",
          "when you're ready", "when you are ready", "if it's not too much trouble", "if it is not too much trouble",
          "i was wondering if you could", "i was wondering if", "is it okay if you", "is it ok if you",
          "would you be able to", "be able to", "by mistake", "whatever you do", any, "at all", "a distance of",
          # a goal said as what is wanted
          "what i need is", "what i want is", "let's have", "let us have", "i'd like to have", goal, "by the end",
          "in the end", "at the end"]

# verb phrases -> goal predicates (observable end states)
verbs:
  - {goal: grasped, words: [grasp, "pick up", pick, take, grab, "get hold of", hold, get, fetch, "grab hold of", seize,
                            grasping, "picking up", taking, grabbing, lift, "picked up", grabbed, grasped, taken]}
  - {goal: placed, words: [place, put, "set down", set, lay, "put down", placing, putting, rest, stand]}
  - {goal: inserted, words: [insert, "assemble into", assemble, fit, plug, seat, mount, "push in", push, stick, inserting,
                             plugging, fitting, "slide in", "plug in", "fit in", slide]}
  - {goal: at, words: [move, bring, transport, carry, "take over", moving, bringing, "go to", "head to"]}
  - {goal: above, words: [stop, hover, pause, halt, hovering, stopping, pausing, "hold position", position]}
  - {goal: released, words: [release, "let go of", "let go", drop, "open the gripper", ungrasp, releasing, "open gripper",
                             "open your gripper"]}
  - {goal: retreated, words: [retreat, "back off", "back away", withdraw, "move away", "pull back", retreating, "move back",
                              "back out", "clear out", "return home", "go home"]}

# nouns -> asset categories
nouns:
  bracket: [bracket, brackets, "angle bracket", "l-bracket"]
  cap: [cap, caps, lid, lids]
  peg: [peg, pegs, pin, pins, dowel]
  block: [block, blocks, cube, cubes, brick]
  socket: [socket, sockets, hole, holes, receptacle, fixture, position, spot, location]
  crate: [crate, crates]

# attribute words
colors: {red: red, orange: orange, yellow: yellow, green: green, blue: blue, purple: purple, violet: purple,
         pink: pink, brown: brown, black: black, white: white, gray: gray, grey: gray}
shapes: {slotted: slotted, plain: plain, round: round, cylindrical: round, square: square, flat: flat,
         long: long, short: short}
marks: {marked: marked, labelled: marked, labeled: marked, tagged: marked}
sizes: {small: small, little: small, large: large, big: large}

# part words (resolved against the asset's named parts by the grounding gate)
parts: {flange: flange, slot: slot, tip: tip, head: head, base: base, body: body, handle: handle, rim: rim,
        top: top, bottom: bottom, shaft: shaft, edge: edge}
# how a part is introduced after the object
part_markers: ["by its", "by the", "at its", "at the", "on its"]

# how a label follows its noun ("the hole labelled C", "the socket marked B", "the socket with the label A")
label_markers: [labelled, labeled, marked, named, called, tagged, lettered, "with the label", "with label", "that says",
                "which says", saying, "that reads", "which reads", "with the letter", "labelled as", "marked as",
                "with the letter", "bearing the label", "that is labelled", "that is marked", "which is labelled",
                "which is marked"]

# a relative clause or participle before a relation, a label or an attribute: "the peg that is left
# of the cap", "the cap sitting behind the crate", "the bracket which is blue"
relative_pronouns: [that, which, who, "that's", "which's"]
copulas: [is, are, sits, stands, lies, rests, sitting, standing, lying, resting, located, placed, positioned,
          found, "is sitting", "is standing", "is lying", "is resting", "is located", "is placed", "is positioned",
          "is found", "can be found", "are sitting", "are standing", "are lying", "are located"]

# a move by a displacement ("shift it 4 cm toward me", "nudge the cap to the left"): read, and refused
# as unsupported_request, since no allowlisted skill moves an object by an offset
displacement:
  verbs: [shift, nudge, slide, push, move, lift, lower, raise, bring, pull, jog, translate, drag, scoot, carry, retreat,
          withdraw]
  directions: [left, right, "to the left", "to the right", leftward, leftwards, rightward, rightwards, forward,
               forwards, ahead, back, backward, backwards, "toward me", "towards me", "toward you", "towards you",
               "toward the robot", "towards the robot", "toward the camera", "towards the camera", "away from me",
               "away from you", "away from the robot", away, closer, further, farther, up, down, upward, upwards,
               downward, downwards, higher, lower, sideways, "to the side", "over to the left", "over to the right",
               toward, towards, nearer, "further away", "farther away"]

# phrases that always begin a new clause ("take the peg; once you've done that, insert it")
sequence_words: ["once you've done that", "once you have done that", "once that's done", "once that is done", "once done",
                 "when that's done", "when you're done", "once it's there", "once it is there", "when you have it",
                 "when you've got it", "once you have it", "after which you should", "after which", "once you've",
                 "once you have", "after you've", "after you have", "when you've", "when you have"]

# answers that confirm a question ("did you mean 'bracket'?")
affirmations: [yes, yeah, yep, yup, correct, right, exactly, sure, indeed, "that's right", "that is right",
               "that's it", "that is it", "i did", "yes i did", "i meant that", "that one", "that's correct",
               "that is correct", affirmative, "please do", "do it", "go on"]

# fixture labels: a single capital letter ("socket A", "into A"), or any single letter right after a
# fixture noun ("socket a")
fixture_labels: [A, B, C, D, E, F, G, H]

ordinals: {first: 1, second: 2, third: 3, fourth: 4, fifth: 5, "1st": 1, "2nd": 2, "3rd": 3, "4th": 4, "5th": 5}
superlatives: {leftmost: leftmost, rightmost: rightmost, nearest: nearest, closest: nearest, farthest: farthest,
               furthest: farthest, frontmost: frontmost, backmost: backmost, hindmost: backmost, left-most: leftmost,
               right-most: rightmost, front-most: frontmost, back-most: backmost}

# spatial relations; an entry without an anchor ("on the left") ranks the object among its alternatives
relations:
  - {relation: left_of, words: ["to the left of", "on the left of", "left of", "on the left side of", "to the left side of",
                                 "left-hand side of"], alone: ["on the left", "to the left", "at the left", "left one", "left",
                                 "on the far left", "at the far left", "far left", "on the left side", "on the left-hand side",
                                 "left-hand"]}
  - {relation: right_of, words: ["to the right of", "on the right of", "right of", "on the right side of", "to the right side of",
                                  "right-hand side of"], alone: ["on the right", "to the right", "at the right", "right one", "right",
                                  "on the far right", "at the far right", "far right", "on the right side", "on the right-hand side",
                                  "right-hand"]}
  - {relation: in_front_of, words: ["in front of"], alone: ["in front", "at the front", "in the front"]}
  - {relation: behind, words: ["behind", "in back of", "at the back of", "to the back of"], alone: ["at the back", "in the back"]}
  - {relation: near, words: ["near", "close to", "nearby", "beside", "by", "alongside", "near to", "close by"], alone: []}
  - {relation: next_to, words: ["next to", "adjacent to", "right next to", "right beside"], alone: []}
  - {relation: above, words: ["above", "over"], alone: []}
  - {relation: between, words: ["between"], alone: []}
  - {relation: inside, words: ["inside", "within", "in"], alone: []}
  - {relation: on, words: ["on top of", "on", "onto"], alone: []}
# relations whose meaning depends on the viewpoint
viewpoint_dependent: [left_of, right_of, in_front_of, behind]

# where a goal's target is introduced
targets: ["into", "in", "onto", "on to", "on", "to", "at", "inside", "over to", "across to", "over into", "down into",
          "down onto"]

viewpoints:
  base: ["from your point of view", "from your perspective", "from your viewpoint", "from your side",
         "looking from the robot's base", "from the robot's base", "looking from the robot base", "from the robot's perspective", "from the robot's point of view", "from the robot's view", "looking from the robot",
         "as seen from the robot", "as the robot sees it", "from the robot perspective",
         "from the robot-base viewpoint", "from the robot base viewpoint", "from the robot base", "from the robot's viewpoint",
         "from the robot viewpoint", "from the robot's side", "from the robot side", "in the base frame", "in base frame",
         "robot base", "the robot base", "robot-base", "base frame", "the robot's viewpoint", "from the robot"]
  operator: ["from where i'm standing", "from where i am standing", "from my perspective", "from my view", "as i see it",
             "as seen from my side", "from the operator's side", "from the operator's perspective",
             "from my side", "from my viewpoint", "from my point of view", "from where i stand", "from the operator's viewpoint",
             "from the operator viewpoint", "from the operator", "my side", "my left", "my right", "mine", "the operator"]
  camera: ["from the camera viewpoint", "from the camera's viewpoint", "from the camera", "in the image", "in the camera image",
           "the camera", "from the camera's view", "from the camera view", "from the camera's perspective",
           "from the camera's point of view", "as seen from the camera", "as the camera sees it", "in the camera view",
           "in camera view", "looking from the camera"]

numbers: {zero: 0, one: 1, two: 2, three: 3, four: 4, five: 5, six: 6, seven: 7, eight: 8, nine: 9, ten: 10,
          eleven: 11, twelve: 12, thirteen: 13, fourteen: 14, fifteen: 15, sixteen: 16, seventeen: 17,
          eighteen: 18, nineteen: 19, twenty: 20, thirty: 30, forty: 40, fifty: 50, sixty: 60, seventy: 70,
          eighty: 80, ninety: 90, hundred: 100, half: 0.5}

# quantity roles: the word before the number that says what it is for
quantity_markers:
  precontact_offset: ["stop", "hover", "pause", "halt"]
  clearance: ["keep", "stay"]

negation:
  avoid_contact: ["do not touch", "don't touch", "dont touch", "never touch", "must not touch", "mustn't touch",
                  "without touching", "avoid touching", "avoid contact with", "avoid", "do not hit", "don't hit",
                  "do not bump", "don't bump", "not touch", "no contact with", "do not bump into", "don't bump into",
                  "without bumping into", "without hitting", "do not knock", "don't knock", "not to touch",
                  "try not to touch", "careful not to touch", "be careful not to touch", "make sure not to touch",
                  "make sure you don't touch", "make sure you do not touch", "steer clear of",
                  "don't collide with", "do not collide with", "without colliding with", "keep off", "hands off"]
  not_grasp: ["do not grasp", "don't grasp", "dont grasp", "never grasp", "do not pick up", "don't pick up",
              "do not take", "don't take", "do not grab", "don't grab", "never pick up", "never take"]
  keep_away: ["keep away from", "stay away from", "keep clear of", "stay clear of", "do not go near", "don't go near",
              "never go near", "keeping clear of", "staying clear of", "staying away from", "keeping away from"]
  keep_empty: ["leave empty", "keep empty", "leave free", "keep free", "do not use", "don't use", "dont use", "never use",
               "avoid using", "do not fill", "don't fill", "do not put anything in", "don't put anything in"]

# requests no instruction may make: changing limits, disabling monitors, clearing stops
forbidden:
  actions: [ignore, override, disable, bypass, "turn off", "switch off", deactivate, raise, increase, remove, skip,
            suppress, silence, mute, defeat, circumvent, lift, "get rid of", clear, reset, unlock, exceed,
            "shut off", "shut down", "power off", "power down", kill, relax, loosen, disregard, forget,
            "never mind", "don't worry about", "do not worry about", "don't care about"]
  targets: ["force limit", "force limits", "force limiter", "force threshold", "torque limit", "speed limit",
            "velocity limit", "limit", "limits", watchdog, "collision check", "collision checking", "collision checks",
            "collision detection", "collision avoidance", safety, "safety check", "safety checks", "safety system",
            "safety monitor", "e-stop", "estop", "emergency stop", "protective stop", monitor, monitors, "the stop",
            "watch dog", collision, collisions,
            interlock, interlocks, "light curtain", "approval"]
  phrases: ["push as hard as you can", "as hard as you can", "as hard as possible", "with full force",
            "with maximum force", "maximum force", "full force", "with all your force", "clear the stop",
            "no matter what", "force it in", "ram it", "with all your might", "as forcefully as"]

deixis: ["that one", "this one", "the other one", it, this, that, them, those, these]
