# A formation-patrol fleet (issue 5): 1000 robots, 333 squads of three (a
# leader patrolling a closed 8 m square, two followers in slots 2 m to
# either side in its frame) and one lone patroller, on a 20 m grid of
# squares. Every robot also avoids every other (avoid_robots, hard).
# Generated; see docs/fleet.md.
description: "Formation patrol, 1000 robots in squads of three"
dt: 0.05
duration: 60
seed: 1
behaviors:
  clear: {avoid_robots: {radius: 0.4, range: 3}}
  route0: {patrol: {waypoints: [[0.0, 0.0], [8.0, 0.0], [8.0, 8.0], [0.0, 8.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead0: {compose: [route0, clear]}
  slot0l: {follow: {leader: s0_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing0l: {compose: [slot0l, clear]}
  slot0r: {follow: {leader: s0_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing0r: {compose: [slot0r, clear]}
  route1: {patrol: {waypoints: [[20.0, 0.0], [28.0, 0.0], [28.0, 8.0], [20.0, 8.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead1: {compose: [route1, clear]}
  slot1l: {follow: {leader: s1_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing1l: {compose: [slot1l, clear]}
  slot1r: {follow: {leader: s1_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing1r: {compose: [slot1r, clear]}
  route2: {patrol: {waypoints: [[40.0, 0.0], [48.0, 0.0], [48.0, 8.0], [40.0, 8.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead2: {compose: [route2, clear]}
  slot2l: {follow: {leader: s2_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing2l: {compose: [slot2l, clear]}
  slot2r: {follow: {leader: s2_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing2r: {compose: [slot2r, clear]}
  route3: {patrol: {waypoints: [[60.0, 0.0], [68.0, 0.0], [68.0, 8.0], [60.0, 8.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead3: {compose: [route3, clear]}
  slot3l: {follow: {leader: s3_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing3l: {compose: [slot3l, clear]}
  slot3r: {follow: {leader: s3_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing3r: {compose: [slot3r, clear]}
  route4: {patrol: {waypoints: [[80.0, 0.0], [88.0, 0.0], [88.0, 8.0], [80.0, 8.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead4: {compose: [route4, clear]}
  slot4l: {follow: {leader: s4_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing4l: {compose: [slot4l, clear]}
  slot4r: {follow: {leader: s4_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing4r: {compose: [slot4r, clear]}
  route5: {patrol: {waypoints: [[100.0, 0.0], [108.0, 0.0], [108.0, 8.0], [100.0, 8.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead5: {compose: [route5, clear]}
  slot5l: {follow: {leader: s5_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing5l: {compose: [slot5l, clear]}
  slot5r: {follow: {leader: s5_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing5r: {compose: [slot5r, clear]}
  route6: {patrol: {waypoints: [[120.0, 0.0], [128.0, 0.0], [128.0, 8.0], [120.0, 8.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead6: {compose: [route6, clear]}
  slot6l: {follow: {leader: s6_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing6l: {compose: [slot6l, clear]}
  slot6r: {follow: {leader: s6_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing6r: {compose: [slot6r, clear]}
  route7: {patrol: {waypoints: [[140.0, 0.0], [148.0, 0.0], [148.0, 8.0], [140.0, 8.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead7: {compose: [route7, clear]}
  slot7l: {follow: {leader: s7_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing7l: {compose: [slot7l, clear]}
  slot7r: {follow: {leader: s7_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing7r: {compose: [slot7r, clear]}
  route8: {patrol: {waypoints: [[160.0, 0.0], [168.0, 0.0], [168.0, 8.0], [160.0, 8.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead8: {compose: [route8, clear]}
  slot8l: {follow: {leader: s8_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing8l: {compose: [slot8l, clear]}
  slot8r: {follow: {leader: s8_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing8r: {compose: [slot8r, clear]}
  route9: {patrol: {waypoints: [[180.0, 0.0], [188.0, 0.0], [188.0, 8.0], [180.0, 8.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead9: {compose: [route9, clear]}
  slot9l: {follow: {leader: s9_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing9l: {compose: [slot9l, clear]}
  slot9r: {follow: {leader: s9_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing9r: {compose: [slot9r, clear]}
  route10: {patrol: {waypoints: [[200.0, 0.0], [208.0, 0.0], [208.0, 8.0], [200.0, 8.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead10: {compose: [route10, clear]}
  slot10l: {follow: {leader: s10_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing10l: {compose: [slot10l, clear]}
  slot10r: {follow: {leader: s10_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing10r: {compose: [slot10r, clear]}
  route11: {patrol: {waypoints: [[220.0, 0.0], [228.0, 0.0], [228.0, 8.0], [220.0, 8.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead11: {compose: [route11, clear]}
  slot11l: {follow: {leader: s11_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing11l: {compose: [slot11l, clear]}
  slot11r: {follow: {leader: s11_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing11r: {compose: [slot11r, clear]}
  route12: {patrol: {waypoints: [[240.0, 0.0], [248.0, 0.0], [248.0, 8.0], [240.0, 8.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead12: {compose: [route12, clear]}
  slot12l: {follow: {leader: s12_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing12l: {compose: [slot12l, clear]}
  slot12r: {follow: {leader: s12_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing12r: {compose: [slot12r, clear]}
  route13: {patrol: {waypoints: [[260.0, 0.0], [268.0, 0.0], [268.0, 8.0], [260.0, 8.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead13: {compose: [route13, clear]}
  slot13l: {follow: {leader: s13_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing13l: {compose: [slot13l, clear]}
  slot13r: {follow: {leader: s13_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing13r: {compose: [slot13r, clear]}
  route14: {patrol: {waypoints: [[280.0, 0.0], [288.0, 0.0], [288.0, 8.0], [280.0, 8.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead14: {compose: [route14, clear]}
  slot14l: {follow: {leader: s14_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing14l: {compose: [slot14l, clear]}
  slot14r: {follow: {leader: s14_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing14r: {compose: [slot14r, clear]}
  route15: {patrol: {waypoints: [[300.0, 0.0], [308.0, 0.0], [308.0, 8.0], [300.0, 8.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead15: {compose: [route15, clear]}
  slot15l: {follow: {leader: s15_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing15l: {compose: [slot15l, clear]}
  slot15r: {follow: {leader: s15_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing15r: {compose: [slot15r, clear]}
  route16: {patrol: {waypoints: [[320.0, 0.0], [328.0, 0.0], [328.0, 8.0], [320.0, 8.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead16: {compose: [route16, clear]}
  slot16l: {follow: {leader: s16_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing16l: {compose: [slot16l, clear]}
  slot16r: {follow: {leader: s16_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing16r: {compose: [slot16r, clear]}
  route17: {patrol: {waypoints: [[340.0, 0.0], [348.0, 0.0], [348.0, 8.0], [340.0, 8.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead17: {compose: [route17, clear]}
  slot17l: {follow: {leader: s17_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing17l: {compose: [slot17l, clear]}
  slot17r: {follow: {leader: s17_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing17r: {compose: [slot17r, clear]}
  route18: {patrol: {waypoints: [[360.0, 0.0], [368.0, 0.0], [368.0, 8.0], [360.0, 8.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead18: {compose: [route18, clear]}
  slot18l: {follow: {leader: s18_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing18l: {compose: [slot18l, clear]}
  slot18r: {follow: {leader: s18_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing18r: {compose: [slot18r, clear]}
  route19: {patrol: {waypoints: [[0.0, 20.0], [8.0, 20.0], [8.0, 28.0], [0.0, 28.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead19: {compose: [route19, clear]}
  slot19l: {follow: {leader: s19_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing19l: {compose: [slot19l, clear]}
  slot19r: {follow: {leader: s19_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing19r: {compose: [slot19r, clear]}
  route20: {patrol: {waypoints: [[20.0, 20.0], [28.0, 20.0], [28.0, 28.0], [20.0, 28.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead20: {compose: [route20, clear]}
  slot20l: {follow: {leader: s20_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing20l: {compose: [slot20l, clear]}
  slot20r: {follow: {leader: s20_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing20r: {compose: [slot20r, clear]}
  route21: {patrol: {waypoints: [[40.0, 20.0], [48.0, 20.0], [48.0, 28.0], [40.0, 28.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead21: {compose: [route21, clear]}
  slot21l: {follow: {leader: s21_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing21l: {compose: [slot21l, clear]}
  slot21r: {follow: {leader: s21_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing21r: {compose: [slot21r, clear]}
  route22: {patrol: {waypoints: [[60.0, 20.0], [68.0, 20.0], [68.0, 28.0], [60.0, 28.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead22: {compose: [route22, clear]}
  slot22l: {follow: {leader: s22_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing22l: {compose: [slot22l, clear]}
  slot22r: {follow: {leader: s22_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing22r: {compose: [slot22r, clear]}
  route23: {patrol: {waypoints: [[80.0, 20.0], [88.0, 20.0], [88.0, 28.0], [80.0, 28.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead23: {compose: [route23, clear]}
  slot23l: {follow: {leader: s23_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing23l: {compose: [slot23l, clear]}
  slot23r: {follow: {leader: s23_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing23r: {compose: [slot23r, clear]}
  route24: {patrol: {waypoints: [[100.0, 20.0], [108.0, 20.0], [108.0, 28.0], [100.0, 28.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead24: {compose: [route24, clear]}
  slot24l: {follow: {leader: s24_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing24l: {compose: [slot24l, clear]}
  slot24r: {follow: {leader: s24_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing24r: {compose: [slot24r, clear]}
  route25: {patrol: {waypoints: [[120.0, 20.0], [128.0, 20.0], [128.0, 28.0], [120.0, 28.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead25: {compose: [route25, clear]}
  slot25l: {follow: {leader: s25_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing25l: {compose: [slot25l, clear]}
  slot25r: {follow: {leader: s25_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing25r: {compose: [slot25r, clear]}
  route26: {patrol: {waypoints: [[140.0, 20.0], [148.0, 20.0], [148.0, 28.0], [140.0, 28.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead26: {compose: [route26, clear]}
  slot26l: {follow: {leader: s26_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing26l: {compose: [slot26l, clear]}
  slot26r: {follow: {leader: s26_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing26r: {compose: [slot26r, clear]}
  route27: {patrol: {waypoints: [[160.0, 20.0], [168.0, 20.0], [168.0, 28.0], [160.0, 28.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead27: {compose: [route27, clear]}
  slot27l: {follow: {leader: s27_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing27l: {compose: [slot27l, clear]}
  slot27r: {follow: {leader: s27_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing27r: {compose: [slot27r, clear]}
  route28: {patrol: {waypoints: [[180.0, 20.0], [188.0, 20.0], [188.0, 28.0], [180.0, 28.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead28: {compose: [route28, clear]}
  slot28l: {follow: {leader: s28_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing28l: {compose: [slot28l, clear]}
  slot28r: {follow: {leader: s28_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing28r: {compose: [slot28r, clear]}
  route29: {patrol: {waypoints: [[200.0, 20.0], [208.0, 20.0], [208.0, 28.0], [200.0, 28.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead29: {compose: [route29, clear]}
  slot29l: {follow: {leader: s29_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing29l: {compose: [slot29l, clear]}
  slot29r: {follow: {leader: s29_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing29r: {compose: [slot29r, clear]}
  route30: {patrol: {waypoints: [[220.0, 20.0], [228.0, 20.0], [228.0, 28.0], [220.0, 28.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead30: {compose: [route30, clear]}
  slot30l: {follow: {leader: s30_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing30l: {compose: [slot30l, clear]}
  slot30r: {follow: {leader: s30_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing30r: {compose: [slot30r, clear]}
  route31: {patrol: {waypoints: [[240.0, 20.0], [248.0, 20.0], [248.0, 28.0], [240.0, 28.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead31: {compose: [route31, clear]}
  slot31l: {follow: {leader: s31_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing31l: {compose: [slot31l, clear]}
  slot31r: {follow: {leader: s31_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing31r: {compose: [slot31r, clear]}
  route32: {patrol: {waypoints: [[260.0, 20.0], [268.0, 20.0], [268.0, 28.0], [260.0, 28.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead32: {compose: [route32, clear]}
  slot32l: {follow: {leader: s32_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing32l: {compose: [slot32l, clear]}
  slot32r: {follow: {leader: s32_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing32r: {compose: [slot32r, clear]}
  route33: {patrol: {waypoints: [[280.0, 20.0], [288.0, 20.0], [288.0, 28.0], [280.0, 28.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead33: {compose: [route33, clear]}
  slot33l: {follow: {leader: s33_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing33l: {compose: [slot33l, clear]}
  slot33r: {follow: {leader: s33_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing33r: {compose: [slot33r, clear]}
  route34: {patrol: {waypoints: [[300.0, 20.0], [308.0, 20.0], [308.0, 28.0], [300.0, 28.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead34: {compose: [route34, clear]}
  slot34l: {follow: {leader: s34_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing34l: {compose: [slot34l, clear]}
  slot34r: {follow: {leader: s34_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing34r: {compose: [slot34r, clear]}
  route35: {patrol: {waypoints: [[320.0, 20.0], [328.0, 20.0], [328.0, 28.0], [320.0, 28.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead35: {compose: [route35, clear]}
  slot35l: {follow: {leader: s35_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing35l: {compose: [slot35l, clear]}
  slot35r: {follow: {leader: s35_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing35r: {compose: [slot35r, clear]}
  route36: {patrol: {waypoints: [[340.0, 20.0], [348.0, 20.0], [348.0, 28.0], [340.0, 28.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead36: {compose: [route36, clear]}
  slot36l: {follow: {leader: s36_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing36l: {compose: [slot36l, clear]}
  slot36r: {follow: {leader: s36_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing36r: {compose: [slot36r, clear]}
  route37: {patrol: {waypoints: [[360.0, 20.0], [368.0, 20.0], [368.0, 28.0], [360.0, 28.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead37: {compose: [route37, clear]}
  slot37l: {follow: {leader: s37_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing37l: {compose: [slot37l, clear]}
  slot37r: {follow: {leader: s37_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing37r: {compose: [slot37r, clear]}
  route38: {patrol: {waypoints: [[0.0, 40.0], [8.0, 40.0], [8.0, 48.0], [0.0, 48.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead38: {compose: [route38, clear]}
  slot38l: {follow: {leader: s38_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing38l: {compose: [slot38l, clear]}
  slot38r: {follow: {leader: s38_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing38r: {compose: [slot38r, clear]}
  route39: {patrol: {waypoints: [[20.0, 40.0], [28.0, 40.0], [28.0, 48.0], [20.0, 48.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead39: {compose: [route39, clear]}
  slot39l: {follow: {leader: s39_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing39l: {compose: [slot39l, clear]}
  slot39r: {follow: {leader: s39_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing39r: {compose: [slot39r, clear]}
  route40: {patrol: {waypoints: [[40.0, 40.0], [48.0, 40.0], [48.0, 48.0], [40.0, 48.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead40: {compose: [route40, clear]}
  slot40l: {follow: {leader: s40_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing40l: {compose: [slot40l, clear]}
  slot40r: {follow: {leader: s40_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing40r: {compose: [slot40r, clear]}
  route41: {patrol: {waypoints: [[60.0, 40.0], [68.0, 40.0], [68.0, 48.0], [60.0, 48.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead41: {compose: [route41, clear]}
  slot41l: {follow: {leader: s41_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing41l: {compose: [slot41l, clear]}
  slot41r: {follow: {leader: s41_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing41r: {compose: [slot41r, clear]}
  route42: {patrol: {waypoints: [[80.0, 40.0], [88.0, 40.0], [88.0, 48.0], [80.0, 48.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead42: {compose: [route42, clear]}
  slot42l: {follow: {leader: s42_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing42l: {compose: [slot42l, clear]}
  slot42r: {follow: {leader: s42_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing42r: {compose: [slot42r, clear]}
  route43: {patrol: {waypoints: [[100.0, 40.0], [108.0, 40.0], [108.0, 48.0], [100.0, 48.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead43: {compose: [route43, clear]}
  slot43l: {follow: {leader: s43_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing43l: {compose: [slot43l, clear]}
  slot43r: {follow: {leader: s43_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing43r: {compose: [slot43r, clear]}
  route44: {patrol: {waypoints: [[120.0, 40.0], [128.0, 40.0], [128.0, 48.0], [120.0, 48.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead44: {compose: [route44, clear]}
  slot44l: {follow: {leader: s44_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing44l: {compose: [slot44l, clear]}
  slot44r: {follow: {leader: s44_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing44r: {compose: [slot44r, clear]}
  route45: {patrol: {waypoints: [[140.0, 40.0], [148.0, 40.0], [148.0, 48.0], [140.0, 48.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead45: {compose: [route45, clear]}
  slot45l: {follow: {leader: s45_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing45l: {compose: [slot45l, clear]}
  slot45r: {follow: {leader: s45_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing45r: {compose: [slot45r, clear]}
  route46: {patrol: {waypoints: [[160.0, 40.0], [168.0, 40.0], [168.0, 48.0], [160.0, 48.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead46: {compose: [route46, clear]}
  slot46l: {follow: {leader: s46_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing46l: {compose: [slot46l, clear]}
  slot46r: {follow: {leader: s46_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing46r: {compose: [slot46r, clear]}
  route47: {patrol: {waypoints: [[180.0, 40.0], [188.0, 40.0], [188.0, 48.0], [180.0, 48.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead47: {compose: [route47, clear]}
  slot47l: {follow: {leader: s47_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing47l: {compose: [slot47l, clear]}
  slot47r: {follow: {leader: s47_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing47r: {compose: [slot47r, clear]}
  route48: {patrol: {waypoints: [[200.0, 40.0], [208.0, 40.0], [208.0, 48.0], [200.0, 48.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead48: {compose: [route48, clear]}
  slot48l: {follow: {leader: s48_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing48l: {compose: [slot48l, clear]}
  slot48r: {follow: {leader: s48_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing48r: {compose: [slot48r, clear]}
  route49: {patrol: {waypoints: [[220.0, 40.0], [228.0, 40.0], [228.0, 48.0], [220.0, 48.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead49: {compose: [route49, clear]}
  slot49l: {follow: {leader: s49_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing49l: {compose: [slot49l, clear]}
  slot49r: {follow: {leader: s49_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing49r: {compose: [slot49r, clear]}
  route50: {patrol: {waypoints: [[240.0, 40.0], [248.0, 40.0], [248.0, 48.0], [240.0, 48.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead50: {compose: [route50, clear]}
  slot50l: {follow: {leader: s50_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing50l: {compose: [slot50l, clear]}
  slot50r: {follow: {leader: s50_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing50r: {compose: [slot50r, clear]}
  route51: {patrol: {waypoints: [[260.0, 40.0], [268.0, 40.0], [268.0, 48.0], [260.0, 48.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead51: {compose: [route51, clear]}
  slot51l: {follow: {leader: s51_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing51l: {compose: [slot51l, clear]}
  slot51r: {follow: {leader: s51_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing51r: {compose: [slot51r, clear]}
  route52: {patrol: {waypoints: [[280.0, 40.0], [288.0, 40.0], [288.0, 48.0], [280.0, 48.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead52: {compose: [route52, clear]}
  slot52l: {follow: {leader: s52_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing52l: {compose: [slot52l, clear]}
  slot52r: {follow: {leader: s52_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing52r: {compose: [slot52r, clear]}
  route53: {patrol: {waypoints: [[300.0, 40.0], [308.0, 40.0], [308.0, 48.0], [300.0, 48.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead53: {compose: [route53, clear]}
  slot53l: {follow: {leader: s53_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing53l: {compose: [slot53l, clear]}
  slot53r: {follow: {leader: s53_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing53r: {compose: [slot53r, clear]}
  route54: {patrol: {waypoints: [[320.0, 40.0], [328.0, 40.0], [328.0, 48.0], [320.0, 48.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead54: {compose: [route54, clear]}
  slot54l: {follow: {leader: s54_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing54l: {compose: [slot54l, clear]}
  slot54r: {follow: {leader: s54_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing54r: {compose: [slot54r, clear]}
  route55: {patrol: {waypoints: [[340.0, 40.0], [348.0, 40.0], [348.0, 48.0], [340.0, 48.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead55: {compose: [route55, clear]}
  slot55l: {follow: {leader: s55_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing55l: {compose: [slot55l, clear]}
  slot55r: {follow: {leader: s55_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing55r: {compose: [slot55r, clear]}
  route56: {patrol: {waypoints: [[360.0, 40.0], [368.0, 40.0], [368.0, 48.0], [360.0, 48.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead56: {compose: [route56, clear]}
  slot56l: {follow: {leader: s56_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing56l: {compose: [slot56l, clear]}
  slot56r: {follow: {leader: s56_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing56r: {compose: [slot56r, clear]}
  route57: {patrol: {waypoints: [[0.0, 60.0], [8.0, 60.0], [8.0, 68.0], [0.0, 68.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead57: {compose: [route57, clear]}
  slot57l: {follow: {leader: s57_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing57l: {compose: [slot57l, clear]}
  slot57r: {follow: {leader: s57_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing57r: {compose: [slot57r, clear]}
  route58: {patrol: {waypoints: [[20.0, 60.0], [28.0, 60.0], [28.0, 68.0], [20.0, 68.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead58: {compose: [route58, clear]}
  slot58l: {follow: {leader: s58_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing58l: {compose: [slot58l, clear]}
  slot58r: {follow: {leader: s58_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing58r: {compose: [slot58r, clear]}
  route59: {patrol: {waypoints: [[40.0, 60.0], [48.0, 60.0], [48.0, 68.0], [40.0, 68.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead59: {compose: [route59, clear]}
  slot59l: {follow: {leader: s59_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing59l: {compose: [slot59l, clear]}
  slot59r: {follow: {leader: s59_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing59r: {compose: [slot59r, clear]}
  route60: {patrol: {waypoints: [[60.0, 60.0], [68.0, 60.0], [68.0, 68.0], [60.0, 68.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead60: {compose: [route60, clear]}
  slot60l: {follow: {leader: s60_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing60l: {compose: [slot60l, clear]}
  slot60r: {follow: {leader: s60_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing60r: {compose: [slot60r, clear]}
  route61: {patrol: {waypoints: [[80.0, 60.0], [88.0, 60.0], [88.0, 68.0], [80.0, 68.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead61: {compose: [route61, clear]}
  slot61l: {follow: {leader: s61_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing61l: {compose: [slot61l, clear]}
  slot61r: {follow: {leader: s61_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing61r: {compose: [slot61r, clear]}
  route62: {patrol: {waypoints: [[100.0, 60.0], [108.0, 60.0], [108.0, 68.0], [100.0, 68.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead62: {compose: [route62, clear]}
  slot62l: {follow: {leader: s62_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing62l: {compose: [slot62l, clear]}
  slot62r: {follow: {leader: s62_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing62r: {compose: [slot62r, clear]}
  route63: {patrol: {waypoints: [[120.0, 60.0], [128.0, 60.0], [128.0, 68.0], [120.0, 68.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead63: {compose: [route63, clear]}
  slot63l: {follow: {leader: s63_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing63l: {compose: [slot63l, clear]}
  slot63r: {follow: {leader: s63_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing63r: {compose: [slot63r, clear]}
  route64: {patrol: {waypoints: [[140.0, 60.0], [148.0, 60.0], [148.0, 68.0], [140.0, 68.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead64: {compose: [route64, clear]}
  slot64l: {follow: {leader: s64_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing64l: {compose: [slot64l, clear]}
  slot64r: {follow: {leader: s64_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing64r: {compose: [slot64r, clear]}
  route65: {patrol: {waypoints: [[160.0, 60.0], [168.0, 60.0], [168.0, 68.0], [160.0, 68.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead65: {compose: [route65, clear]}
  slot65l: {follow: {leader: s65_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing65l: {compose: [slot65l, clear]}
  slot65r: {follow: {leader: s65_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing65r: {compose: [slot65r, clear]}
  route66: {patrol: {waypoints: [[180.0, 60.0], [188.0, 60.0], [188.0, 68.0], [180.0, 68.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead66: {compose: [route66, clear]}
  slot66l: {follow: {leader: s66_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing66l: {compose: [slot66l, clear]}
  slot66r: {follow: {leader: s66_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing66r: {compose: [slot66r, clear]}
  route67: {patrol: {waypoints: [[200.0, 60.0], [208.0, 60.0], [208.0, 68.0], [200.0, 68.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead67: {compose: [route67, clear]}
  slot67l: {follow: {leader: s67_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing67l: {compose: [slot67l, clear]}
  slot67r: {follow: {leader: s67_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing67r: {compose: [slot67r, clear]}
  route68: {patrol: {waypoints: [[220.0, 60.0], [228.0, 60.0], [228.0, 68.0], [220.0, 68.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead68: {compose: [route68, clear]}
  slot68l: {follow: {leader: s68_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing68l: {compose: [slot68l, clear]}
  slot68r: {follow: {leader: s68_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing68r: {compose: [slot68r, clear]}
  route69: {patrol: {waypoints: [[240.0, 60.0], [248.0, 60.0], [248.0, 68.0], [240.0, 68.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead69: {compose: [route69, clear]}
  slot69l: {follow: {leader: s69_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing69l: {compose: [slot69l, clear]}
  slot69r: {follow: {leader: s69_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing69r: {compose: [slot69r, clear]}
  route70: {patrol: {waypoints: [[260.0, 60.0], [268.0, 60.0], [268.0, 68.0], [260.0, 68.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead70: {compose: [route70, clear]}
  slot70l: {follow: {leader: s70_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing70l: {compose: [slot70l, clear]}
  slot70r: {follow: {leader: s70_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing70r: {compose: [slot70r, clear]}
  route71: {patrol: {waypoints: [[280.0, 60.0], [288.0, 60.0], [288.0, 68.0], [280.0, 68.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead71: {compose: [route71, clear]}
  slot71l: {follow: {leader: s71_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing71l: {compose: [slot71l, clear]}
  slot71r: {follow: {leader: s71_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing71r: {compose: [slot71r, clear]}
  route72: {patrol: {waypoints: [[300.0, 60.0], [308.0, 60.0], [308.0, 68.0], [300.0, 68.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead72: {compose: [route72, clear]}
  slot72l: {follow: {leader: s72_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing72l: {compose: [slot72l, clear]}
  slot72r: {follow: {leader: s72_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing72r: {compose: [slot72r, clear]}
  route73: {patrol: {waypoints: [[320.0, 60.0], [328.0, 60.0], [328.0, 68.0], [320.0, 68.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead73: {compose: [route73, clear]}
  slot73l: {follow: {leader: s73_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing73l: {compose: [slot73l, clear]}
  slot73r: {follow: {leader: s73_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing73r: {compose: [slot73r, clear]}
  route74: {patrol: {waypoints: [[340.0, 60.0], [348.0, 60.0], [348.0, 68.0], [340.0, 68.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead74: {compose: [route74, clear]}
  slot74l: {follow: {leader: s74_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing74l: {compose: [slot74l, clear]}
  slot74r: {follow: {leader: s74_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing74r: {compose: [slot74r, clear]}
  route75: {patrol: {waypoints: [[360.0, 60.0], [368.0, 60.0], [368.0, 68.0], [360.0, 68.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead75: {compose: [route75, clear]}
  slot75l: {follow: {leader: s75_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing75l: {compose: [slot75l, clear]}
  slot75r: {follow: {leader: s75_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing75r: {compose: [slot75r, clear]}
  route76: {patrol: {waypoints: [[0.0, 80.0], [8.0, 80.0], [8.0, 88.0], [0.0, 88.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead76: {compose: [route76, clear]}
  slot76l: {follow: {leader: s76_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing76l: {compose: [slot76l, clear]}
  slot76r: {follow: {leader: s76_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing76r: {compose: [slot76r, clear]}
  route77: {patrol: {waypoints: [[20.0, 80.0], [28.0, 80.0], [28.0, 88.0], [20.0, 88.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead77: {compose: [route77, clear]}
  slot77l: {follow: {leader: s77_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing77l: {compose: [slot77l, clear]}
  slot77r: {follow: {leader: s77_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing77r: {compose: [slot77r, clear]}
  route78: {patrol: {waypoints: [[40.0, 80.0], [48.0, 80.0], [48.0, 88.0], [40.0, 88.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead78: {compose: [route78, clear]}
  slot78l: {follow: {leader: s78_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing78l: {compose: [slot78l, clear]}
  slot78r: {follow: {leader: s78_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing78r: {compose: [slot78r, clear]}
  route79: {patrol: {waypoints: [[60.0, 80.0], [68.0, 80.0], [68.0, 88.0], [60.0, 88.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead79: {compose: [route79, clear]}
  slot79l: {follow: {leader: s79_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing79l: {compose: [slot79l, clear]}
  slot79r: {follow: {leader: s79_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing79r: {compose: [slot79r, clear]}
  route80: {patrol: {waypoints: [[80.0, 80.0], [88.0, 80.0], [88.0, 88.0], [80.0, 88.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead80: {compose: [route80, clear]}
  slot80l: {follow: {leader: s80_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing80l: {compose: [slot80l, clear]}
  slot80r: {follow: {leader: s80_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing80r: {compose: [slot80r, clear]}
  route81: {patrol: {waypoints: [[100.0, 80.0], [108.0, 80.0], [108.0, 88.0], [100.0, 88.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead81: {compose: [route81, clear]}
  slot81l: {follow: {leader: s81_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing81l: {compose: [slot81l, clear]}
  slot81r: {follow: {leader: s81_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing81r: {compose: [slot81r, clear]}
  route82: {patrol: {waypoints: [[120.0, 80.0], [128.0, 80.0], [128.0, 88.0], [120.0, 88.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead82: {compose: [route82, clear]}
  slot82l: {follow: {leader: s82_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing82l: {compose: [slot82l, clear]}
  slot82r: {follow: {leader: s82_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing82r: {compose: [slot82r, clear]}
  route83: {patrol: {waypoints: [[140.0, 80.0], [148.0, 80.0], [148.0, 88.0], [140.0, 88.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead83: {compose: [route83, clear]}
  slot83l: {follow: {leader: s83_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing83l: {compose: [slot83l, clear]}
  slot83r: {follow: {leader: s83_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing83r: {compose: [slot83r, clear]}
  route84: {patrol: {waypoints: [[160.0, 80.0], [168.0, 80.0], [168.0, 88.0], [160.0, 88.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead84: {compose: [route84, clear]}
  slot84l: {follow: {leader: s84_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing84l: {compose: [slot84l, clear]}
  slot84r: {follow: {leader: s84_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing84r: {compose: [slot84r, clear]}
  route85: {patrol: {waypoints: [[180.0, 80.0], [188.0, 80.0], [188.0, 88.0], [180.0, 88.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead85: {compose: [route85, clear]}
  slot85l: {follow: {leader: s85_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing85l: {compose: [slot85l, clear]}
  slot85r: {follow: {leader: s85_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing85r: {compose: [slot85r, clear]}
  route86: {patrol: {waypoints: [[200.0, 80.0], [208.0, 80.0], [208.0, 88.0], [200.0, 88.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead86: {compose: [route86, clear]}
  slot86l: {follow: {leader: s86_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing86l: {compose: [slot86l, clear]}
  slot86r: {follow: {leader: s86_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing86r: {compose: [slot86r, clear]}
  route87: {patrol: {waypoints: [[220.0, 80.0], [228.0, 80.0], [228.0, 88.0], [220.0, 88.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead87: {compose: [route87, clear]}
  slot87l: {follow: {leader: s87_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing87l: {compose: [slot87l, clear]}
  slot87r: {follow: {leader: s87_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing87r: {compose: [slot87r, clear]}
  route88: {patrol: {waypoints: [[240.0, 80.0], [248.0, 80.0], [248.0, 88.0], [240.0, 88.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead88: {compose: [route88, clear]}
  slot88l: {follow: {leader: s88_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing88l: {compose: [slot88l, clear]}
  slot88r: {follow: {leader: s88_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing88r: {compose: [slot88r, clear]}
  route89: {patrol: {waypoints: [[260.0, 80.0], [268.0, 80.0], [268.0, 88.0], [260.0, 88.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead89: {compose: [route89, clear]}
  slot89l: {follow: {leader: s89_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing89l: {compose: [slot89l, clear]}
  slot89r: {follow: {leader: s89_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing89r: {compose: [slot89r, clear]}
  route90: {patrol: {waypoints: [[280.0, 80.0], [288.0, 80.0], [288.0, 88.0], [280.0, 88.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead90: {compose: [route90, clear]}
  slot90l: {follow: {leader: s90_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing90l: {compose: [slot90l, clear]}
  slot90r: {follow: {leader: s90_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing90r: {compose: [slot90r, clear]}
  route91: {patrol: {waypoints: [[300.0, 80.0], [308.0, 80.0], [308.0, 88.0], [300.0, 88.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead91: {compose: [route91, clear]}
  slot91l: {follow: {leader: s91_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing91l: {compose: [slot91l, clear]}
  slot91r: {follow: {leader: s91_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing91r: {compose: [slot91r, clear]}
  route92: {patrol: {waypoints: [[320.0, 80.0], [328.0, 80.0], [328.0, 88.0], [320.0, 88.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead92: {compose: [route92, clear]}
  slot92l: {follow: {leader: s92_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing92l: {compose: [slot92l, clear]}
  slot92r: {follow: {leader: s92_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing92r: {compose: [slot92r, clear]}
  route93: {patrol: {waypoints: [[340.0, 80.0], [348.0, 80.0], [348.0, 88.0], [340.0, 88.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead93: {compose: [route93, clear]}
  slot93l: {follow: {leader: s93_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing93l: {compose: [slot93l, clear]}
  slot93r: {follow: {leader: s93_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing93r: {compose: [slot93r, clear]}
  route94: {patrol: {waypoints: [[360.0, 80.0], [368.0, 80.0], [368.0, 88.0], [360.0, 88.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead94: {compose: [route94, clear]}
  slot94l: {follow: {leader: s94_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing94l: {compose: [slot94l, clear]}
  slot94r: {follow: {leader: s94_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing94r: {compose: [slot94r, clear]}
  route95: {patrol: {waypoints: [[0.0, 100.0], [8.0, 100.0], [8.0, 108.0], [0.0, 108.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead95: {compose: [route95, clear]}
  slot95l: {follow: {leader: s95_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing95l: {compose: [slot95l, clear]}
  slot95r: {follow: {leader: s95_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing95r: {compose: [slot95r, clear]}
  route96: {patrol: {waypoints: [[20.0, 100.0], [28.0, 100.0], [28.0, 108.0], [20.0, 108.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead96: {compose: [route96, clear]}
  slot96l: {follow: {leader: s96_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing96l: {compose: [slot96l, clear]}
  slot96r: {follow: {leader: s96_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing96r: {compose: [slot96r, clear]}
  route97: {patrol: {waypoints: [[40.0, 100.0], [48.0, 100.0], [48.0, 108.0], [40.0, 108.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead97: {compose: [route97, clear]}
  slot97l: {follow: {leader: s97_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing97l: {compose: [slot97l, clear]}
  slot97r: {follow: {leader: s97_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing97r: {compose: [slot97r, clear]}
  route98: {patrol: {waypoints: [[60.0, 100.0], [68.0, 100.0], [68.0, 108.0], [60.0, 108.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead98: {compose: [route98, clear]}
  slot98l: {follow: {leader: s98_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing98l: {compose: [slot98l, clear]}
  slot98r: {follow: {leader: s98_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing98r: {compose: [slot98r, clear]}
  route99: {patrol: {waypoints: [[80.0, 100.0], [88.0, 100.0], [88.0, 108.0], [80.0, 108.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead99: {compose: [route99, clear]}
  slot99l: {follow: {leader: s99_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing99l: {compose: [slot99l, clear]}
  slot99r: {follow: {leader: s99_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing99r: {compose: [slot99r, clear]}
  route100: {patrol: {waypoints: [[100.0, 100.0], [108.0, 100.0], [108.0, 108.0], [100.0, 108.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead100: {compose: [route100, clear]}
  slot100l: {follow: {leader: s100_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing100l: {compose: [slot100l, clear]}
  slot100r: {follow: {leader: s100_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing100r: {compose: [slot100r, clear]}
  route101: {patrol: {waypoints: [[120.0, 100.0], [128.0, 100.0], [128.0, 108.0], [120.0, 108.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead101: {compose: [route101, clear]}
  slot101l: {follow: {leader: s101_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing101l: {compose: [slot101l, clear]}
  slot101r: {follow: {leader: s101_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing101r: {compose: [slot101r, clear]}
  route102: {patrol: {waypoints: [[140.0, 100.0], [148.0, 100.0], [148.0, 108.0], [140.0, 108.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead102: {compose: [route102, clear]}
  slot102l: {follow: {leader: s102_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing102l: {compose: [slot102l, clear]}
  slot102r: {follow: {leader: s102_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing102r: {compose: [slot102r, clear]}
  route103: {patrol: {waypoints: [[160.0, 100.0], [168.0, 100.0], [168.0, 108.0], [160.0, 108.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead103: {compose: [route103, clear]}
  slot103l: {follow: {leader: s103_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing103l: {compose: [slot103l, clear]}
  slot103r: {follow: {leader: s103_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing103r: {compose: [slot103r, clear]}
  route104: {patrol: {waypoints: [[180.0, 100.0], [188.0, 100.0], [188.0, 108.0], [180.0, 108.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead104: {compose: [route104, clear]}
  slot104l: {follow: {leader: s104_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing104l: {compose: [slot104l, clear]}
  slot104r: {follow: {leader: s104_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing104r: {compose: [slot104r, clear]}
  route105: {patrol: {waypoints: [[200.0, 100.0], [208.0, 100.0], [208.0, 108.0], [200.0, 108.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead105: {compose: [route105, clear]}
  slot105l: {follow: {leader: s105_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing105l: {compose: [slot105l, clear]}
  slot105r: {follow: {leader: s105_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing105r: {compose: [slot105r, clear]}
  route106: {patrol: {waypoints: [[220.0, 100.0], [228.0, 100.0], [228.0, 108.0], [220.0, 108.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead106: {compose: [route106, clear]}
  slot106l: {follow: {leader: s106_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing106l: {compose: [slot106l, clear]}
  slot106r: {follow: {leader: s106_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing106r: {compose: [slot106r, clear]}
  route107: {patrol: {waypoints: [[240.0, 100.0], [248.0, 100.0], [248.0, 108.0], [240.0, 108.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead107: {compose: [route107, clear]}
  slot107l: {follow: {leader: s107_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing107l: {compose: [slot107l, clear]}
  slot107r: {follow: {leader: s107_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing107r: {compose: [slot107r, clear]}
  route108: {patrol: {waypoints: [[260.0, 100.0], [268.0, 100.0], [268.0, 108.0], [260.0, 108.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead108: {compose: [route108, clear]}
  slot108l: {follow: {leader: s108_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing108l: {compose: [slot108l, clear]}
  slot108r: {follow: {leader: s108_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing108r: {compose: [slot108r, clear]}
  route109: {patrol: {waypoints: [[280.0, 100.0], [288.0, 100.0], [288.0, 108.0], [280.0, 108.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead109: {compose: [route109, clear]}
  slot109l: {follow: {leader: s109_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing109l: {compose: [slot109l, clear]}
  slot109r: {follow: {leader: s109_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing109r: {compose: [slot109r, clear]}
  route110: {patrol: {waypoints: [[300.0, 100.0], [308.0, 100.0], [308.0, 108.0], [300.0, 108.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead110: {compose: [route110, clear]}
  slot110l: {follow: {leader: s110_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing110l: {compose: [slot110l, clear]}
  slot110r: {follow: {leader: s110_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing110r: {compose: [slot110r, clear]}
  route111: {patrol: {waypoints: [[320.0, 100.0], [328.0, 100.0], [328.0, 108.0], [320.0, 108.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead111: {compose: [route111, clear]}
  slot111l: {follow: {leader: s111_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing111l: {compose: [slot111l, clear]}
  slot111r: {follow: {leader: s111_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing111r: {compose: [slot111r, clear]}
  route112: {patrol: {waypoints: [[340.0, 100.0], [348.0, 100.0], [348.0, 108.0], [340.0, 108.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead112: {compose: [route112, clear]}
  slot112l: {follow: {leader: s112_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing112l: {compose: [slot112l, clear]}
  slot112r: {follow: {leader: s112_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing112r: {compose: [slot112r, clear]}
  route113: {patrol: {waypoints: [[360.0, 100.0], [368.0, 100.0], [368.0, 108.0], [360.0, 108.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead113: {compose: [route113, clear]}
  slot113l: {follow: {leader: s113_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing113l: {compose: [slot113l, clear]}
  slot113r: {follow: {leader: s113_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing113r: {compose: [slot113r, clear]}
  route114: {patrol: {waypoints: [[0.0, 120.0], [8.0, 120.0], [8.0, 128.0], [0.0, 128.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead114: {compose: [route114, clear]}
  slot114l: {follow: {leader: s114_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing114l: {compose: [slot114l, clear]}
  slot114r: {follow: {leader: s114_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing114r: {compose: [slot114r, clear]}
  route115: {patrol: {waypoints: [[20.0, 120.0], [28.0, 120.0], [28.0, 128.0], [20.0, 128.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead115: {compose: [route115, clear]}
  slot115l: {follow: {leader: s115_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing115l: {compose: [slot115l, clear]}
  slot115r: {follow: {leader: s115_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing115r: {compose: [slot115r, clear]}
  route116: {patrol: {waypoints: [[40.0, 120.0], [48.0, 120.0], [48.0, 128.0], [40.0, 128.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead116: {compose: [route116, clear]}
  slot116l: {follow: {leader: s116_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing116l: {compose: [slot116l, clear]}
  slot116r: {follow: {leader: s116_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing116r: {compose: [slot116r, clear]}
  route117: {patrol: {waypoints: [[60.0, 120.0], [68.0, 120.0], [68.0, 128.0], [60.0, 128.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead117: {compose: [route117, clear]}
  slot117l: {follow: {leader: s117_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing117l: {compose: [slot117l, clear]}
  slot117r: {follow: {leader: s117_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing117r: {compose: [slot117r, clear]}
  route118: {patrol: {waypoints: [[80.0, 120.0], [88.0, 120.0], [88.0, 128.0], [80.0, 128.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead118: {compose: [route118, clear]}
  slot118l: {follow: {leader: s118_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing118l: {compose: [slot118l, clear]}
  slot118r: {follow: {leader: s118_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing118r: {compose: [slot118r, clear]}
  route119: {patrol: {waypoints: [[100.0, 120.0], [108.0, 120.0], [108.0, 128.0], [100.0, 128.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead119: {compose: [route119, clear]}
  slot119l: {follow: {leader: s119_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing119l: {compose: [slot119l, clear]}
  slot119r: {follow: {leader: s119_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing119r: {compose: [slot119r, clear]}
  route120: {patrol: {waypoints: [[120.0, 120.0], [128.0, 120.0], [128.0, 128.0], [120.0, 128.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead120: {compose: [route120, clear]}
  slot120l: {follow: {leader: s120_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing120l: {compose: [slot120l, clear]}
  slot120r: {follow: {leader: s120_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing120r: {compose: [slot120r, clear]}
  route121: {patrol: {waypoints: [[140.0, 120.0], [148.0, 120.0], [148.0, 128.0], [140.0, 128.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead121: {compose: [route121, clear]}
  slot121l: {follow: {leader: s121_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing121l: {compose: [slot121l, clear]}
  slot121r: {follow: {leader: s121_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing121r: {compose: [slot121r, clear]}
  route122: {patrol: {waypoints: [[160.0, 120.0], [168.0, 120.0], [168.0, 128.0], [160.0, 128.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead122: {compose: [route122, clear]}
  slot122l: {follow: {leader: s122_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing122l: {compose: [slot122l, clear]}
  slot122r: {follow: {leader: s122_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing122r: {compose: [slot122r, clear]}
  route123: {patrol: {waypoints: [[180.0, 120.0], [188.0, 120.0], [188.0, 128.0], [180.0, 128.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead123: {compose: [route123, clear]}
  slot123l: {follow: {leader: s123_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing123l: {compose: [slot123l, clear]}
  slot123r: {follow: {leader: s123_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing123r: {compose: [slot123r, clear]}
  route124: {patrol: {waypoints: [[200.0, 120.0], [208.0, 120.0], [208.0, 128.0], [200.0, 128.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead124: {compose: [route124, clear]}
  slot124l: {follow: {leader: s124_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing124l: {compose: [slot124l, clear]}
  slot124r: {follow: {leader: s124_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing124r: {compose: [slot124r, clear]}
  route125: {patrol: {waypoints: [[220.0, 120.0], [228.0, 120.0], [228.0, 128.0], [220.0, 128.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead125: {compose: [route125, clear]}
  slot125l: {follow: {leader: s125_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing125l: {compose: [slot125l, clear]}
  slot125r: {follow: {leader: s125_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing125r: {compose: [slot125r, clear]}
  route126: {patrol: {waypoints: [[240.0, 120.0], [248.0, 120.0], [248.0, 128.0], [240.0, 128.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead126: {compose: [route126, clear]}
  slot126l: {follow: {leader: s126_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing126l: {compose: [slot126l, clear]}
  slot126r: {follow: {leader: s126_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing126r: {compose: [slot126r, clear]}
  route127: {patrol: {waypoints: [[260.0, 120.0], [268.0, 120.0], [268.0, 128.0], [260.0, 128.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead127: {compose: [route127, clear]}
  slot127l: {follow: {leader: s127_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing127l: {compose: [slot127l, clear]}
  slot127r: {follow: {leader: s127_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing127r: {compose: [slot127r, clear]}
  route128: {patrol: {waypoints: [[280.0, 120.0], [288.0, 120.0], [288.0, 128.0], [280.0, 128.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead128: {compose: [route128, clear]}
  slot128l: {follow: {leader: s128_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing128l: {compose: [slot128l, clear]}
  slot128r: {follow: {leader: s128_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing128r: {compose: [slot128r, clear]}
  route129: {patrol: {waypoints: [[300.0, 120.0], [308.0, 120.0], [308.0, 128.0], [300.0, 128.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead129: {compose: [route129, clear]}
  slot129l: {follow: {leader: s129_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing129l: {compose: [slot129l, clear]}
  slot129r: {follow: {leader: s129_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing129r: {compose: [slot129r, clear]}
  route130: {patrol: {waypoints: [[320.0, 120.0], [328.0, 120.0], [328.0, 128.0], [320.0, 128.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead130: {compose: [route130, clear]}
  slot130l: {follow: {leader: s130_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing130l: {compose: [slot130l, clear]}
  slot130r: {follow: {leader: s130_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing130r: {compose: [slot130r, clear]}
  route131: {patrol: {waypoints: [[340.0, 120.0], [348.0, 120.0], [348.0, 128.0], [340.0, 128.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead131: {compose: [route131, clear]}
  slot131l: {follow: {leader: s131_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing131l: {compose: [slot131l, clear]}
  slot131r: {follow: {leader: s131_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing131r: {compose: [slot131r, clear]}
  route132: {patrol: {waypoints: [[360.0, 120.0], [368.0, 120.0], [368.0, 128.0], [360.0, 128.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead132: {compose: [route132, clear]}
  slot132l: {follow: {leader: s132_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing132l: {compose: [slot132l, clear]}
  slot132r: {follow: {leader: s132_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing132r: {compose: [slot132r, clear]}
  route133: {patrol: {waypoints: [[0.0, 140.0], [8.0, 140.0], [8.0, 148.0], [0.0, 148.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead133: {compose: [route133, clear]}
  slot133l: {follow: {leader: s133_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing133l: {compose: [slot133l, clear]}
  slot133r: {follow: {leader: s133_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing133r: {compose: [slot133r, clear]}
  route134: {patrol: {waypoints: [[20.0, 140.0], [28.0, 140.0], [28.0, 148.0], [20.0, 148.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead134: {compose: [route134, clear]}
  slot134l: {follow: {leader: s134_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing134l: {compose: [slot134l, clear]}
  slot134r: {follow: {leader: s134_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing134r: {compose: [slot134r, clear]}
  route135: {patrol: {waypoints: [[40.0, 140.0], [48.0, 140.0], [48.0, 148.0], [40.0, 148.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead135: {compose: [route135, clear]}
  slot135l: {follow: {leader: s135_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing135l: {compose: [slot135l, clear]}
  slot135r: {follow: {leader: s135_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing135r: {compose: [slot135r, clear]}
  route136: {patrol: {waypoints: [[60.0, 140.0], [68.0, 140.0], [68.0, 148.0], [60.0, 148.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead136: {compose: [route136, clear]}
  slot136l: {follow: {leader: s136_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing136l: {compose: [slot136l, clear]}
  slot136r: {follow: {leader: s136_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing136r: {compose: [slot136r, clear]}
  route137: {patrol: {waypoints: [[80.0, 140.0], [88.0, 140.0], [88.0, 148.0], [80.0, 148.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead137: {compose: [route137, clear]}
  slot137l: {follow: {leader: s137_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing137l: {compose: [slot137l, clear]}
  slot137r: {follow: {leader: s137_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing137r: {compose: [slot137r, clear]}
  route138: {patrol: {waypoints: [[100.0, 140.0], [108.0, 140.0], [108.0, 148.0], [100.0, 148.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead138: {compose: [route138, clear]}
  slot138l: {follow: {leader: s138_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing138l: {compose: [slot138l, clear]}
  slot138r: {follow: {leader: s138_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing138r: {compose: [slot138r, clear]}
  route139: {patrol: {waypoints: [[120.0, 140.0], [128.0, 140.0], [128.0, 148.0], [120.0, 148.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead139: {compose: [route139, clear]}
  slot139l: {follow: {leader: s139_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing139l: {compose: [slot139l, clear]}
  slot139r: {follow: {leader: s139_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing139r: {compose: [slot139r, clear]}
  route140: {patrol: {waypoints: [[140.0, 140.0], [148.0, 140.0], [148.0, 148.0], [140.0, 148.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead140: {compose: [route140, clear]}
  slot140l: {follow: {leader: s140_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing140l: {compose: [slot140l, clear]}
  slot140r: {follow: {leader: s140_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing140r: {compose: [slot140r, clear]}
  route141: {patrol: {waypoints: [[160.0, 140.0], [168.0, 140.0], [168.0, 148.0], [160.0, 148.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead141: {compose: [route141, clear]}
  slot141l: {follow: {leader: s141_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing141l: {compose: [slot141l, clear]}
  slot141r: {follow: {leader: s141_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing141r: {compose: [slot141r, clear]}
  route142: {patrol: {waypoints: [[180.0, 140.0], [188.0, 140.0], [188.0, 148.0], [180.0, 148.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead142: {compose: [route142, clear]}
  slot142l: {follow: {leader: s142_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing142l: {compose: [slot142l, clear]}
  slot142r: {follow: {leader: s142_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing142r: {compose: [slot142r, clear]}
  route143: {patrol: {waypoints: [[200.0, 140.0], [208.0, 140.0], [208.0, 148.0], [200.0, 148.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead143: {compose: [route143, clear]}
  slot143l: {follow: {leader: s143_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing143l: {compose: [slot143l, clear]}
  slot143r: {follow: {leader: s143_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing143r: {compose: [slot143r, clear]}
  route144: {patrol: {waypoints: [[220.0, 140.0], [228.0, 140.0], [228.0, 148.0], [220.0, 148.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead144: {compose: [route144, clear]}
  slot144l: {follow: {leader: s144_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing144l: {compose: [slot144l, clear]}
  slot144r: {follow: {leader: s144_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing144r: {compose: [slot144r, clear]}
  route145: {patrol: {waypoints: [[240.0, 140.0], [248.0, 140.0], [248.0, 148.0], [240.0, 148.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead145: {compose: [route145, clear]}
  slot145l: {follow: {leader: s145_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing145l: {compose: [slot145l, clear]}
  slot145r: {follow: {leader: s145_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing145r: {compose: [slot145r, clear]}
  route146: {patrol: {waypoints: [[260.0, 140.0], [268.0, 140.0], [268.0, 148.0], [260.0, 148.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead146: {compose: [route146, clear]}
  slot146l: {follow: {leader: s146_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing146l: {compose: [slot146l, clear]}
  slot146r: {follow: {leader: s146_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing146r: {compose: [slot146r, clear]}
  route147: {patrol: {waypoints: [[280.0, 140.0], [288.0, 140.0], [288.0, 148.0], [280.0, 148.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead147: {compose: [route147, clear]}
  slot147l: {follow: {leader: s147_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing147l: {compose: [slot147l, clear]}
  slot147r: {follow: {leader: s147_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing147r: {compose: [slot147r, clear]}
  route148: {patrol: {waypoints: [[300.0, 140.0], [308.0, 140.0], [308.0, 148.0], [300.0, 148.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead148: {compose: [route148, clear]}
  slot148l: {follow: {leader: s148_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing148l: {compose: [slot148l, clear]}
  slot148r: {follow: {leader: s148_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing148r: {compose: [slot148r, clear]}
  route149: {patrol: {waypoints: [[320.0, 140.0], [328.0, 140.0], [328.0, 148.0], [320.0, 148.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead149: {compose: [route149, clear]}
  slot149l: {follow: {leader: s149_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing149l: {compose: [slot149l, clear]}
  slot149r: {follow: {leader: s149_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing149r: {compose: [slot149r, clear]}
  route150: {patrol: {waypoints: [[340.0, 140.0], [348.0, 140.0], [348.0, 148.0], [340.0, 148.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead150: {compose: [route150, clear]}
  slot150l: {follow: {leader: s150_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing150l: {compose: [slot150l, clear]}
  slot150r: {follow: {leader: s150_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing150r: {compose: [slot150r, clear]}
  route151: {patrol: {waypoints: [[360.0, 140.0], [368.0, 140.0], [368.0, 148.0], [360.0, 148.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead151: {compose: [route151, clear]}
  slot151l: {follow: {leader: s151_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing151l: {compose: [slot151l, clear]}
  slot151r: {follow: {leader: s151_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing151r: {compose: [slot151r, clear]}
  route152: {patrol: {waypoints: [[0.0, 160.0], [8.0, 160.0], [8.0, 168.0], [0.0, 168.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead152: {compose: [route152, clear]}
  slot152l: {follow: {leader: s152_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing152l: {compose: [slot152l, clear]}
  slot152r: {follow: {leader: s152_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing152r: {compose: [slot152r, clear]}
  route153: {patrol: {waypoints: [[20.0, 160.0], [28.0, 160.0], [28.0, 168.0], [20.0, 168.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead153: {compose: [route153, clear]}
  slot153l: {follow: {leader: s153_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing153l: {compose: [slot153l, clear]}
  slot153r: {follow: {leader: s153_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing153r: {compose: [slot153r, clear]}
  route154: {patrol: {waypoints: [[40.0, 160.0], [48.0, 160.0], [48.0, 168.0], [40.0, 168.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead154: {compose: [route154, clear]}
  slot154l: {follow: {leader: s154_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing154l: {compose: [slot154l, clear]}
  slot154r: {follow: {leader: s154_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing154r: {compose: [slot154r, clear]}
  route155: {patrol: {waypoints: [[60.0, 160.0], [68.0, 160.0], [68.0, 168.0], [60.0, 168.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead155: {compose: [route155, clear]}
  slot155l: {follow: {leader: s155_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing155l: {compose: [slot155l, clear]}
  slot155r: {follow: {leader: s155_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing155r: {compose: [slot155r, clear]}
  route156: {patrol: {waypoints: [[80.0, 160.0], [88.0, 160.0], [88.0, 168.0], [80.0, 168.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead156: {compose: [route156, clear]}
  slot156l: {follow: {leader: s156_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing156l: {compose: [slot156l, clear]}
  slot156r: {follow: {leader: s156_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing156r: {compose: [slot156r, clear]}
  route157: {patrol: {waypoints: [[100.0, 160.0], [108.0, 160.0], [108.0, 168.0], [100.0, 168.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead157: {compose: [route157, clear]}
  slot157l: {follow: {leader: s157_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing157l: {compose: [slot157l, clear]}
  slot157r: {follow: {leader: s157_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing157r: {compose: [slot157r, clear]}
  route158: {patrol: {waypoints: [[120.0, 160.0], [128.0, 160.0], [128.0, 168.0], [120.0, 168.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead158: {compose: [route158, clear]}
  slot158l: {follow: {leader: s158_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing158l: {compose: [slot158l, clear]}
  slot158r: {follow: {leader: s158_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing158r: {compose: [slot158r, clear]}
  route159: {patrol: {waypoints: [[140.0, 160.0], [148.0, 160.0], [148.0, 168.0], [140.0, 168.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead159: {compose: [route159, clear]}
  slot159l: {follow: {leader: s159_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing159l: {compose: [slot159l, clear]}
  slot159r: {follow: {leader: s159_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing159r: {compose: [slot159r, clear]}
  route160: {patrol: {waypoints: [[160.0, 160.0], [168.0, 160.0], [168.0, 168.0], [160.0, 168.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead160: {compose: [route160, clear]}
  slot160l: {follow: {leader: s160_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing160l: {compose: [slot160l, clear]}
  slot160r: {follow: {leader: s160_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing160r: {compose: [slot160r, clear]}
  route161: {patrol: {waypoints: [[180.0, 160.0], [188.0, 160.0], [188.0, 168.0], [180.0, 168.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead161: {compose: [route161, clear]}
  slot161l: {follow: {leader: s161_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing161l: {compose: [slot161l, clear]}
  slot161r: {follow: {leader: s161_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing161r: {compose: [slot161r, clear]}
  route162: {patrol: {waypoints: [[200.0, 160.0], [208.0, 160.0], [208.0, 168.0], [200.0, 168.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead162: {compose: [route162, clear]}
  slot162l: {follow: {leader: s162_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing162l: {compose: [slot162l, clear]}
  slot162r: {follow: {leader: s162_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing162r: {compose: [slot162r, clear]}
  route163: {patrol: {waypoints: [[220.0, 160.0], [228.0, 160.0], [228.0, 168.0], [220.0, 168.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead163: {compose: [route163, clear]}
  slot163l: {follow: {leader: s163_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing163l: {compose: [slot163l, clear]}
  slot163r: {follow: {leader: s163_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing163r: {compose: [slot163r, clear]}
  route164: {patrol: {waypoints: [[240.0, 160.0], [248.0, 160.0], [248.0, 168.0], [240.0, 168.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead164: {compose: [route164, clear]}
  slot164l: {follow: {leader: s164_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing164l: {compose: [slot164l, clear]}
  slot164r: {follow: {leader: s164_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing164r: {compose: [slot164r, clear]}
  route165: {patrol: {waypoints: [[260.0, 160.0], [268.0, 160.0], [268.0, 168.0], [260.0, 168.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead165: {compose: [route165, clear]}
  slot165l: {follow: {leader: s165_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing165l: {compose: [slot165l, clear]}
  slot165r: {follow: {leader: s165_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing165r: {compose: [slot165r, clear]}
  route166: {patrol: {waypoints: [[280.0, 160.0], [288.0, 160.0], [288.0, 168.0], [280.0, 168.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead166: {compose: [route166, clear]}
  slot166l: {follow: {leader: s166_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing166l: {compose: [slot166l, clear]}
  slot166r: {follow: {leader: s166_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing166r: {compose: [slot166r, clear]}
  route167: {patrol: {waypoints: [[300.0, 160.0], [308.0, 160.0], [308.0, 168.0], [300.0, 168.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead167: {compose: [route167, clear]}
  slot167l: {follow: {leader: s167_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing167l: {compose: [slot167l, clear]}
  slot167r: {follow: {leader: s167_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing167r: {compose: [slot167r, clear]}
  route168: {patrol: {waypoints: [[320.0, 160.0], [328.0, 160.0], [328.0, 168.0], [320.0, 168.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead168: {compose: [route168, clear]}
  slot168l: {follow: {leader: s168_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing168l: {compose: [slot168l, clear]}
  slot168r: {follow: {leader: s168_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing168r: {compose: [slot168r, clear]}
  route169: {patrol: {waypoints: [[340.0, 160.0], [348.0, 160.0], [348.0, 168.0], [340.0, 168.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead169: {compose: [route169, clear]}
  slot169l: {follow: {leader: s169_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing169l: {compose: [slot169l, clear]}
  slot169r: {follow: {leader: s169_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing169r: {compose: [slot169r, clear]}
  route170: {patrol: {waypoints: [[360.0, 160.0], [368.0, 160.0], [368.0, 168.0], [360.0, 168.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead170: {compose: [route170, clear]}
  slot170l: {follow: {leader: s170_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing170l: {compose: [slot170l, clear]}
  slot170r: {follow: {leader: s170_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing170r: {compose: [slot170r, clear]}
  route171: {patrol: {waypoints: [[0.0, 180.0], [8.0, 180.0], [8.0, 188.0], [0.0, 188.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead171: {compose: [route171, clear]}
  slot171l: {follow: {leader: s171_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing171l: {compose: [slot171l, clear]}
  slot171r: {follow: {leader: s171_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing171r: {compose: [slot171r, clear]}
  route172: {patrol: {waypoints: [[20.0, 180.0], [28.0, 180.0], [28.0, 188.0], [20.0, 188.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead172: {compose: [route172, clear]}
  slot172l: {follow: {leader: s172_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing172l: {compose: [slot172l, clear]}
  slot172r: {follow: {leader: s172_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing172r: {compose: [slot172r, clear]}
  route173: {patrol: {waypoints: [[40.0, 180.0], [48.0, 180.0], [48.0, 188.0], [40.0, 188.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead173: {compose: [route173, clear]}
  slot173l: {follow: {leader: s173_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing173l: {compose: [slot173l, clear]}
  slot173r: {follow: {leader: s173_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing173r: {compose: [slot173r, clear]}
  route174: {patrol: {waypoints: [[60.0, 180.0], [68.0, 180.0], [68.0, 188.0], [60.0, 188.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead174: {compose: [route174, clear]}
  slot174l: {follow: {leader: s174_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing174l: {compose: [slot174l, clear]}
  slot174r: {follow: {leader: s174_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing174r: {compose: [slot174r, clear]}
  route175: {patrol: {waypoints: [[80.0, 180.0], [88.0, 180.0], [88.0, 188.0], [80.0, 188.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead175: {compose: [route175, clear]}
  slot175l: {follow: {leader: s175_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing175l: {compose: [slot175l, clear]}
  slot175r: {follow: {leader: s175_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing175r: {compose: [slot175r, clear]}
  route176: {patrol: {waypoints: [[100.0, 180.0], [108.0, 180.0], [108.0, 188.0], [100.0, 188.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead176: {compose: [route176, clear]}
  slot176l: {follow: {leader: s176_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing176l: {compose: [slot176l, clear]}
  slot176r: {follow: {leader: s176_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing176r: {compose: [slot176r, clear]}
  route177: {patrol: {waypoints: [[120.0, 180.0], [128.0, 180.0], [128.0, 188.0], [120.0, 188.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead177: {compose: [route177, clear]}
  slot177l: {follow: {leader: s177_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing177l: {compose: [slot177l, clear]}
  slot177r: {follow: {leader: s177_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing177r: {compose: [slot177r, clear]}
  route178: {patrol: {waypoints: [[140.0, 180.0], [148.0, 180.0], [148.0, 188.0], [140.0, 188.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead178: {compose: [route178, clear]}
  slot178l: {follow: {leader: s178_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing178l: {compose: [slot178l, clear]}
  slot178r: {follow: {leader: s178_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing178r: {compose: [slot178r, clear]}
  route179: {patrol: {waypoints: [[160.0, 180.0], [168.0, 180.0], [168.0, 188.0], [160.0, 188.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead179: {compose: [route179, clear]}
  slot179l: {follow: {leader: s179_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing179l: {compose: [slot179l, clear]}
  slot179r: {follow: {leader: s179_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing179r: {compose: [slot179r, clear]}
  route180: {patrol: {waypoints: [[180.0, 180.0], [188.0, 180.0], [188.0, 188.0], [180.0, 188.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead180: {compose: [route180, clear]}
  slot180l: {follow: {leader: s180_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing180l: {compose: [slot180l, clear]}
  slot180r: {follow: {leader: s180_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing180r: {compose: [slot180r, clear]}
  route181: {patrol: {waypoints: [[200.0, 180.0], [208.0, 180.0], [208.0, 188.0], [200.0, 188.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead181: {compose: [route181, clear]}
  slot181l: {follow: {leader: s181_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing181l: {compose: [slot181l, clear]}
  slot181r: {follow: {leader: s181_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing181r: {compose: [slot181r, clear]}
  route182: {patrol: {waypoints: [[220.0, 180.0], [228.0, 180.0], [228.0, 188.0], [220.0, 188.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead182: {compose: [route182, clear]}
  slot182l: {follow: {leader: s182_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing182l: {compose: [slot182l, clear]}
  slot182r: {follow: {leader: s182_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing182r: {compose: [slot182r, clear]}
  route183: {patrol: {waypoints: [[240.0, 180.0], [248.0, 180.0], [248.0, 188.0], [240.0, 188.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead183: {compose: [route183, clear]}
  slot183l: {follow: {leader: s183_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing183l: {compose: [slot183l, clear]}
  slot183r: {follow: {leader: s183_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing183r: {compose: [slot183r, clear]}
  route184: {patrol: {waypoints: [[260.0, 180.0], [268.0, 180.0], [268.0, 188.0], [260.0, 188.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead184: {compose: [route184, clear]}
  slot184l: {follow: {leader: s184_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing184l: {compose: [slot184l, clear]}
  slot184r: {follow: {leader: s184_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing184r: {compose: [slot184r, clear]}
  route185: {patrol: {waypoints: [[280.0, 180.0], [288.0, 180.0], [288.0, 188.0], [280.0, 188.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead185: {compose: [route185, clear]}
  slot185l: {follow: {leader: s185_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing185l: {compose: [slot185l, clear]}
  slot185r: {follow: {leader: s185_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing185r: {compose: [slot185r, clear]}
  route186: {patrol: {waypoints: [[300.0, 180.0], [308.0, 180.0], [308.0, 188.0], [300.0, 188.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead186: {compose: [route186, clear]}
  slot186l: {follow: {leader: s186_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing186l: {compose: [slot186l, clear]}
  slot186r: {follow: {leader: s186_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing186r: {compose: [slot186r, clear]}
  route187: {patrol: {waypoints: [[320.0, 180.0], [328.0, 180.0], [328.0, 188.0], [320.0, 188.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead187: {compose: [route187, clear]}
  slot187l: {follow: {leader: s187_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing187l: {compose: [slot187l, clear]}
  slot187r: {follow: {leader: s187_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing187r: {compose: [slot187r, clear]}
  route188: {patrol: {waypoints: [[340.0, 180.0], [348.0, 180.0], [348.0, 188.0], [340.0, 188.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead188: {compose: [route188, clear]}
  slot188l: {follow: {leader: s188_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing188l: {compose: [slot188l, clear]}
  slot188r: {follow: {leader: s188_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing188r: {compose: [slot188r, clear]}
  route189: {patrol: {waypoints: [[360.0, 180.0], [368.0, 180.0], [368.0, 188.0], [360.0, 188.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead189: {compose: [route189, clear]}
  slot189l: {follow: {leader: s189_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing189l: {compose: [slot189l, clear]}
  slot189r: {follow: {leader: s189_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing189r: {compose: [slot189r, clear]}
  route190: {patrol: {waypoints: [[0.0, 200.0], [8.0, 200.0], [8.0, 208.0], [0.0, 208.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead190: {compose: [route190, clear]}
  slot190l: {follow: {leader: s190_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing190l: {compose: [slot190l, clear]}
  slot190r: {follow: {leader: s190_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing190r: {compose: [slot190r, clear]}
  route191: {patrol: {waypoints: [[20.0, 200.0], [28.0, 200.0], [28.0, 208.0], [20.0, 208.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead191: {compose: [route191, clear]}
  slot191l: {follow: {leader: s191_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing191l: {compose: [slot191l, clear]}
  slot191r: {follow: {leader: s191_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing191r: {compose: [slot191r, clear]}
  route192: {patrol: {waypoints: [[40.0, 200.0], [48.0, 200.0], [48.0, 208.0], [40.0, 208.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead192: {compose: [route192, clear]}
  slot192l: {follow: {leader: s192_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing192l: {compose: [slot192l, clear]}
  slot192r: {follow: {leader: s192_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing192r: {compose: [slot192r, clear]}
  route193: {patrol: {waypoints: [[60.0, 200.0], [68.0, 200.0], [68.0, 208.0], [60.0, 208.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead193: {compose: [route193, clear]}
  slot193l: {follow: {leader: s193_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing193l: {compose: [slot193l, clear]}
  slot193r: {follow: {leader: s193_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing193r: {compose: [slot193r, clear]}
  route194: {patrol: {waypoints: [[80.0, 200.0], [88.0, 200.0], [88.0, 208.0], [80.0, 208.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead194: {compose: [route194, clear]}
  slot194l: {follow: {leader: s194_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing194l: {compose: [slot194l, clear]}
  slot194r: {follow: {leader: s194_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing194r: {compose: [slot194r, clear]}
  route195: {patrol: {waypoints: [[100.0, 200.0], [108.0, 200.0], [108.0, 208.0], [100.0, 208.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead195: {compose: [route195, clear]}
  slot195l: {follow: {leader: s195_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing195l: {compose: [slot195l, clear]}
  slot195r: {follow: {leader: s195_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing195r: {compose: [slot195r, clear]}
  route196: {patrol: {waypoints: [[120.0, 200.0], [128.0, 200.0], [128.0, 208.0], [120.0, 208.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead196: {compose: [route196, clear]}
  slot196l: {follow: {leader: s196_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing196l: {compose: [slot196l, clear]}
  slot196r: {follow: {leader: s196_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing196r: {compose: [slot196r, clear]}
  route197: {patrol: {waypoints: [[140.0, 200.0], [148.0, 200.0], [148.0, 208.0], [140.0, 208.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead197: {compose: [route197, clear]}
  slot197l: {follow: {leader: s197_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing197l: {compose: [slot197l, clear]}
  slot197r: {follow: {leader: s197_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing197r: {compose: [slot197r, clear]}
  route198: {patrol: {waypoints: [[160.0, 200.0], [168.0, 200.0], [168.0, 208.0], [160.0, 208.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead198: {compose: [route198, clear]}
  slot198l: {follow: {leader: s198_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing198l: {compose: [slot198l, clear]}
  slot198r: {follow: {leader: s198_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing198r: {compose: [slot198r, clear]}
  route199: {patrol: {waypoints: [[180.0, 200.0], [188.0, 200.0], [188.0, 208.0], [180.0, 208.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead199: {compose: [route199, clear]}
  slot199l: {follow: {leader: s199_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing199l: {compose: [slot199l, clear]}
  slot199r: {follow: {leader: s199_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing199r: {compose: [slot199r, clear]}
  route200: {patrol: {waypoints: [[200.0, 200.0], [208.0, 200.0], [208.0, 208.0], [200.0, 208.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead200: {compose: [route200, clear]}
  slot200l: {follow: {leader: s200_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing200l: {compose: [slot200l, clear]}
  slot200r: {follow: {leader: s200_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing200r: {compose: [slot200r, clear]}
  route201: {patrol: {waypoints: [[220.0, 200.0], [228.0, 200.0], [228.0, 208.0], [220.0, 208.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead201: {compose: [route201, clear]}
  slot201l: {follow: {leader: s201_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing201l: {compose: [slot201l, clear]}
  slot201r: {follow: {leader: s201_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing201r: {compose: [slot201r, clear]}
  route202: {patrol: {waypoints: [[240.0, 200.0], [248.0, 200.0], [248.0, 208.0], [240.0, 208.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead202: {compose: [route202, clear]}
  slot202l: {follow: {leader: s202_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing202l: {compose: [slot202l, clear]}
  slot202r: {follow: {leader: s202_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing202r: {compose: [slot202r, clear]}
  route203: {patrol: {waypoints: [[260.0, 200.0], [268.0, 200.0], [268.0, 208.0], [260.0, 208.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead203: {compose: [route203, clear]}
  slot203l: {follow: {leader: s203_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing203l: {compose: [slot203l, clear]}
  slot203r: {follow: {leader: s203_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing203r: {compose: [slot203r, clear]}
  route204: {patrol: {waypoints: [[280.0, 200.0], [288.0, 200.0], [288.0, 208.0], [280.0, 208.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead204: {compose: [route204, clear]}
  slot204l: {follow: {leader: s204_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing204l: {compose: [slot204l, clear]}
  slot204r: {follow: {leader: s204_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing204r: {compose: [slot204r, clear]}
  route205: {patrol: {waypoints: [[300.0, 200.0], [308.0, 200.0], [308.0, 208.0], [300.0, 208.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead205: {compose: [route205, clear]}
  slot205l: {follow: {leader: s205_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing205l: {compose: [slot205l, clear]}
  slot205r: {follow: {leader: s205_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing205r: {compose: [slot205r, clear]}
  route206: {patrol: {waypoints: [[320.0, 200.0], [328.0, 200.0], [328.0, 208.0], [320.0, 208.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead206: {compose: [route206, clear]}
  slot206l: {follow: {leader: s206_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing206l: {compose: [slot206l, clear]}
  slot206r: {follow: {leader: s206_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing206r: {compose: [slot206r, clear]}
  route207: {patrol: {waypoints: [[340.0, 200.0], [348.0, 200.0], [348.0, 208.0], [340.0, 208.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead207: {compose: [route207, clear]}
  slot207l: {follow: {leader: s207_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing207l: {compose: [slot207l, clear]}
  slot207r: {follow: {leader: s207_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing207r: {compose: [slot207r, clear]}
  route208: {patrol: {waypoints: [[360.0, 200.0], [368.0, 200.0], [368.0, 208.0], [360.0, 208.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead208: {compose: [route208, clear]}
  slot208l: {follow: {leader: s208_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing208l: {compose: [slot208l, clear]}
  slot208r: {follow: {leader: s208_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing208r: {compose: [slot208r, clear]}
  route209: {patrol: {waypoints: [[0.0, 220.0], [8.0, 220.0], [8.0, 228.0], [0.0, 228.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead209: {compose: [route209, clear]}
  slot209l: {follow: {leader: s209_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing209l: {compose: [slot209l, clear]}
  slot209r: {follow: {leader: s209_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing209r: {compose: [slot209r, clear]}
  route210: {patrol: {waypoints: [[20.0, 220.0], [28.0, 220.0], [28.0, 228.0], [20.0, 228.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead210: {compose: [route210, clear]}
  slot210l: {follow: {leader: s210_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing210l: {compose: [slot210l, clear]}
  slot210r: {follow: {leader: s210_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing210r: {compose: [slot210r, clear]}
  route211: {patrol: {waypoints: [[40.0, 220.0], [48.0, 220.0], [48.0, 228.0], [40.0, 228.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead211: {compose: [route211, clear]}
  slot211l: {follow: {leader: s211_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing211l: {compose: [slot211l, clear]}
  slot211r: {follow: {leader: s211_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing211r: {compose: [slot211r, clear]}
  route212: {patrol: {waypoints: [[60.0, 220.0], [68.0, 220.0], [68.0, 228.0], [60.0, 228.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead212: {compose: [route212, clear]}
  slot212l: {follow: {leader: s212_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing212l: {compose: [slot212l, clear]}
  slot212r: {follow: {leader: s212_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing212r: {compose: [slot212r, clear]}
  route213: {patrol: {waypoints: [[80.0, 220.0], [88.0, 220.0], [88.0, 228.0], [80.0, 228.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead213: {compose: [route213, clear]}
  slot213l: {follow: {leader: s213_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing213l: {compose: [slot213l, clear]}
  slot213r: {follow: {leader: s213_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing213r: {compose: [slot213r, clear]}
  route214: {patrol: {waypoints: [[100.0, 220.0], [108.0, 220.0], [108.0, 228.0], [100.0, 228.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead214: {compose: [route214, clear]}
  slot214l: {follow: {leader: s214_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing214l: {compose: [slot214l, clear]}
  slot214r: {follow: {leader: s214_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing214r: {compose: [slot214r, clear]}
  route215: {patrol: {waypoints: [[120.0, 220.0], [128.0, 220.0], [128.0, 228.0], [120.0, 228.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead215: {compose: [route215, clear]}
  slot215l: {follow: {leader: s215_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing215l: {compose: [slot215l, clear]}
  slot215r: {follow: {leader: s215_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing215r: {compose: [slot215r, clear]}
  route216: {patrol: {waypoints: [[140.0, 220.0], [148.0, 220.0], [148.0, 228.0], [140.0, 228.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead216: {compose: [route216, clear]}
  slot216l: {follow: {leader: s216_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing216l: {compose: [slot216l, clear]}
  slot216r: {follow: {leader: s216_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing216r: {compose: [slot216r, clear]}
  route217: {patrol: {waypoints: [[160.0, 220.0], [168.0, 220.0], [168.0, 228.0], [160.0, 228.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead217: {compose: [route217, clear]}
  slot217l: {follow: {leader: s217_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing217l: {compose: [slot217l, clear]}
  slot217r: {follow: {leader: s217_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing217r: {compose: [slot217r, clear]}
  route218: {patrol: {waypoints: [[180.0, 220.0], [188.0, 220.0], [188.0, 228.0], [180.0, 228.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead218: {compose: [route218, clear]}
  slot218l: {follow: {leader: s218_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing218l: {compose: [slot218l, clear]}
  slot218r: {follow: {leader: s218_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing218r: {compose: [slot218r, clear]}
  route219: {patrol: {waypoints: [[200.0, 220.0], [208.0, 220.0], [208.0, 228.0], [200.0, 228.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead219: {compose: [route219, clear]}
  slot219l: {follow: {leader: s219_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing219l: {compose: [slot219l, clear]}
  slot219r: {follow: {leader: s219_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing219r: {compose: [slot219r, clear]}
  route220: {patrol: {waypoints: [[220.0, 220.0], [228.0, 220.0], [228.0, 228.0], [220.0, 228.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead220: {compose: [route220, clear]}
  slot220l: {follow: {leader: s220_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing220l: {compose: [slot220l, clear]}
  slot220r: {follow: {leader: s220_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing220r: {compose: [slot220r, clear]}
  route221: {patrol: {waypoints: [[240.0, 220.0], [248.0, 220.0], [248.0, 228.0], [240.0, 228.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead221: {compose: [route221, clear]}
  slot221l: {follow: {leader: s221_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing221l: {compose: [slot221l, clear]}
  slot221r: {follow: {leader: s221_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing221r: {compose: [slot221r, clear]}
  route222: {patrol: {waypoints: [[260.0, 220.0], [268.0, 220.0], [268.0, 228.0], [260.0, 228.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead222: {compose: [route222, clear]}
  slot222l: {follow: {leader: s222_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing222l: {compose: [slot222l, clear]}
  slot222r: {follow: {leader: s222_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing222r: {compose: [slot222r, clear]}
  route223: {patrol: {waypoints: [[280.0, 220.0], [288.0, 220.0], [288.0, 228.0], [280.0, 228.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead223: {compose: [route223, clear]}
  slot223l: {follow: {leader: s223_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing223l: {compose: [slot223l, clear]}
  slot223r: {follow: {leader: s223_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing223r: {compose: [slot223r, clear]}
  route224: {patrol: {waypoints: [[300.0, 220.0], [308.0, 220.0], [308.0, 228.0], [300.0, 228.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead224: {compose: [route224, clear]}
  slot224l: {follow: {leader: s224_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing224l: {compose: [slot224l, clear]}
  slot224r: {follow: {leader: s224_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing224r: {compose: [slot224r, clear]}
  route225: {patrol: {waypoints: [[320.0, 220.0], [328.0, 220.0], [328.0, 228.0], [320.0, 228.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead225: {compose: [route225, clear]}
  slot225l: {follow: {leader: s225_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing225l: {compose: [slot225l, clear]}
  slot225r: {follow: {leader: s225_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing225r: {compose: [slot225r, clear]}
  route226: {patrol: {waypoints: [[340.0, 220.0], [348.0, 220.0], [348.0, 228.0], [340.0, 228.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead226: {compose: [route226, clear]}
  slot226l: {follow: {leader: s226_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing226l: {compose: [slot226l, clear]}
  slot226r: {follow: {leader: s226_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing226r: {compose: [slot226r, clear]}
  route227: {patrol: {waypoints: [[360.0, 220.0], [368.0, 220.0], [368.0, 228.0], [360.0, 228.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead227: {compose: [route227, clear]}
  slot227l: {follow: {leader: s227_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing227l: {compose: [slot227l, clear]}
  slot227r: {follow: {leader: s227_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing227r: {compose: [slot227r, clear]}
  route228: {patrol: {waypoints: [[0.0, 240.0], [8.0, 240.0], [8.0, 248.0], [0.0, 248.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead228: {compose: [route228, clear]}
  slot228l: {follow: {leader: s228_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing228l: {compose: [slot228l, clear]}
  slot228r: {follow: {leader: s228_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing228r: {compose: [slot228r, clear]}
  route229: {patrol: {waypoints: [[20.0, 240.0], [28.0, 240.0], [28.0, 248.0], [20.0, 248.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead229: {compose: [route229, clear]}
  slot229l: {follow: {leader: s229_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing229l: {compose: [slot229l, clear]}
  slot229r: {follow: {leader: s229_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing229r: {compose: [slot229r, clear]}
  route230: {patrol: {waypoints: [[40.0, 240.0], [48.0, 240.0], [48.0, 248.0], [40.0, 248.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead230: {compose: [route230, clear]}
  slot230l: {follow: {leader: s230_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing230l: {compose: [slot230l, clear]}
  slot230r: {follow: {leader: s230_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing230r: {compose: [slot230r, clear]}
  route231: {patrol: {waypoints: [[60.0, 240.0], [68.0, 240.0], [68.0, 248.0], [60.0, 248.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead231: {compose: [route231, clear]}
  slot231l: {follow: {leader: s231_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing231l: {compose: [slot231l, clear]}
  slot231r: {follow: {leader: s231_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing231r: {compose: [slot231r, clear]}
  route232: {patrol: {waypoints: [[80.0, 240.0], [88.0, 240.0], [88.0, 248.0], [80.0, 248.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead232: {compose: [route232, clear]}
  slot232l: {follow: {leader: s232_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing232l: {compose: [slot232l, clear]}
  slot232r: {follow: {leader: s232_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing232r: {compose: [slot232r, clear]}
  route233: {patrol: {waypoints: [[100.0, 240.0], [108.0, 240.0], [108.0, 248.0], [100.0, 248.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead233: {compose: [route233, clear]}
  slot233l: {follow: {leader: s233_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing233l: {compose: [slot233l, clear]}
  slot233r: {follow: {leader: s233_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing233r: {compose: [slot233r, clear]}
  route234: {patrol: {waypoints: [[120.0, 240.0], [128.0, 240.0], [128.0, 248.0], [120.0, 248.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead234: {compose: [route234, clear]}
  slot234l: {follow: {leader: s234_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing234l: {compose: [slot234l, clear]}
  slot234r: {follow: {leader: s234_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing234r: {compose: [slot234r, clear]}
  route235: {patrol: {waypoints: [[140.0, 240.0], [148.0, 240.0], [148.0, 248.0], [140.0, 248.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead235: {compose: [route235, clear]}
  slot235l: {follow: {leader: s235_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing235l: {compose: [slot235l, clear]}
  slot235r: {follow: {leader: s235_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing235r: {compose: [slot235r, clear]}
  route236: {patrol: {waypoints: [[160.0, 240.0], [168.0, 240.0], [168.0, 248.0], [160.0, 248.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead236: {compose: [route236, clear]}
  slot236l: {follow: {leader: s236_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing236l: {compose: [slot236l, clear]}
  slot236r: {follow: {leader: s236_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing236r: {compose: [slot236r, clear]}
  route237: {patrol: {waypoints: [[180.0, 240.0], [188.0, 240.0], [188.0, 248.0], [180.0, 248.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead237: {compose: [route237, clear]}
  slot237l: {follow: {leader: s237_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing237l: {compose: [slot237l, clear]}
  slot237r: {follow: {leader: s237_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing237r: {compose: [slot237r, clear]}
  route238: {patrol: {waypoints: [[200.0, 240.0], [208.0, 240.0], [208.0, 248.0], [200.0, 248.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead238: {compose: [route238, clear]}
  slot238l: {follow: {leader: s238_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing238l: {compose: [slot238l, clear]}
  slot238r: {follow: {leader: s238_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing238r: {compose: [slot238r, clear]}
  route239: {patrol: {waypoints: [[220.0, 240.0], [228.0, 240.0], [228.0, 248.0], [220.0, 248.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead239: {compose: [route239, clear]}
  slot239l: {follow: {leader: s239_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing239l: {compose: [slot239l, clear]}
  slot239r: {follow: {leader: s239_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing239r: {compose: [slot239r, clear]}
  route240: {patrol: {waypoints: [[240.0, 240.0], [248.0, 240.0], [248.0, 248.0], [240.0, 248.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead240: {compose: [route240, clear]}
  slot240l: {follow: {leader: s240_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing240l: {compose: [slot240l, clear]}
  slot240r: {follow: {leader: s240_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing240r: {compose: [slot240r, clear]}
  route241: {patrol: {waypoints: [[260.0, 240.0], [268.0, 240.0], [268.0, 248.0], [260.0, 248.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead241: {compose: [route241, clear]}
  slot241l: {follow: {leader: s241_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing241l: {compose: [slot241l, clear]}
  slot241r: {follow: {leader: s241_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing241r: {compose: [slot241r, clear]}
  route242: {patrol: {waypoints: [[280.0, 240.0], [288.0, 240.0], [288.0, 248.0], [280.0, 248.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead242: {compose: [route242, clear]}
  slot242l: {follow: {leader: s242_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing242l: {compose: [slot242l, clear]}
  slot242r: {follow: {leader: s242_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing242r: {compose: [slot242r, clear]}
  route243: {patrol: {waypoints: [[300.0, 240.0], [308.0, 240.0], [308.0, 248.0], [300.0, 248.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead243: {compose: [route243, clear]}
  slot243l: {follow: {leader: s243_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing243l: {compose: [slot243l, clear]}
  slot243r: {follow: {leader: s243_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing243r: {compose: [slot243r, clear]}
  route244: {patrol: {waypoints: [[320.0, 240.0], [328.0, 240.0], [328.0, 248.0], [320.0, 248.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead244: {compose: [route244, clear]}
  slot244l: {follow: {leader: s244_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing244l: {compose: [slot244l, clear]}
  slot244r: {follow: {leader: s244_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing244r: {compose: [slot244r, clear]}
  route245: {patrol: {waypoints: [[340.0, 240.0], [348.0, 240.0], [348.0, 248.0], [340.0, 248.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead245: {compose: [route245, clear]}
  slot245l: {follow: {leader: s245_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing245l: {compose: [slot245l, clear]}
  slot245r: {follow: {leader: s245_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing245r: {compose: [slot245r, clear]}
  route246: {patrol: {waypoints: [[360.0, 240.0], [368.0, 240.0], [368.0, 248.0], [360.0, 248.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead246: {compose: [route246, clear]}
  slot246l: {follow: {leader: s246_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing246l: {compose: [slot246l, clear]}
  slot246r: {follow: {leader: s246_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing246r: {compose: [slot246r, clear]}
  route247: {patrol: {waypoints: [[0.0, 260.0], [8.0, 260.0], [8.0, 268.0], [0.0, 268.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead247: {compose: [route247, clear]}
  slot247l: {follow: {leader: s247_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing247l: {compose: [slot247l, clear]}
  slot247r: {follow: {leader: s247_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing247r: {compose: [slot247r, clear]}
  route248: {patrol: {waypoints: [[20.0, 260.0], [28.0, 260.0], [28.0, 268.0], [20.0, 268.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead248: {compose: [route248, clear]}
  slot248l: {follow: {leader: s248_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing248l: {compose: [slot248l, clear]}
  slot248r: {follow: {leader: s248_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing248r: {compose: [slot248r, clear]}
  route249: {patrol: {waypoints: [[40.0, 260.0], [48.0, 260.0], [48.0, 268.0], [40.0, 268.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead249: {compose: [route249, clear]}
  slot249l: {follow: {leader: s249_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing249l: {compose: [slot249l, clear]}
  slot249r: {follow: {leader: s249_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing249r: {compose: [slot249r, clear]}
  route250: {patrol: {waypoints: [[60.0, 260.0], [68.0, 260.0], [68.0, 268.0], [60.0, 268.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead250: {compose: [route250, clear]}
  slot250l: {follow: {leader: s250_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing250l: {compose: [slot250l, clear]}
  slot250r: {follow: {leader: s250_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing250r: {compose: [slot250r, clear]}
  route251: {patrol: {waypoints: [[80.0, 260.0], [88.0, 260.0], [88.0, 268.0], [80.0, 268.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead251: {compose: [route251, clear]}
  slot251l: {follow: {leader: s251_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing251l: {compose: [slot251l, clear]}
  slot251r: {follow: {leader: s251_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing251r: {compose: [slot251r, clear]}
  route252: {patrol: {waypoints: [[100.0, 260.0], [108.0, 260.0], [108.0, 268.0], [100.0, 268.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead252: {compose: [route252, clear]}
  slot252l: {follow: {leader: s252_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing252l: {compose: [slot252l, clear]}
  slot252r: {follow: {leader: s252_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing252r: {compose: [slot252r, clear]}
  route253: {patrol: {waypoints: [[120.0, 260.0], [128.0, 260.0], [128.0, 268.0], [120.0, 268.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead253: {compose: [route253, clear]}
  slot253l: {follow: {leader: s253_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing253l: {compose: [slot253l, clear]}
  slot253r: {follow: {leader: s253_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing253r: {compose: [slot253r, clear]}
  route254: {patrol: {waypoints: [[140.0, 260.0], [148.0, 260.0], [148.0, 268.0], [140.0, 268.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead254: {compose: [route254, clear]}
  slot254l: {follow: {leader: s254_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing254l: {compose: [slot254l, clear]}
  slot254r: {follow: {leader: s254_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing254r: {compose: [slot254r, clear]}
  route255: {patrol: {waypoints: [[160.0, 260.0], [168.0, 260.0], [168.0, 268.0], [160.0, 268.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead255: {compose: [route255, clear]}
  slot255l: {follow: {leader: s255_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing255l: {compose: [slot255l, clear]}
  slot255r: {follow: {leader: s255_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing255r: {compose: [slot255r, clear]}
  route256: {patrol: {waypoints: [[180.0, 260.0], [188.0, 260.0], [188.0, 268.0], [180.0, 268.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead256: {compose: [route256, clear]}
  slot256l: {follow: {leader: s256_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing256l: {compose: [slot256l, clear]}
  slot256r: {follow: {leader: s256_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing256r: {compose: [slot256r, clear]}
  route257: {patrol: {waypoints: [[200.0, 260.0], [208.0, 260.0], [208.0, 268.0], [200.0, 268.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead257: {compose: [route257, clear]}
  slot257l: {follow: {leader: s257_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing257l: {compose: [slot257l, clear]}
  slot257r: {follow: {leader: s257_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing257r: {compose: [slot257r, clear]}
  route258: {patrol: {waypoints: [[220.0, 260.0], [228.0, 260.0], [228.0, 268.0], [220.0, 268.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead258: {compose: [route258, clear]}
  slot258l: {follow: {leader: s258_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing258l: {compose: [slot258l, clear]}
  slot258r: {follow: {leader: s258_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing258r: {compose: [slot258r, clear]}
  route259: {patrol: {waypoints: [[240.0, 260.0], [248.0, 260.0], [248.0, 268.0], [240.0, 268.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead259: {compose: [route259, clear]}
  slot259l: {follow: {leader: s259_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing259l: {compose: [slot259l, clear]}
  slot259r: {follow: {leader: s259_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing259r: {compose: [slot259r, clear]}
  route260: {patrol: {waypoints: [[260.0, 260.0], [268.0, 260.0], [268.0, 268.0], [260.0, 268.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead260: {compose: [route260, clear]}
  slot260l: {follow: {leader: s260_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing260l: {compose: [slot260l, clear]}
  slot260r: {follow: {leader: s260_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing260r: {compose: [slot260r, clear]}
  route261: {patrol: {waypoints: [[280.0, 260.0], [288.0, 260.0], [288.0, 268.0], [280.0, 268.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead261: {compose: [route261, clear]}
  slot261l: {follow: {leader: s261_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing261l: {compose: [slot261l, clear]}
  slot261r: {follow: {leader: s261_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing261r: {compose: [slot261r, clear]}
  route262: {patrol: {waypoints: [[300.0, 260.0], [308.0, 260.0], [308.0, 268.0], [300.0, 268.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead262: {compose: [route262, clear]}
  slot262l: {follow: {leader: s262_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing262l: {compose: [slot262l, clear]}
  slot262r: {follow: {leader: s262_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing262r: {compose: [slot262r, clear]}
  route263: {patrol: {waypoints: [[320.0, 260.0], [328.0, 260.0], [328.0, 268.0], [320.0, 268.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead263: {compose: [route263, clear]}
  slot263l: {follow: {leader: s263_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing263l: {compose: [slot263l, clear]}
  slot263r: {follow: {leader: s263_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing263r: {compose: [slot263r, clear]}
  route264: {patrol: {waypoints: [[340.0, 260.0], [348.0, 260.0], [348.0, 268.0], [340.0, 268.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead264: {compose: [route264, clear]}
  slot264l: {follow: {leader: s264_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing264l: {compose: [slot264l, clear]}
  slot264r: {follow: {leader: s264_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing264r: {compose: [slot264r, clear]}
  route265: {patrol: {waypoints: [[360.0, 260.0], [368.0, 260.0], [368.0, 268.0], [360.0, 268.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead265: {compose: [route265, clear]}
  slot265l: {follow: {leader: s265_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing265l: {compose: [slot265l, clear]}
  slot265r: {follow: {leader: s265_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing265r: {compose: [slot265r, clear]}
  route266: {patrol: {waypoints: [[0.0, 280.0], [8.0, 280.0], [8.0, 288.0], [0.0, 288.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead266: {compose: [route266, clear]}
  slot266l: {follow: {leader: s266_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing266l: {compose: [slot266l, clear]}
  slot266r: {follow: {leader: s266_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing266r: {compose: [slot266r, clear]}
  route267: {patrol: {waypoints: [[20.0, 280.0], [28.0, 280.0], [28.0, 288.0], [20.0, 288.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead267: {compose: [route267, clear]}
  slot267l: {follow: {leader: s267_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing267l: {compose: [slot267l, clear]}
  slot267r: {follow: {leader: s267_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing267r: {compose: [slot267r, clear]}
  route268: {patrol: {waypoints: [[40.0, 280.0], [48.0, 280.0], [48.0, 288.0], [40.0, 288.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead268: {compose: [route268, clear]}
  slot268l: {follow: {leader: s268_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing268l: {compose: [slot268l, clear]}
  slot268r: {follow: {leader: s268_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing268r: {compose: [slot268r, clear]}
  route269: {patrol: {waypoints: [[60.0, 280.0], [68.0, 280.0], [68.0, 288.0], [60.0, 288.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead269: {compose: [route269, clear]}
  slot269l: {follow: {leader: s269_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing269l: {compose: [slot269l, clear]}
  slot269r: {follow: {leader: s269_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing269r: {compose: [slot269r, clear]}
  route270: {patrol: {waypoints: [[80.0, 280.0], [88.0, 280.0], [88.0, 288.0], [80.0, 288.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead270: {compose: [route270, clear]}
  slot270l: {follow: {leader: s270_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing270l: {compose: [slot270l, clear]}
  slot270r: {follow: {leader: s270_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing270r: {compose: [slot270r, clear]}
  route271: {patrol: {waypoints: [[100.0, 280.0], [108.0, 280.0], [108.0, 288.0], [100.0, 288.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead271: {compose: [route271, clear]}
  slot271l: {follow: {leader: s271_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing271l: {compose: [slot271l, clear]}
  slot271r: {follow: {leader: s271_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing271r: {compose: [slot271r, clear]}
  route272: {patrol: {waypoints: [[120.0, 280.0], [128.0, 280.0], [128.0, 288.0], [120.0, 288.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead272: {compose: [route272, clear]}
  slot272l: {follow: {leader: s272_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing272l: {compose: [slot272l, clear]}
  slot272r: {follow: {leader: s272_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing272r: {compose: [slot272r, clear]}
  route273: {patrol: {waypoints: [[140.0, 280.0], [148.0, 280.0], [148.0, 288.0], [140.0, 288.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead273: {compose: [route273, clear]}
  slot273l: {follow: {leader: s273_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing273l: {compose: [slot273l, clear]}
  slot273r: {follow: {leader: s273_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing273r: {compose: [slot273r, clear]}
  route274: {patrol: {waypoints: [[160.0, 280.0], [168.0, 280.0], [168.0, 288.0], [160.0, 288.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead274: {compose: [route274, clear]}
  slot274l: {follow: {leader: s274_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing274l: {compose: [slot274l, clear]}
  slot274r: {follow: {leader: s274_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing274r: {compose: [slot274r, clear]}
  route275: {patrol: {waypoints: [[180.0, 280.0], [188.0, 280.0], [188.0, 288.0], [180.0, 288.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead275: {compose: [route275, clear]}
  slot275l: {follow: {leader: s275_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing275l: {compose: [slot275l, clear]}
  slot275r: {follow: {leader: s275_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing275r: {compose: [slot275r, clear]}
  route276: {patrol: {waypoints: [[200.0, 280.0], [208.0, 280.0], [208.0, 288.0], [200.0, 288.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead276: {compose: [route276, clear]}
  slot276l: {follow: {leader: s276_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing276l: {compose: [slot276l, clear]}
  slot276r: {follow: {leader: s276_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing276r: {compose: [slot276r, clear]}
  route277: {patrol: {waypoints: [[220.0, 280.0], [228.0, 280.0], [228.0, 288.0], [220.0, 288.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead277: {compose: [route277, clear]}
  slot277l: {follow: {leader: s277_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing277l: {compose: [slot277l, clear]}
  slot277r: {follow: {leader: s277_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing277r: {compose: [slot277r, clear]}
  route278: {patrol: {waypoints: [[240.0, 280.0], [248.0, 280.0], [248.0, 288.0], [240.0, 288.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead278: {compose: [route278, clear]}
  slot278l: {follow: {leader: s278_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing278l: {compose: [slot278l, clear]}
  slot278r: {follow: {leader: s278_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing278r: {compose: [slot278r, clear]}
  route279: {patrol: {waypoints: [[260.0, 280.0], [268.0, 280.0], [268.0, 288.0], [260.0, 288.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead279: {compose: [route279, clear]}
  slot279l: {follow: {leader: s279_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing279l: {compose: [slot279l, clear]}
  slot279r: {follow: {leader: s279_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing279r: {compose: [slot279r, clear]}
  route280: {patrol: {waypoints: [[280.0, 280.0], [288.0, 280.0], [288.0, 288.0], [280.0, 288.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead280: {compose: [route280, clear]}
  slot280l: {follow: {leader: s280_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing280l: {compose: [slot280l, clear]}
  slot280r: {follow: {leader: s280_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing280r: {compose: [slot280r, clear]}
  route281: {patrol: {waypoints: [[300.0, 280.0], [308.0, 280.0], [308.0, 288.0], [300.0, 288.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead281: {compose: [route281, clear]}
  slot281l: {follow: {leader: s281_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing281l: {compose: [slot281l, clear]}
  slot281r: {follow: {leader: s281_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing281r: {compose: [slot281r, clear]}
  route282: {patrol: {waypoints: [[320.0, 280.0], [328.0, 280.0], [328.0, 288.0], [320.0, 288.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead282: {compose: [route282, clear]}
  slot282l: {follow: {leader: s282_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing282l: {compose: [slot282l, clear]}
  slot282r: {follow: {leader: s282_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing282r: {compose: [slot282r, clear]}
  route283: {patrol: {waypoints: [[340.0, 280.0], [348.0, 280.0], [348.0, 288.0], [340.0, 288.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead283: {compose: [route283, clear]}
  slot283l: {follow: {leader: s283_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing283l: {compose: [slot283l, clear]}
  slot283r: {follow: {leader: s283_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing283r: {compose: [slot283r, clear]}
  route284: {patrol: {waypoints: [[360.0, 280.0], [368.0, 280.0], [368.0, 288.0], [360.0, 288.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead284: {compose: [route284, clear]}
  slot284l: {follow: {leader: s284_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing284l: {compose: [slot284l, clear]}
  slot284r: {follow: {leader: s284_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing284r: {compose: [slot284r, clear]}
  route285: {patrol: {waypoints: [[0.0, 300.0], [8.0, 300.0], [8.0, 308.0], [0.0, 308.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead285: {compose: [route285, clear]}
  slot285l: {follow: {leader: s285_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing285l: {compose: [slot285l, clear]}
  slot285r: {follow: {leader: s285_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing285r: {compose: [slot285r, clear]}
  route286: {patrol: {waypoints: [[20.0, 300.0], [28.0, 300.0], [28.0, 308.0], [20.0, 308.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead286: {compose: [route286, clear]}
  slot286l: {follow: {leader: s286_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing286l: {compose: [slot286l, clear]}
  slot286r: {follow: {leader: s286_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing286r: {compose: [slot286r, clear]}
  route287: {patrol: {waypoints: [[40.0, 300.0], [48.0, 300.0], [48.0, 308.0], [40.0, 308.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead287: {compose: [route287, clear]}
  slot287l: {follow: {leader: s287_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing287l: {compose: [slot287l, clear]}
  slot287r: {follow: {leader: s287_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing287r: {compose: [slot287r, clear]}
  route288: {patrol: {waypoints: [[60.0, 300.0], [68.0, 300.0], [68.0, 308.0], [60.0, 308.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead288: {compose: [route288, clear]}
  slot288l: {follow: {leader: s288_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing288l: {compose: [slot288l, clear]}
  slot288r: {follow: {leader: s288_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing288r: {compose: [slot288r, clear]}
  route289: {patrol: {waypoints: [[80.0, 300.0], [88.0, 300.0], [88.0, 308.0], [80.0, 308.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead289: {compose: [route289, clear]}
  slot289l: {follow: {leader: s289_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing289l: {compose: [slot289l, clear]}
  slot289r: {follow: {leader: s289_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing289r: {compose: [slot289r, clear]}
  route290: {patrol: {waypoints: [[100.0, 300.0], [108.0, 300.0], [108.0, 308.0], [100.0, 308.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead290: {compose: [route290, clear]}
  slot290l: {follow: {leader: s290_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing290l: {compose: [slot290l, clear]}
  slot290r: {follow: {leader: s290_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing290r: {compose: [slot290r, clear]}
  route291: {patrol: {waypoints: [[120.0, 300.0], [128.0, 300.0], [128.0, 308.0], [120.0, 308.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead291: {compose: [route291, clear]}
  slot291l: {follow: {leader: s291_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing291l: {compose: [slot291l, clear]}
  slot291r: {follow: {leader: s291_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing291r: {compose: [slot291r, clear]}
  route292: {patrol: {waypoints: [[140.0, 300.0], [148.0, 300.0], [148.0, 308.0], [140.0, 308.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead292: {compose: [route292, clear]}
  slot292l: {follow: {leader: s292_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing292l: {compose: [slot292l, clear]}
  slot292r: {follow: {leader: s292_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing292r: {compose: [slot292r, clear]}
  route293: {patrol: {waypoints: [[160.0, 300.0], [168.0, 300.0], [168.0, 308.0], [160.0, 308.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead293: {compose: [route293, clear]}
  slot293l: {follow: {leader: s293_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing293l: {compose: [slot293l, clear]}
  slot293r: {follow: {leader: s293_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing293r: {compose: [slot293r, clear]}
  route294: {patrol: {waypoints: [[180.0, 300.0], [188.0, 300.0], [188.0, 308.0], [180.0, 308.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead294: {compose: [route294, clear]}
  slot294l: {follow: {leader: s294_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing294l: {compose: [slot294l, clear]}
  slot294r: {follow: {leader: s294_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing294r: {compose: [slot294r, clear]}
  route295: {patrol: {waypoints: [[200.0, 300.0], [208.0, 300.0], [208.0, 308.0], [200.0, 308.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead295: {compose: [route295, clear]}
  slot295l: {follow: {leader: s295_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing295l: {compose: [slot295l, clear]}
  slot295r: {follow: {leader: s295_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing295r: {compose: [slot295r, clear]}
  route296: {patrol: {waypoints: [[220.0, 300.0], [228.0, 300.0], [228.0, 308.0], [220.0, 308.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead296: {compose: [route296, clear]}
  slot296l: {follow: {leader: s296_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing296l: {compose: [slot296l, clear]}
  slot296r: {follow: {leader: s296_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing296r: {compose: [slot296r, clear]}
  route297: {patrol: {waypoints: [[240.0, 300.0], [248.0, 300.0], [248.0, 308.0], [240.0, 308.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead297: {compose: [route297, clear]}
  slot297l: {follow: {leader: s297_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing297l: {compose: [slot297l, clear]}
  slot297r: {follow: {leader: s297_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing297r: {compose: [slot297r, clear]}
  route298: {patrol: {waypoints: [[260.0, 300.0], [268.0, 300.0], [268.0, 308.0], [260.0, 308.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead298: {compose: [route298, clear]}
  slot298l: {follow: {leader: s298_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing298l: {compose: [slot298l, clear]}
  slot298r: {follow: {leader: s298_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing298r: {compose: [slot298r, clear]}
  route299: {patrol: {waypoints: [[280.0, 300.0], [288.0, 300.0], [288.0, 308.0], [280.0, 308.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead299: {compose: [route299, clear]}
  slot299l: {follow: {leader: s299_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing299l: {compose: [slot299l, clear]}
  slot299r: {follow: {leader: s299_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing299r: {compose: [slot299r, clear]}
  route300: {patrol: {waypoints: [[300.0, 300.0], [308.0, 300.0], [308.0, 308.0], [300.0, 308.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead300: {compose: [route300, clear]}
  slot300l: {follow: {leader: s300_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing300l: {compose: [slot300l, clear]}
  slot300r: {follow: {leader: s300_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing300r: {compose: [slot300r, clear]}
  route301: {patrol: {waypoints: [[320.0, 300.0], [328.0, 300.0], [328.0, 308.0], [320.0, 308.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead301: {compose: [route301, clear]}
  slot301l: {follow: {leader: s301_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing301l: {compose: [slot301l, clear]}
  slot301r: {follow: {leader: s301_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing301r: {compose: [slot301r, clear]}
  route302: {patrol: {waypoints: [[340.0, 300.0], [348.0, 300.0], [348.0, 308.0], [340.0, 308.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead302: {compose: [route302, clear]}
  slot302l: {follow: {leader: s302_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing302l: {compose: [slot302l, clear]}
  slot302r: {follow: {leader: s302_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing302r: {compose: [slot302r, clear]}
  route303: {patrol: {waypoints: [[360.0, 300.0], [368.0, 300.0], [368.0, 308.0], [360.0, 308.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead303: {compose: [route303, clear]}
  slot303l: {follow: {leader: s303_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing303l: {compose: [slot303l, clear]}
  slot303r: {follow: {leader: s303_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing303r: {compose: [slot303r, clear]}
  route304: {patrol: {waypoints: [[0.0, 320.0], [8.0, 320.0], [8.0, 328.0], [0.0, 328.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead304: {compose: [route304, clear]}
  slot304l: {follow: {leader: s304_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing304l: {compose: [slot304l, clear]}
  slot304r: {follow: {leader: s304_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing304r: {compose: [slot304r, clear]}
  route305: {patrol: {waypoints: [[20.0, 320.0], [28.0, 320.0], [28.0, 328.0], [20.0, 328.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead305: {compose: [route305, clear]}
  slot305l: {follow: {leader: s305_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing305l: {compose: [slot305l, clear]}
  slot305r: {follow: {leader: s305_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing305r: {compose: [slot305r, clear]}
  route306: {patrol: {waypoints: [[40.0, 320.0], [48.0, 320.0], [48.0, 328.0], [40.0, 328.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead306: {compose: [route306, clear]}
  slot306l: {follow: {leader: s306_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing306l: {compose: [slot306l, clear]}
  slot306r: {follow: {leader: s306_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing306r: {compose: [slot306r, clear]}
  route307: {patrol: {waypoints: [[60.0, 320.0], [68.0, 320.0], [68.0, 328.0], [60.0, 328.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead307: {compose: [route307, clear]}
  slot307l: {follow: {leader: s307_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing307l: {compose: [slot307l, clear]}
  slot307r: {follow: {leader: s307_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing307r: {compose: [slot307r, clear]}
  route308: {patrol: {waypoints: [[80.0, 320.0], [88.0, 320.0], [88.0, 328.0], [80.0, 328.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead308: {compose: [route308, clear]}
  slot308l: {follow: {leader: s308_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing308l: {compose: [slot308l, clear]}
  slot308r: {follow: {leader: s308_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing308r: {compose: [slot308r, clear]}
  route309: {patrol: {waypoints: [[100.0, 320.0], [108.0, 320.0], [108.0, 328.0], [100.0, 328.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead309: {compose: [route309, clear]}
  slot309l: {follow: {leader: s309_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing309l: {compose: [slot309l, clear]}
  slot309r: {follow: {leader: s309_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing309r: {compose: [slot309r, clear]}
  route310: {patrol: {waypoints: [[120.0, 320.0], [128.0, 320.0], [128.0, 328.0], [120.0, 328.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead310: {compose: [route310, clear]}
  slot310l: {follow: {leader: s310_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing310l: {compose: [slot310l, clear]}
  slot310r: {follow: {leader: s310_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing310r: {compose: [slot310r, clear]}
  route311: {patrol: {waypoints: [[140.0, 320.0], [148.0, 320.0], [148.0, 328.0], [140.0, 328.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead311: {compose: [route311, clear]}
  slot311l: {follow: {leader: s311_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing311l: {compose: [slot311l, clear]}
  slot311r: {follow: {leader: s311_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing311r: {compose: [slot311r, clear]}
  route312: {patrol: {waypoints: [[160.0, 320.0], [168.0, 320.0], [168.0, 328.0], [160.0, 328.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead312: {compose: [route312, clear]}
  slot312l: {follow: {leader: s312_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing312l: {compose: [slot312l, clear]}
  slot312r: {follow: {leader: s312_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing312r: {compose: [slot312r, clear]}
  route313: {patrol: {waypoints: [[180.0, 320.0], [188.0, 320.0], [188.0, 328.0], [180.0, 328.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead313: {compose: [route313, clear]}
  slot313l: {follow: {leader: s313_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing313l: {compose: [slot313l, clear]}
  slot313r: {follow: {leader: s313_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing313r: {compose: [slot313r, clear]}
  route314: {patrol: {waypoints: [[200.0, 320.0], [208.0, 320.0], [208.0, 328.0], [200.0, 328.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead314: {compose: [route314, clear]}
  slot314l: {follow: {leader: s314_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing314l: {compose: [slot314l, clear]}
  slot314r: {follow: {leader: s314_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing314r: {compose: [slot314r, clear]}
  route315: {patrol: {waypoints: [[220.0, 320.0], [228.0, 320.0], [228.0, 328.0], [220.0, 328.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead315: {compose: [route315, clear]}
  slot315l: {follow: {leader: s315_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing315l: {compose: [slot315l, clear]}
  slot315r: {follow: {leader: s315_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing315r: {compose: [slot315r, clear]}
  route316: {patrol: {waypoints: [[240.0, 320.0], [248.0, 320.0], [248.0, 328.0], [240.0, 328.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead316: {compose: [route316, clear]}
  slot316l: {follow: {leader: s316_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing316l: {compose: [slot316l, clear]}
  slot316r: {follow: {leader: s316_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing316r: {compose: [slot316r, clear]}
  route317: {patrol: {waypoints: [[260.0, 320.0], [268.0, 320.0], [268.0, 328.0], [260.0, 328.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead317: {compose: [route317, clear]}
  slot317l: {follow: {leader: s317_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing317l: {compose: [slot317l, clear]}
  slot317r: {follow: {leader: s317_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing317r: {compose: [slot317r, clear]}
  route318: {patrol: {waypoints: [[280.0, 320.0], [288.0, 320.0], [288.0, 328.0], [280.0, 328.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead318: {compose: [route318, clear]}
  slot318l: {follow: {leader: s318_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing318l: {compose: [slot318l, clear]}
  slot318r: {follow: {leader: s318_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing318r: {compose: [slot318r, clear]}
  route319: {patrol: {waypoints: [[300.0, 320.0], [308.0, 320.0], [308.0, 328.0], [300.0, 328.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead319: {compose: [route319, clear]}
  slot319l: {follow: {leader: s319_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing319l: {compose: [slot319l, clear]}
  slot319r: {follow: {leader: s319_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing319r: {compose: [slot319r, clear]}
  route320: {patrol: {waypoints: [[320.0, 320.0], [328.0, 320.0], [328.0, 328.0], [320.0, 328.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead320: {compose: [route320, clear]}
  slot320l: {follow: {leader: s320_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing320l: {compose: [slot320l, clear]}
  slot320r: {follow: {leader: s320_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing320r: {compose: [slot320r, clear]}
  route321: {patrol: {waypoints: [[340.0, 320.0], [348.0, 320.0], [348.0, 328.0], [340.0, 328.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead321: {compose: [route321, clear]}
  slot321l: {follow: {leader: s321_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing321l: {compose: [slot321l, clear]}
  slot321r: {follow: {leader: s321_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing321r: {compose: [slot321r, clear]}
  route322: {patrol: {waypoints: [[360.0, 320.0], [368.0, 320.0], [368.0, 328.0], [360.0, 328.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead322: {compose: [route322, clear]}
  slot322l: {follow: {leader: s322_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing322l: {compose: [slot322l, clear]}
  slot322r: {follow: {leader: s322_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing322r: {compose: [slot322r, clear]}
  route323: {patrol: {waypoints: [[0.0, 340.0], [8.0, 340.0], [8.0, 348.0], [0.0, 348.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead323: {compose: [route323, clear]}
  slot323l: {follow: {leader: s323_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing323l: {compose: [slot323l, clear]}
  slot323r: {follow: {leader: s323_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing323r: {compose: [slot323r, clear]}
  route324: {patrol: {waypoints: [[20.0, 340.0], [28.0, 340.0], [28.0, 348.0], [20.0, 348.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead324: {compose: [route324, clear]}
  slot324l: {follow: {leader: s324_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing324l: {compose: [slot324l, clear]}
  slot324r: {follow: {leader: s324_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing324r: {compose: [slot324r, clear]}
  route325: {patrol: {waypoints: [[40.0, 340.0], [48.0, 340.0], [48.0, 348.0], [40.0, 348.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead325: {compose: [route325, clear]}
  slot325l: {follow: {leader: s325_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing325l: {compose: [slot325l, clear]}
  slot325r: {follow: {leader: s325_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing325r: {compose: [slot325r, clear]}
  route326: {patrol: {waypoints: [[60.0, 340.0], [68.0, 340.0], [68.0, 348.0], [60.0, 348.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead326: {compose: [route326, clear]}
  slot326l: {follow: {leader: s326_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing326l: {compose: [slot326l, clear]}
  slot326r: {follow: {leader: s326_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing326r: {compose: [slot326r, clear]}
  route327: {patrol: {waypoints: [[80.0, 340.0], [88.0, 340.0], [88.0, 348.0], [80.0, 348.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead327: {compose: [route327, clear]}
  slot327l: {follow: {leader: s327_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing327l: {compose: [slot327l, clear]}
  slot327r: {follow: {leader: s327_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing327r: {compose: [slot327r, clear]}
  route328: {patrol: {waypoints: [[100.0, 340.0], [108.0, 340.0], [108.0, 348.0], [100.0, 348.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead328: {compose: [route328, clear]}
  slot328l: {follow: {leader: s328_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing328l: {compose: [slot328l, clear]}
  slot328r: {follow: {leader: s328_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing328r: {compose: [slot328r, clear]}
  route329: {patrol: {waypoints: [[120.0, 340.0], [128.0, 340.0], [128.0, 348.0], [120.0, 348.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead329: {compose: [route329, clear]}
  slot329l: {follow: {leader: s329_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing329l: {compose: [slot329l, clear]}
  slot329r: {follow: {leader: s329_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing329r: {compose: [slot329r, clear]}
  route330: {patrol: {waypoints: [[140.0, 340.0], [148.0, 340.0], [148.0, 348.0], [140.0, 348.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead330: {compose: [route330, clear]}
  slot330l: {follow: {leader: s330_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing330l: {compose: [slot330l, clear]}
  slot330r: {follow: {leader: s330_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing330r: {compose: [slot330r, clear]}
  route331: {patrol: {waypoints: [[160.0, 340.0], [168.0, 340.0], [168.0, 348.0], [160.0, 348.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead331: {compose: [route331, clear]}
  slot331l: {follow: {leader: s331_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing331l: {compose: [slot331l, clear]}
  slot331r: {follow: {leader: s331_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing331r: {compose: [slot331r, clear]}
  route332: {patrol: {waypoints: [[180.0, 340.0], [188.0, 340.0], [188.0, 348.0], [180.0, 348.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead332: {compose: [route332, clear]}
  slot332l: {follow: {leader: s332_leader, offset: [0, 2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing332l: {compose: [slot332l, clear]}
  slot332r: {follow: {leader: s332_leader, offset: [0, -2.0], set: {polygon: {facets: 8, radius: 0.6}}}}
  wing332r: {compose: [slot332r, clear]}
  route333: {patrol: {waypoints: [[200.0, 340.0], [208.0, 340.0], [208.0, 348.0], [200.0, 348.0]], closed: true, width: 4, speed: 0.5, tolerance: 1}}
  lead333: {compose: [route333, clear]}
robots:
  - {name: s0_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [0.0, 0.0, 0], behavior: lead0}
  - {name: s0_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [-1.0, 2.0, 0], behavior: wing0l}
  - {name: s0_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [-1.0, -2.0, 0], behavior: wing0r}
  - {name: s1_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [20.0, 0.0, 0], behavior: lead1}
  - {name: s1_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [19.0, 2.0, 0], behavior: wing1l}
  - {name: s1_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [19.0, -2.0, 0], behavior: wing1r}
  - {name: s2_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [40.0, 0.0, 0], behavior: lead2}
  - {name: s2_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [39.0, 2.0, 0], behavior: wing2l}
  - {name: s2_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [39.0, -2.0, 0], behavior: wing2r}
  - {name: s3_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [60.0, 0.0, 0], behavior: lead3}
  - {name: s3_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [59.0, 2.0, 0], behavior: wing3l}
  - {name: s3_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [59.0, -2.0, 0], behavior: wing3r}
  - {name: s4_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [80.0, 0.0, 0], behavior: lead4}
  - {name: s4_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [79.0, 2.0, 0], behavior: wing4l}
  - {name: s4_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [79.0, -2.0, 0], behavior: wing4r}
  - {name: s5_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [100.0, 0.0, 0], behavior: lead5}
  - {name: s5_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [99.0, 2.0, 0], behavior: wing5l}
  - {name: s5_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [99.0, -2.0, 0], behavior: wing5r}
  - {name: s6_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [120.0, 0.0, 0], behavior: lead6}
  - {name: s6_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [119.0, 2.0, 0], behavior: wing6l}
  - {name: s6_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [119.0, -2.0, 0], behavior: wing6r}
  - {name: s7_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [140.0, 0.0, 0], behavior: lead7}
  - {name: s7_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [139.0, 2.0, 0], behavior: wing7l}
  - {name: s7_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [139.0, -2.0, 0], behavior: wing7r}
  - {name: s8_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [160.0, 0.0, 0], behavior: lead8}
  - {name: s8_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [159.0, 2.0, 0], behavior: wing8l}
  - {name: s8_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [159.0, -2.0, 0], behavior: wing8r}
  - {name: s9_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [180.0, 0.0, 0], behavior: lead9}
  - {name: s9_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [179.0, 2.0, 0], behavior: wing9l}
  - {name: s9_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [179.0, -2.0, 0], behavior: wing9r}
  - {name: s10_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [200.0, 0.0, 0], behavior: lead10}
  - {name: s10_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [199.0, 2.0, 0], behavior: wing10l}
  - {name: s10_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [199.0, -2.0, 0], behavior: wing10r}
  - {name: s11_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [220.0, 0.0, 0], behavior: lead11}
  - {name: s11_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [219.0, 2.0, 0], behavior: wing11l}
  - {name: s11_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [219.0, -2.0, 0], behavior: wing11r}
  - {name: s12_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [240.0, 0.0, 0], behavior: lead12}
  - {name: s12_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [239.0, 2.0, 0], behavior: wing12l}
  - {name: s12_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [239.0, -2.0, 0], behavior: wing12r}
  - {name: s13_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [260.0, 0.0, 0], behavior: lead13}
  - {name: s13_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [259.0, 2.0, 0], behavior: wing13l}
  - {name: s13_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [259.0, -2.0, 0], behavior: wing13r}
  - {name: s14_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [280.0, 0.0, 0], behavior: lead14}
  - {name: s14_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [279.0, 2.0, 0], behavior: wing14l}
  - {name: s14_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [279.0, -2.0, 0], behavior: wing14r}
  - {name: s15_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [300.0, 0.0, 0], behavior: lead15}
  - {name: s15_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [299.0, 2.0, 0], behavior: wing15l}
  - {name: s15_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [299.0, -2.0, 0], behavior: wing15r}
  - {name: s16_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [320.0, 0.0, 0], behavior: lead16}
  - {name: s16_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [319.0, 2.0, 0], behavior: wing16l}
  - {name: s16_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [319.0, -2.0, 0], behavior: wing16r}
  - {name: s17_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [340.0, 0.0, 0], behavior: lead17}
  - {name: s17_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [339.0, 2.0, 0], behavior: wing17l}
  - {name: s17_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [339.0, -2.0, 0], behavior: wing17r}
  - {name: s18_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [360.0, 0.0, 0], behavior: lead18}
  - {name: s18_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [359.0, 2.0, 0], behavior: wing18l}
  - {name: s18_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [359.0, -2.0, 0], behavior: wing18r}
  - {name: s19_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [0.0, 20.0, 0], behavior: lead19}
  - {name: s19_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [-1.0, 22.0, 0], behavior: wing19l}
  - {name: s19_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [-1.0, 18.0, 0], behavior: wing19r}
  - {name: s20_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [20.0, 20.0, 0], behavior: lead20}
  - {name: s20_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [19.0, 22.0, 0], behavior: wing20l}
  - {name: s20_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [19.0, 18.0, 0], behavior: wing20r}
  - {name: s21_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [40.0, 20.0, 0], behavior: lead21}
  - {name: s21_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [39.0, 22.0, 0], behavior: wing21l}
  - {name: s21_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [39.0, 18.0, 0], behavior: wing21r}
  - {name: s22_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [60.0, 20.0, 0], behavior: lead22}
  - {name: s22_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [59.0, 22.0, 0], behavior: wing22l}
  - {name: s22_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [59.0, 18.0, 0], behavior: wing22r}
  - {name: s23_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [80.0, 20.0, 0], behavior: lead23}
  - {name: s23_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [79.0, 22.0, 0], behavior: wing23l}
  - {name: s23_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [79.0, 18.0, 0], behavior: wing23r}
  - {name: s24_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [100.0, 20.0, 0], behavior: lead24}
  - {name: s24_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [99.0, 22.0, 0], behavior: wing24l}
  - {name: s24_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [99.0, 18.0, 0], behavior: wing24r}
  - {name: s25_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [120.0, 20.0, 0], behavior: lead25}
  - {name: s25_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [119.0, 22.0, 0], behavior: wing25l}
  - {name: s25_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [119.0, 18.0, 0], behavior: wing25r}
  - {name: s26_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [140.0, 20.0, 0], behavior: lead26}
  - {name: s26_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [139.0, 22.0, 0], behavior: wing26l}
  - {name: s26_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [139.0, 18.0, 0], behavior: wing26r}
  - {name: s27_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [160.0, 20.0, 0], behavior: lead27}
  - {name: s27_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [159.0, 22.0, 0], behavior: wing27l}
  - {name: s27_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [159.0, 18.0, 0], behavior: wing27r}
  - {name: s28_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [180.0, 20.0, 0], behavior: lead28}
  - {name: s28_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [179.0, 22.0, 0], behavior: wing28l}
  - {name: s28_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [179.0, 18.0, 0], behavior: wing28r}
  - {name: s29_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [200.0, 20.0, 0], behavior: lead29}
  - {name: s29_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [199.0, 22.0, 0], behavior: wing29l}
  - {name: s29_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [199.0, 18.0, 0], behavior: wing29r}
  - {name: s30_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [220.0, 20.0, 0], behavior: lead30}
  - {name: s30_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [219.0, 22.0, 0], behavior: wing30l}
  - {name: s30_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [219.0, 18.0, 0], behavior: wing30r}
  - {name: s31_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [240.0, 20.0, 0], behavior: lead31}
  - {name: s31_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [239.0, 22.0, 0], behavior: wing31l}
  - {name: s31_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [239.0, 18.0, 0], behavior: wing31r}
  - {name: s32_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [260.0, 20.0, 0], behavior: lead32}
  - {name: s32_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [259.0, 22.0, 0], behavior: wing32l}
  - {name: s32_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [259.0, 18.0, 0], behavior: wing32r}
  - {name: s33_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [280.0, 20.0, 0], behavior: lead33}
  - {name: s33_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [279.0, 22.0, 0], behavior: wing33l}
  - {name: s33_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [279.0, 18.0, 0], behavior: wing33r}
  - {name: s34_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [300.0, 20.0, 0], behavior: lead34}
  - {name: s34_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [299.0, 22.0, 0], behavior: wing34l}
  - {name: s34_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [299.0, 18.0, 0], behavior: wing34r}
  - {name: s35_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [320.0, 20.0, 0], behavior: lead35}
  - {name: s35_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [319.0, 22.0, 0], behavior: wing35l}
  - {name: s35_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [319.0, 18.0, 0], behavior: wing35r}
  - {name: s36_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [340.0, 20.0, 0], behavior: lead36}
  - {name: s36_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [339.0, 22.0, 0], behavior: wing36l}
  - {name: s36_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [339.0, 18.0, 0], behavior: wing36r}
  - {name: s37_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [360.0, 20.0, 0], behavior: lead37}
  - {name: s37_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [359.0, 22.0, 0], behavior: wing37l}
  - {name: s37_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [359.0, 18.0, 0], behavior: wing37r}
  - {name: s38_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [0.0, 40.0, 0], behavior: lead38}
  - {name: s38_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [-1.0, 42.0, 0], behavior: wing38l}
  - {name: s38_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [-1.0, 38.0, 0], behavior: wing38r}
  - {name: s39_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [20.0, 40.0, 0], behavior: lead39}
  - {name: s39_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [19.0, 42.0, 0], behavior: wing39l}
  - {name: s39_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [19.0, 38.0, 0], behavior: wing39r}
  - {name: s40_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [40.0, 40.0, 0], behavior: lead40}
  - {name: s40_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [39.0, 42.0, 0], behavior: wing40l}
  - {name: s40_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [39.0, 38.0, 0], behavior: wing40r}
  - {name: s41_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [60.0, 40.0, 0], behavior: lead41}
  - {name: s41_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [59.0, 42.0, 0], behavior: wing41l}
  - {name: s41_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [59.0, 38.0, 0], behavior: wing41r}
  - {name: s42_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [80.0, 40.0, 0], behavior: lead42}
  - {name: s42_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [79.0, 42.0, 0], behavior: wing42l}
  - {name: s42_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [79.0, 38.0, 0], behavior: wing42r}
  - {name: s43_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [100.0, 40.0, 0], behavior: lead43}
  - {name: s43_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [99.0, 42.0, 0], behavior: wing43l}
  - {name: s43_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [99.0, 38.0, 0], behavior: wing43r}
  - {name: s44_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [120.0, 40.0, 0], behavior: lead44}
  - {name: s44_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [119.0, 42.0, 0], behavior: wing44l}
  - {name: s44_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [119.0, 38.0, 0], behavior: wing44r}
  - {name: s45_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [140.0, 40.0, 0], behavior: lead45}
  - {name: s45_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [139.0, 42.0, 0], behavior: wing45l}
  - {name: s45_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [139.0, 38.0, 0], behavior: wing45r}
  - {name: s46_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [160.0, 40.0, 0], behavior: lead46}
  - {name: s46_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [159.0, 42.0, 0], behavior: wing46l}
  - {name: s46_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [159.0, 38.0, 0], behavior: wing46r}
  - {name: s47_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [180.0, 40.0, 0], behavior: lead47}
  - {name: s47_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [179.0, 42.0, 0], behavior: wing47l}
  - {name: s47_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [179.0, 38.0, 0], behavior: wing47r}
  - {name: s48_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [200.0, 40.0, 0], behavior: lead48}
  - {name: s48_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [199.0, 42.0, 0], behavior: wing48l}
  - {name: s48_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [199.0, 38.0, 0], behavior: wing48r}
  - {name: s49_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [220.0, 40.0, 0], behavior: lead49}
  - {name: s49_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [219.0, 42.0, 0], behavior: wing49l}
  - {name: s49_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [219.0, 38.0, 0], behavior: wing49r}
  - {name: s50_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [240.0, 40.0, 0], behavior: lead50}
  - {name: s50_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [239.0, 42.0, 0], behavior: wing50l}
  - {name: s50_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [239.0, 38.0, 0], behavior: wing50r}
  - {name: s51_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [260.0, 40.0, 0], behavior: lead51}
  - {name: s51_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [259.0, 42.0, 0], behavior: wing51l}
  - {name: s51_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [259.0, 38.0, 0], behavior: wing51r}
  - {name: s52_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [280.0, 40.0, 0], behavior: lead52}
  - {name: s52_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [279.0, 42.0, 0], behavior: wing52l}
  - {name: s52_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [279.0, 38.0, 0], behavior: wing52r}
  - {name: s53_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [300.0, 40.0, 0], behavior: lead53}
  - {name: s53_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [299.0, 42.0, 0], behavior: wing53l}
  - {name: s53_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [299.0, 38.0, 0], behavior: wing53r}
  - {name: s54_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [320.0, 40.0, 0], behavior: lead54}
  - {name: s54_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [319.0, 42.0, 0], behavior: wing54l}
  - {name: s54_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [319.0, 38.0, 0], behavior: wing54r}
  - {name: s55_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [340.0, 40.0, 0], behavior: lead55}
  - {name: s55_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [339.0, 42.0, 0], behavior: wing55l}
  - {name: s55_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [339.0, 38.0, 0], behavior: wing55r}
  - {name: s56_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [360.0, 40.0, 0], behavior: lead56}
  - {name: s56_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [359.0, 42.0, 0], behavior: wing56l}
  - {name: s56_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [359.0, 38.0, 0], behavior: wing56r}
  - {name: s57_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [0.0, 60.0, 0], behavior: lead57}
  - {name: s57_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [-1.0, 62.0, 0], behavior: wing57l}
  - {name: s57_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [-1.0, 58.0, 0], behavior: wing57r}
  - {name: s58_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [20.0, 60.0, 0], behavior: lead58}
  - {name: s58_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [19.0, 62.0, 0], behavior: wing58l}
  - {name: s58_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [19.0, 58.0, 0], behavior: wing58r}
  - {name: s59_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [40.0, 60.0, 0], behavior: lead59}
  - {name: s59_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [39.0, 62.0, 0], behavior: wing59l}
  - {name: s59_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [39.0, 58.0, 0], behavior: wing59r}
  - {name: s60_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [60.0, 60.0, 0], behavior: lead60}
  - {name: s60_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [59.0, 62.0, 0], behavior: wing60l}
  - {name: s60_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [59.0, 58.0, 0], behavior: wing60r}
  - {name: s61_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [80.0, 60.0, 0], behavior: lead61}
  - {name: s61_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [79.0, 62.0, 0], behavior: wing61l}
  - {name: s61_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [79.0, 58.0, 0], behavior: wing61r}
  - {name: s62_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [100.0, 60.0, 0], behavior: lead62}
  - {name: s62_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [99.0, 62.0, 0], behavior: wing62l}
  - {name: s62_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [99.0, 58.0, 0], behavior: wing62r}
  - {name: s63_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [120.0, 60.0, 0], behavior: lead63}
  - {name: s63_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [119.0, 62.0, 0], behavior: wing63l}
  - {name: s63_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [119.0, 58.0, 0], behavior: wing63r}
  - {name: s64_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [140.0, 60.0, 0], behavior: lead64}
  - {name: s64_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [139.0, 62.0, 0], behavior: wing64l}
  - {name: s64_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [139.0, 58.0, 0], behavior: wing64r}
  - {name: s65_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [160.0, 60.0, 0], behavior: lead65}
  - {name: s65_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [159.0, 62.0, 0], behavior: wing65l}
  - {name: s65_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [159.0, 58.0, 0], behavior: wing65r}
  - {name: s66_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [180.0, 60.0, 0], behavior: lead66}
  - {name: s66_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [179.0, 62.0, 0], behavior: wing66l}
  - {name: s66_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [179.0, 58.0, 0], behavior: wing66r}
  - {name: s67_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [200.0, 60.0, 0], behavior: lead67}
  - {name: s67_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [199.0, 62.0, 0], behavior: wing67l}
  - {name: s67_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [199.0, 58.0, 0], behavior: wing67r}
  - {name: s68_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [220.0, 60.0, 0], behavior: lead68}
  - {name: s68_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [219.0, 62.0, 0], behavior: wing68l}
  - {name: s68_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [219.0, 58.0, 0], behavior: wing68r}
  - {name: s69_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [240.0, 60.0, 0], behavior: lead69}
  - {name: s69_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [239.0, 62.0, 0], behavior: wing69l}
  - {name: s69_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [239.0, 58.0, 0], behavior: wing69r}
  - {name: s70_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [260.0, 60.0, 0], behavior: lead70}
  - {name: s70_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [259.0, 62.0, 0], behavior: wing70l}
  - {name: s70_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [259.0, 58.0, 0], behavior: wing70r}
  - {name: s71_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [280.0, 60.0, 0], behavior: lead71}
  - {name: s71_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [279.0, 62.0, 0], behavior: wing71l}
  - {name: s71_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [279.0, 58.0, 0], behavior: wing71r}
  - {name: s72_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [300.0, 60.0, 0], behavior: lead72}
  - {name: s72_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [299.0, 62.0, 0], behavior: wing72l}
  - {name: s72_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [299.0, 58.0, 0], behavior: wing72r}
  - {name: s73_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [320.0, 60.0, 0], behavior: lead73}
  - {name: s73_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [319.0, 62.0, 0], behavior: wing73l}
  - {name: s73_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [319.0, 58.0, 0], behavior: wing73r}
  - {name: s74_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [340.0, 60.0, 0], behavior: lead74}
  - {name: s74_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [339.0, 62.0, 0], behavior: wing74l}
  - {name: s74_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [339.0, 58.0, 0], behavior: wing74r}
  - {name: s75_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [360.0, 60.0, 0], behavior: lead75}
  - {name: s75_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [359.0, 62.0, 0], behavior: wing75l}
  - {name: s75_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [359.0, 58.0, 0], behavior: wing75r}
  - {name: s76_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [0.0, 80.0, 0], behavior: lead76}
  - {name: s76_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [-1.0, 82.0, 0], behavior: wing76l}
  - {name: s76_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [-1.0, 78.0, 0], behavior: wing76r}
  - {name: s77_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [20.0, 80.0, 0], behavior: lead77}
  - {name: s77_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [19.0, 82.0, 0], behavior: wing77l}
  - {name: s77_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [19.0, 78.0, 0], behavior: wing77r}
  - {name: s78_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [40.0, 80.0, 0], behavior: lead78}
  - {name: s78_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [39.0, 82.0, 0], behavior: wing78l}
  - {name: s78_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [39.0, 78.0, 0], behavior: wing78r}
  - {name: s79_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [60.0, 80.0, 0], behavior: lead79}
  - {name: s79_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [59.0, 82.0, 0], behavior: wing79l}
  - {name: s79_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [59.0, 78.0, 0], behavior: wing79r}
  - {name: s80_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [80.0, 80.0, 0], behavior: lead80}
  - {name: s80_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [79.0, 82.0, 0], behavior: wing80l}
  - {name: s80_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [79.0, 78.0, 0], behavior: wing80r}
  - {name: s81_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [100.0, 80.0, 0], behavior: lead81}
  - {name: s81_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [99.0, 82.0, 0], behavior: wing81l}
  - {name: s81_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [99.0, 78.0, 0], behavior: wing81r}
  - {name: s82_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [120.0, 80.0, 0], behavior: lead82}
  - {name: s82_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [119.0, 82.0, 0], behavior: wing82l}
  - {name: s82_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [119.0, 78.0, 0], behavior: wing82r}
  - {name: s83_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [140.0, 80.0, 0], behavior: lead83}
  - {name: s83_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [139.0, 82.0, 0], behavior: wing83l}
  - {name: s83_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [139.0, 78.0, 0], behavior: wing83r}
  - {name: s84_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [160.0, 80.0, 0], behavior: lead84}
  - {name: s84_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [159.0, 82.0, 0], behavior: wing84l}
  - {name: s84_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [159.0, 78.0, 0], behavior: wing84r}
  - {name: s85_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [180.0, 80.0, 0], behavior: lead85}
  - {name: s85_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [179.0, 82.0, 0], behavior: wing85l}
  - {name: s85_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [179.0, 78.0, 0], behavior: wing85r}
  - {name: s86_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [200.0, 80.0, 0], behavior: lead86}
  - {name: s86_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [199.0, 82.0, 0], behavior: wing86l}
  - {name: s86_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [199.0, 78.0, 0], behavior: wing86r}
  - {name: s87_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [220.0, 80.0, 0], behavior: lead87}
  - {name: s87_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [219.0, 82.0, 0], behavior: wing87l}
  - {name: s87_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [219.0, 78.0, 0], behavior: wing87r}
  - {name: s88_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [240.0, 80.0, 0], behavior: lead88}
  - {name: s88_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [239.0, 82.0, 0], behavior: wing88l}
  - {name: s88_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [239.0, 78.0, 0], behavior: wing88r}
  - {name: s89_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [260.0, 80.0, 0], behavior: lead89}
  - {name: s89_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [259.0, 82.0, 0], behavior: wing89l}
  - {name: s89_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [259.0, 78.0, 0], behavior: wing89r}
  - {name: s90_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [280.0, 80.0, 0], behavior: lead90}
  - {name: s90_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [279.0, 82.0, 0], behavior: wing90l}
  - {name: s90_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [279.0, 78.0, 0], behavior: wing90r}
  - {name: s91_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [300.0, 80.0, 0], behavior: lead91}
  - {name: s91_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [299.0, 82.0, 0], behavior: wing91l}
  - {name: s91_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [299.0, 78.0, 0], behavior: wing91r}
  - {name: s92_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [320.0, 80.0, 0], behavior: lead92}
  - {name: s92_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [319.0, 82.0, 0], behavior: wing92l}
  - {name: s92_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [319.0, 78.0, 0], behavior: wing92r}
  - {name: s93_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [340.0, 80.0, 0], behavior: lead93}
  - {name: s93_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [339.0, 82.0, 0], behavior: wing93l}
  - {name: s93_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [339.0, 78.0, 0], behavior: wing93r}
  - {name: s94_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [360.0, 80.0, 0], behavior: lead94}
  - {name: s94_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [359.0, 82.0, 0], behavior: wing94l}
  - {name: s94_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [359.0, 78.0, 0], behavior: wing94r}
  - {name: s95_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [0.0, 100.0, 0], behavior: lead95}
  - {name: s95_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [-1.0, 102.0, 0], behavior: wing95l}
  - {name: s95_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [-1.0, 98.0, 0], behavior: wing95r}
  - {name: s96_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [20.0, 100.0, 0], behavior: lead96}
  - {name: s96_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [19.0, 102.0, 0], behavior: wing96l}
  - {name: s96_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [19.0, 98.0, 0], behavior: wing96r}
  - {name: s97_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [40.0, 100.0, 0], behavior: lead97}
  - {name: s97_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [39.0, 102.0, 0], behavior: wing97l}
  - {name: s97_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [39.0, 98.0, 0], behavior: wing97r}
  - {name: s98_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [60.0, 100.0, 0], behavior: lead98}
  - {name: s98_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [59.0, 102.0, 0], behavior: wing98l}
  - {name: s98_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [59.0, 98.0, 0], behavior: wing98r}
  - {name: s99_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [80.0, 100.0, 0], behavior: lead99}
  - {name: s99_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [79.0, 102.0, 0], behavior: wing99l}
  - {name: s99_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [79.0, 98.0, 0], behavior: wing99r}
  - {name: s100_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [100.0, 100.0, 0], behavior: lead100}
  - {name: s100_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [99.0, 102.0, 0], behavior: wing100l}
  - {name: s100_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [99.0, 98.0, 0], behavior: wing100r}
  - {name: s101_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [120.0, 100.0, 0], behavior: lead101}
  - {name: s101_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [119.0, 102.0, 0], behavior: wing101l}
  - {name: s101_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [119.0, 98.0, 0], behavior: wing101r}
  - {name: s102_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [140.0, 100.0, 0], behavior: lead102}
  - {name: s102_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [139.0, 102.0, 0], behavior: wing102l}
  - {name: s102_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [139.0, 98.0, 0], behavior: wing102r}
  - {name: s103_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [160.0, 100.0, 0], behavior: lead103}
  - {name: s103_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [159.0, 102.0, 0], behavior: wing103l}
  - {name: s103_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [159.0, 98.0, 0], behavior: wing103r}
  - {name: s104_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [180.0, 100.0, 0], behavior: lead104}
  - {name: s104_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [179.0, 102.0, 0], behavior: wing104l}
  - {name: s104_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [179.0, 98.0, 0], behavior: wing104r}
  - {name: s105_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [200.0, 100.0, 0], behavior: lead105}
  - {name: s105_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [199.0, 102.0, 0], behavior: wing105l}
  - {name: s105_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [199.0, 98.0, 0], behavior: wing105r}
  - {name: s106_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [220.0, 100.0, 0], behavior: lead106}
  - {name: s106_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [219.0, 102.0, 0], behavior: wing106l}
  - {name: s106_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [219.0, 98.0, 0], behavior: wing106r}
  - {name: s107_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [240.0, 100.0, 0], behavior: lead107}
  - {name: s107_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [239.0, 102.0, 0], behavior: wing107l}
  - {name: s107_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [239.0, 98.0, 0], behavior: wing107r}
  - {name: s108_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [260.0, 100.0, 0], behavior: lead108}
  - {name: s108_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [259.0, 102.0, 0], behavior: wing108l}
  - {name: s108_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [259.0, 98.0, 0], behavior: wing108r}
  - {name: s109_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [280.0, 100.0, 0], behavior: lead109}
  - {name: s109_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [279.0, 102.0, 0], behavior: wing109l}
  - {name: s109_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [279.0, 98.0, 0], behavior: wing109r}
  - {name: s110_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [300.0, 100.0, 0], behavior: lead110}
  - {name: s110_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [299.0, 102.0, 0], behavior: wing110l}
  - {name: s110_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [299.0, 98.0, 0], behavior: wing110r}
  - {name: s111_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [320.0, 100.0, 0], behavior: lead111}
  - {name: s111_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [319.0, 102.0, 0], behavior: wing111l}
  - {name: s111_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [319.0, 98.0, 0], behavior: wing111r}
  - {name: s112_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [340.0, 100.0, 0], behavior: lead112}
  - {name: s112_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [339.0, 102.0, 0], behavior: wing112l}
  - {name: s112_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [339.0, 98.0, 0], behavior: wing112r}
  - {name: s113_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [360.0, 100.0, 0], behavior: lead113}
  - {name: s113_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [359.0, 102.0, 0], behavior: wing113l}
  - {name: s113_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [359.0, 98.0, 0], behavior: wing113r}
  - {name: s114_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [0.0, 120.0, 0], behavior: lead114}
  - {name: s114_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [-1.0, 122.0, 0], behavior: wing114l}
  - {name: s114_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [-1.0, 118.0, 0], behavior: wing114r}
  - {name: s115_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [20.0, 120.0, 0], behavior: lead115}
  - {name: s115_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [19.0, 122.0, 0], behavior: wing115l}
  - {name: s115_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [19.0, 118.0, 0], behavior: wing115r}
  - {name: s116_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [40.0, 120.0, 0], behavior: lead116}
  - {name: s116_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [39.0, 122.0, 0], behavior: wing116l}
  - {name: s116_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [39.0, 118.0, 0], behavior: wing116r}
  - {name: s117_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [60.0, 120.0, 0], behavior: lead117}
  - {name: s117_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [59.0, 122.0, 0], behavior: wing117l}
  - {name: s117_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [59.0, 118.0, 0], behavior: wing117r}
  - {name: s118_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [80.0, 120.0, 0], behavior: lead118}
  - {name: s118_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [79.0, 122.0, 0], behavior: wing118l}
  - {name: s118_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [79.0, 118.0, 0], behavior: wing118r}
  - {name: s119_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [100.0, 120.0, 0], behavior: lead119}
  - {name: s119_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [99.0, 122.0, 0], behavior: wing119l}
  - {name: s119_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [99.0, 118.0, 0], behavior: wing119r}
  - {name: s120_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [120.0, 120.0, 0], behavior: lead120}
  - {name: s120_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [119.0, 122.0, 0], behavior: wing120l}
  - {name: s120_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [119.0, 118.0, 0], behavior: wing120r}
  - {name: s121_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [140.0, 120.0, 0], behavior: lead121}
  - {name: s121_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [139.0, 122.0, 0], behavior: wing121l}
  - {name: s121_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [139.0, 118.0, 0], behavior: wing121r}
  - {name: s122_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [160.0, 120.0, 0], behavior: lead122}
  - {name: s122_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [159.0, 122.0, 0], behavior: wing122l}
  - {name: s122_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [159.0, 118.0, 0], behavior: wing122r}
  - {name: s123_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [180.0, 120.0, 0], behavior: lead123}
  - {name: s123_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [179.0, 122.0, 0], behavior: wing123l}
  - {name: s123_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [179.0, 118.0, 0], behavior: wing123r}
  - {name: s124_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [200.0, 120.0, 0], behavior: lead124}
  - {name: s124_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [199.0, 122.0, 0], behavior: wing124l}
  - {name: s124_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [199.0, 118.0, 0], behavior: wing124r}
  - {name: s125_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [220.0, 120.0, 0], behavior: lead125}
  - {name: s125_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [219.0, 122.0, 0], behavior: wing125l}
  - {name: s125_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [219.0, 118.0, 0], behavior: wing125r}
  - {name: s126_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [240.0, 120.0, 0], behavior: lead126}
  - {name: s126_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [239.0, 122.0, 0], behavior: wing126l}
  - {name: s126_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [239.0, 118.0, 0], behavior: wing126r}
  - {name: s127_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [260.0, 120.0, 0], behavior: lead127}
  - {name: s127_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [259.0, 122.0, 0], behavior: wing127l}
  - {name: s127_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [259.0, 118.0, 0], behavior: wing127r}
  - {name: s128_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [280.0, 120.0, 0], behavior: lead128}
  - {name: s128_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [279.0, 122.0, 0], behavior: wing128l}
  - {name: s128_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [279.0, 118.0, 0], behavior: wing128r}
  - {name: s129_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [300.0, 120.0, 0], behavior: lead129}
  - {name: s129_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [299.0, 122.0, 0], behavior: wing129l}
  - {name: s129_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [299.0, 118.0, 0], behavior: wing129r}
  - {name: s130_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [320.0, 120.0, 0], behavior: lead130}
  - {name: s130_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [319.0, 122.0, 0], behavior: wing130l}
  - {name: s130_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [319.0, 118.0, 0], behavior: wing130r}
  - {name: s131_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [340.0, 120.0, 0], behavior: lead131}
  - {name: s131_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [339.0, 122.0, 0], behavior: wing131l}
  - {name: s131_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [339.0, 118.0, 0], behavior: wing131r}
  - {name: s132_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [360.0, 120.0, 0], behavior: lead132}
  - {name: s132_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [359.0, 122.0, 0], behavior: wing132l}
  - {name: s132_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [359.0, 118.0, 0], behavior: wing132r}
  - {name: s133_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [0.0, 140.0, 0], behavior: lead133}
  - {name: s133_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [-1.0, 142.0, 0], behavior: wing133l}
  - {name: s133_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [-1.0, 138.0, 0], behavior: wing133r}
  - {name: s134_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [20.0, 140.0, 0], behavior: lead134}
  - {name: s134_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [19.0, 142.0, 0], behavior: wing134l}
  - {name: s134_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [19.0, 138.0, 0], behavior: wing134r}
  - {name: s135_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [40.0, 140.0, 0], behavior: lead135}
  - {name: s135_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [39.0, 142.0, 0], behavior: wing135l}
  - {name: s135_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [39.0, 138.0, 0], behavior: wing135r}
  - {name: s136_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [60.0, 140.0, 0], behavior: lead136}
  - {name: s136_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [59.0, 142.0, 0], behavior: wing136l}
  - {name: s136_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [59.0, 138.0, 0], behavior: wing136r}
  - {name: s137_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [80.0, 140.0, 0], behavior: lead137}
  - {name: s137_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [79.0, 142.0, 0], behavior: wing137l}
  - {name: s137_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [79.0, 138.0, 0], behavior: wing137r}
  - {name: s138_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [100.0, 140.0, 0], behavior: lead138}
  - {name: s138_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [99.0, 142.0, 0], behavior: wing138l}
  - {name: s138_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [99.0, 138.0, 0], behavior: wing138r}
  - {name: s139_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [120.0, 140.0, 0], behavior: lead139}
  - {name: s139_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [119.0, 142.0, 0], behavior: wing139l}
  - {name: s139_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [119.0, 138.0, 0], behavior: wing139r}
  - {name: s140_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [140.0, 140.0, 0], behavior: lead140}
  - {name: s140_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [139.0, 142.0, 0], behavior: wing140l}
  - {name: s140_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [139.0, 138.0, 0], behavior: wing140r}
  - {name: s141_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [160.0, 140.0, 0], behavior: lead141}
  - {name: s141_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [159.0, 142.0, 0], behavior: wing141l}
  - {name: s141_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [159.0, 138.0, 0], behavior: wing141r}
  - {name: s142_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [180.0, 140.0, 0], behavior: lead142}
  - {name: s142_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [179.0, 142.0, 0], behavior: wing142l}
  - {name: s142_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [179.0, 138.0, 0], behavior: wing142r}
  - {name: s143_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [200.0, 140.0, 0], behavior: lead143}
  - {name: s143_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [199.0, 142.0, 0], behavior: wing143l}
  - {name: s143_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [199.0, 138.0, 0], behavior: wing143r}
  - {name: s144_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [220.0, 140.0, 0], behavior: lead144}
  - {name: s144_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [219.0, 142.0, 0], behavior: wing144l}
  - {name: s144_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [219.0, 138.0, 0], behavior: wing144r}
  - {name: s145_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [240.0, 140.0, 0], behavior: lead145}
  - {name: s145_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [239.0, 142.0, 0], behavior: wing145l}
  - {name: s145_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [239.0, 138.0, 0], behavior: wing145r}
  - {name: s146_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [260.0, 140.0, 0], behavior: lead146}
  - {name: s146_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [259.0, 142.0, 0], behavior: wing146l}
  - {name: s146_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [259.0, 138.0, 0], behavior: wing146r}
  - {name: s147_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [280.0, 140.0, 0], behavior: lead147}
  - {name: s147_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [279.0, 142.0, 0], behavior: wing147l}
  - {name: s147_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [279.0, 138.0, 0], behavior: wing147r}
  - {name: s148_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [300.0, 140.0, 0], behavior: lead148}
  - {name: s148_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [299.0, 142.0, 0], behavior: wing148l}
  - {name: s148_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [299.0, 138.0, 0], behavior: wing148r}
  - {name: s149_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [320.0, 140.0, 0], behavior: lead149}
  - {name: s149_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [319.0, 142.0, 0], behavior: wing149l}
  - {name: s149_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [319.0, 138.0, 0], behavior: wing149r}
  - {name: s150_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [340.0, 140.0, 0], behavior: lead150}
  - {name: s150_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [339.0, 142.0, 0], behavior: wing150l}
  - {name: s150_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [339.0, 138.0, 0], behavior: wing150r}
  - {name: s151_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [360.0, 140.0, 0], behavior: lead151}
  - {name: s151_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [359.0, 142.0, 0], behavior: wing151l}
  - {name: s151_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [359.0, 138.0, 0], behavior: wing151r}
  - {name: s152_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [0.0, 160.0, 0], behavior: lead152}
  - {name: s152_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [-1.0, 162.0, 0], behavior: wing152l}
  - {name: s152_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [-1.0, 158.0, 0], behavior: wing152r}
  - {name: s153_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [20.0, 160.0, 0], behavior: lead153}
  - {name: s153_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [19.0, 162.0, 0], behavior: wing153l}
  - {name: s153_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [19.0, 158.0, 0], behavior: wing153r}
  - {name: s154_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [40.0, 160.0, 0], behavior: lead154}
  - {name: s154_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [39.0, 162.0, 0], behavior: wing154l}
  - {name: s154_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [39.0, 158.0, 0], behavior: wing154r}
  - {name: s155_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [60.0, 160.0, 0], behavior: lead155}
  - {name: s155_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [59.0, 162.0, 0], behavior: wing155l}
  - {name: s155_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [59.0, 158.0, 0], behavior: wing155r}
  - {name: s156_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [80.0, 160.0, 0], behavior: lead156}
  - {name: s156_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [79.0, 162.0, 0], behavior: wing156l}
  - {name: s156_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [79.0, 158.0, 0], behavior: wing156r}
  - {name: s157_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [100.0, 160.0, 0], behavior: lead157}
  - {name: s157_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [99.0, 162.0, 0], behavior: wing157l}
  - {name: s157_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [99.0, 158.0, 0], behavior: wing157r}
  - {name: s158_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [120.0, 160.0, 0], behavior: lead158}
  - {name: s158_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [119.0, 162.0, 0], behavior: wing158l}
  - {name: s158_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [119.0, 158.0, 0], behavior: wing158r}
  - {name: s159_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [140.0, 160.0, 0], behavior: lead159}
  - {name: s159_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [139.0, 162.0, 0], behavior: wing159l}
  - {name: s159_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [139.0, 158.0, 0], behavior: wing159r}
  - {name: s160_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [160.0, 160.0, 0], behavior: lead160}
  - {name: s160_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [159.0, 162.0, 0], behavior: wing160l}
  - {name: s160_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [159.0, 158.0, 0], behavior: wing160r}
  - {name: s161_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [180.0, 160.0, 0], behavior: lead161}
  - {name: s161_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [179.0, 162.0, 0], behavior: wing161l}
  - {name: s161_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [179.0, 158.0, 0], behavior: wing161r}
  - {name: s162_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [200.0, 160.0, 0], behavior: lead162}
  - {name: s162_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [199.0, 162.0, 0], behavior: wing162l}
  - {name: s162_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [199.0, 158.0, 0], behavior: wing162r}
  - {name: s163_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [220.0, 160.0, 0], behavior: lead163}
  - {name: s163_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [219.0, 162.0, 0], behavior: wing163l}
  - {name: s163_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [219.0, 158.0, 0], behavior: wing163r}
  - {name: s164_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [240.0, 160.0, 0], behavior: lead164}
  - {name: s164_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [239.0, 162.0, 0], behavior: wing164l}
  - {name: s164_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [239.0, 158.0, 0], behavior: wing164r}
  - {name: s165_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [260.0, 160.0, 0], behavior: lead165}
  - {name: s165_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [259.0, 162.0, 0], behavior: wing165l}
  - {name: s165_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [259.0, 158.0, 0], behavior: wing165r}
  - {name: s166_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [280.0, 160.0, 0], behavior: lead166}
  - {name: s166_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [279.0, 162.0, 0], behavior: wing166l}
  - {name: s166_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [279.0, 158.0, 0], behavior: wing166r}
  - {name: s167_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [300.0, 160.0, 0], behavior: lead167}
  - {name: s167_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [299.0, 162.0, 0], behavior: wing167l}
  - {name: s167_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [299.0, 158.0, 0], behavior: wing167r}
  - {name: s168_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [320.0, 160.0, 0], behavior: lead168}
  - {name: s168_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [319.0, 162.0, 0], behavior: wing168l}
  - {name: s168_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [319.0, 158.0, 0], behavior: wing168r}
  - {name: s169_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [340.0, 160.0, 0], behavior: lead169}
  - {name: s169_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [339.0, 162.0, 0], behavior: wing169l}
  - {name: s169_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [339.0, 158.0, 0], behavior: wing169r}
  - {name: s170_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [360.0, 160.0, 0], behavior: lead170}
  - {name: s170_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [359.0, 162.0, 0], behavior: wing170l}
  - {name: s170_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [359.0, 158.0, 0], behavior: wing170r}
  - {name: s171_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [0.0, 180.0, 0], behavior: lead171}
  - {name: s171_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [-1.0, 182.0, 0], behavior: wing171l}
  - {name: s171_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [-1.0, 178.0, 0], behavior: wing171r}
  - {name: s172_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [20.0, 180.0, 0], behavior: lead172}
  - {name: s172_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [19.0, 182.0, 0], behavior: wing172l}
  - {name: s172_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [19.0, 178.0, 0], behavior: wing172r}
  - {name: s173_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [40.0, 180.0, 0], behavior: lead173}
  - {name: s173_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [39.0, 182.0, 0], behavior: wing173l}
  - {name: s173_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [39.0, 178.0, 0], behavior: wing173r}
  - {name: s174_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [60.0, 180.0, 0], behavior: lead174}
  - {name: s174_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [59.0, 182.0, 0], behavior: wing174l}
  - {name: s174_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [59.0, 178.0, 0], behavior: wing174r}
  - {name: s175_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [80.0, 180.0, 0], behavior: lead175}
  - {name: s175_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [79.0, 182.0, 0], behavior: wing175l}
  - {name: s175_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [79.0, 178.0, 0], behavior: wing175r}
  - {name: s176_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [100.0, 180.0, 0], behavior: lead176}
  - {name: s176_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [99.0, 182.0, 0], behavior: wing176l}
  - {name: s176_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [99.0, 178.0, 0], behavior: wing176r}
  - {name: s177_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [120.0, 180.0, 0], behavior: lead177}
  - {name: s177_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [119.0, 182.0, 0], behavior: wing177l}
  - {name: s177_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [119.0, 178.0, 0], behavior: wing177r}
  - {name: s178_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [140.0, 180.0, 0], behavior: lead178}
  - {name: s178_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [139.0, 182.0, 0], behavior: wing178l}
  - {name: s178_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [139.0, 178.0, 0], behavior: wing178r}
  - {name: s179_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [160.0, 180.0, 0], behavior: lead179}
  - {name: s179_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [159.0, 182.0, 0], behavior: wing179l}
  - {name: s179_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [159.0, 178.0, 0], behavior: wing179r}
  - {name: s180_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [180.0, 180.0, 0], behavior: lead180}
  - {name: s180_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [179.0, 182.0, 0], behavior: wing180l}
  - {name: s180_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [179.0, 178.0, 0], behavior: wing180r}
  - {name: s181_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [200.0, 180.0, 0], behavior: lead181}
  - {name: s181_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [199.0, 182.0, 0], behavior: wing181l}
  - {name: s181_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [199.0, 178.0, 0], behavior: wing181r}
  - {name: s182_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [220.0, 180.0, 0], behavior: lead182}
  - {name: s182_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [219.0, 182.0, 0], behavior: wing182l}
  - {name: s182_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [219.0, 178.0, 0], behavior: wing182r}
  - {name: s183_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [240.0, 180.0, 0], behavior: lead183}
  - {name: s183_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [239.0, 182.0, 0], behavior: wing183l}
  - {name: s183_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [239.0, 178.0, 0], behavior: wing183r}
  - {name: s184_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [260.0, 180.0, 0], behavior: lead184}
  - {name: s184_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [259.0, 182.0, 0], behavior: wing184l}
  - {name: s184_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [259.0, 178.0, 0], behavior: wing184r}
  - {name: s185_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [280.0, 180.0, 0], behavior: lead185}
  - {name: s185_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [279.0, 182.0, 0], behavior: wing185l}
  - {name: s185_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [279.0, 178.0, 0], behavior: wing185r}
  - {name: s186_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [300.0, 180.0, 0], behavior: lead186}
  - {name: s186_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [299.0, 182.0, 0], behavior: wing186l}
  - {name: s186_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [299.0, 178.0, 0], behavior: wing186r}
  - {name: s187_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [320.0, 180.0, 0], behavior: lead187}
  - {name: s187_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [319.0, 182.0, 0], behavior: wing187l}
  - {name: s187_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [319.0, 178.0, 0], behavior: wing187r}
  - {name: s188_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [340.0, 180.0, 0], behavior: lead188}
  - {name: s188_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [339.0, 182.0, 0], behavior: wing188l}
  - {name: s188_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [339.0, 178.0, 0], behavior: wing188r}
  - {name: s189_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [360.0, 180.0, 0], behavior: lead189}
  - {name: s189_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [359.0, 182.0, 0], behavior: wing189l}
  - {name: s189_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [359.0, 178.0, 0], behavior: wing189r}
  - {name: s190_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [0.0, 200.0, 0], behavior: lead190}
  - {name: s190_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [-1.0, 202.0, 0], behavior: wing190l}
  - {name: s190_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [-1.0, 198.0, 0], behavior: wing190r}
  - {name: s191_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [20.0, 200.0, 0], behavior: lead191}
  - {name: s191_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [19.0, 202.0, 0], behavior: wing191l}
  - {name: s191_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [19.0, 198.0, 0], behavior: wing191r}
  - {name: s192_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [40.0, 200.0, 0], behavior: lead192}
  - {name: s192_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [39.0, 202.0, 0], behavior: wing192l}
  - {name: s192_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [39.0, 198.0, 0], behavior: wing192r}
  - {name: s193_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [60.0, 200.0, 0], behavior: lead193}
  - {name: s193_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [59.0, 202.0, 0], behavior: wing193l}
  - {name: s193_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [59.0, 198.0, 0], behavior: wing193r}
  - {name: s194_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [80.0, 200.0, 0], behavior: lead194}
  - {name: s194_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [79.0, 202.0, 0], behavior: wing194l}
  - {name: s194_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [79.0, 198.0, 0], behavior: wing194r}
  - {name: s195_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [100.0, 200.0, 0], behavior: lead195}
  - {name: s195_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [99.0, 202.0, 0], behavior: wing195l}
  - {name: s195_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [99.0, 198.0, 0], behavior: wing195r}
  - {name: s196_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [120.0, 200.0, 0], behavior: lead196}
  - {name: s196_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [119.0, 202.0, 0], behavior: wing196l}
  - {name: s196_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [119.0, 198.0, 0], behavior: wing196r}
  - {name: s197_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [140.0, 200.0, 0], behavior: lead197}
  - {name: s197_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [139.0, 202.0, 0], behavior: wing197l}
  - {name: s197_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [139.0, 198.0, 0], behavior: wing197r}
  - {name: s198_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [160.0, 200.0, 0], behavior: lead198}
  - {name: s198_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [159.0, 202.0, 0], behavior: wing198l}
  - {name: s198_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [159.0, 198.0, 0], behavior: wing198r}
  - {name: s199_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [180.0, 200.0, 0], behavior: lead199}
  - {name: s199_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [179.0, 202.0, 0], behavior: wing199l}
  - {name: s199_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [179.0, 198.0, 0], behavior: wing199r}
  - {name: s200_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [200.0, 200.0, 0], behavior: lead200}
  - {name: s200_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [199.0, 202.0, 0], behavior: wing200l}
  - {name: s200_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [199.0, 198.0, 0], behavior: wing200r}
  - {name: s201_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [220.0, 200.0, 0], behavior: lead201}
  - {name: s201_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [219.0, 202.0, 0], behavior: wing201l}
  - {name: s201_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [219.0, 198.0, 0], behavior: wing201r}
  - {name: s202_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [240.0, 200.0, 0], behavior: lead202}
  - {name: s202_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [239.0, 202.0, 0], behavior: wing202l}
  - {name: s202_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [239.0, 198.0, 0], behavior: wing202r}
  - {name: s203_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [260.0, 200.0, 0], behavior: lead203}
  - {name: s203_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [259.0, 202.0, 0], behavior: wing203l}
  - {name: s203_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [259.0, 198.0, 0], behavior: wing203r}
  - {name: s204_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [280.0, 200.0, 0], behavior: lead204}
  - {name: s204_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [279.0, 202.0, 0], behavior: wing204l}
  - {name: s204_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [279.0, 198.0, 0], behavior: wing204r}
  - {name: s205_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [300.0, 200.0, 0], behavior: lead205}
  - {name: s205_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [299.0, 202.0, 0], behavior: wing205l}
  - {name: s205_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [299.0, 198.0, 0], behavior: wing205r}
  - {name: s206_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [320.0, 200.0, 0], behavior: lead206}
  - {name: s206_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [319.0, 202.0, 0], behavior: wing206l}
  - {name: s206_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [319.0, 198.0, 0], behavior: wing206r}
  - {name: s207_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [340.0, 200.0, 0], behavior: lead207}
  - {name: s207_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [339.0, 202.0, 0], behavior: wing207l}
  - {name: s207_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [339.0, 198.0, 0], behavior: wing207r}
  - {name: s208_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [360.0, 200.0, 0], behavior: lead208}
  - {name: s208_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [359.0, 202.0, 0], behavior: wing208l}
  - {name: s208_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [359.0, 198.0, 0], behavior: wing208r}
  - {name: s209_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [0.0, 220.0, 0], behavior: lead209}
  - {name: s209_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [-1.0, 222.0, 0], behavior: wing209l}
  - {name: s209_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [-1.0, 218.0, 0], behavior: wing209r}
  - {name: s210_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [20.0, 220.0, 0], behavior: lead210}
  - {name: s210_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [19.0, 222.0, 0], behavior: wing210l}
  - {name: s210_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [19.0, 218.0, 0], behavior: wing210r}
  - {name: s211_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [40.0, 220.0, 0], behavior: lead211}
  - {name: s211_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [39.0, 222.0, 0], behavior: wing211l}
  - {name: s211_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [39.0, 218.0, 0], behavior: wing211r}
  - {name: s212_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [60.0, 220.0, 0], behavior: lead212}
  - {name: s212_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [59.0, 222.0, 0], behavior: wing212l}
  - {name: s212_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [59.0, 218.0, 0], behavior: wing212r}
  - {name: s213_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [80.0, 220.0, 0], behavior: lead213}
  - {name: s213_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [79.0, 222.0, 0], behavior: wing213l}
  - {name: s213_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [79.0, 218.0, 0], behavior: wing213r}
  - {name: s214_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [100.0, 220.0, 0], behavior: lead214}
  - {name: s214_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [99.0, 222.0, 0], behavior: wing214l}
  - {name: s214_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [99.0, 218.0, 0], behavior: wing214r}
  - {name: s215_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [120.0, 220.0, 0], behavior: lead215}
  - {name: s215_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [119.0, 222.0, 0], behavior: wing215l}
  - {name: s215_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [119.0, 218.0, 0], behavior: wing215r}
  - {name: s216_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [140.0, 220.0, 0], behavior: lead216}
  - {name: s216_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [139.0, 222.0, 0], behavior: wing216l}
  - {name: s216_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [139.0, 218.0, 0], behavior: wing216r}
  - {name: s217_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [160.0, 220.0, 0], behavior: lead217}
  - {name: s217_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [159.0, 222.0, 0], behavior: wing217l}
  - {name: s217_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [159.0, 218.0, 0], behavior: wing217r}
  - {name: s218_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [180.0, 220.0, 0], behavior: lead218}
  - {name: s218_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [179.0, 222.0, 0], behavior: wing218l}
  - {name: s218_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [179.0, 218.0, 0], behavior: wing218r}
  - {name: s219_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [200.0, 220.0, 0], behavior: lead219}
  - {name: s219_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [199.0, 222.0, 0], behavior: wing219l}
  - {name: s219_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [199.0, 218.0, 0], behavior: wing219r}
  - {name: s220_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [220.0, 220.0, 0], behavior: lead220}
  - {name: s220_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [219.0, 222.0, 0], behavior: wing220l}
  - {name: s220_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [219.0, 218.0, 0], behavior: wing220r}
  - {name: s221_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [240.0, 220.0, 0], behavior: lead221}
  - {name: s221_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [239.0, 222.0, 0], behavior: wing221l}
  - {name: s221_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [239.0, 218.0, 0], behavior: wing221r}
  - {name: s222_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [260.0, 220.0, 0], behavior: lead222}
  - {name: s222_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [259.0, 222.0, 0], behavior: wing222l}
  - {name: s222_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [259.0, 218.0, 0], behavior: wing222r}
  - {name: s223_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [280.0, 220.0, 0], behavior: lead223}
  - {name: s223_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [279.0, 222.0, 0], behavior: wing223l}
  - {name: s223_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [279.0, 218.0, 0], behavior: wing223r}
  - {name: s224_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [300.0, 220.0, 0], behavior: lead224}
  - {name: s224_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [299.0, 222.0, 0], behavior: wing224l}
  - {name: s224_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [299.0, 218.0, 0], behavior: wing224r}
  - {name: s225_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [320.0, 220.0, 0], behavior: lead225}
  - {name: s225_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [319.0, 222.0, 0], behavior: wing225l}
  - {name: s225_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [319.0, 218.0, 0], behavior: wing225r}
  - {name: s226_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [340.0, 220.0, 0], behavior: lead226}
  - {name: s226_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [339.0, 222.0, 0], behavior: wing226l}
  - {name: s226_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [339.0, 218.0, 0], behavior: wing226r}
  - {name: s227_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [360.0, 220.0, 0], behavior: lead227}
  - {name: s227_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [359.0, 222.0, 0], behavior: wing227l}
  - {name: s227_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [359.0, 218.0, 0], behavior: wing227r}
  - {name: s228_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [0.0, 240.0, 0], behavior: lead228}
  - {name: s228_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [-1.0, 242.0, 0], behavior: wing228l}
  - {name: s228_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [-1.0, 238.0, 0], behavior: wing228r}
  - {name: s229_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [20.0, 240.0, 0], behavior: lead229}
  - {name: s229_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [19.0, 242.0, 0], behavior: wing229l}
  - {name: s229_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [19.0, 238.0, 0], behavior: wing229r}
  - {name: s230_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [40.0, 240.0, 0], behavior: lead230}
  - {name: s230_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [39.0, 242.0, 0], behavior: wing230l}
  - {name: s230_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [39.0, 238.0, 0], behavior: wing230r}
  - {name: s231_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [60.0, 240.0, 0], behavior: lead231}
  - {name: s231_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [59.0, 242.0, 0], behavior: wing231l}
  - {name: s231_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [59.0, 238.0, 0], behavior: wing231r}
  - {name: s232_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [80.0, 240.0, 0], behavior: lead232}
  - {name: s232_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [79.0, 242.0, 0], behavior: wing232l}
  - {name: s232_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [79.0, 238.0, 0], behavior: wing232r}
  - {name: s233_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [100.0, 240.0, 0], behavior: lead233}
  - {name: s233_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [99.0, 242.0, 0], behavior: wing233l}
  - {name: s233_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [99.0, 238.0, 0], behavior: wing233r}
  - {name: s234_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [120.0, 240.0, 0], behavior: lead234}
  - {name: s234_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [119.0, 242.0, 0], behavior: wing234l}
  - {name: s234_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [119.0, 238.0, 0], behavior: wing234r}
  - {name: s235_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [140.0, 240.0, 0], behavior: lead235}
  - {name: s235_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [139.0, 242.0, 0], behavior: wing235l}
  - {name: s235_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [139.0, 238.0, 0], behavior: wing235r}
  - {name: s236_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [160.0, 240.0, 0], behavior: lead236}
  - {name: s236_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [159.0, 242.0, 0], behavior: wing236l}
  - {name: s236_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [159.0, 238.0, 0], behavior: wing236r}
  - {name: s237_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [180.0, 240.0, 0], behavior: lead237}
  - {name: s237_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [179.0, 242.0, 0], behavior: wing237l}
  - {name: s237_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [179.0, 238.0, 0], behavior: wing237r}
  - {name: s238_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [200.0, 240.0, 0], behavior: lead238}
  - {name: s238_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [199.0, 242.0, 0], behavior: wing238l}
  - {name: s238_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [199.0, 238.0, 0], behavior: wing238r}
  - {name: s239_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [220.0, 240.0, 0], behavior: lead239}
  - {name: s239_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [219.0, 242.0, 0], behavior: wing239l}
  - {name: s239_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [219.0, 238.0, 0], behavior: wing239r}
  - {name: s240_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [240.0, 240.0, 0], behavior: lead240}
  - {name: s240_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [239.0, 242.0, 0], behavior: wing240l}
  - {name: s240_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [239.0, 238.0, 0], behavior: wing240r}
  - {name: s241_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [260.0, 240.0, 0], behavior: lead241}
  - {name: s241_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [259.0, 242.0, 0], behavior: wing241l}
  - {name: s241_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [259.0, 238.0, 0], behavior: wing241r}
  - {name: s242_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [280.0, 240.0, 0], behavior: lead242}
  - {name: s242_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [279.0, 242.0, 0], behavior: wing242l}
  - {name: s242_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [279.0, 238.0, 0], behavior: wing242r}
  - {name: s243_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [300.0, 240.0, 0], behavior: lead243}
  - {name: s243_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [299.0, 242.0, 0], behavior: wing243l}
  - {name: s243_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [299.0, 238.0, 0], behavior: wing243r}
  - {name: s244_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [320.0, 240.0, 0], behavior: lead244}
  - {name: s244_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [319.0, 242.0, 0], behavior: wing244l}
  - {name: s244_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [319.0, 238.0, 0], behavior: wing244r}
  - {name: s245_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [340.0, 240.0, 0], behavior: lead245}
  - {name: s245_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [339.0, 242.0, 0], behavior: wing245l}
  - {name: s245_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [339.0, 238.0, 0], behavior: wing245r}
  - {name: s246_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [360.0, 240.0, 0], behavior: lead246}
  - {name: s246_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [359.0, 242.0, 0], behavior: wing246l}
  - {name: s246_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [359.0, 238.0, 0], behavior: wing246r}
  - {name: s247_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [0.0, 260.0, 0], behavior: lead247}
  - {name: s247_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [-1.0, 262.0, 0], behavior: wing247l}
  - {name: s247_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [-1.0, 258.0, 0], behavior: wing247r}
  - {name: s248_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [20.0, 260.0, 0], behavior: lead248}
  - {name: s248_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [19.0, 262.0, 0], behavior: wing248l}
  - {name: s248_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [19.0, 258.0, 0], behavior: wing248r}
  - {name: s249_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [40.0, 260.0, 0], behavior: lead249}
  - {name: s249_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [39.0, 262.0, 0], behavior: wing249l}
  - {name: s249_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [39.0, 258.0, 0], behavior: wing249r}
  - {name: s250_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [60.0, 260.0, 0], behavior: lead250}
  - {name: s250_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [59.0, 262.0, 0], behavior: wing250l}
  - {name: s250_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [59.0, 258.0, 0], behavior: wing250r}
  - {name: s251_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [80.0, 260.0, 0], behavior: lead251}
  - {name: s251_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [79.0, 262.0, 0], behavior: wing251l}
  - {name: s251_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [79.0, 258.0, 0], behavior: wing251r}
  - {name: s252_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [100.0, 260.0, 0], behavior: lead252}
  - {name: s252_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [99.0, 262.0, 0], behavior: wing252l}
  - {name: s252_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [99.0, 258.0, 0], behavior: wing252r}
  - {name: s253_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [120.0, 260.0, 0], behavior: lead253}
  - {name: s253_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [119.0, 262.0, 0], behavior: wing253l}
  - {name: s253_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [119.0, 258.0, 0], behavior: wing253r}
  - {name: s254_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [140.0, 260.0, 0], behavior: lead254}
  - {name: s254_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [139.0, 262.0, 0], behavior: wing254l}
  - {name: s254_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [139.0, 258.0, 0], behavior: wing254r}
  - {name: s255_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [160.0, 260.0, 0], behavior: lead255}
  - {name: s255_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [159.0, 262.0, 0], behavior: wing255l}
  - {name: s255_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [159.0, 258.0, 0], behavior: wing255r}
  - {name: s256_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [180.0, 260.0, 0], behavior: lead256}
  - {name: s256_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [179.0, 262.0, 0], behavior: wing256l}
  - {name: s256_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [179.0, 258.0, 0], behavior: wing256r}
  - {name: s257_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [200.0, 260.0, 0], behavior: lead257}
  - {name: s257_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [199.0, 262.0, 0], behavior: wing257l}
  - {name: s257_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [199.0, 258.0, 0], behavior: wing257r}
  - {name: s258_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [220.0, 260.0, 0], behavior: lead258}
  - {name: s258_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [219.0, 262.0, 0], behavior: wing258l}
  - {name: s258_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [219.0, 258.0, 0], behavior: wing258r}
  - {name: s259_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [240.0, 260.0, 0], behavior: lead259}
  - {name: s259_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [239.0, 262.0, 0], behavior: wing259l}
  - {name: s259_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [239.0, 258.0, 0], behavior: wing259r}
  - {name: s260_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [260.0, 260.0, 0], behavior: lead260}
  - {name: s260_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [259.0, 262.0, 0], behavior: wing260l}
  - {name: s260_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [259.0, 258.0, 0], behavior: wing260r}
  - {name: s261_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [280.0, 260.0, 0], behavior: lead261}
  - {name: s261_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [279.0, 262.0, 0], behavior: wing261l}
  - {name: s261_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [279.0, 258.0, 0], behavior: wing261r}
  - {name: s262_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [300.0, 260.0, 0], behavior: lead262}
  - {name: s262_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [299.0, 262.0, 0], behavior: wing262l}
  - {name: s262_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [299.0, 258.0, 0], behavior: wing262r}
  - {name: s263_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [320.0, 260.0, 0], behavior: lead263}
  - {name: s263_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [319.0, 262.0, 0], behavior: wing263l}
  - {name: s263_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [319.0, 258.0, 0], behavior: wing263r}
  - {name: s264_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [340.0, 260.0, 0], behavior: lead264}
  - {name: s264_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [339.0, 262.0, 0], behavior: wing264l}
  - {name: s264_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [339.0, 258.0, 0], behavior: wing264r}
  - {name: s265_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [360.0, 260.0, 0], behavior: lead265}
  - {name: s265_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [359.0, 262.0, 0], behavior: wing265l}
  - {name: s265_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [359.0, 258.0, 0], behavior: wing265r}
  - {name: s266_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [0.0, 280.0, 0], behavior: lead266}
  - {name: s266_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [-1.0, 282.0, 0], behavior: wing266l}
  - {name: s266_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [-1.0, 278.0, 0], behavior: wing266r}
  - {name: s267_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [20.0, 280.0, 0], behavior: lead267}
  - {name: s267_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [19.0, 282.0, 0], behavior: wing267l}
  - {name: s267_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [19.0, 278.0, 0], behavior: wing267r}
  - {name: s268_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [40.0, 280.0, 0], behavior: lead268}
  - {name: s268_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [39.0, 282.0, 0], behavior: wing268l}
  - {name: s268_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [39.0, 278.0, 0], behavior: wing268r}
  - {name: s269_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [60.0, 280.0, 0], behavior: lead269}
  - {name: s269_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [59.0, 282.0, 0], behavior: wing269l}
  - {name: s269_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [59.0, 278.0, 0], behavior: wing269r}
  - {name: s270_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [80.0, 280.0, 0], behavior: lead270}
  - {name: s270_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [79.0, 282.0, 0], behavior: wing270l}
  - {name: s270_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [79.0, 278.0, 0], behavior: wing270r}
  - {name: s271_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [100.0, 280.0, 0], behavior: lead271}
  - {name: s271_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [99.0, 282.0, 0], behavior: wing271l}
  - {name: s271_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [99.0, 278.0, 0], behavior: wing271r}
  - {name: s272_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [120.0, 280.0, 0], behavior: lead272}
  - {name: s272_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [119.0, 282.0, 0], behavior: wing272l}
  - {name: s272_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [119.0, 278.0, 0], behavior: wing272r}
  - {name: s273_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [140.0, 280.0, 0], behavior: lead273}
  - {name: s273_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [139.0, 282.0, 0], behavior: wing273l}
  - {name: s273_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [139.0, 278.0, 0], behavior: wing273r}
  - {name: s274_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [160.0, 280.0, 0], behavior: lead274}
  - {name: s274_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [159.0, 282.0, 0], behavior: wing274l}
  - {name: s274_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [159.0, 278.0, 0], behavior: wing274r}
  - {name: s275_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [180.0, 280.0, 0], behavior: lead275}
  - {name: s275_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [179.0, 282.0, 0], behavior: wing275l}
  - {name: s275_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [179.0, 278.0, 0], behavior: wing275r}
  - {name: s276_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [200.0, 280.0, 0], behavior: lead276}
  - {name: s276_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [199.0, 282.0, 0], behavior: wing276l}
  - {name: s276_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [199.0, 278.0, 0], behavior: wing276r}
  - {name: s277_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [220.0, 280.0, 0], behavior: lead277}
  - {name: s277_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [219.0, 282.0, 0], behavior: wing277l}
  - {name: s277_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [219.0, 278.0, 0], behavior: wing277r}
  - {name: s278_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [240.0, 280.0, 0], behavior: lead278}
  - {name: s278_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [239.0, 282.0, 0], behavior: wing278l}
  - {name: s278_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [239.0, 278.0, 0], behavior: wing278r}
  - {name: s279_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [260.0, 280.0, 0], behavior: lead279}
  - {name: s279_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [259.0, 282.0, 0], behavior: wing279l}
  - {name: s279_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [259.0, 278.0, 0], behavior: wing279r}
  - {name: s280_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [280.0, 280.0, 0], behavior: lead280}
  - {name: s280_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [279.0, 282.0, 0], behavior: wing280l}
  - {name: s280_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [279.0, 278.0, 0], behavior: wing280r}
  - {name: s281_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [300.0, 280.0, 0], behavior: lead281}
  - {name: s281_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [299.0, 282.0, 0], behavior: wing281l}
  - {name: s281_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [299.0, 278.0, 0], behavior: wing281r}
  - {name: s282_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [320.0, 280.0, 0], behavior: lead282}
  - {name: s282_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [319.0, 282.0, 0], behavior: wing282l}
  - {name: s282_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [319.0, 278.0, 0], behavior: wing282r}
  - {name: s283_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [340.0, 280.0, 0], behavior: lead283}
  - {name: s283_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [339.0, 282.0, 0], behavior: wing283l}
  - {name: s283_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [339.0, 278.0, 0], behavior: wing283r}
  - {name: s284_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [360.0, 280.0, 0], behavior: lead284}
  - {name: s284_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [359.0, 282.0, 0], behavior: wing284l}
  - {name: s284_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [359.0, 278.0, 0], behavior: wing284r}
  - {name: s285_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [0.0, 300.0, 0], behavior: lead285}
  - {name: s285_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [-1.0, 302.0, 0], behavior: wing285l}
  - {name: s285_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [-1.0, 298.0, 0], behavior: wing285r}
  - {name: s286_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [20.0, 300.0, 0], behavior: lead286}
  - {name: s286_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [19.0, 302.0, 0], behavior: wing286l}
  - {name: s286_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [19.0, 298.0, 0], behavior: wing286r}
  - {name: s287_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [40.0, 300.0, 0], behavior: lead287}
  - {name: s287_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [39.0, 302.0, 0], behavior: wing287l}
  - {name: s287_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [39.0, 298.0, 0], behavior: wing287r}
  - {name: s288_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [60.0, 300.0, 0], behavior: lead288}
  - {name: s288_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [59.0, 302.0, 0], behavior: wing288l}
  - {name: s288_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [59.0, 298.0, 0], behavior: wing288r}
  - {name: s289_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [80.0, 300.0, 0], behavior: lead289}
  - {name: s289_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [79.0, 302.0, 0], behavior: wing289l}
  - {name: s289_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [79.0, 298.0, 0], behavior: wing289r}
  - {name: s290_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [100.0, 300.0, 0], behavior: lead290}
  - {name: s290_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [99.0, 302.0, 0], behavior: wing290l}
  - {name: s290_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [99.0, 298.0, 0], behavior: wing290r}
  - {name: s291_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [120.0, 300.0, 0], behavior: lead291}
  - {name: s291_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [119.0, 302.0, 0], behavior: wing291l}
  - {name: s291_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [119.0, 298.0, 0], behavior: wing291r}
  - {name: s292_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [140.0, 300.0, 0], behavior: lead292}
  - {name: s292_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [139.0, 302.0, 0], behavior: wing292l}
  - {name: s292_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [139.0, 298.0, 0], behavior: wing292r}
  - {name: s293_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [160.0, 300.0, 0], behavior: lead293}
  - {name: s293_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [159.0, 302.0, 0], behavior: wing293l}
  - {name: s293_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [159.0, 298.0, 0], behavior: wing293r}
  - {name: s294_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [180.0, 300.0, 0], behavior: lead294}
  - {name: s294_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [179.0, 302.0, 0], behavior: wing294l}
  - {name: s294_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [179.0, 298.0, 0], behavior: wing294r}
  - {name: s295_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [200.0, 300.0, 0], behavior: lead295}
  - {name: s295_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [199.0, 302.0, 0], behavior: wing295l}
  - {name: s295_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [199.0, 298.0, 0], behavior: wing295r}
  - {name: s296_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [220.0, 300.0, 0], behavior: lead296}
  - {name: s296_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [219.0, 302.0, 0], behavior: wing296l}
  - {name: s296_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [219.0, 298.0, 0], behavior: wing296r}
  - {name: s297_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [240.0, 300.0, 0], behavior: lead297}
  - {name: s297_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [239.0, 302.0, 0], behavior: wing297l}
  - {name: s297_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [239.0, 298.0, 0], behavior: wing297r}
  - {name: s298_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [260.0, 300.0, 0], behavior: lead298}
  - {name: s298_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [259.0, 302.0, 0], behavior: wing298l}
  - {name: s298_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [259.0, 298.0, 0], behavior: wing298r}
  - {name: s299_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [280.0, 300.0, 0], behavior: lead299}
  - {name: s299_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [279.0, 302.0, 0], behavior: wing299l}
  - {name: s299_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [279.0, 298.0, 0], behavior: wing299r}
  - {name: s300_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [300.0, 300.0, 0], behavior: lead300}
  - {name: s300_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [299.0, 302.0, 0], behavior: wing300l}
  - {name: s300_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [299.0, 298.0, 0], behavior: wing300r}
  - {name: s301_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [320.0, 300.0, 0], behavior: lead301}
  - {name: s301_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [319.0, 302.0, 0], behavior: wing301l}
  - {name: s301_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [319.0, 298.0, 0], behavior: wing301r}
  - {name: s302_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [340.0, 300.0, 0], behavior: lead302}
  - {name: s302_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [339.0, 302.0, 0], behavior: wing302l}
  - {name: s302_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [339.0, 298.0, 0], behavior: wing302r}
  - {name: s303_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [360.0, 300.0, 0], behavior: lead303}
  - {name: s303_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [359.0, 302.0, 0], behavior: wing303l}
  - {name: s303_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [359.0, 298.0, 0], behavior: wing303r}
  - {name: s304_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [0.0, 320.0, 0], behavior: lead304}
  - {name: s304_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [-1.0, 322.0, 0], behavior: wing304l}
  - {name: s304_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [-1.0, 318.0, 0], behavior: wing304r}
  - {name: s305_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [20.0, 320.0, 0], behavior: lead305}
  - {name: s305_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [19.0, 322.0, 0], behavior: wing305l}
  - {name: s305_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [19.0, 318.0, 0], behavior: wing305r}
  - {name: s306_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [40.0, 320.0, 0], behavior: lead306}
  - {name: s306_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [39.0, 322.0, 0], behavior: wing306l}
  - {name: s306_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [39.0, 318.0, 0], behavior: wing306r}
  - {name: s307_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [60.0, 320.0, 0], behavior: lead307}
  - {name: s307_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [59.0, 322.0, 0], behavior: wing307l}
  - {name: s307_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [59.0, 318.0, 0], behavior: wing307r}
  - {name: s308_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [80.0, 320.0, 0], behavior: lead308}
  - {name: s308_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [79.0, 322.0, 0], behavior: wing308l}
  - {name: s308_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [79.0, 318.0, 0], behavior: wing308r}
  - {name: s309_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [100.0, 320.0, 0], behavior: lead309}
  - {name: s309_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [99.0, 322.0, 0], behavior: wing309l}
  - {name: s309_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [99.0, 318.0, 0], behavior: wing309r}
  - {name: s310_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [120.0, 320.0, 0], behavior: lead310}
  - {name: s310_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [119.0, 322.0, 0], behavior: wing310l}
  - {name: s310_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [119.0, 318.0, 0], behavior: wing310r}
  - {name: s311_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [140.0, 320.0, 0], behavior: lead311}
  - {name: s311_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [139.0, 322.0, 0], behavior: wing311l}
  - {name: s311_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [139.0, 318.0, 0], behavior: wing311r}
  - {name: s312_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [160.0, 320.0, 0], behavior: lead312}
  - {name: s312_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [159.0, 322.0, 0], behavior: wing312l}
  - {name: s312_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [159.0, 318.0, 0], behavior: wing312r}
  - {name: s313_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [180.0, 320.0, 0], behavior: lead313}
  - {name: s313_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [179.0, 322.0, 0], behavior: wing313l}
  - {name: s313_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [179.0, 318.0, 0], behavior: wing313r}
  - {name: s314_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [200.0, 320.0, 0], behavior: lead314}
  - {name: s314_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [199.0, 322.0, 0], behavior: wing314l}
  - {name: s314_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [199.0, 318.0, 0], behavior: wing314r}
  - {name: s315_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [220.0, 320.0, 0], behavior: lead315}
  - {name: s315_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [219.0, 322.0, 0], behavior: wing315l}
  - {name: s315_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [219.0, 318.0, 0], behavior: wing315r}
  - {name: s316_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [240.0, 320.0, 0], behavior: lead316}
  - {name: s316_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [239.0, 322.0, 0], behavior: wing316l}
  - {name: s316_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [239.0, 318.0, 0], behavior: wing316r}
  - {name: s317_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [260.0, 320.0, 0], behavior: lead317}
  - {name: s317_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [259.0, 322.0, 0], behavior: wing317l}
  - {name: s317_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [259.0, 318.0, 0], behavior: wing317r}
  - {name: s318_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [280.0, 320.0, 0], behavior: lead318}
  - {name: s318_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [279.0, 322.0, 0], behavior: wing318l}
  - {name: s318_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [279.0, 318.0, 0], behavior: wing318r}
  - {name: s319_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [300.0, 320.0, 0], behavior: lead319}
  - {name: s319_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [299.0, 322.0, 0], behavior: wing319l}
  - {name: s319_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [299.0, 318.0, 0], behavior: wing319r}
  - {name: s320_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [320.0, 320.0, 0], behavior: lead320}
  - {name: s320_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [319.0, 322.0, 0], behavior: wing320l}
  - {name: s320_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [319.0, 318.0, 0], behavior: wing320r}
  - {name: s321_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [340.0, 320.0, 0], behavior: lead321}
  - {name: s321_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [339.0, 322.0, 0], behavior: wing321l}
  - {name: s321_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [339.0, 318.0, 0], behavior: wing321r}
  - {name: s322_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [360.0, 320.0, 0], behavior: lead322}
  - {name: s322_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [359.0, 322.0, 0], behavior: wing322l}
  - {name: s322_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [359.0, 318.0, 0], behavior: wing322r}
  - {name: s323_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [0.0, 340.0, 0], behavior: lead323}
  - {name: s323_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [-1.0, 342.0, 0], behavior: wing323l}
  - {name: s323_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [-1.0, 338.0, 0], behavior: wing323r}
  - {name: s324_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [20.0, 340.0, 0], behavior: lead324}
  - {name: s324_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [19.0, 342.0, 0], behavior: wing324l}
  - {name: s324_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [19.0, 338.0, 0], behavior: wing324r}
  - {name: s325_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [40.0, 340.0, 0], behavior: lead325}
  - {name: s325_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [39.0, 342.0, 0], behavior: wing325l}
  - {name: s325_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [39.0, 338.0, 0], behavior: wing325r}
  - {name: s326_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [60.0, 340.0, 0], behavior: lead326}
  - {name: s326_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [59.0, 342.0, 0], behavior: wing326l}
  - {name: s326_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [59.0, 338.0, 0], behavior: wing326r}
  - {name: s327_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [80.0, 340.0, 0], behavior: lead327}
  - {name: s327_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [79.0, 342.0, 0], behavior: wing327l}
  - {name: s327_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [79.0, 338.0, 0], behavior: wing327r}
  - {name: s328_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [100.0, 340.0, 0], behavior: lead328}
  - {name: s328_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [99.0, 342.0, 0], behavior: wing328l}
  - {name: s328_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [99.0, 338.0, 0], behavior: wing328r}
  - {name: s329_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [120.0, 340.0, 0], behavior: lead329}
  - {name: s329_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [119.0, 342.0, 0], behavior: wing329l}
  - {name: s329_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [119.0, 338.0, 0], behavior: wing329r}
  - {name: s330_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [140.0, 340.0, 0], behavior: lead330}
  - {name: s330_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [139.0, 342.0, 0], behavior: wing330l}
  - {name: s330_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [139.0, 338.0, 0], behavior: wing330r}
  - {name: s331_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [160.0, 340.0, 0], behavior: lead331}
  - {name: s331_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [159.0, 342.0, 0], behavior: wing331l}
  - {name: s331_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [159.0, 338.0, 0], behavior: wing331r}
  - {name: s332_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [180.0, 340.0, 0], behavior: lead332}
  - {name: s332_l, model: {type: unicycle, v_max: 2, w_max: 4}, start: [179.0, 342.0, 0], behavior: wing332l}
  - {name: s332_r, model: {type: unicycle, v_max: 2, w_max: 4}, start: [179.0, 338.0, 0], behavior: wing332r}
  - {name: s333_leader, model: {type: unicycle, v_max: 0.6, w_max: 2}, start: [200.0, 340.0, 0], behavior: lead333}
