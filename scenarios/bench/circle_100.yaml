# RVO2's Circle for unicycles (issue 5): 100 robots spaced 5 m apart on a
# circle of radius 79.5775 m, each heading for its antipode at the preferred
# speed 1 m/s (goto), v_max 2 m/s, safety radius 1.5 m, neighbour range 15 m,
# dt 0.25 s, for three times the straight-line time 2R/1 m/s = 159.155 s.
# Generated; see docs/fleet.md.
description: "Circle, 100 unicycles"
dt: 0.25
duration: 477.50
seed: 1
behaviors:
  clear: {avoid_robots: {radius: 1.5, range: 15}}
  go0: {compose: [to0, clear]}
  to0: {profile: {goto: {point: [-79.577471545947674, -0], speed: 1, slow_radius: 1}}}
  go1: {compose: [to1, clear]}
  to1: {profile: {goto: {point: [-79.420443583596025, -4.9967107811992069], speed: 1, slow_radius: 1}}}
  go2: {compose: [to2, clear]}
  to2: {profile: {goto: {point: [-78.949979414169235, -9.9737018277250353], speed: 1, slow_radius: 1}}}
  go3: {compose: [to3, clear]}
  to3: {profile: {goto: {point: [-78.167935744809398, -14.91133122968777], speed: 1, slow_radius: 1}}}
  go4: {compose: [to4, clear]}
  to4: {profile: {goto: {point: [-77.077398944597689, -19.790112419626169], speed: 1, slow_radius: 1}}}
  go5: {compose: [to5, clear]}
  to5: {profile: {goto: {point: [-75.682672864065694, -24.590791077086649], speed: 1, slow_radius: 1}}}
  go6: {compose: [to6, clear]}
  to6: {profile: {goto: {point: [-73.989261849863553, -29.294421116629671], speed: 1, slow_radius: 1}}}
  go7: {compose: [to7, clear]}
  to7: {profile: {goto: {point: [-72.003849021618379, -33.88243945937333], speed: 1, slow_radius: 1}}}
  go8: {compose: [to8, clear]}
  to8: {profile: {goto: {point: [-69.734269896714423, -38.336739292985001], speed: 1, slow_radius: 1}}}
  go9: {compose: [to9, clear]}
  to9: {profile: {goto: {point: [-67.189481467085628, -42.639741530997448], speed: 1, slow_radius: 1}}}
  go10: {compose: [to10, clear]}
  to10: {profile: {goto: {point: [-64.379526850060486, -46.774464189431953], speed: 1, slow_radius: 1}}}
  go11: {compose: [to11, clear]}
  to11: {profile: {goto: {point: [-61.315495652766238, -50.724589406930789], speed: 1, slow_radius: 1}}}
  go12: {compose: [to12, clear]}
  to12: {profile: {goto: {point: [-58.00948020651591, -54.474527843901043], speed: 1, slow_radius: 1}}}
  go13: {compose: [to13, clear]}
  to13: {profile: {goto: {point: [-54.474527843901043, -58.00948020651591], speed: 1, slow_radius: 1}}}
  go14: {compose: [to14, clear]}
  to14: {profile: {goto: {point: [-50.724589406930797, -61.315495652766238], speed: 1, slow_radius: 1}}}
  go15: {compose: [to15, clear]}
  to15: {profile: {goto: {point: [-46.774464189431967, -64.379526850060486], speed: 1, slow_radius: 1}}}
  go16: {compose: [to16, clear]}
  to16: {profile: {goto: {point: [-42.639741530997433, -67.189481467085628], speed: 1, slow_radius: 1}}}
  go17: {compose: [to17, clear]}
  to17: {profile: {goto: {point: [-38.336739292984987, -69.734269896714437], speed: 1, slow_radius: 1}}}
  go18: {compose: [to18, clear]}
  to18: {profile: {goto: {point: [-33.88243945937333, -72.003849021618379], speed: 1, slow_radius: 1}}}
  go19: {compose: [to19, clear]}
  to19: {profile: {goto: {point: [-29.294421116629685, -73.989261849863539], speed: 1, slow_radius: 1}}}
  go20: {compose: [to20, clear]}
  to20: {profile: {goto: {point: [-24.590791077086653, -75.682672864065694], speed: 1, slow_radius: 1}}}
  go21: {compose: [to21, clear]}
  to21: {profile: {goto: {point: [-19.790112419626166, -77.077398944597689], speed: 1, slow_radius: 1}}}
  go22: {compose: [to22, clear]}
  to22: {profile: {goto: {point: [-14.91133122968778, -78.167935744809384], speed: 1, slow_radius: 1}}}
  go23: {compose: [to23, clear]}
  to23: {profile: {goto: {point: [-9.9737018277250531, -78.949979414169235], speed: 1, slow_radius: 1}}}
  go24: {compose: [to24, clear]}
  to24: {profile: {goto: {point: [-4.9967107811992193, -79.420443583596025], speed: 1, slow_radius: 1}}}
  go25: {compose: [to25, clear]}
  to25: {profile: {goto: {point: [-4.8727147906492201e-15, -79.577471545947674], speed: 1, slow_radius: 1}}}
  go26: {compose: [to26, clear]}
  to26: {profile: {goto: {point: [4.9967107811992086, -79.420443583596025], speed: 1, slow_radius: 1}}}
  go27: {compose: [to27, clear]}
  to27: {profile: {goto: {point: [9.9737018277250264, -78.949979414169235], speed: 1, slow_radius: 1}}}
  go28: {compose: [to28, clear]}
  to28: {profile: {goto: {point: [14.91133122968777, -78.167935744809398], speed: 1, slow_radius: 1}}}
  go29: {compose: [to29, clear]}
  to29: {profile: {goto: {point: [19.790112419626176, -77.077398944597689], speed: 1, slow_radius: 1}}}
  go30: {compose: [to30, clear]}
  to30: {profile: {goto: {point: [24.590791077086628, -75.682672864065708], speed: 1, slow_radius: 1}}}
  go31: {compose: [to31, clear]}
  to31: {profile: {goto: {point: [29.29442111662966, -73.989261849863553], speed: 1, slow_radius: 1}}}
  go32: {compose: [to32, clear]}
  to32: {profile: {goto: {point: [33.88243945937333, -72.003849021618365], speed: 1, slow_radius: 1}}}
  go33: {compose: [to33, clear]}
  to33: {profile: {goto: {point: [38.336739292985008, -69.734269896714423], speed: 1, slow_radius: 1}}}
  go34: {compose: [to34, clear]}
  to34: {profile: {goto: {point: [42.639741530997462, -67.189481467085628], speed: 1, slow_radius: 1}}}
  go35: {compose: [to35, clear]}
  to35: {profile: {goto: {point: [46.774464189431946, -64.379526850060486], speed: 1, slow_radius: 1}}}
  go36: {compose: [to36, clear]}
  to36: {profile: {goto: {point: [50.724589406930797, -61.315495652766238], speed: 1, slow_radius: 1}}}
  go37: {compose: [to37, clear]}
  to37: {profile: {goto: {point: [54.474527843901058, -58.009480206515903], speed: 1, slow_radius: 1}}}
  go38: {compose: [to38, clear]}
  to38: {profile: {goto: {point: [58.009480206515889, -54.474527843901065], speed: 1, slow_radius: 1}}}
  go39: {compose: [to39, clear]}
  to39: {profile: {goto: {point: [61.315495652766231, -50.724589406930811], speed: 1, slow_radius: 1}}}
  go40: {compose: [to40, clear]}
  to40: {profile: {goto: {point: [64.379526850060486, -46.774464189431967], speed: 1, slow_radius: 1}}}
  go41: {compose: [to41, clear]}
  to41: {profile: {goto: {point: [67.189481467085614, -42.639741530997469], speed: 1, slow_radius: 1}}}
  go42: {compose: [to42, clear]}
  to42: {profile: {goto: {point: [69.734269896714423, -38.336739292984994], speed: 1, slow_radius: 1}}}
  go43: {compose: [to43, clear]}
  to43: {profile: {goto: {point: [72.003849021618365, -33.882439459373344], speed: 1, slow_radius: 1}}}
  go44: {compose: [to44, clear]}
  to44: {profile: {goto: {point: [73.989261849863539, -29.294421116629689], speed: 1, slow_radius: 1}}}
  go45: {compose: [to45, clear]}
  to45: {profile: {goto: {point: [75.682672864065694, -24.590791077086656], speed: 1, slow_radius: 1}}}
  go46: {compose: [to46, clear]}
  to46: {profile: {goto: {point: [77.077398944597675, -19.790112419626205], speed: 1, slow_radius: 1}}}
  go47: {compose: [to47, clear]}
  to47: {profile: {goto: {point: [78.167935744809398, -14.911331229687766], speed: 1, slow_radius: 1}}}
  go48: {compose: [to48, clear]}
  to48: {profile: {goto: {point: [78.949979414169235, -9.9737018277250584], speed: 1, slow_radius: 1}}}
  go49: {compose: [to49, clear]}
  to49: {profile: {goto: {point: [79.420443583596025, -4.9967107811992237], speed: 1, slow_radius: 1}}}
  go50: {compose: [to50, clear]}
  to50: {profile: {goto: {point: [79.577471545947674, -9.7454295812984402e-15], speed: 1, slow_radius: 1}}}
  go51: {compose: [to51, clear]}
  to51: {profile: {goto: {point: [79.420443583596025, 4.9967107811992042], speed: 1, slow_radius: 1}}}
  go52: {compose: [to52, clear]}
  to52: {profile: {goto: {point: [78.949979414169235, 9.9737018277250389], speed: 1, slow_radius: 1}}}
  go53: {compose: [to53, clear]}
  to53: {profile: {goto: {point: [78.167935744809384, 14.911331229687782], speed: 1, slow_radius: 1}}}
  go54: {compose: [to54, clear]}
  to54: {profile: {goto: {point: [77.077398944597704, 19.790112419626151], speed: 1, slow_radius: 1}}}
  go55: {compose: [to55, clear]}
  to55: {profile: {goto: {point: [75.682672864065708, 24.590791077086639], speed: 1, slow_radius: 1}}}
  go56: {compose: [to56, clear]}
  to56: {profile: {goto: {point: [73.989261849863553, 29.294421116629671], speed: 1, slow_radius: 1}}}
  go57: {compose: [to57, clear]}
  to57: {profile: {goto: {point: [72.003849021618379, 33.882439459373295], speed: 1, slow_radius: 1}}}
  go58: {compose: [to58, clear]}
  to58: {profile: {goto: {point: [69.734269896714423, 38.336739292985001], speed: 1, slow_radius: 1}}}
  go59: {compose: [to59, clear]}
  to59: {profile: {goto: {point: [67.189481467085642, 42.639741530997426], speed: 1, slow_radius: 1}}}
  go60: {compose: [to60, clear]}
  to60: {profile: {goto: {point: [64.379526850060515, 46.774464189431917], speed: 1, slow_radius: 1}}}
  go61: {compose: [to61, clear]}
  to61: {profile: {goto: {point: [61.315495652766238, 50.724589406930789], speed: 1, slow_radius: 1}}}
  go62: {compose: [to62, clear]}
  to62: {profile: {goto: {point: [58.009480206515924, 54.474527843901029], speed: 1, slow_radius: 1}}}
  go63: {compose: [to63, clear]}
  to63: {profile: {goto: {point: [54.474527843901043, 58.00948020651591], speed: 1, slow_radius: 1}}}
  go64: {compose: [to64, clear]}
  to64: {profile: {goto: {point: [50.724589406930782, 61.315495652766252], speed: 1, slow_radius: 1}}}
  go65: {compose: [to65, clear]}
  to65: {profile: {goto: {point: [46.774464189431967, 64.379526850060486], speed: 1, slow_radius: 1}}}
  go66: {compose: [to66, clear]}
  to66: {profile: {goto: {point: [42.639741530997419, 67.189481467085656], speed: 1, slow_radius: 1}}}
  go67: {compose: [to67, clear]}
  to67: {profile: {goto: {point: [38.336739292984994, 69.734269896714423], speed: 1, slow_radius: 1}}}
  go68: {compose: [to68, clear]}
  to68: {profile: {goto: {point: [33.882439459373288, 72.003849021618393], speed: 1, slow_radius: 1}}}
  go69: {compose: [to69, clear]}
  to69: {profile: {goto: {point: [29.294421116629664, 73.989261849863553], speed: 1, slow_radius: 1}}}
  go70: {compose: [to70, clear]}
  to70: {profile: {goto: {point: [24.590791077086664, 75.682672864065694], speed: 1, slow_radius: 1}}}
  go71: {compose: [to71, clear]}
  to71: {profile: {goto: {point: [19.790112419626141, 77.077398944597704], speed: 1, slow_radius: 1}}}
  go72: {compose: [to72, clear]}
  to72: {profile: {goto: {point: [14.911331229687772, 78.167935744809398], speed: 1, slow_radius: 1}}}
  go73: {compose: [to73, clear]}
  to73: {profile: {goto: {point: [9.973701827725062, 78.949979414169235], speed: 1, slow_radius: 1}}}
  go74: {compose: [to74, clear]}
  to74: {profile: {goto: {point: [4.9967107811991935, 79.420443583596025], speed: 1, slow_radius: 1}}}
  go75: {compose: [to75, clear]}
  to75: {profile: {goto: {point: [1.4618144371947659e-14, 79.577471545947674], speed: 1, slow_radius: 1}}}
  go76: {compose: [to76, clear]}
  to76: {profile: {goto: {point: [-4.9967107811991633, 79.420443583596025], speed: 1, slow_radius: 1}}}
  go77: {compose: [to77, clear]}
  to77: {profile: {goto: {point: [-9.9737018277250336, 78.949979414169235], speed: 1, slow_radius: 1}}}
  go78: {compose: [to78, clear]}
  to78: {profile: {goto: {point: [-14.911331229687743, 78.167935744809398], speed: 1, slow_radius: 1}}}
  go79: {compose: [to79, clear]}
  to79: {profile: {goto: {point: [-19.79011241962618, 77.077398944597689], speed: 1, slow_radius: 1}}}
  go80: {compose: [to80, clear]}
  to80: {profile: {goto: {point: [-24.590791077086635, 75.682672864065708], speed: 1, slow_radius: 1}}}
  go81: {compose: [to81, clear]}
  to81: {profile: {goto: {point: [-29.294421116629632, 73.989261849863553], speed: 1, slow_radius: 1}}}
  go82: {compose: [to82, clear]}
  to82: {profile: {goto: {point: [-33.882439459373259, 72.003849021618407], speed: 1, slow_radius: 1}}}
  go83: {compose: [to83, clear]}
  to83: {profile: {goto: {point: [-38.33673929298503, 69.734269896714409], speed: 1, slow_radius: 1}}}
  go84: {compose: [to84, clear]}
  to84: {profile: {goto: {point: [-42.639741530997455, 67.189481467085628], speed: 1, slow_radius: 1}}}
  go85: {compose: [to85, clear]}
  to85: {profile: {goto: {point: [-46.774464189431939, 64.3795268500605], speed: 1, slow_radius: 1}}}
  go86: {compose: [to86, clear]}
  to86: {profile: {goto: {point: [-50.724589406930768, 61.315495652766266], speed: 1, slow_radius: 1}}}
  go87: {compose: [to87, clear]}
  to87: {profile: {goto: {point: [-54.474527843900994, 58.009480206515953], speed: 1, slow_radius: 1}}}
  go88: {compose: [to88, clear]}
  to88: {profile: {goto: {point: [-58.009480206515882, 54.474527843901072], speed: 1, slow_radius: 1}}}
  go89: {compose: [to89, clear]}
  to89: {profile: {goto: {point: [-61.315495652766252, 50.724589406930789], speed: 1, slow_radius: 1}}}
  go90: {compose: [to90, clear]}
  to90: {profile: {goto: {point: [-64.379526850060486, 46.774464189431974], speed: 1, slow_radius: 1}}}
  go91: {compose: [to91, clear]}
  to91: {profile: {goto: {point: [-67.189481467085599, 42.639741530997483], speed: 1, slow_radius: 1}}}
  go92: {compose: [to92, clear]}
  to92: {profile: {goto: {point: [-69.734269896714395, 38.336739292985065], speed: 1, slow_radius: 1}}}
  go93: {compose: [to93, clear]}
  to93: {profile: {goto: {point: [-72.003849021618365, 33.882439459373352], speed: 1, slow_radius: 1}}}
  go94: {compose: [to94, clear]}
  to94: {profile: {goto: {point: [-73.989261849863553, 29.294421116629668], speed: 1, slow_radius: 1}}}
  go95: {compose: [to95, clear]}
  to95: {profile: {goto: {point: [-75.682672864065694, 24.590791077086667], speed: 1, slow_radius: 1}}}
  go96: {compose: [to96, clear]}
  to96: {profile: {goto: {point: [-77.077398944597675, 19.790112419626215], speed: 1, slow_radius: 1}}}
  go97: {compose: [to97, clear]}
  to97: {profile: {goto: {point: [-78.167935744809398, 14.911331229687775], speed: 1, slow_radius: 1}}}
  go98: {compose: [to98, clear]}
  to98: {profile: {goto: {point: [-78.949979414169235, 9.9737018277250673], speed: 1, slow_radius: 1}}}
  go99: {compose: [to99, clear]}
  to99: {profile: {goto: {point: [-79.420443583596025, 4.996710781199198], speed: 1, slow_radius: 1}}}
robots:
  - {name: r0, model: {type: unicycle, v_max: 2, w_max: 2}, start: [79.577471545947674, 0, 3.1415926535897931], behavior: go0}
  - {name: r1, model: {type: unicycle, v_max: 2, w_max: 2}, start: [79.420443583596025, 4.9967107811992069, 3.2044245066615891], behavior: go1}
  - {name: r2, model: {type: unicycle, v_max: 2, w_max: 2}, start: [78.949979414169235, 9.9737018277250353, 3.267256359733385], behavior: go2}
  - {name: r3, model: {type: unicycle, v_max: 2, w_max: 2}, start: [78.167935744809398, 14.91133122968777, 3.3300882128051805], behavior: go3}
  - {name: r4, model: {type: unicycle, v_max: 2, w_max: 2}, start: [77.077398944597689, 19.790112419626169, 3.3929200658769765], behavior: go4}
  - {name: r5, model: {type: unicycle, v_max: 2, w_max: 2}, start: [75.682672864065694, 24.590791077086649, 3.4557519189487724], behavior: go5}
  - {name: r6, model: {type: unicycle, v_max: 2, w_max: 2}, start: [73.989261849863553, 29.294421116629671, 3.5185837720205684], behavior: go6}
  - {name: r7, model: {type: unicycle, v_max: 2, w_max: 2}, start: [72.003849021618379, 33.88243945937333, 3.5814156250923643], behavior: go7}
  - {name: r8, model: {type: unicycle, v_max: 2, w_max: 2}, start: [69.734269896714423, 38.336739292985001, 3.6442474781641598], behavior: go8}
  - {name: r9, model: {type: unicycle, v_max: 2, w_max: 2}, start: [67.189481467085628, 42.639741530997448, 3.7070793312359558], behavior: go9}
  - {name: r10, model: {type: unicycle, v_max: 2, w_max: 2}, start: [64.379526850060486, 46.774464189431953, 3.7699111843077517], behavior: go10}
  - {name: r11, model: {type: unicycle, v_max: 2, w_max: 2}, start: [61.315495652766238, 50.724589406930789, 3.8327430373795477], behavior: go11}
  - {name: r12, model: {type: unicycle, v_max: 2, w_max: 2}, start: [58.00948020651591, 54.474527843901043, 3.8955748904513436], behavior: go12}
  - {name: r13, model: {type: unicycle, v_max: 2, w_max: 2}, start: [54.474527843901043, 58.00948020651591, 3.9584067435231391], behavior: go13}
  - {name: r14, model: {type: unicycle, v_max: 2, w_max: 2}, start: [50.724589406930797, 61.315495652766238, 4.0212385965949355], behavior: go14}
  - {name: r15, model: {type: unicycle, v_max: 2, w_max: 2}, start: [46.774464189431967, 64.379526850060486, 4.0840704496667311], behavior: go15}
  - {name: r16, model: {type: unicycle, v_max: 2, w_max: 2}, start: [42.639741530997433, 67.189481467085628, 4.1469023027385266], behavior: go16}
  - {name: r17, model: {type: unicycle, v_max: 2, w_max: 2}, start: [38.336739292984987, 69.734269896714437, 4.209734155810323], behavior: go17}
  - {name: r18, model: {type: unicycle, v_max: 2, w_max: 2}, start: [33.88243945937333, 72.003849021618379, 4.2725660088821185], behavior: go18}
  - {name: r19, model: {type: unicycle, v_max: 2, w_max: 2}, start: [29.294421116629685, 73.989261849863539, 4.3353978619539149], behavior: go19}
  - {name: r20, model: {type: unicycle, v_max: 2, w_max: 2}, start: [24.590791077086653, 75.682672864065694, 4.3982297150257104], behavior: go20}
  - {name: r21, model: {type: unicycle, v_max: 2, w_max: 2}, start: [19.790112419626166, 77.077398944597689, 4.4610615680975059], behavior: go21}
  - {name: r22, model: {type: unicycle, v_max: 2, w_max: 2}, start: [14.91133122968778, 78.167935744809384, 4.5238934211693023], behavior: go22}
  - {name: r23, model: {type: unicycle, v_max: 2, w_max: 2}, start: [9.9737018277250531, 78.949979414169235, 4.5867252742410978], behavior: go23}
  - {name: r24, model: {type: unicycle, v_max: 2, w_max: 2}, start: [4.9967107811992193, 79.420443583596025, 4.6495571273128942], behavior: go24}
  - {name: r25, model: {type: unicycle, v_max: 2, w_max: 2}, start: [4.8727147906492201e-15, 79.577471545947674, 4.7123889803846897], behavior: go25}
  - {name: r26, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-4.9967107811992086, 79.420443583596025, 4.7752208334564852], behavior: go26}
  - {name: r27, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-9.9737018277250264, 78.949979414169235, 4.8380526865282816], behavior: go27}
  - {name: r28, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-14.91133122968777, 78.167935744809398, 4.9008845396000771], behavior: go28}
  - {name: r29, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-19.790112419626176, 77.077398944597689, 4.9637163926718735], behavior: go29}
  - {name: r30, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-24.590791077086628, 75.682672864065708, 5.026548245743669], behavior: go30}
  - {name: r31, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-29.29442111662966, 73.989261849863553, 5.0893800988154645], behavior: go31}
  - {name: r32, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-33.88243945937333, 72.003849021618365, 5.1522119518872609], behavior: go32}
  - {name: r33, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-38.336739292985008, 69.734269896714423, 5.2150438049590573], behavior: go33}
  - {name: r34, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-42.639741530997462, 67.189481467085628, 5.2778756580308528], behavior: go34}
  - {name: r35, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-46.774464189431946, 64.379526850060486, 5.3407075111026483], behavior: go35}
  - {name: r36, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-50.724589406930797, 61.315495652766238, 5.4035393641744438], behavior: go36}
  - {name: r37, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-54.474527843901058, 58.009480206515903, 5.4663712172462402], behavior: go37}
  - {name: r38, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-58.009480206515889, 54.474527843901065, 5.5292030703180357], behavior: go38}
  - {name: r39, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-61.315495652766231, 50.724589406930811, 5.5920349233898321], behavior: go39}
  - {name: r40, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-64.379526850060486, 46.774464189431967, 5.6548667764616276], behavior: go40}
  - {name: r41, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-67.189481467085614, 42.639741530997469, 5.7176986295334231], behavior: go41}
  - {name: r42, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-69.734269896714423, 38.336739292984994, 5.7805304826052195], behavior: go42}
  - {name: r43, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-72.003849021618365, 33.882439459373344, 5.843362335677015], behavior: go43}
  - {name: r44, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-73.989261849863539, 29.294421116629689, 5.9061941887488114], behavior: go44}
  - {name: r45, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-75.682672864065694, 24.590791077086656, 5.9690260418206069], behavior: go45}
  - {name: r46, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-77.077398944597675, 19.790112419626205, 6.0318578948924024], behavior: go46}
  - {name: r47, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-78.167935744809398, 14.911331229687766, 6.0946897479641988], behavior: go47}
  - {name: r48, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-78.949979414169235, 9.9737018277250584, 6.1575216010359943], behavior: go48}
  - {name: r49, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-79.420443583596025, 4.9967107811992237, 6.2203534541077907], behavior: go49}
  - {name: r50, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-79.577471545947674, 9.7454295812984402e-15, 6.2831853071795862], behavior: go50}
  - {name: r51, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-79.420443583596025, -4.9967107811992042, 6.3460171602513817], behavior: go51}
  - {name: r52, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-78.949979414169235, -9.9737018277250389, 6.4088490133231781], behavior: go52}
  - {name: r53, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-78.167935744809384, -14.911331229687782, 6.4716808663949745], behavior: go53}
  - {name: r54, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-77.077398944597704, -19.790112419626151, 6.53451271946677], behavior: go54}
  - {name: r55, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-75.682672864065708, -24.590791077086639, 6.5973445725385655], behavior: go55}
  - {name: r56, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-73.989261849863553, -29.294421116629671, 6.6601764256103611], behavior: go56}
  - {name: r57, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-72.003849021618379, -33.882439459373295, 6.7230082786821566], behavior: go57}
  - {name: r58, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-69.734269896714423, -38.336739292985001, 6.7858401317539538], behavior: go58}
  - {name: r59, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-67.189481467085642, -42.639741530997426, 6.8486719848257493], behavior: go59}
  - {name: r60, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-64.379526850060515, -46.774464189431917, 6.9115038378975449], behavior: go60}
  - {name: r61, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-61.315495652766238, -50.724589406930789, 6.9743356909693404], behavior: go61}
  - {name: r62, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-58.009480206515924, -54.474527843901029, 7.0371675440411359], behavior: go62}
  - {name: r63, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-54.474527843901043, -58.00948020651591, 7.0999993971129332], behavior: go63}
  - {name: r64, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-50.724589406930782, -61.315495652766252, 7.1628312501847287], behavior: go64}
  - {name: r65, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-46.774464189431967, -64.379526850060486, 7.2256631032565242], behavior: go65}
  - {name: r66, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-42.639741530997419, -67.189481467085656, 7.2884949563283206], behavior: go66}
  - {name: r67, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-38.336739292984994, -69.734269896714423, 7.3513268094001161], behavior: go67}
  - {name: r68, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-33.882439459373288, -72.003849021618393, 7.4141586624719125], behavior: go68}
  - {name: r69, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-29.294421116629664, -73.989261849863553, 7.476990515543708], behavior: go69}
  - {name: r70, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-24.590791077086664, -75.682672864065694, 7.5398223686155035], behavior: go70}
  - {name: r71, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-19.790112419626141, -77.077398944597704, 7.6026542216872999], behavior: go71}
  - {name: r72, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-14.911331229687772, -78.167935744809398, 7.6654860747590954], behavior: go72}
  - {name: r73, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-9.973701827725062, -78.949979414169235, 7.7283179278308909], behavior: go73}
  - {name: r74, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-4.9967107811991935, -79.420443583596025, 7.7911497809026873], behavior: go74}
  - {name: r75, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-1.4618144371947659e-14, -79.577471545947674, 7.8539816339744828], behavior: go75}
  - {name: r76, model: {type: unicycle, v_max: 2, w_max: 2}, start: [4.9967107811991633, -79.420443583596025, 7.9168134870462783], behavior: go76}
  - {name: r77, model: {type: unicycle, v_max: 2, w_max: 2}, start: [9.9737018277250336, -78.949979414169235, 7.9796453401180747], behavior: go77}
  - {name: r78, model: {type: unicycle, v_max: 2, w_max: 2}, start: [14.911331229687743, -78.167935744809398, 8.0424771931898711], behavior: go78}
  - {name: r79, model: {type: unicycle, v_max: 2, w_max: 2}, start: [19.79011241962618, -77.077398944597689, 8.1053090462616666], behavior: go79}
  - {name: r80, model: {type: unicycle, v_max: 2, w_max: 2}, start: [24.590791077086635, -75.682672864065708, 8.1681408993334621], behavior: go80}
  - {name: r81, model: {type: unicycle, v_max: 2, w_max: 2}, start: [29.294421116629632, -73.989261849863553, 8.2309727524052576], behavior: go81}
  - {name: r82, model: {type: unicycle, v_max: 2, w_max: 2}, start: [33.882439459373259, -72.003849021618407, 8.2938046054770531], behavior: go82}
  - {name: r83, model: {type: unicycle, v_max: 2, w_max: 2}, start: [38.33673929298503, -69.734269896714409, 8.3566364585488504], behavior: go83}
  - {name: r84, model: {type: unicycle, v_max: 2, w_max: 2}, start: [42.639741530997455, -67.189481467085628, 8.4194683116206459], behavior: go84}
  - {name: r85, model: {type: unicycle, v_max: 2, w_max: 2}, start: [46.774464189431939, -64.3795268500605, 8.4823001646924414], behavior: go85}
  - {name: r86, model: {type: unicycle, v_max: 2, w_max: 2}, start: [50.724589406930768, -61.315495652766266, 8.5451320177642369], behavior: go86}
  - {name: r87, model: {type: unicycle, v_max: 2, w_max: 2}, start: [54.474527843900994, -58.009480206515953, 8.6079638708360324], behavior: go87}
  - {name: r88, model: {type: unicycle, v_max: 2, w_max: 2}, start: [58.009480206515882, -54.474527843901072, 8.6707957239078297], behavior: go88}
  - {name: r89, model: {type: unicycle, v_max: 2, w_max: 2}, start: [61.315495652766252, -50.724589406930789, 8.7336275769796252], behavior: go89}
  - {name: r90, model: {type: unicycle, v_max: 2, w_max: 2}, start: [64.379526850060486, -46.774464189431974, 8.7964594300514207], behavior: go90}
  - {name: r91, model: {type: unicycle, v_max: 2, w_max: 2}, start: [67.189481467085599, -42.639741530997483, 8.8592912831232162], behavior: go91}
  - {name: r92, model: {type: unicycle, v_max: 2, w_max: 2}, start: [69.734269896714395, -38.336739292985065, 8.9221231361950117], behavior: go92}
  - {name: r93, model: {type: unicycle, v_max: 2, w_max: 2}, start: [72.003849021618365, -33.882439459373352, 8.9849549892668072], behavior: go93}
  - {name: r94, model: {type: unicycle, v_max: 2, w_max: 2}, start: [73.989261849863553, -29.294421116629668, 9.0477868423386045], behavior: go94}
  - {name: r95, model: {type: unicycle, v_max: 2, w_max: 2}, start: [75.682672864065694, -24.590791077086667, 9.1106186954104], behavior: go95}
  - {name: r96, model: {type: unicycle, v_max: 2, w_max: 2}, start: [77.077398944597675, -19.790112419626215, 9.1734505484821955], behavior: go96}
  - {name: r97, model: {type: unicycle, v_max: 2, w_max: 2}, start: [78.167935744809398, -14.911331229687775, 9.2362824015539928], behavior: go97}
  - {name: r98, model: {type: unicycle, v_max: 2, w_max: 2}, start: [78.949979414169235, -9.9737018277250673, 9.2991142546257883], behavior: go98}
  - {name: r99, model: {type: unicycle, v_max: 2, w_max: 2}, start: [79.420443583596025, -4.996710781199198, 9.3619461076975838], behavior: go99}
