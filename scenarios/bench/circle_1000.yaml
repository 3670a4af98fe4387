# RVO2's Circle for unicycles (issue 5): 1000 robots spaced 5 m apart on a
# circle of radius 795.775 m, each heading for its antipode at the preferred
# speed 1 m/s (goto), v_max 2 m/s, safety radius 1.5 m, neighbour range 15 m,
# dt 0.25 s, for three times the straight-line time 2R/1 m/s = 1591.55 s.
# Generated; see docs/fleet.md.
description: "Circle, 1000 unicycles"
dt: 0.25
duration: 4774.75
seed: 1
behaviors:
  clear: {avoid_robots: {radius: 1.5, range: 15}}
  go0: {compose: [to0, clear]}
  to0: {profile: {goto: {point: [-795.77471545947674, -0], speed: 1, slow_radius: 1}}}
  go1: {compose: [to1, clear]}
  to1: {profile: {goto: {point: [-795.75900754788586, -4.9999671013836027], speed: 1, slow_radius: 1}}}
  go2: {compose: [to2, clear]}
  to2: {profile: {goto: {point: [-795.71188443323467, -9.9997368126273578], speed: 1, slow_radius: 1}}}
  go3: {compose: [to3, clear]}
  to3: {profile: {goto: {point: [-795.63334797586299, -14.999111751384042], speed: 1, slow_radius: 1}}}
  go4: {compose: [to4, clear]}
  to4: {profile: {goto: {point: [-795.52340127625564, -19.997894550891374], speed: 1, slow_radius: 1}}}
  go5: {compose: [to5, clear]}
  to5: {profile: {goto: {point: [-795.38204867492038, -24.995887867763717], speed: 1, slow_radius: 1}}}
  go6: {compose: [to6, clear]}
  to6: {profile: {goto: {point: [-795.20929575221544, -29.992894389782862], speed: 1, slow_radius: 1}}}
  go7: {compose: [to7, clear]}
  to7: {profile: {goto: {point: [-795.00514932813076, -34.988716843687548], speed: 1, slow_radius: 1}}}
  go8: {compose: [to8, clear]}
  to8: {profile: {goto: {point: [-794.76961746201732, -39.983158002961531], speed: 1, slow_radius: 1}}}
  go9: {compose: [to9, clear]}
  to9: {profile: {goto: {point: [-794.5027094522701, -44.976020695619695], speed: 1, slow_radius: 1}}}
  go10: {compose: [to10, clear]}
  to10: {profile: {goto: {point: [-794.20443583596023, -49.967107811992065], speed: 1, slow_radius: 1}}}
  go11: {compose: [to11, clear]}
  to11: {profile: {goto: {point: [-793.87480838841941, -54.95622231250541], speed: 1, slow_radius: 1}}}
  go12: {compose: [to12, clear]}
  to12: {profile: {goto: {point: [-793.51384012277481, -59.943167235461999], speed: 1, slow_radius: 1}}}
  go13: {compose: [to13, clear]}
  to13: {profile: {goto: {point: [-793.1215452894354, -64.927745704815266], speed: 1, slow_radius: 1}}}
  go14: {compose: [to14, clear]}
  to14: {profile: {goto: {point: [-792.6979393755297, -69.90976093794221], speed: 1, slow_radius: 1}}}
  go15: {compose: [to15, clear]}
  to15: {profile: {goto: {point: [-792.24303910429364, -74.889016253412009], speed: 1, slow_radius: 1}}}
  go16: {compose: [to16, clear]}
  to16: {profile: {goto: {point: [-791.75686243441112, -79.865315078750669], speed: 1, slow_radius: 1}}}
  go17: {compose: [to17, clear]}
  to17: {profile: {goto: {point: [-791.23942855930466, -84.838460958201338], speed: 1, slow_radius: 1}}}
  go18: {compose: [to18, clear]}
  to18: {profile: {goto: {point: [-790.69075790637748, -89.808257560480072], speed: 1, slow_radius: 1}}}
  go19: {compose: [to19, clear]}
  to19: {profile: {goto: {point: [-790.1108721362076, -94.774508686526701], speed: 1, slow_radius: 1}}}
  go20: {compose: [to20, clear]}
  to20: {profile: {goto: {point: [-789.4997941416924, -99.737018277250357], speed: 1, slow_radius: 1}}}
  go21: {compose: [to21, clear]}
  to21: {profile: {goto: {point: [-788.85754804714452, -104.69559042126953], speed: 1, slow_radius: 1}}}
  go22: {compose: [to22, clear]}
  to22: {profile: {goto: {point: [-788.18415920734026, -109.65002936264644], speed: 1, slow_radius: 1}}}
  go23: {compose: [to23, clear]}
  to23: {profile: {goto: {point: [-787.47965420651792, -114.60013950861504], speed: 1, slow_radius: 1}}}
  go24: {compose: [to24, clear]}
  to24: {profile: {goto: {point: [-786.7440608573288, -119.54572543730272], speed: 1, slow_radius: 1}}}
  go25: {compose: [to25, clear]}
  to25: {profile: {goto: {point: [-785.97740819973853, -124.48659190544518], speed: 1, slow_radius: 1}}}
  go26: {compose: [to26, clear]}
  to26: {profile: {goto: {point: [-785.17972649988133, -129.42254385609442], speed: 1, slow_radius: 1}}}
  go27: {compose: [to27, clear]}
  to27: {profile: {goto: {point: [-784.35104724886503, -134.3533864263191], speed: 1, slow_radius: 1}}}
  go28: {compose: [to28, clear]}
  to28: {profile: {goto: {point: [-783.49140316152739, -139.27892495489749], speed: 1, slow_radius: 1}}}
  go29: {compose: [to29, clear]}
  to29: {profile: {goto: {point: [-782.60082817514524, -144.19896499000242], speed: 1, slow_radius: 1}}}
  go30: {compose: [to30, clear]}
  to30: {profile: {goto: {point: [-781.67935744809392, -149.11331229687769], speed: 1, slow_radius: 1}}}
  go31: {compose: [to31, clear]}
  to31: {profile: {goto: {point: [-780.72702735845996, -154.02177286550639], speed: 1, slow_radius: 1}}}
  go32: {compose: [to32, clear]}
  to32: {profile: {goto: {point: [-779.74387550260474, -158.9241529182699], speed: 1, slow_radius: 1}}}
  go33: {compose: [to33, clear]}
  to33: {profile: {goto: {point: [-778.72994069367996, -163.8202589175979], speed: 1, slow_radius: 1}}}
  go34: {compose: [to34, clear]}
  to34: {profile: {goto: {point: [-777.68526296009588, -168.70989757360903], speed: 1, slow_radius: 1}}}
  go35: {compose: [to35, clear]}
  to35: {profile: {goto: {point: [-776.60988354394067, -173.59287585174158], speed: 1, slow_radius: 1}}}
  go36: {compose: [to36, clear]}
  to36: {profile: {goto: {point: [-775.50384489935209, -178.46900098037412], speed: 1, slow_radius: 1}}}
  go37: {compose: [to37, clear]}
  to37: {profile: {goto: {point: [-774.36719069084222, -183.33808045843583], speed: 1, slow_radius: 1}}}
  go38: {compose: [to38, clear]}
  to38: {profile: {goto: {point: [-773.19996579157294, -188.19992206300614], speed: 1, slow_radius: 1}}}
  go39: {compose: [to39, clear]}
  to39: {profile: {goto: {point: [-772.00221628158454, -193.05433385690324], speed: 1, slow_radius: 1}}}
  go40: {compose: [to40, clear]}
  to40: {profile: {goto: {point: [-770.77398944597689, -197.90112419626169], speed: 1, slow_radius: 1}}}
  go41: {compose: [to41, clear]}
  to41: {profile: {goto: {point: [-769.51533377304247, -202.74010173809779], speed: 1, slow_radius: 1}}}
  go42: {compose: [to42, clear]}
  to42: {profile: {goto: {point: [-768.22629895235184, -207.57107544786405], speed: 1, slow_radius: 1}}}
  go43: {compose: [to43, clear]}
  to43: {profile: {goto: {point: [-766.90693587279281, -212.39385460699017], speed: 1, slow_radius: 1}}}
  go44: {compose: [to44, clear]}
  to44: {profile: {goto: {point: [-765.55729662056046, -217.20824882041288], speed: 1, slow_radius: 1}}}
  go45: {compose: [to45, clear]}
  to45: {profile: {goto: {point: [-764.17743447710154, -222.01406802409238], speed: 1, slow_radius: 1}}}
  go46: {compose: [to46, clear]}
  to46: {profile: {goto: {point: [-762.76740391701082, -226.81112249251515], speed: 1, slow_radius: 1}}}
  go47: {compose: [to47, clear]}
  to47: {profile: {goto: {point: [-761.3272606058805, -231.5992228461848], speed: 1, slow_radius: 1}}}
  go48: {compose: [to48, clear]}
  to48: {profile: {goto: {point: [-759.85706139810259, -236.3781800590979], speed: 1, slow_radius: 1}}}
  go49: {compose: [to49, clear]}
  to49: {profile: {goto: {point: [-758.35686433462433, -241.14780546620651], speed: 1, slow_radius: 1}}}
  go50: {compose: [to50, clear]}
  to50: {profile: {goto: {point: [-756.82672864065705, -245.90791077086649], speed: 1, slow_radius: 1}}}
  go51: {compose: [to51, clear]}
  to51: {profile: {goto: {point: [-755.26671472333794, -250.65830805227102], speed: 1, slow_radius: 1}}}
  go52: {compose: [to52, clear]}
  to52: {profile: {goto: {point: [-753.67688416934527, -255.3988097728695], speed: 1, slow_radius: 1}}}
  go53: {compose: [to53, clear]}
  to53: {profile: {goto: {point: [-752.05729974246719, -260.12922878577081], speed: 1, slow_radius: 1}}}
  go54: {compose: [to54, clear]}
  to54: {profile: {goto: {point: [-750.40802538112371, -264.84937834213235], speed: 1, slow_radius: 1}}}
  go55: {compose: [to55, clear]}
  to55: {profile: {goto: {point: [-748.72912619584247, -269.55907209853171], speed: 1, slow_radius: 1}}}
  go56: {compose: [to56, clear]}
  to56: {profile: {goto: {point: [-747.02066846668856, -274.25812412432361], speed: 1, slow_radius: 1}}}
  go57: {compose: [to57, clear]}
  to57: {profile: {goto: {point: [-745.282719640648, -278.94634890898021], speed: 1, slow_radius: 1}}}
  go58: {compose: [to58, clear]}
  to58: {profile: {goto: {point: [-743.51534832896425, -283.62356136941463], speed: 1, slow_radius: 1}}}
  go59: {compose: [to59, clear]}
  to59: {profile: {goto: {point: [-741.7186243044307, -288.28957685728739], speed: 1, slow_radius: 1}}}
  go60: {compose: [to60, clear]}
  to60: {profile: {goto: {point: [-739.89261849863544, -292.94421116629672], speed: 1, slow_radius: 1}}}
  go61: {compose: [to61, clear]}
  to61: {profile: {goto: {point: [-738.0374029991608, -297.58728053945009], speed: 1, slow_radius: 1}}}
  go62: {compose: [to62, clear]}
  to62: {profile: {goto: {point: [-736.15305104673837, -302.21860167631866], speed: 1, slow_radius: 1}}}
  go63: {compose: [to63, clear]}
  to63: {profile: {goto: {point: [-734.23963703235643, -306.83799174027433], speed: 1, slow_radius: 1}}}
  go64: {compose: [to64, clear]}
  to64: {profile: {goto: {point: [-732.29723649432412, -311.4452683657068], speed: 1, slow_radius: 1}}}
  go65: {compose: [to65, clear]}
  to65: {profile: {goto: {point: [-730.32592611528867, -316.04024966522388], speed: 1, slow_radius: 1}}}
  go66: {compose: [to66, clear]}
  to66: {profile: {goto: {point: [-728.32578371920852, -320.62275423683184], speed: 1, slow_radius: 1}}}
  go67: {compose: [to67, clear]}
  to67: {profile: {goto: {point: [-726.29688826828055, -325.19260117109661], speed: 1, slow_radius: 1}}}
  go68: {compose: [to68, clear]}
  to68: {profile: {goto: {point: [-724.23931985982324, -329.74961005828607], speed: 1, slow_radius: 1}}}
  go69: {compose: [to69, clear]}
  to69: {profile: {goto: {point: [-722.1531597231143, -334.29360099549211], speed: 1, slow_radius: 1}}}
  go70: {compose: [to70, clear]}
  to70: {profile: {goto: {point: [-720.03849021618373, -338.8243945937333], speed: 1, slow_radius: 1}}}
  go71: {compose: [to71, clear]}
  to71: {profile: {goto: {point: [-717.89539482256282, -343.34181198503614], speed: 1, slow_radius: 1}}}
  go72: {compose: [to72, clear]}
  to72: {profile: {goto: {point: [-715.72395814798801, -347.84567482949717], speed: 1, slow_radius: 1}}}
  go73: {compose: [to73, clear]}
  to73: {profile: {goto: {point: [-713.52426591706126, -352.3358053223231], speed: 1, slow_radius: 1}}}
  go74: {compose: [to74, clear]}
  to74: {profile: {goto: {point: [-711.29640496986542, -356.81202620085048], speed: 1, slow_radius: 1}}}
  go75: {compose: [to75, clear]}
  to75: {profile: {goto: {point: [-709.04046325853585, -361.27416075154343], speed: 1, slow_radius: 1}}}
  go76: {compose: [to76, clear]}
  to76: {profile: {goto: {point: [-706.7565298437886, -365.72203281697045], speed: 1, slow_radius: 1}}}
  go77: {compose: [to77, clear]}
  to77: {profile: {goto: {point: [-704.44469489140408, -370.15546680275821], speed: 1, slow_radius: 1}}}
  go78: {compose: [to78, clear]}
  to78: {profile: {goto: {point: [-702.10504966866768, -374.57428768452434], speed: 1, slow_radius: 1}}}
  go79: {compose: [to79, clear]}
  to79: {profile: {goto: {point: [-699.73768654076684, -378.97832101478656], speed: 1, slow_radius: 1}}}
  go80: {compose: [to80, clear]}
  to80: {profile: {goto: {point: [-697.34269896714432, -383.36739292984998], speed: 1, slow_radius: 1}}}
  go81: {compose: [to81, clear]}
  to81: {profile: {goto: {point: [-694.92018149780836, -387.74133015667053], speed: 1, slow_radius: 1}}}
  go82: {compose: [to82, clear]}
  to82: {profile: {goto: {point: [-692.47022976960091, -392.09996001969608], speed: 1, slow_radius: 1}}}
  go83: {compose: [to83, clear]}
  to83: {profile: {goto: {point: [-689.99294050242099, -396.44311044768284], speed: 1, slow_radius: 1}}}
  go84: {compose: [to84, clear]}
  to84: {profile: {goto: {point: [-687.48841149540726, -400.77060998048825], speed: 1, slow_radius: 1}}}
  go85: {compose: [to85, clear]}
  to85: {profile: {goto: {point: [-684.95674162307648, -405.08228777584094], speed: 1, slow_radius: 1}}}
  go86: {compose: [to86, clear]}
  to86: {profile: {goto: {point: [-682.3980308314201, -409.37797361608415], speed: 1, slow_radius: 1}}}
  go87: {compose: [to87, clear]}
  to87: {profile: {goto: {point: [-679.81238013395921, -413.6574979148964], speed: 1, slow_radius: 1}}}
  go88: {compose: [to88, clear]}
  to88: {profile: {goto: {point: [-677.19989160775583, -417.92069172398601], speed: 1, slow_radius: 1}}}
  go89: {compose: [to89, clear]}
  to89: {profile: {goto: {point: [-674.56066838938364, -422.1673867397613], speed: 1, slow_radius: 1}}}
  go90: {compose: [to90, clear]}
  to90: {profile: {goto: {point: [-671.89481467085636, -426.39741530997446], speed: 1, slow_radius: 1}}}
  go91: {compose: [to91, clear]}
  to91: {profile: {goto: {point: [-669.20243569551405, -430.61061044034034], speed: 1, slow_radius: 1}}}
  go92: {compose: [to92, clear]}
  to92: {profile: {goto: {point: [-666.48363775386861, -434.80680580112966], speed: 1, slow_radius: 1}}}
  go93: {compose: [to93, clear]}
  to93: {profile: {goto: {point: [-663.73852817940735, -438.98583573373435], speed: 1, slow_radius: 1}}}
  go94: {compose: [to94, clear]}
  to94: {profile: {goto: {point: [-660.96721534435608, -443.14753525720846], speed: 1, slow_radius: 1}}}
  go95: {compose: [to95, clear]}
  to95: {profile: {goto: {point: [-658.16980865540006, -447.29174007478076], speed: 1, slow_radius: 1}}}
  go96: {compose: [to96, clear]}
  to96: {profile: {goto: {point: [-655.34641854936558, -451.41828658034103], speed: 1, slow_radius: 1}}}
  go97: {compose: [to97, clear]}
  to97: {profile: {goto: {point: [-652.49715648885967, -455.52701186489895], speed: 1, slow_radius: 1}}}
  go98: {compose: [to98, clear]}
  to98: {profile: {goto: {point: [-649.62213495786943, -459.61775372301577], speed: 1, slow_radius: 1}}}
  go99: {compose: [to99, clear]}
  to99: {profile: {goto: {point: [-646.72146745732255, -463.69035065920718], speed: 1, slow_radius: 1}}}
  go100: {compose: [to100, clear]}
  to100: {profile: {goto: {point: [-643.79526850060495, -467.74464189431956], speed: 1, slow_radius: 1}}}
  go101: {compose: [to101, clear]}
  to101: {profile: {goto: {point: [-640.84365360904087, -471.78046737187708], speed: 1, slow_radius: 1}}}
  go102: {compose: [to102, clear]}
  to102: {profile: {goto: {point: [-637.86673930733252, -475.79766776440033], speed: 1, slow_radius: 1}}}
  go103: {compose: [to103, clear]}
  to103: {profile: {goto: {point: [-634.86464311895918, -479.79608447969633], speed: 1, slow_radius: 1}}}
  go104: {compose: [to104, clear]}
  to104: {profile: {goto: {point: [-631.83748356153762, -483.77555966711969], speed: 1, slow_radius: 1}}}
  go105: {compose: [to105, clear]}
  to105: {profile: {goto: {point: [-628.78538014214428, -487.73593622380361], speed: 1, slow_radius: 1}}}
  go106: {compose: [to106, clear]}
  to106: {profile: {goto: {point: [-625.70845335259605, -491.67705780086317], speed: 1, slow_radius: 1}}}
  go107: {compose: [to107, clear]}
  to107: {profile: {goto: {point: [-622.6068246646937, -495.59876880956682], speed: 1, slow_radius: 1}}}
  go108: {compose: [to108, clear]}
  to108: {profile: {goto: {point: [-619.48061652542742, -499.50091442747879], speed: 1, slow_radius: 1}}}
  go109: {compose: [to109, clear]}
  to109: {profile: {goto: {point: [-616.3299523521415, -503.38334060457174], speed: 1, slow_radius: 1}}}
  go110: {compose: [to110, clear]}
  to110: {profile: {goto: {point: [-613.15495652766231, -507.24589406930801], speed: 1, slow_radius: 1}}}
  go111: {compose: [to111, clear]}
  to111: {profile: {goto: {point: [-609.95575439538914, -511.08842233469045], speed: 1, slow_radius: 1}}}
  go112: {compose: [to112, clear]}
  to112: {profile: {goto: {point: [-606.73247225434386, -514.91077370428263], speed: 1, slow_radius: 1}}}
  go113: {compose: [to113, clear]}
  to113: {profile: {goto: {point: [-603.48523735418644, -518.71279727819751], speed: 1, slow_radius: 1}}}
  go114: {compose: [to114, clear]}
  to114: {profile: {goto: {point: [-600.21417789019051, -522.49434295905439], speed: 1, slow_radius: 1}}}
  go115: {compose: [to115, clear]}
  to115: {profile: {goto: {point: [-596.91942299818277, -526.25526145790479], speed: 1, slow_radius: 1}}}
  go116: {compose: [to116, clear]}
  to116: {profile: {goto: {point: [-593.60110274944464, -529.99540430012632], speed: 1, slow_radius: 1}}}
  go117: {compose: [to117, clear]}
  to117: {profile: {goto: {point: [-590.25934814557809, -533.71462383128346], speed: 1, slow_radius: 1}}}
  go118: {compose: [to118, clear]}
  to118: {profile: {goto: {point: [-586.89429111333254, -537.41277322295753], speed: 1, slow_radius: 1}}}
  go119: {compose: [to119, clear]}
  to119: {profile: {goto: {point: [-583.50606449939778, -541.08970647854301], speed: 1, slow_radius: 1}}}
  go120: {compose: [to120, clear]}
  to120: {profile: {goto: {point: [-580.09480206515912, -544.74527843901046], speed: 1, slow_radius: 1}}}
  go121: {compose: [to121, clear]}
  to121: {profile: {goto: {point: [-576.66063848141619, -548.3793447886386], speed: 1, slow_radius: 1}}}
  go122: {compose: [to122, clear]}
  to122: {profile: {goto: {point: [-573.20370932306719, -551.99176206071036], speed: 1, slow_radius: 1}}}
  go123: {compose: [to123, clear]}
  to123: {profile: {goto: {point: [-569.72415106375627, -555.58238764317707], speed: 1, slow_radius: 1}}}
  go124: {compose: [to124, clear]}
  to124: {profile: {goto: {point: [-566.22210107048522, -559.1510797842891], speed: 1, slow_radius: 1}}}
  go125: {compose: [to125, clear]}
  to125: {profile: {goto: {point: [-562.69769759819133, -562.69769759819133], speed: 1, slow_radius: 1}}}
  go126: {compose: [to126, clear]}
  to126: {profile: {goto: {point: [-559.1510797842891, -566.22210107048511], speed: 1, slow_radius: 1}}}
  go127: {compose: [to127, clear]}
  to127: {profile: {goto: {point: [-555.58238764317707, -569.72415106375615], speed: 1, slow_radius: 1}}}
  go128: {compose: [to128, clear]}
  to128: {profile: {goto: {point: [-551.99176206071024, -573.2037093230673], speed: 1, slow_radius: 1}}}
  go129: {compose: [to129, clear]}
  to129: {profile: {goto: {point: [-548.3793447886386, -576.66063848141619], speed: 1, slow_radius: 1}}}
  go130: {compose: [to130, clear]}
  to130: {profile: {goto: {point: [-544.74527843901058, -580.094802065159], speed: 1, slow_radius: 1}}}
  go131: {compose: [to131, clear]}
  to131: {profile: {goto: {point: [-541.08970647854289, -583.50606449939778], speed: 1, slow_radius: 1}}}
  go132: {compose: [to132, clear]}
  to132: {profile: {goto: {point: [-537.41277322295764, -586.89429111333254], speed: 1, slow_radius: 1}}}
  go133: {compose: [to133, clear]}
  to133: {profile: {goto: {point: [-533.71462383128357, -590.25934814557809], speed: 1, slow_radius: 1}}}
  go134: {compose: [to134, clear]}
  to134: {profile: {goto: {point: [-529.99540430012632, -593.60110274944464], speed: 1, slow_radius: 1}}}
  go135: {compose: [to135, clear]}
  to135: {profile: {goto: {point: [-526.25526145790491, -596.91942299818265], speed: 1, slow_radius: 1}}}
  go136: {compose: [to136, clear]}
  to136: {profile: {goto: {point: [-522.49434295905439, -600.2141778901904], speed: 1, slow_radius: 1}}}
  go137: {compose: [to137, clear]}
  to137: {profile: {goto: {point: [-518.71279727819751, -603.48523735418644], speed: 1, slow_radius: 1}}}
  go138: {compose: [to138, clear]}
  to138: {profile: {goto: {point: [-514.91077370428263, -606.73247225434386], speed: 1, slow_radius: 1}}}
  go139: {compose: [to139, clear]}
  to139: {profile: {goto: {point: [-511.08842233469045, -609.95575439538914], speed: 1, slow_radius: 1}}}
  go140: {compose: [to140, clear]}
  to140: {profile: {goto: {point: [-507.24589406930801, -613.15495652766242], speed: 1, slow_radius: 1}}}
  go141: {compose: [to141, clear]}
  to141: {profile: {goto: {point: [-503.3833406045718, -616.32995235214139], speed: 1, slow_radius: 1}}}
  go142: {compose: [to142, clear]}
  to142: {profile: {goto: {point: [-499.50091442747879, -619.48061652542742], speed: 1, slow_radius: 1}}}
  go143: {compose: [to143, clear]}
  to143: {profile: {goto: {point: [-495.59876880956676, -622.6068246646937], speed: 1, slow_radius: 1}}}
  go144: {compose: [to144, clear]}
  to144: {profile: {goto: {point: [-491.67705780086317, -625.70845335259605], speed: 1, slow_radius: 1}}}
  go145: {compose: [to145, clear]}
  to145: {profile: {goto: {point: [-487.73593622380372, -628.78538014214428], speed: 1, slow_radius: 1}}}
  go146: {compose: [to146, clear]}
  to146: {profile: {goto: {point: [-483.77555966711958, -631.83748356153762], speed: 1, slow_radius: 1}}}
  go147: {compose: [to147, clear]}
  to147: {profile: {goto: {point: [-479.79608447969633, -634.86464311895907], speed: 1, slow_radius: 1}}}
  go148: {compose: [to148, clear]}
  to148: {profile: {goto: {point: [-475.79766776440039, -637.86673930733241], speed: 1, slow_radius: 1}}}
  go149: {compose: [to149, clear]}
  to149: {profile: {goto: {point: [-471.78046737187708, -640.84365360904087], speed: 1, slow_radius: 1}}}
  go150: {compose: [to150, clear]}
  to150: {profile: {goto: {point: [-467.74464189431956, -643.79526850060495], speed: 1, slow_radius: 1}}}
  go151: {compose: [to151, clear]}
  to151: {profile: {goto: {point: [-463.69035065920718, -646.72146745732255], speed: 1, slow_radius: 1}}}
  go152: {compose: [to152, clear]}
  to152: {profile: {goto: {point: [-459.61775372301577, -649.62213495786943], speed: 1, slow_radius: 1}}}
  go153: {compose: [to153, clear]}
  to153: {profile: {goto: {point: [-455.52701186489901, -652.49715648885967], speed: 1, slow_radius: 1}}}
  go154: {compose: [to154, clear]}
  to154: {profile: {goto: {point: [-451.41828658034103, -655.34641854936558], speed: 1, slow_radius: 1}}}
  go155: {compose: [to155, clear]}
  to155: {profile: {goto: {point: [-447.29174007478076, -658.16980865540006], speed: 1, slow_radius: 1}}}
  go156: {compose: [to156, clear]}
  to156: {profile: {goto: {point: [-443.14753525720857, -660.96721534435596], speed: 1, slow_radius: 1}}}
  go157: {compose: [to157, clear]}
  to157: {profile: {goto: {point: [-438.9858357337344, -663.73852817940735], speed: 1, slow_radius: 1}}}
  go158: {compose: [to158, clear]}
  to158: {profile: {goto: {point: [-434.8068058011296, -666.48363775386861], speed: 1, slow_radius: 1}}}
  go159: {compose: [to159, clear]}
  to159: {profile: {goto: {point: [-430.61061044034045, -669.20243569551394], speed: 1, slow_radius: 1}}}
  go160: {compose: [to160, clear]}
  to160: {profile: {goto: {point: [-426.39741530997435, -671.89481467085636], speed: 1, slow_radius: 1}}}
  go161: {compose: [to161, clear]}
  to161: {profile: {goto: {point: [-422.16738673976141, -674.56066838938352], speed: 1, slow_radius: 1}}}
  go162: {compose: [to162, clear]}
  to162: {profile: {goto: {point: [-417.92069172398607, -677.19989160775572], speed: 1, slow_radius: 1}}}
  go163: {compose: [to163, clear]}
  to163: {profile: {goto: {point: [-413.6574979148964, -679.81238013395921], speed: 1, slow_radius: 1}}}
  go164: {compose: [to164, clear]}
  to164: {profile: {goto: {point: [-409.37797361608432, -682.3980308314201], speed: 1, slow_radius: 1}}}
  go165: {compose: [to165, clear]}
  to165: {profile: {goto: {point: [-405.082287775841, -684.95674162307637], speed: 1, slow_radius: 1}}}
  go166: {compose: [to166, clear]}
  to166: {profile: {goto: {point: [-400.77060998048813, -687.48841149540738], speed: 1, slow_radius: 1}}}
  go167: {compose: [to167, clear]}
  to167: {profile: {goto: {point: [-396.44311044768278, -689.99294050242099], speed: 1, slow_radius: 1}}}
  go168: {compose: [to168, clear]}
  to168: {profile: {goto: {point: [-392.09996001969614, -692.47022976960091], speed: 1, slow_radius: 1}}}
  go169: {compose: [to169, clear]}
  to169: {profile: {goto: {point: [-387.74133015667053, -694.92018149780836], speed: 1, slow_radius: 1}}}
  go170: {compose: [to170, clear]}
  to170: {profile: {goto: {point: [-383.36739292984998, -697.34269896714432], speed: 1, slow_radius: 1}}}
  go171: {compose: [to171, clear]}
  to171: {profile: {goto: {point: [-378.97832101478656, -699.73768654076684], speed: 1, slow_radius: 1}}}
  go172: {compose: [to172, clear]}
  to172: {profile: {goto: {point: [-374.57428768452434, -702.10504966866768], speed: 1, slow_radius: 1}}}
  go173: {compose: [to173, clear]}
  to173: {profile: {goto: {point: [-370.15546680275838, -704.44469489140397], speed: 1, slow_radius: 1}}}
  go174: {compose: [to174, clear]}
  to174: {profile: {goto: {point: [-365.72203281697051, -706.75652984378848], speed: 1, slow_radius: 1}}}
  go175: {compose: [to175, clear]}
  to175: {profile: {goto: {point: [-361.27416075154349, -709.04046325853574], speed: 1, slow_radius: 1}}}
  go176: {compose: [to176, clear]}
  to176: {profile: {goto: {point: [-356.81202620085065, -711.29640496986531], speed: 1, slow_radius: 1}}}
  go177: {compose: [to177, clear]}
  to177: {profile: {goto: {point: [-352.3358053223231, -713.52426591706126], speed: 1, slow_radius: 1}}}
  go178: {compose: [to178, clear]}
  to178: {profile: {goto: {point: [-347.84567482949711, -715.72395814798801], speed: 1, slow_radius: 1}}}
  go179: {compose: [to179, clear]}
  to179: {profile: {goto: {point: [-343.34181198503614, -717.89539482256282], speed: 1, slow_radius: 1}}}
  go180: {compose: [to180, clear]}
  to180: {profile: {goto: {point: [-338.8243945937333, -720.03849021618373], speed: 1, slow_radius: 1}}}
  go181: {compose: [to181, clear]}
  to181: {profile: {goto: {point: [-334.29360099549211, -722.15315972311441], speed: 1, slow_radius: 1}}}
  go182: {compose: [to182, clear]}
  to182: {profile: {goto: {point: [-329.74961005828612, -724.23931985982324], speed: 1, slow_radius: 1}}}
  go183: {compose: [to183, clear]}
  to183: {profile: {goto: {point: [-325.19260117109667, -726.29688826828055], speed: 1, slow_radius: 1}}}
  go184: {compose: [to184, clear]}
  to184: {profile: {goto: {point: [-320.6227542368319, -728.32578371920852], speed: 1, slow_radius: 1}}}
  go185: {compose: [to185, clear]}
  to185: {profile: {goto: {point: [-316.04024966522405, -730.32592611528855], speed: 1, slow_radius: 1}}}
  go186: {compose: [to186, clear]}
  to186: {profile: {goto: {point: [-311.44526836570691, -732.29723649432401], speed: 1, slow_radius: 1}}}
  go187: {compose: [to187, clear]}
  to187: {profile: {goto: {point: [-306.83799174027422, -734.23963703235643], speed: 1, slow_radius: 1}}}
  go188: {compose: [to188, clear]}
  to188: {profile: {goto: {point: [-302.21860167631871, -736.15305104673837], speed: 1, slow_radius: 1}}}
  go189: {compose: [to189, clear]}
  to189: {profile: {goto: {point: [-297.58728053945003, -738.03740299916092], speed: 1, slow_radius: 1}}}
  go190: {compose: [to190, clear]}
  to190: {profile: {goto: {point: [-292.94421116629667, -739.89261849863544], speed: 1, slow_radius: 1}}}
  go191: {compose: [to191, clear]}
  to191: {profile: {goto: {point: [-288.2895768572875, -741.7186243044307], speed: 1, slow_radius: 1}}}
  go192: {compose: [to192, clear]}
  to192: {profile: {goto: {point: [-283.62356136941463, -743.51534832896425], speed: 1, slow_radius: 1}}}
  go193: {compose: [to193, clear]}
  to193: {profile: {goto: {point: [-278.94634890898021, -745.282719640648], speed: 1, slow_radius: 1}}}
  go194: {compose: [to194, clear]}
  to194: {profile: {goto: {point: [-274.25812412432373, -747.02066846668856], speed: 1, slow_radius: 1}}}
  go195: {compose: [to195, clear]}
  to195: {profile: {goto: {point: [-269.55907209853177, -748.72912619584247], speed: 1, slow_radius: 1}}}
  go196: {compose: [to196, clear]}
  to196: {profile: {goto: {point: [-264.84937834213235, -750.40802538112371], speed: 1, slow_radius: 1}}}
  go197: {compose: [to197, clear]}
  to197: {profile: {goto: {point: [-260.12922878577103, -752.05729974246719], speed: 1, slow_radius: 1}}}
  go198: {compose: [to198, clear]}
  to198: {profile: {goto: {point: [-255.39880977286941, -753.67688416934539], speed: 1, slow_radius: 1}}}
  go199: {compose: [to199, clear]}
  to199: {profile: {goto: {point: [-250.65830805227094, -755.26671472333794], speed: 1, slow_radius: 1}}}
  go200: {compose: [to200, clear]}
  to200: {profile: {goto: {point: [-245.90791077086652, -756.82672864065705], speed: 1, slow_radius: 1}}}
  go201: {compose: [to201, clear]}
  to201: {profile: {goto: {point: [-241.14780546620653, -758.35686433462433], speed: 1, slow_radius: 1}}}
  go202: {compose: [to202, clear]}
  to202: {profile: {goto: {point: [-236.37818005909787, -759.85706139810259], speed: 1, slow_radius: 1}}}
  go203: {compose: [to203, clear]}
  to203: {profile: {goto: {point: [-231.59922284618492, -761.3272606058805], speed: 1, slow_radius: 1}}}
  go204: {compose: [to204, clear]}
  to204: {profile: {goto: {point: [-226.81112249251521, -762.76740391701082], speed: 1, slow_radius: 1}}}
  go205: {compose: [to205, clear]}
  to205: {profile: {goto: {point: [-222.01406802409238, -764.17743447710154], speed: 1, slow_radius: 1}}}
  go206: {compose: [to206, clear]}
  to206: {profile: {goto: {point: [-217.20824882041305, -765.55729662056035], speed: 1, slow_radius: 1}}}
  go207: {compose: [to207, clear]}
  to207: {profile: {goto: {point: [-212.39385460699026, -766.90693587279281], speed: 1, slow_radius: 1}}}
  go208: {compose: [to208, clear]}
  to208: {profile: {goto: {point: [-207.5710754478639, -768.22629895235184], speed: 1, slow_radius: 1}}}
  go209: {compose: [to209, clear]}
  to209: {profile: {goto: {point: [-202.74010173809785, -769.51533377304236], speed: 1, slow_radius: 1}}}
  go210: {compose: [to210, clear]}
  to210: {profile: {goto: {point: [-197.90112419626166, -770.77398944597689], speed: 1, slow_radius: 1}}}
  go211: {compose: [to211, clear]}
  to211: {profile: {goto: {point: [-193.05433385690321, -772.00221628158465], speed: 1, slow_radius: 1}}}
  go212: {compose: [to212, clear]}
  to212: {profile: {goto: {point: [-188.1999220630062, -773.19996579157294], speed: 1, slow_radius: 1}}}
  go213: {compose: [to213, clear]}
  to213: {profile: {goto: {point: [-183.33808045843588, -774.36719069084222], speed: 1, slow_radius: 1}}}
  go214: {compose: [to214, clear]}
  to214: {profile: {goto: {point: [-178.46900098037412, -775.50384489935209], speed: 1, slow_radius: 1}}}
  go215: {compose: [to215, clear]}
  to215: {profile: {goto: {point: [-173.59287585174172, -776.60988354394055], speed: 1, slow_radius: 1}}}
  go216: {compose: [to216, clear]}
  to216: {profile: {goto: {point: [-168.70989757360911, -777.68526296009588], speed: 1, slow_radius: 1}}}
  go217: {compose: [to217, clear]}
  to217: {profile: {goto: {point: [-163.82025891759793, -778.72994069367996], speed: 1, slow_radius: 1}}}
  go218: {compose: [to218, clear]}
  to218: {profile: {goto: {point: [-158.92415291827004, -779.74387550260474], speed: 1, slow_radius: 1}}}
  go219: {compose: [to219, clear]}
  to219: {profile: {goto: {point: [-154.02177286550634, -780.72702735845996], speed: 1, slow_radius: 1}}}
  go220: {compose: [to220, clear]}
  to220: {profile: {goto: {point: [-149.11331229687764, -781.67935744809392], speed: 1, slow_radius: 1}}}
  go221: {compose: [to221, clear]}
  to221: {profile: {goto: {point: [-144.19896499000245, -782.60082817514524], speed: 1, slow_radius: 1}}}
  go222: {compose: [to222, clear]}
  to222: {profile: {goto: {point: [-139.27892495489749, -783.49140316152739], speed: 1, slow_radius: 1}}}
  go223: {compose: [to223, clear]}
  to223: {profile: {goto: {point: [-134.35338642631905, -784.35104724886503], speed: 1, slow_radius: 1}}}
  go224: {compose: [to224, clear]}
  to224: {profile: {goto: {point: [-129.42254385609451, -785.17972649988133], speed: 1, slow_radius: 1}}}
  go225: {compose: [to225, clear]}
  to225: {profile: {goto: {point: [-124.48659190544522, -785.97740819973853], speed: 1, slow_radius: 1}}}
  go226: {compose: [to226, clear]}
  to226: {profile: {goto: {point: [-119.54572543730272, -786.7440608573288], speed: 1, slow_radius: 1}}}
  go227: {compose: [to227, clear]}
  to227: {profile: {goto: {point: [-114.60013950861517, -787.47965420651792], speed: 1, slow_radius: 1}}}
  go228: {compose: [to228, clear]}
  to228: {profile: {goto: {point: [-109.65002936264655, -788.18415920734026], speed: 1, slow_radius: 1}}}
  go229: {compose: [to229, clear]}
  to229: {profile: {goto: {point: [-104.69559042126957, -788.85754804714452], speed: 1, slow_radius: 1}}}
  go230: {compose: [to230, clear]}
  to230: {profile: {goto: {point: [-99.737018277250357, -789.4997941416924], speed: 1, slow_radius: 1}}}
  go231: {compose: [to231, clear]}
  to231: {profile: {goto: {point: [-94.774508686526687, -790.1108721362076], speed: 1, slow_radius: 1}}}
  go232: {compose: [to232, clear]}
  to232: {profile: {goto: {point: [-89.808257560480016, -790.69075790637748], speed: 1, slow_radius: 1}}}
  go233: {compose: [to233, clear]}
  to233: {profile: {goto: {point: [-84.838460958201395, -791.23942855930466], speed: 1, slow_radius: 1}}}
  go234: {compose: [to234, clear]}
  to234: {profile: {goto: {point: [-79.865315078750683, -791.75686243441112], speed: 1, slow_radius: 1}}}
  go235: {compose: [to235, clear]}
  to235: {profile: {goto: {point: [-74.889016253411995, -792.24303910429364], speed: 1, slow_radius: 1}}}
  go236: {compose: [to236, clear]}
  to236: {profile: {goto: {point: [-69.909760937942323, -792.6979393755297], speed: 1, slow_radius: 1}}}
  go237: {compose: [to237, clear]}
  to237: {profile: {goto: {point: [-64.927745704815337, -793.1215452894354], speed: 1, slow_radius: 1}}}
  go238: {compose: [to238, clear]}
  to238: {profile: {goto: {point: [-59.94316723546202, -793.51384012277481], speed: 1, slow_radius: 1}}}
  go239: {compose: [to239, clear]}
  to239: {profile: {goto: {point: [-54.956222312505581, -793.87480838841941], speed: 1, slow_radius: 1}}}
  go240: {compose: [to240, clear]}
  to240: {profile: {goto: {point: [-49.967107811992186, -794.20443583596023], speed: 1, slow_radius: 1}}}
  go241: {compose: [to241, clear]}
  to241: {profile: {goto: {point: [-44.976020695619596, -794.5027094522701], speed: 1, slow_radius: 1}}}
  go242: {compose: [to242, clear]}
  to242: {profile: {goto: {point: [-39.983158002961567, -794.76961746201732], speed: 1, slow_radius: 1}}}
  go243: {compose: [to243, clear]}
  to243: {profile: {goto: {point: [-34.988716843687541, -795.00514932813076], speed: 1, slow_radius: 1}}}
  go244: {compose: [to244, clear]}
  to244: {profile: {goto: {point: [-29.992894389782805, -795.20929575221544], speed: 1, slow_radius: 1}}}
  go245: {compose: [to245, clear]}
  to245: {profile: {goto: {point: [-24.995887867763802, -795.38204867492038], speed: 1, slow_radius: 1}}}
  go246: {compose: [to246, clear]}
  to246: {profile: {goto: {point: [-19.997894550891417, -795.52340127625564], speed: 1, slow_radius: 1}}}
  go247: {compose: [to247, clear]}
  to247: {profile: {goto: {point: [-14.999111751384042, -795.63334797586299], speed: 1, slow_radius: 1}}}
  go248: {compose: [to248, clear]}
  to248: {profile: {goto: {point: [-9.999736812627491, -795.71188443323467], speed: 1, slow_radius: 1}}}
  go249: {compose: [to249, clear]}
  to249: {profile: {goto: {point: [-4.9999671013836942, -795.75900754788586], speed: 1, slow_radius: 1}}}
  go250: {compose: [to250, clear]}
  to250: {profile: {goto: {point: [-4.8727147906492196e-14, -795.77471545947674], speed: 1, slow_radius: 1}}}
  go251: {compose: [to251, clear]}
  to251: {profile: {goto: {point: [4.9999671013835965, -795.75900754788586], speed: 1, slow_radius: 1}}}
  go252: {compose: [to252, clear]}
  to252: {profile: {goto: {point: [9.9997368126273933, -795.71188443323467], speed: 1, slow_radius: 1}}}
  go253: {compose: [to253, clear]}
  to253: {profile: {goto: {point: [14.999111751384122, -795.63334797586299], speed: 1, slow_radius: 1}}}
  go254: {compose: [to254, clear]}
  to254: {profile: {goto: {point: [19.997894550891317, -795.52340127625564], speed: 1, slow_radius: 1}}}
  go255: {compose: [to255, clear]}
  to255: {profile: {goto: {point: [24.995887867763706, -795.38204867492038], speed: 1, slow_radius: 1}}}
  go256: {compose: [to256, clear]}
  to256: {profile: {goto: {point: [29.992894389782887, -795.20929575221544], speed: 1, slow_radius: 1}}}
  go257: {compose: [to257, clear]}
  to257: {profile: {goto: {point: [34.988716843687442, -795.00514932813076], speed: 1, slow_radius: 1}}}
  go258: {compose: [to258, clear]}
  to258: {profile: {goto: {point: [39.983158002961467, -794.76961746201732], speed: 1, slow_radius: 1}}}
  go259: {compose: [to259, clear]}
  to259: {profile: {goto: {point: [44.976020695619667, -794.5027094522701], speed: 1, slow_radius: 1}}}
  go260: {compose: [to260, clear]}
  to260: {profile: {goto: {point: [49.967107811991916, -794.20443583596023], speed: 1, slow_radius: 1}}}
  go261: {compose: [to261, clear]}
  to261: {profile: {goto: {point: [54.956222312505311, -793.87480838841941], speed: 1, slow_radius: 1}}}
  go262: {compose: [to262, clear]}
  to262: {profile: {goto: {point: [59.943167235462099, -793.51384012277481], speed: 1, slow_radius: 1}}}
  go263: {compose: [to263, clear]}
  to263: {profile: {goto: {point: [64.927745704815237, -793.1215452894354], speed: 1, slow_radius: 1}}}
  go264: {compose: [to264, clear]}
  to264: {profile: {goto: {point: [69.909760937942224, -792.6979393755297], speed: 1, slow_radius: 1}}}
  go265: {compose: [to265, clear]}
  to265: {profile: {goto: {point: [74.889016253412066, -792.24303910429364], speed: 1, slow_radius: 1}}}
  go266: {compose: [to266, clear]}
  to266: {profile: {goto: {point: [79.865315078750584, -791.75686243441112], speed: 1, slow_radius: 1}}}
  go267: {compose: [to267, clear]}
  to267: {profile: {goto: {point: [84.838460958201296, -791.23942855930466], speed: 1, slow_radius: 1}}}
  go268: {compose: [to268, clear]}
  to268: {profile: {goto: {point: [89.808257560480087, -790.69075790637748], speed: 1, slow_radius: 1}}}
  go269: {compose: [to269, clear]}
  to269: {profile: {goto: {point: [94.774508686526588, -790.1108721362076], speed: 1, slow_radius: 1}}}
  go270: {compose: [to270, clear]}
  to270: {profile: {goto: {point: [99.737018277250272, -789.4997941416924], speed: 1, slow_radius: 1}}}
  go271: {compose: [to271, clear]}
  to271: {profile: {goto: {point: [104.69559042126949, -788.85754804714452], speed: 1, slow_radius: 1}}}
  go272: {compose: [to272, clear]}
  to272: {profile: {goto: {point: [109.65002936264644, -788.18415920734026], speed: 1, slow_radius: 1}}}
  go273: {compose: [to273, clear]}
  to273: {profile: {goto: {point: [114.60013950861509, -787.47965420651792], speed: 1, slow_radius: 1}}}
  go274: {compose: [to274, clear]}
  to274: {profile: {goto: {point: [119.54572543730278, -786.74406085732869], speed: 1, slow_radius: 1}}}
  go275: {compose: [to275, clear]}
  to275: {profile: {goto: {point: [124.48659190544514, -785.97740819973853], speed: 1, slow_radius: 1}}}
  go276: {compose: [to276, clear]}
  to276: {profile: {goto: {point: [129.42254385609439, -785.17972649988133], speed: 1, slow_radius: 1}}}
  go277: {compose: [to277, clear]}
  to277: {profile: {goto: {point: [134.3533864263191, -784.35104724886503], speed: 1, slow_radius: 1}}}
  go278: {compose: [to278, clear]}
  to278: {profile: {goto: {point: [139.27892495489741, -783.4914031615275], speed: 1, slow_radius: 1}}}
  go279: {compose: [to279, clear]}
  to279: {profile: {goto: {point: [144.19896499000237, -782.60082817514524], speed: 1, slow_radius: 1}}}
  go280: {compose: [to280, clear]}
  to280: {profile: {goto: {point: [149.11331229687769, -781.67935744809392], speed: 1, slow_radius: 1}}}
  go281: {compose: [to281, clear]}
  to281: {profile: {goto: {point: [154.02177286550625, -780.72702735845996], speed: 1, slow_radius: 1}}}
  go282: {compose: [to282, clear]}
  to282: {profile: {goto: {point: [158.92415291826978, -779.74387550260474], speed: 1, slow_radius: 1}}}
  go283: {compose: [to283, clear]}
  to283: {profile: {goto: {point: [163.82025891759801, -778.72994069367996], speed: 1, slow_radius: 1}}}
  go284: {compose: [to284, clear]}
  to284: {profile: {goto: {point: [168.709897573609, -777.68526296009588], speed: 1, slow_radius: 1}}}
  go285: {compose: [to285, clear]}
  to285: {profile: {goto: {point: [173.59287585174161, -776.60988354394067], speed: 1, slow_radius: 1}}}
  go286: {compose: [to286, clear]}
  to286: {profile: {goto: {point: [178.4690009803742, -775.50384489935209], speed: 1, slow_radius: 1}}}
  go287: {compose: [to287, clear]}
  to287: {profile: {goto: {point: [183.33808045843577, -774.36719069084234], speed: 1, slow_radius: 1}}}
  go288: {compose: [to288, clear]}
  to288: {profile: {goto: {point: [188.19992206300611, -773.19996579157294], speed: 1, slow_radius: 1}}}
  go289: {compose: [to289, clear]}
  to289: {profile: {goto: {point: [193.05433385690327, -772.00221628158454], speed: 1, slow_radius: 1}}}
  go290: {compose: [to290, clear]}
  to290: {profile: {goto: {point: [197.90112419626158, -770.77398944597701], speed: 1, slow_radius: 1}}}
  go291: {compose: [to291, clear]}
  to291: {profile: {goto: {point: [202.74010173809776, -769.51533377304247], speed: 1, slow_radius: 1}}}
  go292: {compose: [to292, clear]}
  to292: {profile: {goto: {point: [207.57107544786402, -768.22629895235184], speed: 1, slow_radius: 1}}}
  go293: {compose: [to293, clear]}
  to293: {profile: {goto: {point: [212.39385460698998, -766.90693587279281], speed: 1, slow_radius: 1}}}
  go294: {compose: [to294, clear]}
  to294: {profile: {goto: {point: [217.20824882041296, -765.55729662056046], speed: 1, slow_radius: 1}}}
  go295: {compose: [to295, clear]}
  to295: {profile: {goto: {point: [222.01406802409241, -764.17743447710154], speed: 1, slow_radius: 1}}}
  go296: {compose: [to296, clear]}
  to296: {profile: {goto: {point: [226.81112249251512, -762.76740391701094], speed: 1, slow_radius: 1}}}
  go297: {compose: [to297, clear]}
  to297: {profile: {goto: {point: [231.5992228461848, -761.3272606058805], speed: 1, slow_radius: 1}}}
  go298: {compose: [to298, clear]}
  to298: {profile: {goto: {point: [236.37818005909796, -759.85706139810259], speed: 1, slow_radius: 1}}}
  go299: {compose: [to299, clear]}
  to299: {profile: {goto: {point: [241.14780546620639, -758.35686433462433], speed: 1, slow_radius: 1}}}
  go300: {compose: [to300, clear]}
  to300: {profile: {goto: {point: [245.90791077086644, -756.82672864065705], speed: 1, slow_radius: 1}}}
  go301: {compose: [to301, clear]}
  to301: {profile: {goto: {point: [250.65830805227102, -755.26671472333794], speed: 1, slow_radius: 1}}}
  go302: {compose: [to302, clear]}
  to302: {profile: {goto: {point: [255.39880977286933, -753.67688416934539], speed: 1, slow_radius: 1}}}
  go303: {compose: [to303, clear]}
  to303: {profile: {goto: {point: [260.12922878577075, -752.05729974246731], speed: 1, slow_radius: 1}}}
  go304: {compose: [to304, clear]}
  to304: {profile: {goto: {point: [264.8493783421323, -750.40802538112371], speed: 1, slow_radius: 1}}}
  go305: {compose: [to305, clear]}
  to305: {profile: {goto: {point: [269.55907209853166, -748.72912619584247], speed: 1, slow_radius: 1}}}
  go306: {compose: [to306, clear]}
  to306: {profile: {goto: {point: [274.25812412432361, -747.02066846668856], speed: 1, slow_radius: 1}}}
  go307: {compose: [to307, clear]}
  to307: {profile: {goto: {point: [278.94634890898033, -745.28271964064788], speed: 1, slow_radius: 1}}}
  go308: {compose: [to308, clear]}
  to308: {profile: {goto: {point: [283.62356136941457, -743.51534832896436], speed: 1, slow_radius: 1}}}
  go309: {compose: [to309, clear]}
  to309: {profile: {goto: {point: [288.28957685728739, -741.7186243044307], speed: 1, slow_radius: 1}}}
  go310: {compose: [to310, clear]}
  to310: {profile: {goto: {point: [292.94421116629678, -739.89261849863544], speed: 1, slow_radius: 1}}}
  go311: {compose: [to311, clear]}
  to311: {profile: {goto: {point: [297.58728053944992, -738.03740299916092], speed: 1, slow_radius: 1}}}
  go312: {compose: [to312, clear]}
  to312: {profile: {goto: {point: [302.21860167631866, -736.15305104673837], speed: 1, slow_radius: 1}}}
  go313: {compose: [to313, clear]}
  to313: {profile: {goto: {point: [306.83799174027428, -734.23963703235643], speed: 1, slow_radius: 1}}}
  go314: {compose: [to314, clear]}
  to314: {profile: {goto: {point: [311.44526836570662, -732.29723649432412], speed: 1, slow_radius: 1}}}
  go315: {compose: [to315, clear]}
  to315: {profile: {goto: {point: [316.040249665224, -730.32592611528867], speed: 1, slow_radius: 1}}}
  go316: {compose: [to316, clear]}
  to316: {profile: {goto: {point: [320.62275423683195, -728.32578371920852], speed: 1, slow_radius: 1}}}
  go317: {compose: [to317, clear]}
  to317: {profile: {goto: {point: [325.19260117109656, -726.29688826828067], speed: 1, slow_radius: 1}}}
  go318: {compose: [to318, clear]}
  to318: {profile: {goto: {point: [329.74961005828607, -724.23931985982324], speed: 1, slow_radius: 1}}}
  go319: {compose: [to319, clear]}
  to319: {profile: {goto: {point: [334.29360099549217, -722.1531597231143], speed: 1, slow_radius: 1}}}
  go320: {compose: [to320, clear]}
  to320: {profile: {goto: {point: [338.8243945937333, -720.03849021618362], speed: 1, slow_radius: 1}}}
  go321: {compose: [to321, clear]}
  to321: {profile: {goto: {point: [343.34181198503592, -717.89539482256282], speed: 1, slow_radius: 1}}}
  go322: {compose: [to322, clear]}
  to322: {profile: {goto: {point: [347.845674829497, -715.72395814798813], speed: 1, slow_radius: 1}}}
  go323: {compose: [to323, clear]}
  to323: {profile: {goto: {point: [352.33580532232298, -713.52426591706137], speed: 1, slow_radius: 1}}}
  go324: {compose: [to324, clear]}
  to324: {profile: {goto: {point: [356.81202620085037, -711.29640496986542], speed: 1, slow_radius: 1}}}
  go325: {compose: [to325, clear]}
  to325: {profile: {goto: {point: [361.27416075154343, -709.04046325853585], speed: 1, slow_radius: 1}}}
  go326: {compose: [to326, clear]}
  to326: {profile: {goto: {point: [365.72203281697045, -706.7565298437886], speed: 1, slow_radius: 1}}}
  go327: {compose: [to327, clear]}
  to327: {profile: {goto: {point: [370.15546680275827, -704.44469489140408], speed: 1, slow_radius: 1}}}
  go328: {compose: [to328, clear]}
  to328: {profile: {goto: {point: [374.57428768452411, -702.1050496686679], speed: 1, slow_radius: 1}}}
  go329: {compose: [to329, clear]}
  to329: {profile: {goto: {point: [378.97832101478667, -699.73768654076684], speed: 1, slow_radius: 1}}}
  go330: {compose: [to330, clear]}
  to330: {profile: {goto: {point: [383.36739292984976, -697.34269896714432], speed: 1, slow_radius: 1}}}
  go331: {compose: [to331, clear]}
  to331: {profile: {goto: {point: [387.74133015667047, -694.92018149780847], speed: 1, slow_radius: 1}}}
  go332: {compose: [to332, clear]}
  to332: {profile: {goto: {point: [392.09996001969637, -692.47022976960079], speed: 1, slow_radius: 1}}}
  go333: {compose: [to333, clear]}
  to333: {profile: {goto: {point: [396.44311044768267, -689.99294050242111], speed: 1, slow_radius: 1}}}
  go334: {compose: [to334, clear]}
  to334: {profile: {goto: {point: [400.77060998048825, -687.48841149540738], speed: 1, slow_radius: 1}}}
  go335: {compose: [to335, clear]}
  to335: {profile: {goto: {point: [405.08228777584094, -684.95674162307648], speed: 1, slow_radius: 1}}}
  go336: {compose: [to336, clear]}
  to336: {profile: {goto: {point: [409.3779736160842, -682.3980308314201], speed: 1, slow_radius: 1}}}
  go337: {compose: [to337, clear]}
  to337: {profile: {goto: {point: [413.65749791489623, -679.81238013395932], speed: 1, slow_radius: 1}}}
  go338: {compose: [to338, clear]}
  to338: {profile: {goto: {point: [417.92069172398618, -677.19989160775572], speed: 1, slow_radius: 1}}}
  go339: {compose: [to339, clear]}
  to339: {profile: {goto: {point: [422.16738673976113, -674.56066838938375], speed: 1, slow_radius: 1}}}
  go340: {compose: [to340, clear]}
  to340: {profile: {goto: {point: [426.39741530997429, -671.89481467085636], speed: 1, slow_radius: 1}}}
  go341: {compose: [to341, clear]}
  to341: {profile: {goto: {point: [430.61061044034034, -669.20243569551405], speed: 1, slow_radius: 1}}}
  go342: {compose: [to342, clear]}
  to342: {profile: {goto: {point: [434.8068058011296, -666.48363775386861], speed: 1, slow_radius: 1}}}
  go343: {compose: [to343, clear]}
  to343: {profile: {goto: {point: [438.98583573373435, -663.73852817940735], speed: 1, slow_radius: 1}}}
  go344: {compose: [to344, clear]}
  to344: {profile: {goto: {point: [443.14753525720857, -660.96721534435608], speed: 1, slow_radius: 1}}}
  go345: {compose: [to345, clear]}
  to345: {profile: {goto: {point: [447.29174007478088, -658.16980865539995], speed: 1, slow_radius: 1}}}
  go346: {compose: [to346, clear]}
  to346: {profile: {goto: {point: [451.41828658034086, -655.34641854936569], speed: 1, slow_radius: 1}}}
  go347: {compose: [to347, clear]}
  to347: {profile: {goto: {point: [455.52701186489912, -652.49715648885956], speed: 1, slow_radius: 1}}}
  go348: {compose: [to348, clear]}
  to348: {profile: {goto: {point: [459.6177537230156, -649.62213495786955], speed: 1, slow_radius: 1}}}
  go349: {compose: [to349, clear]}
  to349: {profile: {goto: {point: [463.69035065920701, -646.72146745732266], speed: 1, slow_radius: 1}}}
  go350: {compose: [to350, clear]}
  to350: {profile: {goto: {point: [467.74464189431944, -643.79526850060495], speed: 1, slow_radius: 1}}}
  go351: {compose: [to351, clear]}
  to351: {profile: {goto: {point: [471.78046737187708, -640.84365360904087], speed: 1, slow_radius: 1}}}
  go352: {compose: [to352, clear]}
  to352: {profile: {goto: {point: [475.79766776440005, -637.86673930733275], speed: 1, slow_radius: 1}}}
  go353: {compose: [to353, clear]}
  to353: {profile: {goto: {point: [479.79608447969645, -634.86464311895907], speed: 1, slow_radius: 1}}}
  go354: {compose: [to354, clear]}
  to354: {profile: {goto: {point: [483.77555966711969, -631.83748356153762], speed: 1, slow_radius: 1}}}
  go355: {compose: [to355, clear]}
  to355: {profile: {goto: {point: [487.73593622380344, -628.7853801421445], speed: 1, slow_radius: 1}}}
  go356: {compose: [to356, clear]}
  to356: {profile: {goto: {point: [491.67705780086334, -625.70845335259594], speed: 1, slow_radius: 1}}}
  go357: {compose: [to357, clear]}
  to357: {profile: {goto: {point: [495.59876880956665, -622.60682466469382], speed: 1, slow_radius: 1}}}
  go358: {compose: [to358, clear]}
  to358: {profile: {goto: {point: [499.50091442747868, -619.48061652542742], speed: 1, slow_radius: 1}}}
  go359: {compose: [to359, clear]}
  to359: {profile: {goto: {point: [503.38334060457174, -616.32995235214139], speed: 1, slow_radius: 1}}}
  go360: {compose: [to360, clear]}
  to360: {profile: {goto: {point: [507.24589406930801, -613.15495652766242], speed: 1, slow_radius: 1}}}
  go361: {compose: [to361, clear]}
  to361: {profile: {goto: {point: [511.08842233469022, -609.95575439538936], speed: 1, slow_radius: 1}}}
  go362: {compose: [to362, clear]}
  to362: {profile: {goto: {point: [514.91077370428275, -606.73247225434386], speed: 1, slow_radius: 1}}}
  go363: {compose: [to363, clear]}
  to363: {profile: {goto: {point: [518.71279727819763, -603.48523735418632], speed: 1, slow_radius: 1}}}
  go364: {compose: [to364, clear]}
  to364: {profile: {goto: {point: [522.49434295905428, -600.21417789019063], speed: 1, slow_radius: 1}}}
  go365: {compose: [to365, clear]}
  to365: {profile: {goto: {point: [526.25526145790502, -596.91942299818254], speed: 1, slow_radius: 1}}}
  go366: {compose: [to366, clear]}
  to366: {profile: {goto: {point: [529.99540430012632, -593.60110274944475], speed: 1, slow_radius: 1}}}
  go367: {compose: [to367, clear]}
  to367: {profile: {goto: {point: [533.71462383128346, -590.25934814557809], speed: 1, slow_radius: 1}}}
  go368: {compose: [to368, clear]}
  to368: {profile: {goto: {point: [537.41277322295764, -586.89429111333254], speed: 1, slow_radius: 1}}}
  go369: {compose: [to369, clear]}
  to369: {profile: {goto: {point: [541.08970647854301, -583.50606449939778], speed: 1, slow_radius: 1}}}
  go370: {compose: [to370, clear]}
  to370: {profile: {goto: {point: [544.74527843901024, -580.09480206515923], speed: 1, slow_radius: 1}}}
  go371: {compose: [to371, clear]}
  to371: {profile: {goto: {point: [548.37934478863872, -576.66063848141619], speed: 1, slow_radius: 1}}}
  go372: {compose: [to372, clear]}
  to372: {profile: {goto: {point: [551.99176206071013, -573.20370932306741], speed: 1, slow_radius: 1}}}
  go373: {compose: [to373, clear]}
  to373: {profile: {goto: {point: [555.58238764317696, -569.72415106375627], speed: 1, slow_radius: 1}}}
  go374: {compose: [to374, clear]}
  to374: {profile: {goto: {point: [559.15107978428932, -566.222101070485], speed: 1, slow_radius: 1}}}
  go375: {compose: [to375, clear]}
  to375: {profile: {goto: {point: [562.69769759819133, -562.69769759819133], speed: 1, slow_radius: 1}}}
  go376: {compose: [to376, clear]}
  to376: {profile: {goto: {point: [566.22210107048511, -559.1510797842891], speed: 1, slow_radius: 1}}}
  go377: {compose: [to377, clear]}
  to377: {profile: {goto: {point: [569.72415106375627, -555.58238764317707], speed: 1, slow_radius: 1}}}
  go378: {compose: [to378, clear]}
  to378: {profile: {goto: {point: [573.2037093230673, -551.99176206071024], speed: 1, slow_radius: 1}}}
  go379: {compose: [to379, clear]}
  to379: {profile: {goto: {point: [576.66063848141607, -548.37934478863883], speed: 1, slow_radius: 1}}}
  go380: {compose: [to380, clear]}
  to380: {profile: {goto: {point: [580.09480206515923, -544.74527843901035], speed: 1, slow_radius: 1}}}
  go381: {compose: [to381, clear]}
  to381: {profile: {goto: {point: [583.50606449939767, -541.08970647854312], speed: 1, slow_radius: 1}}}
  go382: {compose: [to382, clear]}
  to382: {profile: {goto: {point: [586.89429111333243, -537.41277322295775], speed: 1, slow_radius: 1}}}
  go383: {compose: [to383, clear]}
  to383: {profile: {goto: {point: [590.25934814557797, -533.71462383128357], speed: 1, slow_radius: 1}}}
  go384: {compose: [to384, clear]}
  to384: {profile: {goto: {point: [593.60110274944464, -529.99540430012632], speed: 1, slow_radius: 1}}}
  go385: {compose: [to385, clear]}
  to385: {profile: {goto: {point: [596.91942299818277, -526.25526145790479], speed: 1, slow_radius: 1}}}
  go386: {compose: [to386, clear]}
  to386: {profile: {goto: {point: [600.21417789019051, -522.49434295905439], speed: 1, slow_radius: 1}}}
  go387: {compose: [to387, clear]}
  to387: {profile: {goto: {point: [603.48523735418644, -518.71279727819751], speed: 1, slow_radius: 1}}}
  go388: {compose: [to388, clear]}
  to388: {profile: {goto: {point: [606.73247225434375, -514.91077370428286], speed: 1, slow_radius: 1}}}
  go389: {compose: [to389, clear]}
  to389: {profile: {goto: {point: [609.95575439538925, -511.08842233469028], speed: 1, slow_radius: 1}}}
  go390: {compose: [to390, clear]}
  to390: {profile: {goto: {point: [613.15495652766231, -507.24589406930806], speed: 1, slow_radius: 1}}}
  go391: {compose: [to391, clear]}
  to391: {profile: {goto: {point: [616.32995235214128, -503.3833406045718], speed: 1, slow_radius: 1}}}
  go392: {compose: [to392, clear]}
  to392: {profile: {goto: {point: [619.48061652542742, -499.50091442747885], speed: 1, slow_radius: 1}}}
  go393: {compose: [to393, clear]}
  to393: {profile: {goto: {point: [622.6068246646937, -495.59876880956682], speed: 1, slow_radius: 1}}}
  go394: {compose: [to394, clear]}
  to394: {profile: {goto: {point: [625.70845335259571, -491.67705780086345], speed: 1, slow_radius: 1}}}
  go395: {compose: [to395, clear]}
  to395: {profile: {goto: {point: [628.78538014214439, -487.73593622380349], speed: 1, slow_radius: 1}}}
  go396: {compose: [to396, clear]}
  to396: {profile: {goto: {point: [631.83748356153774, -483.77555966711952], speed: 1, slow_radius: 1}}}
  go397: {compose: [to397, clear]}
  to397: {profile: {goto: {point: [634.86464311895895, -479.7960844796965], speed: 1, slow_radius: 1}}}
  go398: {compose: [to398, clear]}
  to398: {profile: {goto: {point: [637.86673930733264, -475.79766776440022], speed: 1, slow_radius: 1}}}
  go399: {compose: [to399, clear]}
  to399: {profile: {goto: {point: [640.84365360904087, -471.78046737187719], speed: 1, slow_radius: 1}}}
  go400: {compose: [to400, clear]}
  to400: {profile: {goto: {point: [643.79526850060483, -467.74464189431967], speed: 1, slow_radius: 1}}}
  go401: {compose: [to401, clear]}
  to401: {profile: {goto: {point: [646.72146745732255, -463.69035065920718], speed: 1, slow_radius: 1}}}
  go402: {compose: [to402, clear]}
  to402: {profile: {goto: {point: [649.62213495786943, -459.61775372301577], speed: 1, slow_radius: 1}}}
  go403: {compose: [to403, clear]}
  to403: {profile: {goto: {point: [652.49715648885945, -455.52701186489929], speed: 1, slow_radius: 1}}}
  go404: {compose: [to404, clear]}
  to404: {profile: {goto: {point: [655.34641854936558, -451.41828658034098], speed: 1, slow_radius: 1}}}
  go405: {compose: [to405, clear]}
  to405: {profile: {goto: {point: [658.16980865539995, -447.29174007478093], speed: 1, slow_radius: 1}}}
  go406: {compose: [to406, clear]}
  to406: {profile: {goto: {point: [660.96721534435596, -443.14753525720863], speed: 1, slow_radius: 1}}}
  go407: {compose: [to407, clear]}
  to407: {profile: {goto: {point: [663.73852817940747, -438.98583573373418], speed: 1, slow_radius: 1}}}
  go408: {compose: [to408, clear]}
  to408: {profile: {goto: {point: [666.48363775386849, -434.80680580112977], speed: 1, slow_radius: 1}}}
  go409: {compose: [to409, clear]}
  to409: {profile: {goto: {point: [669.20243569551394, -430.61061044034045], speed: 1, slow_radius: 1}}}
  go410: {compose: [to410, clear]}
  to410: {profile: {goto: {point: [671.89481467085636, -426.39741530997446], speed: 1, slow_radius: 1}}}
  go411: {compose: [to411, clear]}
  to411: {profile: {goto: {point: [674.56066838938364, -422.1673867397613], speed: 1, slow_radius: 1}}}
  go412: {compose: [to412, clear]}
  to412: {profile: {goto: {point: [677.19989160775572, -417.92069172398635], speed: 1, slow_radius: 1}}}
  go413: {compose: [to413, clear]}
  to413: {profile: {goto: {point: [679.81238013395921, -413.65749791489628], speed: 1, slow_radius: 1}}}
  go414: {compose: [to414, clear]}
  to414: {profile: {goto: {point: [682.39803083141999, -409.37797361608432], speed: 1, slow_radius: 1}}}
  go415: {compose: [to415, clear]}
  to415: {profile: {goto: {point: [684.95674162307637, -405.082287775841], speed: 1, slow_radius: 1}}}
  go416: {compose: [to416, clear]}
  to416: {profile: {goto: {point: [687.48841149540749, -400.77060998048808], speed: 1, slow_radius: 1}}}
  go417: {compose: [to417, clear]}
  to417: {profile: {goto: {point: [689.99294050242099, -396.44311044768284], speed: 1, slow_radius: 1}}}
  go418: {compose: [to418, clear]}
  to418: {profile: {goto: {point: [692.47022976960091, -392.0999600196962], speed: 1, slow_radius: 1}}}
  go419: {compose: [to419, clear]}
  to419: {profile: {goto: {point: [694.92018149780836, -387.74133015667053], speed: 1, slow_radius: 1}}}
  go420: {compose: [to420, clear]}
  to420: {profile: {goto: {point: [697.34269896714432, -383.36739292984993], speed: 1, slow_radius: 1}}}
  go421: {compose: [to421, clear]}
  to421: {profile: {goto: {point: [699.73768654076673, -378.97832101478679], speed: 1, slow_radius: 1}}}
  go422: {compose: [to422, clear]}
  to422: {profile: {goto: {point: [702.10504966866779, -374.57428768452422], speed: 1, slow_radius: 1}}}
  go423: {compose: [to423, clear]}
  to423: {profile: {goto: {point: [704.44469489140397, -370.15546680275844], speed: 1, slow_radius: 1}}}
  go424: {compose: [to424, clear]}
  to424: {profile: {goto: {point: [706.75652984378848, -365.72203281697057], speed: 1, slow_radius: 1}}}
  go425: {compose: [to425, clear]}
  to425: {profile: {goto: {point: [709.04046325853574, -361.27416075154355], speed: 1, slow_radius: 1}}}
  go426: {compose: [to426, clear]}
  to426: {profile: {goto: {point: [711.29640496986542, -356.81202620085054], speed: 1, slow_radius: 1}}}
  go427: {compose: [to427, clear]}
  to427: {profile: {goto: {point: [713.52426591706126, -352.33580532232315], speed: 1, slow_radius: 1}}}
  go428: {compose: [to428, clear]}
  to428: {profile: {goto: {point: [715.72395814798801, -347.84567482949717], speed: 1, slow_radius: 1}}}
  go429: {compose: [to429, clear]}
  to429: {profile: {goto: {point: [717.89539482256282, -343.34181198503603], speed: 1, slow_radius: 1}}}
  go430: {compose: [to430, clear]}
  to430: {profile: {goto: {point: [720.03849021618362, -338.82439459373347], speed: 1, slow_radius: 1}}}
  go431: {compose: [to431, clear]}
  to431: {profile: {goto: {point: [722.15315972311441, -334.293600995492], speed: 1, slow_radius: 1}}}
  go432: {compose: [to432, clear]}
  to432: {profile: {goto: {point: [724.23931985982324, -329.74961005828618], speed: 1, slow_radius: 1}}}
  go433: {compose: [to433, clear]}
  to433: {profile: {goto: {point: [726.29688826828055, -325.19260117109667], speed: 1, slow_radius: 1}}}
  go434: {compose: [to434, clear]}
  to434: {profile: {goto: {point: [728.32578371920852, -320.62275423683195], speed: 1, slow_radius: 1}}}
  go435: {compose: [to435, clear]}
  to435: {profile: {goto: {point: [730.32592611528867, -316.04024966522394], speed: 1, slow_radius: 1}}}
  go436: {compose: [to436, clear]}
  to436: {profile: {goto: {point: [732.29723649432401, -311.44526836570714], speed: 1, slow_radius: 1}}}
  go437: {compose: [to437, clear]}
  to437: {profile: {goto: {point: [734.23963703235643, -306.83799174027428], speed: 1, slow_radius: 1}}}
  go438: {compose: [to438, clear]}
  to438: {profile: {goto: {point: [736.15305104673848, -302.21860167631866], speed: 1, slow_radius: 1}}}
  go439: {compose: [to439, clear]}
  to439: {profile: {goto: {point: [738.0374029991608, -297.58728053945026], speed: 1, slow_radius: 1}}}
  go440: {compose: [to440, clear]}
  to440: {profile: {goto: {point: [739.89261849863544, -292.94421116629661], speed: 1, slow_radius: 1}}}
  go441: {compose: [to441, clear]}
  to441: {profile: {goto: {point: [741.7186243044307, -288.2895768572875], speed: 1, slow_radius: 1}}}
  go442: {compose: [to442, clear]}
  to442: {profile: {goto: {point: [743.51534832896425, -283.62356136941469], speed: 1, slow_radius: 1}}}
  go443: {compose: [to443, clear]}
  to443: {profile: {goto: {point: [745.28271964064788, -278.94634890898027], speed: 1, slow_radius: 1}}}
  go444: {compose: [to444, clear]}
  to444: {profile: {goto: {point: [747.02066846668856, -274.25812412432361], speed: 1, slow_radius: 1}}}
  go445: {compose: [to445, clear]}
  to445: {profile: {goto: {point: [748.72912619584235, -269.559072098532], speed: 1, slow_radius: 1}}}
  go446: {compose: [to446, clear]}
  to446: {profile: {goto: {point: [750.40802538112371, -264.84937834213224], speed: 1, slow_radius: 1}}}
  go447: {compose: [to447, clear]}
  to447: {profile: {goto: {point: [752.05729974246719, -260.12922878577103], speed: 1, slow_radius: 1}}}
  go448: {compose: [to448, clear]}
  to448: {profile: {goto: {point: [753.67688416934527, -255.39880977286964], speed: 1, slow_radius: 1}}}
  go449: {compose: [to449, clear]}
  to449: {profile: {goto: {point: [755.26671472333805, -250.65830805227085], speed: 1, slow_radius: 1}}}
  go450: {compose: [to450, clear]}
  to450: {profile: {goto: {point: [756.82672864065705, -245.90791077086658], speed: 1, slow_radius: 1}}}
  go451: {compose: [to451, clear]}
  to451: {profile: {goto: {point: [758.35686433462422, -241.14780546620659], speed: 1, slow_radius: 1}}}
  go452: {compose: [to452, clear]}
  to452: {profile: {goto: {point: [759.85706139810259, -236.3781800590979], speed: 1, slow_radius: 1}}}
  go453: {compose: [to453, clear]}
  to453: {profile: {goto: {point: [761.32726060588061, -231.59922284618477], speed: 1, slow_radius: 1}}}
  go454: {compose: [to454, clear]}
  to454: {profile: {goto: {point: [762.76740391701082, -226.81112249251541], speed: 1, slow_radius: 1}}}
  go455: {compose: [to455, clear]}
  to455: {profile: {goto: {point: [764.17743447710154, -222.01406802409224], speed: 1, slow_radius: 1}}}
  go456: {compose: [to456, clear]}
  to456: {profile: {goto: {point: [765.55729662056035, -217.2082488204131], speed: 1, slow_radius: 1}}}
  go457: {compose: [to457, clear]}
  to457: {profile: {goto: {point: [766.90693587279281, -212.39385460699029], speed: 1, slow_radius: 1}}}
  go458: {compose: [to458, clear]}
  to458: {profile: {goto: {point: [768.22629895235184, -207.57107544786413], speed: 1, slow_radius: 1}}}
  go459: {compose: [to459, clear]}
  to459: {profile: {goto: {point: [769.51533377304236, -202.74010173809793], speed: 1, slow_radius: 1}}}
  go460: {compose: [to460, clear]}
  to460: {profile: {goto: {point: [770.77398944597689, -197.90112419626172], speed: 1, slow_radius: 1}}}
  go461: {compose: [to461, clear]}
  to461: {profile: {goto: {point: [772.00221628158454, -193.05433385690324], speed: 1, slow_radius: 1}}}
  go462: {compose: [to462, clear]}
  to462: {profile: {goto: {point: [773.19996579157294, -188.19992206300608], speed: 1, slow_radius: 1}}}
  go463: {compose: [to463, clear]}
  to463: {profile: {goto: {point: [774.36719069084222, -183.33808045843608], speed: 1, slow_radius: 1}}}
  go464: {compose: [to464, clear]}
  to464: {profile: {goto: {point: [775.5038448993522, -178.46900098037401], speed: 1, slow_radius: 1}}}
  go465: {compose: [to465, clear]}
  to465: {profile: {goto: {point: [776.60988354394055, -173.59287585174175], speed: 1, slow_radius: 1}}}
  go466: {compose: [to466, clear]}
  to466: {profile: {goto: {point: [777.68526296009588, -168.70989757360917], speed: 1, slow_radius: 1}}}
  go467: {compose: [to467, clear]}
  to467: {profile: {goto: {point: [778.72994069367996, -163.82025891759795], speed: 1, slow_radius: 1}}}
  go468: {compose: [to468, clear]}
  to468: {profile: {goto: {point: [779.74387550260474, -158.92415291826993], speed: 1, slow_radius: 1}}}
  go469: {compose: [to469, clear]}
  to469: {profile: {goto: {point: [780.72702735845985, -154.02177286550673], speed: 1, slow_radius: 1}}}
  go470: {compose: [to470, clear]}
  to470: {profile: {goto: {point: [781.67935744809392, -149.11331229687767], speed: 1, slow_radius: 1}}}
  go471: {compose: [to471, clear]}
  to471: {profile: {goto: {point: [782.60082817514524, -144.19896499000234], speed: 1, slow_radius: 1}}}
  go472: {compose: [to472, clear]}
  to472: {profile: {goto: {point: [783.49140316152739, -139.27892495489772], speed: 1, slow_radius: 1}}}
  go473: {compose: [to473, clear]}
  to473: {profile: {goto: {point: [784.35104724886503, -134.35338642631891], speed: 1, slow_radius: 1}}}
  go474: {compose: [to474, clear]}
  to474: {profile: {goto: {point: [785.17972649988133, -129.42254385609456], speed: 1, slow_radius: 1}}}
  go475: {compose: [to475, clear]}
  to475: {profile: {goto: {point: [785.97740819973842, -124.48659190544527], speed: 1, slow_radius: 1}}}
  go476: {compose: [to476, clear]}
  to476: {profile: {goto: {point: [786.74406085732869, -119.54572543730276], speed: 1, slow_radius: 1}}}
  go477: {compose: [to477, clear]}
  to477: {profile: {goto: {point: [787.47965420651792, -114.60013950861504], speed: 1, slow_radius: 1}}}
  go478: {compose: [to478, clear]}
  to478: {profile: {goto: {point: [788.18415920734026, -109.65002936264676], speed: 1, slow_radius: 1}}}
  go479: {compose: [to479, clear]}
  to479: {profile: {goto: {point: [788.85754804714452, -104.69559042126944], speed: 1, slow_radius: 1}}}
  go480: {compose: [to480, clear]}
  to480: {profile: {goto: {point: [789.49979414169229, -99.737018277250584], speed: 1, slow_radius: 1}}}
  go481: {compose: [to481, clear]}
  to481: {profile: {goto: {point: [790.1108721362076, -94.7745086865269], speed: 1, slow_radius: 1}}}
  go482: {compose: [to482, clear]}
  to482: {profile: {goto: {point: [790.69075790637748, -89.808257560479873], speed: 1, slow_radius: 1}}}
  go483: {compose: [to483, clear]}
  to483: {profile: {goto: {point: [791.23942855930466, -84.838460958201438], speed: 1, slow_radius: 1}}}
  go484: {compose: [to484, clear]}
  to484: {profile: {goto: {point: [791.75686243441112, -79.86531507875074], speed: 1, slow_radius: 1}}}
  go485: {compose: [to485, clear]}
  to485: {profile: {goto: {point: [792.24303910429364, -74.889016253412038], speed: 1, slow_radius: 1}}}
  go486: {compose: [to486, clear]}
  to486: {profile: {goto: {point: [792.6979393755297, -69.909760937942195], speed: 1, slow_radius: 1}}}
  go487: {compose: [to487, clear]}
  to487: {profile: {goto: {point: [793.1215452894354, -64.927745704815564], speed: 1, slow_radius: 1}}}
  go488: {compose: [to488, clear]}
  to488: {profile: {goto: {point: [793.51384012277481, -59.9431672354619], speed: 1, slow_radius: 1}}}
  go489: {compose: [to489, clear]}
  to489: {profile: {goto: {point: [793.87480838841941, -54.956222312505631], speed: 1, slow_radius: 1}}}
  go490: {compose: [to490, clear]}
  to490: {profile: {goto: {point: [794.20443583596023, -49.967107811992236], speed: 1, slow_radius: 1}}}
  go491: {compose: [to491, clear]}
  to491: {profile: {goto: {point: [794.5027094522701, -44.976020695619461], speed: 1, slow_radius: 1}}}
  go492: {compose: [to492, clear]}
  to492: {profile: {goto: {point: [794.76961746201732, -39.983158002961616], speed: 1, slow_radius: 1}}}
  go493: {compose: [to493, clear]}
  to493: {profile: {goto: {point: [795.00514932813076, -34.988716843687591], speed: 1, slow_radius: 1}}}
  go494: {compose: [to494, clear]}
  to494: {profile: {goto: {point: [795.20929575221544, -29.992894389782855], speed: 1, slow_radius: 1}}}
  go495: {compose: [to495, clear]}
  to495: {profile: {goto: {point: [795.38204867492038, -24.995887867763674], speed: 1, slow_radius: 1}}}
  go496: {compose: [to496, clear]}
  to496: {profile: {goto: {point: [795.52340127625564, -19.99789455089164], speed: 1, slow_radius: 1}}}
  go497: {compose: [to497, clear]}
  to497: {profile: {goto: {point: [795.63334797586299, -14.999111751383914], speed: 1, slow_radius: 1}}}
  go498: {compose: [to498, clear]}
  to498: {profile: {goto: {point: [795.71188443323467, -9.999736812627539], speed: 1, slow_radius: 1}}}
  go499: {compose: [to499, clear]}
  to499: {profile: {goto: {point: [795.75900754788586, -4.999967101383743], speed: 1, slow_radius: 1}}}
  go500: {compose: [to500, clear]}
  to500: {profile: {goto: {point: [795.77471545947674, -9.7454295812984392e-14], speed: 1, slow_radius: 1}}}
  go501: {compose: [to501, clear]}
  to501: {profile: {goto: {point: [795.75900754788586, 4.9999671013835476], speed: 1, slow_radius: 1}}}
  go502: {compose: [to502, clear]}
  to502: {profile: {goto: {point: [795.71188443323467, 9.9997368126273454], speed: 1, slow_radius: 1}}}
  go503: {compose: [to503, clear]}
  to503: {profile: {goto: {point: [795.63334797586299, 14.999111751384072], speed: 1, slow_radius: 1}}}
  go504: {compose: [to504, clear]}
  to504: {profile: {goto: {point: [795.52340127625564, 19.997894550891449], speed: 1, slow_radius: 1}}}
  go505: {compose: [to505, clear]}
  to505: {profile: {goto: {point: [795.38204867492038, 24.995887867763479], speed: 1, slow_radius: 1}}}
  go506: {compose: [to506, clear]}
  to506: {profile: {goto: {point: [795.20929575221544, 29.992894389783014], speed: 1, slow_radius: 1}}}
  go507: {compose: [to507, clear]}
  to507: {profile: {goto: {point: [795.00514932813076, 34.988716843687392], speed: 1, slow_radius: 1}}}
  go508: {compose: [to508, clear]}
  to508: {profile: {goto: {point: [794.76961746201732, 39.983158002961424], speed: 1, slow_radius: 1}}}
  go509: {compose: [to509, clear]}
  to509: {profile: {goto: {point: [794.5027094522701, 44.976020695619617], speed: 1, slow_radius: 1}}}
  go510: {compose: [to510, clear]}
  to510: {profile: {goto: {point: [794.20443583596023, 49.967107811992044], speed: 1, slow_radius: 1}}}
  go511: {compose: [to511, clear]}
  to511: {profile: {goto: {point: [793.87480838841941, 54.956222312505091], speed: 1, slow_radius: 1}}}
  go512: {compose: [to512, clear]}
  to512: {profile: {goto: {point: [793.51384012277481, 59.943167235462056], speed: 1, slow_radius: 1}}}
  go513: {compose: [to513, clear]}
  to513: {profile: {goto: {point: [793.1215452894354, 64.927745704815365], speed: 1, slow_radius: 1}}}
  go514: {compose: [to514, clear]}
  to514: {profile: {goto: {point: [792.6979393755297, 69.909760937941996], speed: 1, slow_radius: 1}}}
  go515: {compose: [to515, clear]}
  to515: {profile: {goto: {point: [792.24303910429364, 74.889016253412194], speed: 1, slow_radius: 1}}}
  go516: {compose: [to516, clear]}
  to516: {profile: {goto: {point: [791.75686243441112, 79.865315078750541], speed: 1, slow_radius: 1}}}
  go517: {compose: [to517, clear]}
  to517: {profile: {goto: {point: [791.23942855930466, 84.838460958201239], speed: 1, slow_radius: 1}}}
  go518: {compose: [to518, clear]}
  to518: {profile: {goto: {point: [790.69075790637748, 89.808257560480044], speed: 1, slow_radius: 1}}}
  go519: {compose: [to519, clear]}
  to519: {profile: {goto: {point: [790.1108721362076, 94.774508686526701], speed: 1, slow_radius: 1}}}
  go520: {compose: [to520, clear]}
  to520: {profile: {goto: {point: [789.4997941416924, 99.73701827725003], speed: 1, slow_radius: 1}}}
  go521: {compose: [to521, clear]}
  to521: {profile: {goto: {point: [788.85754804714452, 104.69559042126963], speed: 1, slow_radius: 1}}}
  go522: {compose: [to522, clear]}
  to522: {profile: {goto: {point: [788.18415920734037, 109.65002936264621], speed: 1, slow_radius: 1}}}
  go523: {compose: [to523, clear]}
  to523: {profile: {goto: {point: [787.47965420651803, 114.60013950861487], speed: 1, slow_radius: 1}}}
  go524: {compose: [to524, clear]}
  to524: {profile: {goto: {point: [786.74406085732869, 119.54572543730292], speed: 1, slow_radius: 1}}}
  go525: {compose: [to525, clear]}
  to525: {profile: {goto: {point: [785.97740819973853, 124.48659190544507], speed: 1, slow_radius: 1}}}
  go526: {compose: [to526, clear]}
  to526: {profile: {goto: {point: [785.17972649988133, 129.42254385609436], speed: 1, slow_radius: 1}}}
  go527: {compose: [to527, clear]}
  to527: {profile: {goto: {point: [784.35104724886503, 134.35338642631908], speed: 1, slow_radius: 1}}}
  go528: {compose: [to528, clear]}
  to528: {profile: {goto: {point: [783.49140316152739, 139.27892495489755], speed: 1, slow_radius: 1}}}
  go529: {compose: [to529, clear]}
  to529: {profile: {goto: {point: [782.60082817514524, 144.19896499000214], speed: 1, slow_radius: 1}}}
  go530: {compose: [to530, clear]}
  to530: {profile: {goto: {point: [781.67935744809381, 149.11331229687784], speed: 1, slow_radius: 1}}}
  go531: {compose: [to531, clear]}
  to531: {profile: {goto: {point: [780.72702735845996, 154.02177286550622], speed: 1, slow_radius: 1}}}
  go532: {compose: [to532, clear]}
  to532: {profile: {goto: {point: [779.74387550260474, 158.92415291826973], speed: 1, slow_radius: 1}}}
  go533: {compose: [to533, clear]}
  to533: {profile: {goto: {point: [778.72994069368008, 163.82025891759778], speed: 1, slow_radius: 1}}}
  go534: {compose: [to534, clear]}
  to534: {profile: {goto: {point: [777.68526296009588, 168.70989757360897], speed: 1, slow_radius: 1}}}
  go535: {compose: [to535, clear]}
  to535: {profile: {goto: {point: [776.60988354394067, 173.59287585174155], speed: 1, slow_radius: 1}}}
  go536: {compose: [to536, clear]}
  to536: {profile: {goto: {point: [775.50384489935209, 178.46900098037415], speed: 1, slow_radius: 1}}}
  go537: {compose: [to537, clear]}
  to537: {profile: {goto: {point: [774.36719069084222, 183.33808045843591], speed: 1, slow_radius: 1}}}
  go538: {compose: [to538, clear]}
  to538: {profile: {goto: {point: [773.19996579157294, 188.19992206300589], speed: 1, slow_radius: 1}}}
  go539: {compose: [to539, clear]}
  to539: {profile: {goto: {point: [772.00221628158454, 193.05433385690341], speed: 1, slow_radius: 1}}}
  go540: {compose: [to540, clear]}
  to540: {profile: {goto: {point: [770.77398944597701, 197.90112419626152], speed: 1, slow_radius: 1}}}
  go541: {compose: [to541, clear]}
  to541: {profile: {goto: {point: [769.51533377304247, 202.74010173809771], speed: 1, slow_radius: 1}}}
  go542: {compose: [to542, clear]}
  to542: {profile: {goto: {point: [768.22629895235184, 207.57107544786396], speed: 1, slow_radius: 1}}}
  go543: {compose: [to543, clear]}
  to543: {profile: {goto: {point: [766.90693587279281, 212.39385460699012], speed: 1, slow_radius: 1}}}
  go544: {compose: [to544, clear]}
  to544: {profile: {goto: {point: [765.55729662056046, 217.2082488204129], speed: 1, slow_radius: 1}}}
  go545: {compose: [to545, clear]}
  to545: {profile: {goto: {point: [764.17743447710154, 222.01406802409238], speed: 1, slow_radius: 1}}}
  go546: {compose: [to546, clear]}
  to546: {profile: {goto: {point: [762.76740391701082, 226.81112249251524], speed: 1, slow_radius: 1}}}
  go547: {compose: [to547, clear]}
  to547: {profile: {goto: {point: [761.32726060588061, 231.5992228461846], speed: 1, slow_radius: 1}}}
  go548: {compose: [to548, clear]}
  to548: {profile: {goto: {point: [759.85706139810259, 236.37818005909804], speed: 1, slow_radius: 1}}}
  go549: {compose: [to549, clear]}
  to549: {profile: {goto: {point: [758.35686433462433, 241.14780546620636], speed: 1, slow_radius: 1}}}
  go550: {compose: [to550, clear]}
  to550: {profile: {goto: {point: [756.82672864065705, 245.90791077086641], speed: 1, slow_radius: 1}}}
  go551: {compose: [to551, clear]}
  to551: {profile: {goto: {point: [755.26671472333794, 250.658308052271], speed: 1, slow_radius: 1}}}
  go552: {compose: [to552, clear]}
  to552: {profile: {goto: {point: [753.67688416934539, 255.39880977286944], speed: 1, slow_radius: 1}}}
  go553: {compose: [to553, clear]}
  to553: {profile: {goto: {point: [752.05729974246731, 260.12922878577052], speed: 1, slow_radius: 1}}}
  go554: {compose: [to554, clear]}
  to554: {profile: {goto: {point: [750.40802538112371, 264.84937834213241], speed: 1, slow_radius: 1}}}
  go555: {compose: [to555, clear]}
  to555: {profile: {goto: {point: [748.72912619584247, 269.55907209853177], speed: 1, slow_radius: 1}}}
  go556: {compose: [to556, clear]}
  to556: {profile: {goto: {point: [747.02066846668868, 274.25812412432344], speed: 1, slow_radius: 1}}}
  go557: {compose: [to557, clear]}
  to557: {profile: {goto: {point: [745.28271964064788, 278.94634890898044], speed: 1, slow_radius: 1}}}
  go558: {compose: [to558, clear]}
  to558: {profile: {goto: {point: [743.51534832896436, 283.62356136941452], speed: 1, slow_radius: 1}}}
  go559: {compose: [to559, clear]}
  to559: {profile: {goto: {point: [741.7186243044307, 288.28957685728733], speed: 1, slow_radius: 1}}}
  go560: {compose: [to560, clear]}
  to560: {profile: {goto: {point: [739.89261849863544, 292.94421116629672], speed: 1, slow_radius: 1}}}
  go561: {compose: [to561, clear]}
  to561: {profile: {goto: {point: [738.0374029991608, 297.58728053945009], speed: 1, slow_radius: 1}}}
  go562: {compose: [to562, clear]}
  to562: {profile: {goto: {point: [736.15305104673848, 302.21860167631843], speed: 1, slow_radius: 1}}}
  go563: {compose: [to563, clear]}
  to563: {profile: {goto: {point: [734.23963703235643, 306.83799174027439], speed: 1, slow_radius: 1}}}
  go564: {compose: [to564, clear]}
  to564: {profile: {goto: {point: [732.29723649432424, 311.44526836570657], speed: 1, slow_radius: 1}}}
  go565: {compose: [to565, clear]}
  to565: {profile: {goto: {point: [730.32592611528878, 316.04024966522377], speed: 1, slow_radius: 1}}}
  go566: {compose: [to566, clear]}
  to566: {profile: {goto: {point: [728.3257837192084, 320.62275423683207], speed: 1, slow_radius: 1}}}
  go567: {compose: [to567, clear]}
  to567: {profile: {goto: {point: [726.29688826828067, 325.1926011710965], speed: 1, slow_radius: 1}}}
  go568: {compose: [to568, clear]}
  to568: {profile: {goto: {point: [724.23931985982324, 329.74961005828601], speed: 1, slow_radius: 1}}}
  go569: {compose: [to569, clear]}
  to569: {profile: {goto: {point: [722.15315972311441, 334.29360099549211], speed: 1, slow_radius: 1}}}
  go570: {compose: [to570, clear]}
  to570: {profile: {goto: {point: [720.03849021618362, 338.8243945937333], speed: 1, slow_radius: 1}}}
  go571: {compose: [to571, clear]}
  to571: {profile: {goto: {point: [717.89539482256282, 343.34181198503586], speed: 1, slow_radius: 1}}}
  go572: {compose: [to572, clear]}
  to572: {profile: {goto: {point: [715.7239581479879, 347.84567482949728], speed: 1, slow_radius: 1}}}
  go573: {compose: [to573, clear]}
  to573: {profile: {goto: {point: [713.52426591706137, 352.33580532232298], speed: 1, slow_radius: 1}}}
  go574: {compose: [to574, clear]}
  to574: {profile: {goto: {point: [711.29640496986542, 356.81202620085031], speed: 1, slow_radius: 1}}}
  go575: {compose: [to575, clear]}
  to575: {profile: {goto: {point: [709.04046325853585, 361.27416075154343], speed: 1, slow_radius: 1}}}
  go576: {compose: [to576, clear]}
  to576: {profile: {goto: {point: [706.7565298437886, 365.7220328169704], speed: 1, slow_radius: 1}}}
  go577: {compose: [to577, clear]}
  to577: {profile: {goto: {point: [704.44469489140408, 370.15546680275821], speed: 1, slow_radius: 1}}}
  go578: {compose: [to578, clear]}
  to578: {profile: {goto: {point: [702.10504966866768, 374.57428768452439], speed: 1, slow_radius: 1}}}
  go579: {compose: [to579, clear]}
  to579: {profile: {goto: {point: [699.73768654076684, 378.97832101478662], speed: 1, slow_radius: 1}}}
  go580: {compose: [to580, clear]}
  to580: {profile: {goto: {point: [697.34269896714432, 383.36739292984976], speed: 1, slow_radius: 1}}}
  go581: {compose: [to581, clear]}
  to581: {profile: {goto: {point: [694.92018149780824, 387.74133015667076], speed: 1, slow_radius: 1}}}
  go582: {compose: [to582, clear]}
  to582: {profile: {goto: {point: [692.47022976960102, 392.09996001969597], speed: 1, slow_radius: 1}}}
  go583: {compose: [to583, clear]}
  to583: {profile: {goto: {point: [689.99294050242111, 396.44311044768261], speed: 1, slow_radius: 1}}}
  go584: {compose: [to584, clear]}
  to584: {profile: {goto: {point: [687.48841149540738, 400.77060998048825], speed: 1, slow_radius: 1}}}
  go585: {compose: [to585, clear]}
  to585: {profile: {goto: {point: [684.95674162307648, 405.08228777584083], speed: 1, slow_radius: 1}}}
  go586: {compose: [to586, clear]}
  to586: {profile: {goto: {point: [682.39803083142033, 409.37797361608386], speed: 1, slow_radius: 1}}}
  go587: {compose: [to587, clear]}
  to587: {profile: {goto: {point: [679.81238013395921, 413.65749791489645], speed: 1, slow_radius: 1}}}
  go588: {compose: [to588, clear]}
  to588: {profile: {goto: {point: [677.19989160775572, 417.92069172398618], speed: 1, slow_radius: 1}}}
  go589: {compose: [to589, clear]}
  to589: {profile: {goto: {point: [674.56066838938375, 422.16738673976113], speed: 1, slow_radius: 1}}}
  go590: {compose: [to590, clear]}
  to590: {profile: {goto: {point: [671.89481467085625, 426.39741530997452], speed: 1, slow_radius: 1}}}
  go591: {compose: [to591, clear]}
  to591: {profile: {goto: {point: [669.20243569551405, 430.61061044034028], speed: 1, slow_radius: 1}}}
  go592: {compose: [to592, clear]}
  to592: {profile: {goto: {point: [666.48363775386861, 434.8068058011296], speed: 1, slow_radius: 1}}}
  go593: {compose: [to593, clear]}
  to593: {profile: {goto: {point: [663.73852817940735, 438.98583573373435], speed: 1, slow_radius: 1}}}
  go594: {compose: [to594, clear]}
  to594: {profile: {goto: {point: [660.96721534435608, 443.14753525720846], speed: 1, slow_radius: 1}}}
  go595: {compose: [to595, clear]}
  to595: {profile: {goto: {point: [658.16980865540029, 447.29174007478048], speed: 1, slow_radius: 1}}}
  go596: {compose: [to596, clear]}
  to596: {profile: {goto: {point: [655.34641854936547, 451.41828658034103], speed: 1, slow_radius: 1}}}
  go597: {compose: [to597, clear]}
  to597: {profile: {goto: {point: [652.49715648885967, 455.52701186489884], speed: 1, slow_radius: 1}}}
  go598: {compose: [to598, clear]}
  to598: {profile: {goto: {point: [649.62213495786955, 459.6177537230156], speed: 1, slow_radius: 1}}}
  go599: {compose: [to599, clear]}
  to599: {profile: {goto: {point: [646.72146745732243, 463.69035065920724], speed: 1, slow_radius: 1}}}
  go600: {compose: [to600, clear]}
  to600: {profile: {goto: {point: [643.79526850060495, 467.74464189431944], speed: 1, slow_radius: 1}}}
  go601: {compose: [to601, clear]}
  to601: {profile: {goto: {point: [640.84365360904087, 471.78046737187697], speed: 1, slow_radius: 1}}}
  go602: {compose: [to602, clear]}
  to602: {profile: {goto: {point: [637.86673930733252, 475.79766776440033], speed: 1, slow_radius: 1}}}
  go603: {compose: [to603, clear]}
  to603: {profile: {goto: {point: [634.86464311895907, 479.79608447969633], speed: 1, slow_radius: 1}}}
  go604: {compose: [to604, clear]}
  to604: {profile: {goto: {point: [631.83748356153785, 483.7755596671193], speed: 1, slow_radius: 1}}}
  go605: {compose: [to605, clear]}
  to605: {profile: {goto: {point: [628.78538014214428, 487.73593622380372], speed: 1, slow_radius: 1}}}
  go606: {compose: [to606, clear]}
  to606: {profile: {goto: {point: [625.70845335259605, 491.677057800863], speed: 1, slow_radius: 1}}}
  go607: {compose: [to607, clear]}
  to607: {profile: {goto: {point: [622.60682466469382, 495.59876880956665], speed: 1, slow_radius: 1}}}
  go608: {compose: [to608, clear]}
  to608: {profile: {goto: {point: [619.48061652542754, 499.50091442747868], speed: 1, slow_radius: 1}}}
  go609: {compose: [to609, clear]}
  to609: {profile: {goto: {point: [616.3299523521415, 503.38334060457163], speed: 1, slow_radius: 1}}}
  go610: {compose: [to610, clear]}
  to610: {profile: {goto: {point: [613.15495652766242, 507.24589406930789], speed: 1, slow_radius: 1}}}
  go611: {compose: [to611, clear]}
  to611: {profile: {goto: {point: [609.95575439538914, 511.08842233469045], speed: 1, slow_radius: 1}}}
  go612: {compose: [to612, clear]}
  to612: {profile: {goto: {point: [606.73247225434386, 514.91077370428263], speed: 1, slow_radius: 1}}}
  go613: {compose: [to613, clear]}
  to613: {profile: {goto: {point: [603.48523735418667, 518.71279727819729], speed: 1, slow_radius: 1}}}
  go614: {compose: [to614, clear]}
  to614: {profile: {goto: {point: [600.2141778901904, 522.49434295905451], speed: 1, slow_radius: 1}}}
  go615: {compose: [to615, clear]}
  to615: {profile: {goto: {point: [596.91942299818277, 526.25526145790479], speed: 1, slow_radius: 1}}}
  go616: {compose: [to616, clear]}
  to616: {profile: {goto: {point: [593.60110274944475, 529.99540430012621], speed: 1, slow_radius: 1}}}
  go617: {compose: [to617, clear]}
  to617: {profile: {goto: {point: [590.25934814557809, 533.71462383128335], speed: 1, slow_radius: 1}}}
  go618: {compose: [to618, clear]}
  to618: {profile: {goto: {point: [586.89429111333254, 537.41277322295753], speed: 1, slow_radius: 1}}}
  go619: {compose: [to619, clear]}
  to619: {profile: {goto: {point: [583.50606449939778, 541.08970647854301], speed: 1, slow_radius: 1}}}
  go620: {compose: [to620, clear]}
  to620: {profile: {goto: {point: [580.09480206515912, 544.74527843901058], speed: 1, slow_radius: 1}}}
  go621: {compose: [to621, clear]}
  to621: {profile: {goto: {point: [576.66063848141619, 548.3793447886386], speed: 1, slow_radius: 1}}}
  go622: {compose: [to622, clear]}
  to622: {profile: {goto: {point: [573.20370932306741, 551.99176206071002], speed: 1, slow_radius: 1}}}
  go623: {compose: [to623, clear]}
  to623: {profile: {goto: {point: [569.72415106375604, 555.58238764317719], speed: 1, slow_radius: 1}}}
  go624: {compose: [to624, clear]}
  to624: {profile: {goto: {point: [566.22210107048522, 559.1510797842891], speed: 1, slow_radius: 1}}}
  go625: {compose: [to625, clear]}
  to625: {profile: {goto: {point: [562.69769759819144, 562.69769759819133], speed: 1, slow_radius: 1}}}
  go626: {compose: [to626, clear]}
  to626: {profile: {goto: {point: [559.15107978428921, 566.222101070485], speed: 1, slow_radius: 1}}}
  go627: {compose: [to627, clear]}
  to627: {profile: {goto: {point: [555.58238764317707, 569.72415106375615], speed: 1, slow_radius: 1}}}
  go628: {compose: [to628, clear]}
  to628: {profile: {goto: {point: [551.99176206071047, 573.20370932306707], speed: 1, slow_radius: 1}}}
  go629: {compose: [to629, clear]}
  to629: {profile: {goto: {point: [548.3793447886386, 576.66063848141619], speed: 1, slow_radius: 1}}}
  go630: {compose: [to630, clear]}
  to630: {profile: {goto: {point: [544.74527843901046, 580.09480206515912], speed: 1, slow_radius: 1}}}
  go631: {compose: [to631, clear]}
  to631: {profile: {goto: {point: [541.08970647854312, 583.50606449939767], speed: 1, slow_radius: 1}}}
  go632: {compose: [to632, clear]}
  to632: {profile: {goto: {point: [537.41277322295753, 586.89429111333266], speed: 1, slow_radius: 1}}}
  go633: {compose: [to633, clear]}
  to633: {profile: {goto: {point: [533.71462383128357, 590.25934814557797], speed: 1, slow_radius: 1}}}
  go634: {compose: [to634, clear]}
  to634: {profile: {goto: {point: [529.99540430012632, 593.60110274944464], speed: 1, slow_radius: 1}}}
  go635: {compose: [to635, clear]}
  to635: {profile: {goto: {point: [526.25526145790491, 596.91942299818265], speed: 1, slow_radius: 1}}}
  go636: {compose: [to636, clear]}
  to636: {profile: {goto: {point: [522.49434295905439, 600.2141778901904], speed: 1, slow_radius: 1}}}
  go637: {compose: [to637, clear]}
  to637: {profile: {goto: {point: [518.71279727819774, 603.48523735418621], speed: 1, slow_radius: 1}}}
  go638: {compose: [to638, clear]}
  to638: {profile: {goto: {point: [514.91077370428263, 606.73247225434386], speed: 1, slow_radius: 1}}}
  go639: {compose: [to639, clear]}
  to639: {profile: {goto: {point: [511.08842233469062, 609.95575439538891], speed: 1, slow_radius: 1}}}
  go640: {compose: [to640, clear]}
  to640: {profile: {goto: {point: [507.24589406930784, 613.15495652766253], speed: 1, slow_radius: 1}}}
  go641: {compose: [to641, clear]}
  to641: {profile: {goto: {point: [503.38334060457191, 616.32995235214128], speed: 1, slow_radius: 1}}}
  go642: {compose: [to642, clear]}
  to642: {profile: {goto: {point: [499.50091442747913, 619.48061652542708], speed: 1, slow_radius: 1}}}
  go643: {compose: [to643, clear]}
  to643: {profile: {goto: {point: [495.59876880956682, 622.6068246646937], speed: 1, slow_radius: 1}}}
  go644: {compose: [to644, clear]}
  to644: {profile: {goto: {point: [491.67705780086357, 625.70845335259571], speed: 1, slow_radius: 1}}}
  go645: {compose: [to645, clear]}
  to645: {profile: {goto: {point: [487.73593622380361, 628.78538014214439], speed: 1, slow_radius: 1}}}
  go646: {compose: [to646, clear]}
  to646: {profile: {goto: {point: [483.77555966711986, 631.8374835615374], speed: 1, slow_radius: 1}}}
  go647: {compose: [to647, clear]}
  to647: {profile: {goto: {point: [479.79608447969622, 634.86464311895918], speed: 1, slow_radius: 1}}}
  go648: {compose: [to648, clear]}
  to648: {profile: {goto: {point: [475.7976677644005, 637.86673930733241], speed: 1, slow_radius: 1}}}
  go649: {compose: [to649, clear]}
  to649: {profile: {goto: {point: [471.78046737187691, 640.84365360904098], speed: 1, slow_radius: 1}}}
  go650: {compose: [to650, clear]}
  to650: {profile: {goto: {point: [467.74464189431967, 643.79526850060483], speed: 1, slow_radius: 1}}}
  go651: {compose: [to651, clear]}
  to651: {profile: {goto: {point: [463.69035065920752, 646.72146745732232], speed: 1, slow_radius: 1}}}
  go652: {compose: [to652, clear]}
  to652: {profile: {goto: {point: [459.61775372301577, 649.62213495786943], speed: 1, slow_radius: 1}}}
  go653: {compose: [to653, clear]}
  to653: {profile: {goto: {point: [455.52701186489872, 652.49715648885979], speed: 1, slow_radius: 1}}}
  go654: {compose: [to654, clear]}
  to654: {profile: {goto: {point: [451.41828658034098, 655.34641854936558], speed: 1, slow_radius: 1}}}
  go655: {compose: [to655, clear]}
  to655: {profile: {goto: {point: [447.29174007478105, 658.16980865539983], speed: 1, slow_radius: 1}}}
  go656: {compose: [to656, clear]}
  to656: {profile: {goto: {point: [443.14753525720897, 660.96721534435574], speed: 1, slow_radius: 1}}}
  go657: {compose: [to657, clear]}
  to657: {profile: {goto: {point: [438.98583573373452, 663.73852817940724], speed: 1, slow_radius: 1}}}
  go658: {compose: [to658, clear]}
  to658: {profile: {goto: {point: [434.80680580112949, 666.48363775386872], speed: 1, slow_radius: 1}}}
  go659: {compose: [to659, clear]}
  to659: {profile: {goto: {point: [430.61061044034045, 669.20243569551394], speed: 1, slow_radius: 1}}}
  go660: {compose: [to660, clear]}
  to660: {profile: {goto: {point: [426.3974153099748, 671.89481467085614], speed: 1, slow_radius: 1}}}
  go661: {compose: [to661, clear]}
  to661: {profile: {goto: {point: [422.1673867397613, 674.56066838938364], speed: 1, slow_radius: 1}}}
  go662: {compose: [to662, clear]}
  to662: {profile: {goto: {point: [417.92069172398635, 677.1998916077556], speed: 1, slow_radius: 1}}}
  go663: {compose: [to663, clear]}
  to663: {profile: {goto: {point: [413.65749791489702, 679.81238013395887], speed: 1, slow_radius: 1}}}
  go664: {compose: [to664, clear]}
  to664: {profile: {goto: {point: [409.37797361608381, 682.39803083142033], speed: 1, slow_radius: 1}}}
  go665: {compose: [to665, clear]}
  to665: {profile: {goto: {point: [405.08228777584077, 684.9567416230766], speed: 1, slow_radius: 1}}}
  go666: {compose: [to666, clear]}
  to666: {profile: {goto: {point: [400.77060998048842, 687.48841149540726], speed: 1, slow_radius: 1}}}
  go667: {compose: [to667, clear]}
  to667: {profile: {goto: {point: [396.44311044768318, 689.99294050242088], speed: 1, slow_radius: 1}}}
  go668: {compose: [to668, clear]}
  to668: {profile: {goto: {point: [392.0999600196962, 692.47022976960079], speed: 1, slow_radius: 1}}}
  go669: {compose: [to669, clear]}
  to669: {profile: {goto: {point: [387.74133015667093, 694.92018149780824], speed: 1, slow_radius: 1}}}
  go670: {compose: [to670, clear]}
  to670: {profile: {goto: {point: [383.36739292984993, 697.34269896714432], speed: 1, slow_radius: 1}}}
  go671: {compose: [to671, clear]}
  to671: {profile: {goto: {point: [378.97832101478684, 699.73768654076673], speed: 1, slow_radius: 1}}}
  go672: {compose: [to672, clear]}
  to672: {profile: {goto: {point: [374.57428768452428, 702.10504966866779], speed: 1, slow_radius: 1}}}
  go673: {compose: [to673, clear]}
  to673: {profile: {goto: {point: [370.15546680275844, 704.44469489140397], speed: 1, slow_radius: 1}}}
  go674: {compose: [to674, clear]}
  to674: {profile: {goto: {point: [365.72203281697091, 706.75652984378826], speed: 1, slow_radius: 1}}}
  go675: {compose: [to675, clear]}
  to675: {profile: {goto: {point: [361.2741607515436, 709.04046325853574], speed: 1, slow_radius: 1}}}
  go676: {compose: [to676, clear]}
  to676: {profile: {goto: {point: [356.81202620085026, 711.29640496986542], speed: 1, slow_radius: 1}}}
  go677: {compose: [to677, clear]}
  to677: {profile: {goto: {point: [352.33580532232321, 713.52426591706126], speed: 1, slow_radius: 1}}}
  go678: {compose: [to678, clear]}
  to678: {profile: {goto: {point: [347.84567482949751, 715.7239581479879], speed: 1, slow_radius: 1}}}
  go679: {compose: [to679, clear]}
  to679: {profile: {goto: {point: [343.34181198503609, 717.89539482256282], speed: 1, slow_radius: 1}}}
  go680: {compose: [to680, clear]}
  to680: {profile: {goto: {point: [338.82439459373347, 720.03849021618362], speed: 1, slow_radius: 1}}}
  go681: {compose: [to681, clear]}
  to681: {profile: {goto: {point: [334.29360099549268, 722.15315972311407], speed: 1, slow_radius: 1}}}
  go682: {compose: [to682, clear]}
  to682: {profile: {goto: {point: [329.74961005828624, 724.23931985982324], speed: 1, slow_radius: 1}}}
  go683: {compose: [to683, clear]}
  to683: {profile: {goto: {point: [325.19260117109644, 726.29688826828067], speed: 1, slow_radius: 1}}}
  go684: {compose: [to684, clear]}
  to684: {profile: {goto: {point: [320.62275423683195, 728.32578371920852], speed: 1, slow_radius: 1}}}
  go685: {compose: [to685, clear]}
  to685: {profile: {goto: {point: [316.04024966522434, 730.32592611528855], speed: 1, slow_radius: 1}}}
  go686: {compose: [to686, clear]}
  to686: {profile: {goto: {point: [311.4452683657068, 732.29723649432412], speed: 1, slow_radius: 1}}}
  go687: {compose: [to687, clear]}
  to687: {profile: {goto: {point: [306.83799174027462, 734.23963703235631], speed: 1, slow_radius: 1}}}
  go688: {compose: [to688, clear]}
  to688: {profile: {goto: {point: [302.21860167631866, 736.15305104673837], speed: 1, slow_radius: 1}}}
  go689: {compose: [to689, clear]}
  to689: {profile: {goto: {point: [297.58728053945032, 738.0374029991608], speed: 1, slow_radius: 1}}}
  go690: {compose: [to690, clear]}
  to690: {profile: {goto: {point: [292.94421116629661, 739.89261849863544], speed: 1, slow_radius: 1}}}
  go691: {compose: [to691, clear]}
  to691: {profile: {goto: {point: [288.28957685728756, 741.7186243044307], speed: 1, slow_radius: 1}}}
  go692: {compose: [to692, clear]}
  to692: {profile: {goto: {point: [283.62356136941503, 743.51534832896402], speed: 1, slow_radius: 1}}}
  go693: {compose: [to693, clear]}
  to693: {profile: {goto: {point: [278.94634890898095, 745.28271964064766], speed: 1, slow_radius: 1}}}
  go694: {compose: [to694, clear]}
  to694: {profile: {goto: {point: [274.25812412432333, 747.02066846668868], speed: 1, slow_radius: 1}}}
  go695: {compose: [to695, clear]}
  to695: {profile: {goto: {point: [269.55907209853166, 748.72912619584247], speed: 1, slow_radius: 1}}}
  go696: {compose: [to696, clear]}
  to696: {profile: {goto: {point: [264.84937834213264, 750.40802538112359], speed: 1, slow_radius: 1}}}
  go697: {compose: [to697, clear]}
  to697: {profile: {goto: {point: [260.12922878577075, 752.05729974246731], speed: 1, slow_radius: 1}}}
  go698: {compose: [to698, clear]}
  to698: {profile: {goto: {point: [255.39880977286967, 753.67688416934527], speed: 1, slow_radius: 1}}}
  go699: {compose: [to699, clear]}
  to699: {profile: {goto: {point: [250.65830805227156, 755.26671472333783], speed: 1, slow_radius: 1}}}
  go700: {compose: [to700, clear]}
  to700: {profile: {goto: {point: [245.90791077086661, 756.82672864065705], speed: 1, slow_radius: 1}}}
  go701: {compose: [to701, clear]}
  to701: {profile: {goto: {point: [241.14780546620628, 758.35686433462445], speed: 1, slow_radius: 1}}}
  go702: {compose: [to702, clear]}
  to702: {profile: {goto: {point: [236.37818005909796, 759.85706139810259], speed: 1, slow_radius: 1}}}
  go703: {compose: [to703, clear]}
  to703: {profile: {goto: {point: [231.59922284618517, 761.32726060588038], speed: 1, slow_radius: 1}}}
  go704: {compose: [to704, clear]}
  to704: {profile: {goto: {point: [226.81112249251581, 762.76740391701071], speed: 1, slow_radius: 1}}}
  go705: {compose: [to705, clear]}
  to705: {profile: {goto: {point: [222.01406802409264, 764.17743447710143], speed: 1, slow_radius: 1}}}
  go706: {compose: [to706, clear]}
  to706: {profile: {goto: {point: [217.20824882041282, 765.55729662056046], speed: 1, slow_radius: 1}}}
  go707: {compose: [to707, clear]}
  to707: {profile: {goto: {point: [212.39385460699035, 766.9069358727927], speed: 1, slow_radius: 1}}}
  go708: {compose: [to708, clear]}
  to708: {profile: {goto: {point: [207.57107544786382, 768.22629895235195], speed: 1, slow_radius: 1}}}
  go709: {compose: [to709, clear]}
  to709: {profile: {goto: {point: [202.74010173809796, 769.51533377304236], speed: 1, slow_radius: 1}}}
  go710: {compose: [to710, clear]}
  to710: {profile: {goto: {point: [197.90112419626209, 770.77398944597678], speed: 1, slow_radius: 1}}}
  go711: {compose: [to711, clear]}
  to711: {profile: {goto: {point: [193.05433385690398, 772.00221628158442], speed: 1, slow_radius: 1}}}
  go712: {compose: [to712, clear]}
  to712: {profile: {goto: {point: [188.1999220630058, 773.19996579157305], speed: 1, slow_radius: 1}}}
  go713: {compose: [to713, clear]}
  to713: {profile: {goto: {point: [183.3380804584358, 774.36719069084234], speed: 1, slow_radius: 1}}}
  go714: {compose: [to714, clear]}
  to714: {profile: {goto: {point: [178.4690009803744, 775.50384489935209], speed: 1, slow_radius: 1}}}
  go715: {compose: [to715, clear]}
  to715: {profile: {goto: {point: [173.59287585174144, 776.60988354394067], speed: 1, slow_radius: 1}}}
  go716: {compose: [to716, clear]}
  to716: {profile: {goto: {point: [168.7098975736092, 777.68526296009588], speed: 1, slow_radius: 1}}}
  go717: {compose: [to717, clear]}
  to717: {profile: {goto: {point: [163.82025891759835, 778.72994069367985], speed: 1, slow_radius: 1}}}
  go718: {compose: [to718, clear]}
  to718: {profile: {goto: {point: [158.92415291826995, 779.74387550260474], speed: 1, slow_radius: 1}}}
  go719: {compose: [to719, clear]}
  to719: {profile: {goto: {point: [154.02177286550611, 780.72702735846008], speed: 1, slow_radius: 1}}}
  go720: {compose: [to720, clear]}
  to720: {profile: {goto: {point: [149.11331229687772, 781.67935744809392], speed: 1, slow_radius: 1}}}
  go721: {compose: [to721, clear]}
  to721: {profile: {goto: {point: [144.19896499000274, 782.60082817514524], speed: 1, slow_radius: 1}}}
  go722: {compose: [to722, clear]}
  to722: {profile: {goto: {point: [139.27892495489812, 783.49140316152739], speed: 1, slow_radius: 1}}}
  go723: {compose: [to723, clear]}
  to723: {profile: {goto: {point: [134.3533864263193, 784.35104724886503], speed: 1, slow_radius: 1}}}
  go724: {compose: [to724, clear]}
  to724: {profile: {goto: {point: [129.42254385609425, 785.17972649988144], speed: 1, slow_radius: 1}}}
  go725: {compose: [to725, clear]}
  to725: {profile: {goto: {point: [124.48659190544531, 785.97740819973842], speed: 1, slow_radius: 1}}}
  go726: {compose: [to726, clear]}
  to726: {profile: {goto: {point: [119.54572543730245, 786.7440608573288], speed: 1, slow_radius: 1}}}
  go727: {compose: [to727, clear]}
  to727: {profile: {goto: {point: [114.60013950861511, 787.47965420651792], speed: 1, slow_radius: 1}}}
  go728: {compose: [to728, clear]}
  to728: {profile: {goto: {point: [109.6500293626468, 788.18415920734026], speed: 1, slow_radius: 1}}}
  go729: {compose: [to729, clear]}
  to729: {profile: {goto: {point: [104.6955904212702, 788.85754804714441], speed: 1, slow_radius: 1}}}
  go730: {compose: [to730, clear]}
  to730: {profile: {goto: {point: [99.737018277249945, 789.4997941416924], speed: 1, slow_radius: 1}}}
  go731: {compose: [to731, clear]}
  to731: {profile: {goto: {point: [94.774508686526602, 790.1108721362076], speed: 1, slow_radius: 1}}}
  go732: {compose: [to732, clear]}
  to732: {profile: {goto: {point: [89.808257560480271, 790.69075790637748], speed: 1, slow_radius: 1}}}
  go733: {compose: [to733, clear]}
  to733: {profile: {goto: {point: [84.838460958201836, 791.23942855930454], speed: 1, slow_radius: 1}}}
  go734: {compose: [to734, clear]}
  to734: {profile: {goto: {point: [79.865315078750783, 791.75686243441112], speed: 1, slow_radius: 1}}}
  go735: {compose: [to735, clear]}
  to735: {profile: {goto: {point: [74.889016253412436, 792.24303910429364], speed: 1, slow_radius: 1}}}
  go736: {compose: [to736, clear]}
  to736: {profile: {goto: {point: [69.909760937942238, 792.6979393755297], speed: 1, slow_radius: 1}}}
  go737: {compose: [to737, clear]}
  to737: {profile: {goto: {point: [64.92774570481491, 793.1215452894354], speed: 1, slow_radius: 1}}}
  go738: {compose: [to738, clear]}
  to738: {profile: {goto: {point: [59.943167235461949, 793.51384012277481], speed: 1, slow_radius: 1}}}
  go739: {compose: [to739, clear]}
  to739: {profile: {goto: {point: [54.956222312505673, 793.87480838841941], speed: 1, slow_radius: 1}}}
  go740: {compose: [to740, clear]}
  to740: {profile: {goto: {point: [49.967107811992641, 794.20443583596023], speed: 1, slow_radius: 1}}}
  go741: {compose: [to741, clear]}
  to741: {profile: {goto: {point: [44.976020695619866, 794.5027094522701], speed: 1, slow_radius: 1}}}
  go742: {compose: [to742, clear]}
  to742: {profile: {goto: {point: [39.983158002961311, 794.76961746201732], speed: 1, slow_radius: 1}}}
  go743: {compose: [to743, clear]}
  to743: {profile: {goto: {point: [34.988716843687641, 795.00514932813076], speed: 1, slow_radius: 1}}}
  go744: {compose: [to744, clear]}
  to744: {profile: {goto: {point: [29.99289438978326, 795.20929575221544], speed: 1, slow_radius: 1}}}
  go745: {compose: [to745, clear]}
  to745: {profile: {goto: {point: [24.995887867763724, 795.38204867492038], speed: 1, slow_radius: 1}}}
  go746: {compose: [to746, clear]}
  to746: {profile: {goto: {point: [19.99789455089169, 795.52340127625564], speed: 1, slow_radius: 1}}}
  go747: {compose: [to747, clear]}
  to747: {profile: {goto: {point: [14.999111751384667, 795.63334797586299], speed: 1, slow_radius: 1}}}
  go748: {compose: [to748, clear]}
  to748: {profile: {goto: {point: [9.9997368126268817, 795.71188443323467], speed: 1, slow_radius: 1}}}
  go749: {compose: [to749, clear]}
  to749: {profile: {goto: {point: [4.9999671013834375, 795.75900754788586], speed: 1, slow_radius: 1}}}
  go750: {compose: [to750, clear]}
  to750: {profile: {goto: {point: [1.4618144371947658e-13, 795.77471545947674], speed: 1, slow_radius: 1}}}
  go751: {compose: [to751, clear]}
  to751: {profile: {goto: {point: [-4.9999671013831453, 795.75900754788586], speed: 1, slow_radius: 1}}}
  go752: {compose: [to752, clear]}
  to752: {profile: {goto: {point: [-9.9997368126272974, 795.71188443323467], speed: 1, slow_radius: 1}}}
  go753: {compose: [to753, clear]}
  to753: {profile: {goto: {point: [-14.999111751383669, 795.63334797586299], speed: 1, slow_radius: 1}}}
  go754: {compose: [to754, clear]}
  to754: {profile: {goto: {point: [-19.997894550891399, 795.52340127625564], speed: 1, slow_radius: 1}}}
  go755: {compose: [to755, clear]}
  to755: {profile: {goto: {point: [-24.995887867763429, 795.38204867492038], speed: 1, slow_radius: 1}}}
  go756: {compose: [to756, clear]}
  to756: {profile: {goto: {point: [-29.992894389782965, 795.20929575221544], speed: 1, slow_radius: 1}}}
  go757: {compose: [to757, clear]}
  to757: {profile: {goto: {point: [-34.988716843687342, 795.00514932813076], speed: 1, slow_radius: 1}}}
  go758: {compose: [to758, clear]}
  to758: {profile: {goto: {point: [-39.983158002961019, 794.76961746201744], speed: 1, slow_radius: 1}}}
  go759: {compose: [to759, clear]}
  to759: {profile: {goto: {point: [-44.976020695619567, 794.5027094522701], speed: 1, slow_radius: 1}}}
  go760: {compose: [to760, clear]}
  to760: {profile: {goto: {point: [-49.967107811992342, 794.20443583596023], speed: 1, slow_radius: 1}}}
  go761: {compose: [to761, clear]}
  to761: {profile: {goto: {point: [-54.956222312505389, 793.87480838841941], speed: 1, slow_radius: 1}}}
  go762: {compose: [to762, clear]}
  to762: {profile: {goto: {point: [-59.943167235461658, 793.51384012277481], speed: 1, slow_radius: 1}}}
  go763: {compose: [to763, clear]}
  to763: {profile: {goto: {point: [-64.927745704815308, 793.1215452894354], speed: 1, slow_radius: 1}}}
  go764: {compose: [to764, clear]}
  to764: {profile: {goto: {point: [-69.909760937941954, 792.6979393755297], speed: 1, slow_radius: 1}}}
  go765: {compose: [to765, clear]}
  to765: {profile: {goto: {point: [-74.889016253411441, 792.24303910429376], speed: 1, slow_radius: 1}}}
  go766: {compose: [to766, clear]}
  to766: {profile: {goto: {point: [-79.865315078750498, 791.75686243441112], speed: 1, slow_radius: 1}}}
  go767: {compose: [to767, clear]}
  to767: {profile: {goto: {point: [-84.838460958201551, 791.23942855930454], speed: 1, slow_radius: 1}}}
  go768: {compose: [to768, clear]}
  to768: {profile: {goto: {point: [-89.808257560479987, 790.69075790637748], speed: 1, slow_radius: 1}}}
  go769: {compose: [to769, clear]}
  to769: {profile: {goto: {point: [-94.774508686526303, 790.1108721362076], speed: 1, slow_radius: 1}}}
  go770: {compose: [to770, clear]}
  to770: {profile: {goto: {point: [-99.737018277250343, 789.4997941416924], speed: 1, slow_radius: 1}}}
  go771: {compose: [to771, clear]}
  to771: {profile: {goto: {point: [-104.69559042126923, 788.85754804714452], speed: 1, slow_radius: 1}}}
  go772: {compose: [to772, clear]}
  to772: {profile: {goto: {point: [-109.65002936264652, 788.18415920734026], speed: 1, slow_radius: 1}}}
  go773: {compose: [to773, clear]}
  to773: {profile: {goto: {point: [-114.6001395086148, 787.47965420651803], speed: 1, slow_radius: 1}}}
  go774: {compose: [to774, clear]}
  to774: {profile: {goto: {point: [-119.54572543730288, 786.74406085732869], speed: 1, slow_radius: 1}}}
  go775: {compose: [to775, clear]}
  to775: {profile: {goto: {point: [-124.48659190544502, 785.97740819973853], speed: 1, slow_radius: 1}}}
  go776: {compose: [to776, clear]}
  to776: {profile: {goto: {point: [-129.42254385609397, 785.17972649988144], speed: 1, slow_radius: 1}}}
  go777: {compose: [to777, clear]}
  to777: {profile: {goto: {point: [-134.35338642631834, 784.35104724886514], speed: 1, slow_radius: 1}}}
  go778: {compose: [to778, clear]}
  to778: {profile: {goto: {point: [-139.27892495489783, 783.49140316152739], speed: 1, slow_radius: 1}}}
  go779: {compose: [to779, clear]}
  to779: {profile: {goto: {point: [-144.19896499000245, 782.60082817514524], speed: 1, slow_radius: 1}}}
  go780: {compose: [to780, clear]}
  to780: {profile: {goto: {point: [-149.11331229687744, 781.67935744809392], speed: 1, slow_radius: 1}}}
  go781: {compose: [to781, clear]}
  to781: {profile: {goto: {point: [-154.02177286550651, 780.72702735845996], speed: 1, slow_radius: 1}}}
  go782: {compose: [to782, clear]}
  to782: {profile: {goto: {point: [-158.92415291826967, 779.74387550260485], speed: 1, slow_radius: 1}}}
  go783: {compose: [to783, clear]}
  to783: {profile: {goto: {point: [-163.82025891759739, 778.72994069368019], speed: 1, slow_radius: 1}}}
  go784: {compose: [to784, clear]}
  to784: {profile: {goto: {point: [-168.70989757360891, 777.68526296009588], speed: 1, slow_radius: 1}}}
  go785: {compose: [to785, clear]}
  to785: {profile: {goto: {point: [-173.59287585174187, 776.60988354394055], speed: 1, slow_radius: 1}}}
  go786: {compose: [to786, clear]}
  to786: {profile: {goto: {point: [-178.46900098037412, 775.50384489935209], speed: 1, slow_radius: 1}}}
  go787: {compose: [to787, clear]}
  to787: {profile: {goto: {point: [-183.33808045843551, 774.36719069084234], speed: 1, slow_radius: 1}}}
  go788: {compose: [to788, clear]}
  to788: {profile: {goto: {point: [-188.19992206300549, 773.19996579157305], speed: 1, slow_radius: 1}}}
  go789: {compose: [to789, clear]}
  to789: {profile: {goto: {point: [-193.05433385690301, 772.00221628158465], speed: 1, slow_radius: 1}}}
  go790: {compose: [to790, clear]}
  to790: {profile: {goto: {point: [-197.9011241962618, 770.77398944597689], speed: 1, slow_radius: 1}}}
  go791: {compose: [to791, clear]}
  to791: {profile: {goto: {point: [-202.74010173809765, 769.51533377304247], speed: 1, slow_radius: 1}}}
  go792: {compose: [to792, clear]}
  to792: {profile: {goto: {point: [-207.57107544786427, 768.22629895235173], speed: 1, slow_radius: 1}}}
  go793: {compose: [to793, clear]}
  to793: {profile: {goto: {point: [-212.39385460699009, 766.90693587279281], speed: 1, slow_radius: 1}}}
  go794: {compose: [to794, clear]}
  to794: {profile: {goto: {point: [-217.20824882041251, 765.55729662056058], speed: 1, slow_radius: 1}}}
  go795: {compose: [to795, clear]}
  to795: {profile: {goto: {point: [-222.01406802409167, 764.17743447710177], speed: 1, slow_radius: 1}}}
  go796: {compose: [to796, clear]}
  to796: {profile: {goto: {point: [-226.81112249251555, 762.76740391701071], speed: 1, slow_radius: 1}}}
  go797: {compose: [to797, clear]}
  to797: {profile: {goto: {point: [-231.59922284618492, 761.3272606058805], speed: 1, slow_radius: 1}}}
  go798: {compose: [to798, clear]}
  to798: {profile: {goto: {point: [-236.3781800590977, 759.8570613981027], speed: 1, slow_radius: 1}}}
  go799: {compose: [to799, clear]}
  to799: {profile: {goto: {point: [-241.14780546620599, 758.35686433462456], speed: 1, slow_radius: 1}}}
  go800: {compose: [to800, clear]}
  to800: {profile: {goto: {point: [-245.90791077086635, 756.82672864065705], speed: 1, slow_radius: 1}}}
  go801: {compose: [to801, clear]}
  to801: {profile: {goto: {point: [-250.6583080522706, 755.26671472333817], speed: 1, slow_radius: 1}}}
  go802: {compose: [to802, clear]}
  to802: {profile: {goto: {point: [-255.39880977286941, 753.67688416934539], speed: 1, slow_radius: 1}}}
  go803: {compose: [to803, clear]}
  to803: {profile: {goto: {point: [-260.12922878577115, 752.05729974246719], speed: 1, slow_radius: 1}}}
  go804: {compose: [to804, clear]}
  to804: {profile: {goto: {point: [-264.84937834213235, 750.40802538112371], speed: 1, slow_radius: 1}}}
  go805: {compose: [to805, clear]}
  to805: {profile: {goto: {point: [-269.55907209853137, 748.72912619584247], speed: 1, slow_radius: 1}}}
  go806: {compose: [to806, clear]}
  to806: {profile: {goto: {point: [-274.25812412432305, 747.02066846668879], speed: 1, slow_radius: 1}}}
  go807: {compose: [to807, clear]}
  to807: {profile: {goto: {point: [-278.94634890898004, 745.282719640648], speed: 1, slow_radius: 1}}}
  go808: {compose: [to808, clear]}
  to808: {profile: {goto: {point: [-283.6235613694148, 743.51534832896425], speed: 1, slow_radius: 1}}}
  go809: {compose: [to809, clear]}
  to809: {profile: {goto: {point: [-288.28957685728733, 741.71862430443082], speed: 1, slow_radius: 1}}}
  go810: {compose: [to810, clear]}
  to810: {profile: {goto: {point: [-292.94421116629633, 739.89261849863556], speed: 1, slow_radius: 1}}}
  go811: {compose: [to811, clear]}
  to811: {profile: {goto: {point: [-297.58728053945003, 738.03740299916092], speed: 1, slow_radius: 1}}}
  go812: {compose: [to812, clear]}
  to812: {profile: {goto: {point: [-302.21860167631837, 736.15305104673848], speed: 1, slow_radius: 1}}}
  go813: {compose: [to813, clear]}
  to813: {profile: {goto: {point: [-306.83799174027371, 734.23963703235665], speed: 1, slow_radius: 1}}}
  go814: {compose: [to814, clear]}
  to814: {profile: {goto: {point: [-311.44526836570719, 732.29723649432401], speed: 1, slow_radius: 1}}}
  go815: {compose: [to815, clear]}
  to815: {profile: {goto: {point: [-316.040249665224, 730.32592611528855], speed: 1, slow_radius: 1}}}
  go816: {compose: [to816, clear]}
  to816: {profile: {goto: {point: [-320.62275423683172, 728.32578371920852], speed: 1, slow_radius: 1}}}
  go817: {compose: [to817, clear]}
  to817: {profile: {goto: {point: [-325.19260117109616, 726.29688826828078], speed: 1, slow_radius: 1}}}
  go818: {compose: [to818, clear]}
  to818: {profile: {goto: {point: [-329.74961005828595, 724.23931985982335], speed: 1, slow_radius: 1}}}
  go819: {compose: [to819, clear]}
  to819: {profile: {goto: {point: [-334.29360099549177, 722.15315972311441], speed: 1, slow_radius: 1}}}
  go820: {compose: [to820, clear]}
  to820: {profile: {goto: {point: [-338.82439459373325, 720.03849021618373], speed: 1, slow_radius: 1}}}
  go821: {compose: [to821, clear]}
  to821: {profile: {goto: {point: [-343.3418119850358, 717.89539482256293], speed: 1, slow_radius: 1}}}
  go822: {compose: [to822, clear]}
  to822: {profile: {goto: {point: [-347.84567482949723, 715.7239581479879], speed: 1, slow_radius: 1}}}
  go823: {compose: [to823, clear]}
  to823: {profile: {goto: {point: [-352.33580532232293, 713.52426591706137], speed: 1, slow_radius: 1}}}
  go824: {compose: [to824, clear]}
  to824: {profile: {goto: {point: [-356.81202620084997, 711.29640496986565], speed: 1, slow_radius: 1}}}
  go825: {compose: [to825, clear]}
  to825: {profile: {goto: {point: [-361.27416075154338, 709.04046325853596], speed: 1, slow_radius: 1}}}
  go826: {compose: [to826, clear]}
  to826: {profile: {goto: {point: [-365.72203281697068, 706.75652984378837], speed: 1, slow_radius: 1}}}
  go827: {compose: [to827, clear]}
  to827: {profile: {goto: {point: [-370.15546680275821, 704.44469489140408], speed: 1, slow_radius: 1}}}
  go828: {compose: [to828, clear]}
  to828: {profile: {goto: {point: [-374.57428768452399, 702.1050496686679], speed: 1, slow_radius: 1}}}
  go829: {compose: [to829, clear]}
  to829: {profile: {goto: {point: [-378.97832101478656, 699.73768654076684], speed: 1, slow_radius: 1}}}
  go830: {compose: [to830, clear]}
  to830: {profile: {goto: {point: [-383.3673929298497, 697.34269896714443], speed: 1, slow_radius: 1}}}
  go831: {compose: [to831, clear]}
  to831: {profile: {goto: {point: [-387.74133015667007, 694.92018149780858], speed: 1, slow_radius: 1}}}
  go832: {compose: [to832, clear]}
  to832: {profile: {goto: {point: [-392.0999600196966, 692.47022976960068], speed: 1, slow_radius: 1}}}
  go833: {compose: [to833, clear]}
  to833: {profile: {goto: {point: [-396.4431104476829, 689.99294050242099], speed: 1, slow_radius: 1}}}
  go834: {compose: [to834, clear]}
  to834: {profile: {goto: {point: [-400.77060998048813, 687.48841149540738], speed: 1, slow_radius: 1}}}
  go835: {compose: [to835, clear]}
  to835: {profile: {goto: {point: [-405.0822877758406, 684.95674162307671], speed: 1, slow_radius: 1}}}
  go836: {compose: [to836, clear]}
  to836: {profile: {goto: {point: [-409.37797361608415, 682.39803083142021], speed: 1, slow_radius: 1}}}
  go837: {compose: [to837, clear]}
  to837: {profile: {goto: {point: [-413.65749791489611, 679.81238013395932], speed: 1, slow_radius: 1}}}
  go838: {compose: [to838, clear]}
  to838: {profile: {goto: {point: [-417.92069172398607, 677.19989160775572], speed: 1, slow_radius: 1}}}
  go839: {compose: [to839, clear]}
  to839: {profile: {goto: {point: [-422.16738673976107, 674.56066838938375], speed: 1, slow_radius: 1}}}
  go840: {compose: [to840, clear]}
  to840: {profile: {goto: {point: [-426.39741530997452, 671.89481467085625], speed: 1, slow_radius: 1}}}
  go841: {compose: [to841, clear]}
  to841: {profile: {goto: {point: [-430.61061044034028, 669.20243569551417], speed: 1, slow_radius: 1}}}
  go842: {compose: [to842, clear]}
  to842: {profile: {goto: {point: [-434.80680580112926, 666.48363775386883], speed: 1, slow_radius: 1}}}
  go843: {compose: [to843, clear]}
  to843: {profile: {goto: {point: [-438.98583573373435, 663.73852817940735], speed: 1, slow_radius: 1}}}
  go844: {compose: [to844, clear]}
  to844: {profile: {goto: {point: [-443.14753525720874, 660.96721534435585], speed: 1, slow_radius: 1}}}
  go845: {compose: [to845, clear]}
  to845: {profile: {goto: {point: [-447.29174007478076, 658.16980865540006], speed: 1, slow_radius: 1}}}
  go846: {compose: [to846, clear]}
  to846: {profile: {goto: {point: [-451.4182865803408, 655.34641854936581], speed: 1, slow_radius: 1}}}
  go847: {compose: [to847, clear]}
  to847: {profile: {goto: {point: [-455.52701186489912, 652.49715648885956], speed: 1, slow_radius: 1}}}
  go848: {compose: [to848, clear]}
  to848: {profile: {goto: {point: [-459.61775372301548, 649.62213495786966], speed: 1, slow_radius: 1}}}
  go849: {compose: [to849, clear]}
  to849: {profile: {goto: {point: [-463.69035065920667, 646.72146745732289], speed: 1, slow_radius: 1}}}
  go850: {compose: [to850, clear]}
  to850: {profile: {goto: {point: [-467.74464189431939, 643.79526850060495], speed: 1, slow_radius: 1}}}
  go851: {compose: [to851, clear]}
  to851: {profile: {goto: {point: [-471.78046737187725, 640.84365360904076], speed: 1, slow_radius: 1}}}
  go852: {compose: [to852, clear]}
  to852: {profile: {goto: {point: [-475.79766776440033, 637.86673930733252], speed: 1, slow_radius: 1}}}
  go853: {compose: [to853, clear]}
  to853: {profile: {goto: {point: [-479.79608447969605, 634.86464311895929], speed: 1, slow_radius: 1}}}
  go854: {compose: [to854, clear]}
  to854: {profile: {goto: {point: [-483.77555966711958, 631.83748356153762], speed: 1, slow_radius: 1}}}
  go855: {compose: [to855, clear]}
  to855: {profile: {goto: {point: [-487.73593622380332, 628.7853801421445], speed: 1, slow_radius: 1}}}
  go856: {compose: [to856, clear]}
  to856: {profile: {goto: {point: [-491.67705780086328, 625.70845335259594], speed: 1, slow_radius: 1}}}
  go857: {compose: [to857, clear]}
  to857: {profile: {goto: {point: [-495.59876880956659, 622.60682466469393], speed: 1, slow_radius: 1}}}
  go858: {compose: [to858, clear]}
  to858: {profile: {goto: {point: [-499.50091442747896, 619.48061652542742], speed: 1, slow_radius: 1}}}
  go859: {compose: [to859, clear]}
  to859: {profile: {goto: {point: [-503.38334060457163, 616.3299523521415], speed: 1, slow_radius: 1}}}
  go860: {compose: [to860, clear]}
  to860: {profile: {goto: {point: [-507.24589406930767, 613.15495652766265], speed: 1, slow_radius: 1}}}
  go861: {compose: [to861, clear]}
  to861: {profile: {goto: {point: [-511.08842233468982, 609.9557543953897], speed: 1, slow_radius: 1}}}
  go862: {compose: [to862, clear]}
  to862: {profile: {goto: {point: [-514.91077370428297, 606.73247225434363], speed: 1, slow_radius: 1}}}
  go863: {compose: [to863, clear]}
  to863: {profile: {goto: {point: [-518.71279727819751, 603.48523735418632], speed: 1, slow_radius: 1}}}
  go864: {compose: [to864, clear]}
  to864: {profile: {goto: {point: [-522.49434295905417, 600.21417789019074], speed: 1, slow_radius: 1}}}
  go865: {compose: [to865, clear]}
  to865: {profile: {goto: {point: [-526.25526145790491, 596.91942299818265], speed: 1, slow_radius: 1}}}
  go866: {compose: [to866, clear]}
  to866: {profile: {goto: {point: [-529.99540430012621, 593.60110274944486], speed: 1, slow_radius: 1}}}
  go867: {compose: [to867, clear]}
  to867: {profile: {goto: {point: [-533.71462383128312, 590.25934814557843], speed: 1, slow_radius: 1}}}
  go868: {compose: [to868, clear]}
  to868: {profile: {goto: {point: [-537.41277322295753, 586.89429111333266], speed: 1, slow_radius: 1}}}
  go869: {compose: [to869, clear]}
  to869: {profile: {goto: {point: [-541.08970647854312, 583.50606449939755], speed: 1, slow_radius: 1}}}
  go870: {compose: [to870, clear]}
  to870: {profile: {goto: {point: [-544.74527843901046, 580.09480206515912], speed: 1, slow_radius: 1}}}
  go871: {compose: [to871, clear]}
  to871: {profile: {goto: {point: [-548.37934478863838, 576.66063848141641], speed: 1, slow_radius: 1}}}
  go872: {compose: [to872, clear]}
  to872: {profile: {goto: {point: [-551.99176206070979, 573.20370932306776], speed: 1, slow_radius: 1}}}
  go873: {compose: [to873, clear]}
  to873: {profile: {goto: {point: [-555.58238764317684, 569.72415106375638], speed: 1, slow_radius: 1}}}
  go874: {compose: [to874, clear]}
  to874: {profile: {goto: {point: [-559.15107978428921, 566.222101070485], speed: 1, slow_radius: 1}}}
  go875: {compose: [to875, clear]}
  to875: {profile: {goto: {point: [-562.69769759819121, 562.69769759819144], speed: 1, slow_radius: 1}}}
  go876: {compose: [to876, clear]}
  to876: {profile: {goto: {point: [-566.22210107048534, 559.15107978428898], speed: 1, slow_radius: 1}}}
  go877: {compose: [to877, clear]}
  to877: {profile: {goto: {point: [-569.72415106375615, 555.58238764317707], speed: 1, slow_radius: 1}}}
  go878: {compose: [to878, clear]}
  to878: {profile: {goto: {point: [-573.20370932306696, 551.99176206071058], speed: 1, slow_radius: 1}}}
  go879: {compose: [to879, clear]}
  to879: {profile: {goto: {point: [-576.66063848141573, 548.37934478863917], speed: 1, slow_radius: 1}}}
  go880: {compose: [to880, clear]}
  to880: {profile: {goto: {point: [-580.09480206515934, 544.74527843901024], speed: 1, slow_radius: 1}}}
  go881: {compose: [to881, clear]}
  to881: {profile: {goto: {point: [-583.50606449939778, 541.08970647854289], speed: 1, slow_radius: 1}}}
  go882: {compose: [to882, clear]}
  to882: {profile: {goto: {point: [-586.89429111333232, 537.41277322295787], speed: 1, slow_radius: 1}}}
  go883: {compose: [to883, clear]}
  to883: {profile: {goto: {point: [-590.25934814557775, 533.71462383128392], speed: 1, slow_radius: 1}}}
  go884: {compose: [to884, clear]}
  to884: {profile: {goto: {point: [-593.60110274944464, 529.99540430012644], speed: 1, slow_radius: 1}}}
  go885: {compose: [to885, clear]}
  to885: {profile: {goto: {point: [-596.91942299818243, 526.25526145790514], speed: 1, slow_radius: 1}}}
  go886: {compose: [to886, clear]}
  to886: {profile: {goto: {point: [-600.2141778901904, 522.49434295905451], speed: 1, slow_radius: 1}}}
  go887: {compose: [to887, clear]}
  to887: {profile: {goto: {point: [-603.48523735418667, 518.71279727819729], speed: 1, slow_radius: 1}}}
  go888: {compose: [to888, clear]}
  to888: {profile: {goto: {point: [-606.73247225434386, 514.91077370428263], speed: 1, slow_radius: 1}}}
  go889: {compose: [to889, clear]}
  to889: {profile: {goto: {point: [-609.95575439538891, 511.08842233469062], speed: 1, slow_radius: 1}}}
  go890: {compose: [to890, clear]}
  to890: {profile: {goto: {point: [-613.15495652766197, 507.24589406930846], speed: 1, slow_radius: 1}}}
  go891: {compose: [to891, clear]}
  to891: {profile: {goto: {point: [-616.32995235214128, 503.38334060457191], speed: 1, slow_radius: 1}}}
  go892: {compose: [to892, clear]}
  to892: {profile: {goto: {point: [-619.48061652542754, 499.50091442747862], speed: 1, slow_radius: 1}}}
  go893: {compose: [to893, clear]}
  to893: {profile: {goto: {point: [-622.6068246646937, 495.59876880956693], speed: 1, slow_radius: 1}}}
  go894: {compose: [to894, clear]}
  to894: {profile: {goto: {point: [-625.70845335259571, 491.67705780086357], speed: 1, slow_radius: 1}}}
  go895: {compose: [to895, clear]}
  to895: {profile: {goto: {point: [-628.78538014214428, 487.73593622380361], speed: 1, slow_radius: 1}}}
  go896: {compose: [to896, clear]}
  to896: {profile: {goto: {point: [-631.8374835615374, 483.77555966711986], speed: 1, slow_radius: 1}}}
  go897: {compose: [to897, clear]}
  to897: {profile: {goto: {point: [-634.86464311895872, 479.79608447969684], speed: 1, slow_radius: 1}}}
  go898: {compose: [to898, clear]}
  to898: {profile: {goto: {point: [-637.86673930733275, 475.79766776439993], speed: 1, slow_radius: 1}}}
  go899: {compose: [to899, clear]}
  to899: {profile: {goto: {point: [-640.84365360904098, 471.78046737187697], speed: 1, slow_radius: 1}}}
  go900: {compose: [to900, clear]}
  to900: {profile: {goto: {point: [-643.79526850060483, 467.74464189431973], speed: 1, slow_radius: 1}}}
  go901: {compose: [to901, clear]}
  to901: {profile: {goto: {point: [-646.72146745732232, 463.69035065920752], speed: 1, slow_radius: 1}}}
  go902: {compose: [to902, clear]}
  to902: {profile: {goto: {point: [-649.62213495786943, 459.61775372301588], speed: 1, slow_radius: 1}}}
  go903: {compose: [to903, clear]}
  to903: {profile: {goto: {point: [-652.49715648885933, 455.52701186489935], speed: 1, slow_radius: 1}}}
  go904: {compose: [to904, clear]}
  to904: {profile: {goto: {point: [-655.34641854936558, 451.41828658034103], speed: 1, slow_radius: 1}}}
  go905: {compose: [to905, clear]}
  to905: {profile: {goto: {point: [-658.16980865539983, 447.29174007478105], speed: 1, slow_radius: 1}}}
  go906: {compose: [to906, clear]}
  to906: {profile: {goto: {point: [-660.96721534435608, 443.14753525720846], speed: 1, slow_radius: 1}}}
  go907: {compose: [to907, clear]}
  to907: {profile: {goto: {point: [-663.73852817940724, 438.98583573373463], speed: 1, slow_radius: 1}}}
  go908: {compose: [to908, clear]}
  to908: {profile: {goto: {point: [-666.48363775386827, 434.80680580113011], speed: 1, slow_radius: 1}}}
  go909: {compose: [to909, clear]}
  to909: {profile: {goto: {point: [-669.20243569551394, 430.61061044034051], speed: 1, slow_radius: 1}}}
  go910: {compose: [to910, clear]}
  to910: {profile: {goto: {point: [-671.89481467085648, 426.39741530997418], speed: 1, slow_radius: 1}}}
  go911: {compose: [to911, clear]}
  to911: {profile: {goto: {point: [-674.56066838938364, 422.16738673976141], speed: 1, slow_radius: 1}}}
  go912: {compose: [to912, clear]}
  to912: {profile: {goto: {point: [-677.1998916077556, 417.92069172398647], speed: 1, slow_radius: 1}}}
  go913: {compose: [to913, clear]}
  to913: {profile: {goto: {point: [-679.81238013395921, 413.6574979148964], speed: 1, slow_radius: 1}}}
  go914: {compose: [to914, clear]}
  to914: {profile: {goto: {point: [-682.39803083141999, 409.37797361608443], speed: 1, slow_radius: 1}}}
  go915: {compose: [to915, clear]}
  to915: {profile: {goto: {point: [-684.95674162307614, 405.08228777584145], speed: 1, slow_radius: 1}}}
  go916: {compose: [to916, clear]}
  to916: {profile: {goto: {point: [-687.48841149540726, 400.77060998048842], speed: 1, slow_radius: 1}}}
  go917: {compose: [to917, clear]}
  to917: {profile: {goto: {point: [-689.99294050242111, 396.44311044768261], speed: 1, slow_radius: 1}}}
  go918: {compose: [to918, clear]}
  to918: {profile: {goto: {point: [-692.47022976960079, 392.0999600196962], speed: 1, slow_radius: 1}}}
  go919: {compose: [to919, clear]}
  to919: {profile: {goto: {point: [-694.92018149780824, 387.74133015667093], speed: 1, slow_radius: 1}}}
  go920: {compose: [to920, clear]}
  to920: {profile: {goto: {point: [-697.34269896714432, 383.36739292984998], speed: 1, slow_radius: 1}}}
  go921: {compose: [to921, clear]}
  to921: {profile: {goto: {point: [-699.73768654076673, 378.9783210147869], speed: 1, slow_radius: 1}}}
  go922: {compose: [to922, clear]}
  to922: {profile: {goto: {point: [-702.10504966866768, 374.57428768452434], speed: 1, slow_radius: 1}}}
  go923: {compose: [to923, clear]}
  to923: {profile: {goto: {point: [-704.44469489140386, 370.1554668027585], speed: 1, slow_radius: 1}}}
  go924: {compose: [to924, clear]}
  to924: {profile: {goto: {point: [-706.7565298437886, 365.72203281697034], speed: 1, slow_radius: 1}}}
  go925: {compose: [to925, clear]}
  to925: {profile: {goto: {point: [-709.04046325853574, 361.27416075154366], speed: 1, slow_radius: 1}}}
  go926: {compose: [to926, clear]}
  to926: {profile: {goto: {point: [-711.29640496986519, 356.81202620085094], speed: 1, slow_radius: 1}}}
  go927: {compose: [to927, clear]}
  to927: {profile: {goto: {point: [-713.52426591706092, 352.33580532232384], speed: 1, slow_radius: 1}}}
  go928: {compose: [to928, clear]}
  to928: {profile: {goto: {point: [-715.72395814798813, 347.84567482949689], speed: 1, slow_radius: 1}}}
  go929: {compose: [to929, clear]}
  to929: {profile: {goto: {point: [-717.89539482256282, 343.34181198503614], speed: 1, slow_radius: 1}}}
  go930: {compose: [to930, clear]}
  to930: {profile: {goto: {point: [-720.03849021618362, 338.82439459373353], speed: 1, slow_radius: 1}}}
  go931: {compose: [to931, clear]}
  to931: {profile: {goto: {point: [-722.15315972311441, 334.29360099549211], speed: 1, slow_radius: 1}}}
  go932: {compose: [to932, clear]}
  to932: {profile: {goto: {point: [-724.23931985982324, 329.74961005828629], speed: 1, slow_radius: 1}}}
  go933: {compose: [to933, clear]}
  to933: {profile: {goto: {point: [-726.29688826828033, 325.19260117109712], speed: 1, slow_radius: 1}}}
  go934: {compose: [to934, clear]}
  to934: {profile: {goto: {point: [-728.32578371920852, 320.62275423683201], speed: 1, slow_radius: 1}}}
  go935: {compose: [to935, clear]}
  to935: {profile: {goto: {point: [-730.32592611528878, 316.04024966522371], speed: 1, slow_radius: 1}}}
  go936: {compose: [to936, clear]}
  to936: {profile: {goto: {point: [-732.29723649432401, 311.44526836570685], speed: 1, slow_radius: 1}}}
  go937: {compose: [to937, clear]}
  to937: {profile: {goto: {point: [-734.23963703235631, 306.83799174027467], speed: 1, slow_radius: 1}}}
  go938: {compose: [to938, clear]}
  to938: {profile: {goto: {point: [-736.15305104673814, 302.21860167631934], speed: 1, slow_radius: 1}}}
  go939: {compose: [to939, clear]}
  to939: {profile: {goto: {point: [-738.0374029991608, 297.58728053945032], speed: 1, slow_radius: 1}}}
  go940: {compose: [to940, clear]}
  to940: {profile: {goto: {point: [-739.89261849863544, 292.94421116629667], speed: 1, slow_radius: 1}}}
  go941: {compose: [to941, clear]}
  to941: {profile: {goto: {point: [-741.7186243044307, 288.28957685728761], speed: 1, slow_radius: 1}}}
  go942: {compose: [to942, clear]}
  to942: {profile: {goto: {point: [-743.51534832896436, 283.6235613694144], speed: 1, slow_radius: 1}}}
  go943: {compose: [to943, clear]}
  to943: {profile: {goto: {point: [-745.28271964064788, 278.94634890898038], speed: 1, slow_radius: 1}}}
  go944: {compose: [to944, clear]}
  to944: {profile: {goto: {point: [-747.02066846668845, 274.25812412432401], speed: 1, slow_radius: 1}}}
  go945: {compose: [to945, clear]}
  to945: {profile: {goto: {point: [-748.72912619584213, 269.5590720985324], speed: 1, slow_radius: 1}}}
  go946: {compose: [to946, clear]}
  to946: {profile: {goto: {point: [-750.40802538112382, 264.84937834213201], speed: 1, slow_radius: 1}}}
  go947: {compose: [to947, clear]}
  to947: {profile: {goto: {point: [-752.05729974246719, 260.12922878577081], speed: 1, slow_radius: 1}}}
  go948: {compose: [to948, clear]}
  to948: {profile: {goto: {point: [-753.67688416934527, 255.39880977286973], speed: 1, slow_radius: 1}}}
  go949: {compose: [to949, clear]}
  to949: {profile: {goto: {point: [-755.26671472333783, 250.65830805227162], speed: 1, slow_radius: 1}}}
  go950: {compose: [to950, clear]}
  to950: {profile: {goto: {point: [-756.82672864065705, 245.90791077086666], speed: 1, slow_radius: 1}}}
  go951: {compose: [to951, clear]}
  to951: {profile: {goto: {point: [-758.35686433462422, 241.14780546620699], speed: 1, slow_radius: 1}}}
  go952: {compose: [to952, clear]}
  to952: {profile: {goto: {point: [-759.85706139810259, 236.37818005909799], speed: 1, slow_radius: 1}}}
  go953: {compose: [to953, clear]}
  to953: {profile: {goto: {point: [-761.32726060588061, 231.59922284618455], speed: 1, slow_radius: 1}}}
  go954: {compose: [to954, clear]}
  to954: {profile: {goto: {point: [-762.76740391701082, 226.81112249251521], speed: 1, slow_radius: 1}}}
  go955: {compose: [to955, clear]}
  to955: {profile: {goto: {point: [-764.17743447710143, 222.01406802409269], speed: 1, slow_radius: 1}}}
  go956: {compose: [to956, clear]}
  to956: {profile: {goto: {point: [-765.55729662056024, 217.20824882041353], speed: 1, slow_radius: 1}}}
  go957: {compose: [to957, clear]}
  to957: {profile: {goto: {point: [-766.9069358727927, 212.39385460699037], speed: 1, slow_radius: 1}}}
  go958: {compose: [to958, clear]}
  to958: {profile: {goto: {point: [-768.22629895235184, 207.5710754478639], speed: 1, slow_radius: 1}}}
  go959: {compose: [to959, clear]}
  to959: {profile: {goto: {point: [-769.51533377304236, 202.74010173809802], speed: 1, slow_radius: 1}}}
  go960: {compose: [to960, clear]}
  to960: {profile: {goto: {point: [-770.77398944597678, 197.90112419626215], speed: 1, slow_radius: 1}}}
  go961: {compose: [to961, clear]}
  to961: {profile: {goto: {point: [-772.00221628158454, 193.05433385690336], speed: 1, slow_radius: 1}}}
  go962: {compose: [to962, clear]}
  to962: {profile: {goto: {point: [-773.19996579157294, 188.19992206300651], speed: 1, slow_radius: 1}}}
  go963: {compose: [to963, clear]}
  to963: {profile: {goto: {point: [-774.36719069084211, 183.33808045843654], speed: 1, slow_radius: 1}}}
  go964: {compose: [to964, clear]}
  to964: {profile: {goto: {point: [-775.5038448993522, 178.46900098037375], speed: 1, slow_radius: 1}}}
  go965: {compose: [to965, clear]}
  to965: {profile: {goto: {point: [-776.60988354394067, 173.5928758517415], speed: 1, slow_radius: 1}}}
  go966: {compose: [to966, clear]}
  to966: {profile: {goto: {point: [-777.68526296009588, 168.70989757360925], speed: 1, slow_radius: 1}}}
  go967: {compose: [to967, clear]}
  to967: {profile: {goto: {point: [-778.72994069367985, 163.82025891759841], speed: 1, slow_radius: 1}}}
  go968: {compose: [to968, clear]}
  to968: {profile: {goto: {point: [-779.74387550260474, 158.92415291827004], speed: 1, slow_radius: 1}}}
  go969: {compose: [to969, clear]}
  to969: {profile: {goto: {point: [-780.72702735845985, 154.02177286550685], speed: 1, slow_radius: 1}}}
  go970: {compose: [to970, clear]}
  to970: {profile: {goto: {point: [-781.67935744809392, 149.11331229687775], speed: 1, slow_radius: 1}}}
  go971: {compose: [to971, clear]}
  to971: {profile: {goto: {point: [-782.60082817514524, 144.19896499000208], speed: 1, slow_radius: 1}}}
  go972: {compose: [to972, clear]}
  to972: {profile: {goto: {point: [-783.4914031615275, 139.27892495489749], speed: 1, slow_radius: 1}}}
  go973: {compose: [to973, clear]}
  to973: {profile: {goto: {point: [-784.35104724886503, 134.35338642631936], speed: 1, slow_radius: 1}}}
  go974: {compose: [to974, clear]}
  to974: {profile: {goto: {point: [-785.17972649988121, 129.42254385609499], speed: 1, slow_radius: 1}}}
  go975: {compose: [to975, clear]}
  to975: {profile: {goto: {point: [-785.97740819973842, 124.48659190544538], speed: 1, slow_radius: 1}}}
  go976: {compose: [to976, clear]}
  to976: {profile: {goto: {point: [-786.7440608573288, 119.54572543730249], speed: 1, slow_radius: 1}}}
  go977: {compose: [to977, clear]}
  to977: {profile: {goto: {point: [-787.47965420651792, 114.60013950861516], speed: 1, slow_radius: 1}}}
  go978: {compose: [to978, clear]}
  to978: {profile: {goto: {point: [-788.18415920734026, 109.65002936264685], speed: 1, slow_radius: 1}}}
  go979: {compose: [to979, clear]}
  to979: {profile: {goto: {point: [-788.85754804714452, 104.69559042126956], speed: 1, slow_radius: 1}}}
  go980: {compose: [to980, clear]}
  to980: {profile: {goto: {point: [-789.49979414169229, 99.737018277250669], speed: 1, slow_radius: 1}}}
  go981: {compose: [to981, clear]}
  to981: {profile: {goto: {point: [-790.1108721362076, 94.774508686527355], speed: 1, slow_radius: 1}}}
  go982: {compose: [to982, clear]}
  to982: {profile: {goto: {point: [-790.6907579063776, 89.808257560479632], speed: 1, slow_radius: 1}}}
  go983: {compose: [to983, clear]}
  to983: {profile: {goto: {point: [-791.23942855930466, 84.838460958201196], speed: 1, slow_radius: 1}}}
  go984: {compose: [to984, clear]}
  to984: {profile: {goto: {point: [-791.75686243441112, 79.865315078750825], speed: 1, slow_radius: 1}}}
  go985: {compose: [to985, clear]}
  to985: {profile: {goto: {point: [-792.24303910429364, 74.889016253412493], speed: 1, slow_radius: 1}}}
  go986: {compose: [to986, clear]}
  to986: {profile: {goto: {point: [-792.6979393755297, 69.909760937942295], speed: 1, slow_radius: 1}}}
  go987: {compose: [to987, clear]}
  to987: {profile: {goto: {point: [-793.1215452894354, 64.927745704815663], speed: 1, slow_radius: 1}}}
  go988: {compose: [to988, clear]}
  to988: {profile: {goto: {point: [-793.51384012277481, 59.943167235461999], speed: 1, slow_radius: 1}}}
  go989: {compose: [to989, clear]}
  to989: {profile: {goto: {point: [-793.87480838841941, 54.95622231250573], speed: 1, slow_radius: 1}}}
  go990: {compose: [to990, clear]}
  to990: {profile: {goto: {point: [-794.20443583596023, 49.96710781199198], speed: 1, slow_radius: 1}}}
  go991: {compose: [to991, clear]}
  to991: {profile: {goto: {point: [-794.5027094522701, 44.976020695619916], speed: 1, slow_radius: 1}}}
  go992: {compose: [to992, clear]}
  to992: {profile: {goto: {point: [-794.76961746201732, 39.983158002962064], speed: 1, slow_radius: 1}}}
  go993: {compose: [to993, clear]}
  to993: {profile: {goto: {point: [-795.00514932813076, 34.988716843687691], speed: 1, slow_radius: 1}}}
  go994: {compose: [to994, clear]}
  to994: {profile: {goto: {point: [-795.20929575221544, 29.992894389782602], speed: 1, slow_radius: 1}}}
  go995: {compose: [to995, clear]}
  to995: {profile: {goto: {point: [-795.38204867492038, 24.995887867763773], speed: 1, slow_radius: 1}}}
  go996: {compose: [to996, clear]}
  to996: {profile: {goto: {point: [-795.52340127625564, 19.99789455089174], speed: 1, slow_radius: 1}}}
  go997: {compose: [to997, clear]}
  to997: {profile: {goto: {point: [-795.63334797586299, 14.99911175138401], speed: 1, slow_radius: 1}}}
  go998: {compose: [to998, clear]}
  to998: {profile: {goto: {point: [-795.71188443323467, 9.9997368126276385], speed: 1, slow_radius: 1}}}
  go999: {compose: [to999, clear]}
  to999: {profile: {goto: {point: [-795.75900754788586, 4.9999671013841933], speed: 1, slow_radius: 1}}}
robots:
  - {name: r0, model: {type: unicycle, v_max: 2, w_max: 2}, start: [795.77471545947674, 0, 3.1415926535897931], behavior: go0}
  - {name: r1, model: {type: unicycle, v_max: 2, w_max: 2}, start: [795.75900754788586, 4.9999671013836027, 3.1478758388969728], behavior: go1}
  - {name: r2, model: {type: unicycle, v_max: 2, w_max: 2}, start: [795.71188443323467, 9.9997368126273578, 3.1541590242041524], behavior: go2}
  - {name: r3, model: {type: unicycle, v_max: 2, w_max: 2}, start: [795.63334797586299, 14.999111751384042, 3.160442209511332], behavior: go3}
  - {name: r4, model: {type: unicycle, v_max: 2, w_max: 2}, start: [795.52340127625564, 19.997894550891374, 3.1667253948185117], behavior: go4}
  - {name: r5, model: {type: unicycle, v_max: 2, w_max: 2}, start: [795.38204867492038, 24.995887867763717, 3.1730085801256909], behavior: go5}
  - {name: r6, model: {type: unicycle, v_max: 2, w_max: 2}, start: [795.20929575221544, 29.992894389782862, 3.1792917654328705], behavior: go6}
  - {name: r7, model: {type: unicycle, v_max: 2, w_max: 2}, start: [795.00514932813076, 34.988716843687548, 3.1855749507400501], behavior: go7}
  - {name: r8, model: {type: unicycle, v_max: 2, w_max: 2}, start: [794.76961746201732, 39.983158002961531, 3.1918581360472298], behavior: go8}
  - {name: r9, model: {type: unicycle, v_max: 2, w_max: 2}, start: [794.5027094522701, 44.976020695619695, 3.1981413213544094], behavior: go9}
  - {name: r10, model: {type: unicycle, v_max: 2, w_max: 2}, start: [794.20443583596023, 49.967107811992065, 3.2044245066615891], behavior: go10}
  - {name: r11, model: {type: unicycle, v_max: 2, w_max: 2}, start: [793.87480838841941, 54.95622231250541, 3.2107076919687687], behavior: go11}
  - {name: r12, model: {type: unicycle, v_max: 2, w_max: 2}, start: [793.51384012277481, 59.943167235461999, 3.2169908772759483], behavior: go12}
  - {name: r13, model: {type: unicycle, v_max: 2, w_max: 2}, start: [793.1215452894354, 64.927745704815266, 3.2232740625831275], behavior: go13}
  - {name: r14, model: {type: unicycle, v_max: 2, w_max: 2}, start: [792.6979393755297, 69.90976093794221, 3.2295572478903072], behavior: go14}
  - {name: r15, model: {type: unicycle, v_max: 2, w_max: 2}, start: [792.24303910429364, 74.889016253412009, 3.2358404331974868], behavior: go15}
  - {name: r16, model: {type: unicycle, v_max: 2, w_max: 2}, start: [791.75686243441112, 79.865315078750669, 3.2421236185046665], behavior: go16}
  - {name: r17, model: {type: unicycle, v_max: 2, w_max: 2}, start: [791.23942855930466, 84.838460958201338, 3.2484068038118461], behavior: go17}
  - {name: r18, model: {type: unicycle, v_max: 2, w_max: 2}, start: [790.69075790637748, 89.808257560480072, 3.2546899891190257], behavior: go18}
  - {name: r19, model: {type: unicycle, v_max: 2, w_max: 2}, start: [790.1108721362076, 94.774508686526701, 3.2609731744262054], behavior: go19}
  - {name: r20, model: {type: unicycle, v_max: 2, w_max: 2}, start: [789.4997941416924, 99.737018277250357, 3.267256359733385], behavior: go20}
  - {name: r21, model: {type: unicycle, v_max: 2, w_max: 2}, start: [788.85754804714452, 104.69559042126953, 3.2735395450405642], behavior: go21}
  - {name: r22, model: {type: unicycle, v_max: 2, w_max: 2}, start: [788.18415920734026, 109.65002936264644, 3.2798227303477439], behavior: go22}
  - {name: r23, model: {type: unicycle, v_max: 2, w_max: 2}, start: [787.47965420651792, 114.60013950861504, 3.2861059156549235], behavior: go23}
  - {name: r24, model: {type: unicycle, v_max: 2, w_max: 2}, start: [786.7440608573288, 119.54572543730272, 3.2923891009621031], behavior: go24}
  - {name: r25, model: {type: unicycle, v_max: 2, w_max: 2}, start: [785.97740819973853, 124.48659190544518, 3.2986722862692828], behavior: go25}
  - {name: r26, model: {type: unicycle, v_max: 2, w_max: 2}, start: [785.17972649988133, 129.42254385609442, 3.3049554715764624], behavior: go26}
  - {name: r27, model: {type: unicycle, v_max: 2, w_max: 2}, start: [784.35104724886503, 134.3533864263191, 3.3112386568836421], behavior: go27}
  - {name: r28, model: {type: unicycle, v_max: 2, w_max: 2}, start: [783.49140316152739, 139.27892495489749, 3.3175218421908217], behavior: go28}
  - {name: r29, model: {type: unicycle, v_max: 2, w_max: 2}, start: [782.60082817514524, 144.19896499000242, 3.3238050274980013], behavior: go29}
  - {name: r30, model: {type: unicycle, v_max: 2, w_max: 2}, start: [781.67935744809392, 149.11331229687769, 3.3300882128051805], behavior: go30}
  - {name: r31, model: {type: unicycle, v_max: 2, w_max: 2}, start: [780.72702735845996, 154.02177286550639, 3.3363713981123602], behavior: go31}
  - {name: r32, model: {type: unicycle, v_max: 2, w_max: 2}, start: [779.74387550260474, 158.9241529182699, 3.3426545834195398], behavior: go32}
  - {name: r33, model: {type: unicycle, v_max: 2, w_max: 2}, start: [778.72994069367996, 163.8202589175979, 3.3489377687267194], behavior: go33}
  - {name: r34, model: {type: unicycle, v_max: 2, w_max: 2}, start: [777.68526296009588, 168.70989757360903, 3.3552209540338991], behavior: go34}
  - {name: r35, model: {type: unicycle, v_max: 2, w_max: 2}, start: [776.60988354394067, 173.59287585174158, 3.3615041393410787], behavior: go35}
  - {name: r36, model: {type: unicycle, v_max: 2, w_max: 2}, start: [775.50384489935209, 178.46900098037412, 3.3677873246482584], behavior: go36}
  - {name: r37, model: {type: unicycle, v_max: 2, w_max: 2}, start: [774.36719069084222, 183.33808045843583, 3.374070509955438], behavior: go37}
  - {name: r38, model: {type: unicycle, v_max: 2, w_max: 2}, start: [773.19996579157294, 188.19992206300614, 3.3803536952626172], behavior: go38}
  - {name: r39, model: {type: unicycle, v_max: 2, w_max: 2}, start: [772.00221628158454, 193.05433385690324, 3.3866368805697968], behavior: go39}
  - {name: r40, model: {type: unicycle, v_max: 2, w_max: 2}, start: [770.77398944597689, 197.90112419626169, 3.3929200658769765], behavior: go40}
  - {name: r41, model: {type: unicycle, v_max: 2, w_max: 2}, start: [769.51533377304247, 202.74010173809779, 3.3992032511841561], behavior: go41}
  - {name: r42, model: {type: unicycle, v_max: 2, w_max: 2}, start: [768.22629895235184, 207.57107544786405, 3.4054864364913358], behavior: go42}
  - {name: r43, model: {type: unicycle, v_max: 2, w_max: 2}, start: [766.90693587279281, 212.39385460699017, 3.4117696217985154], behavior: go43}
  - {name: r44, model: {type: unicycle, v_max: 2, w_max: 2}, start: [765.55729662056046, 217.20824882041288, 3.418052807105695], behavior: go44}
  - {name: r45, model: {type: unicycle, v_max: 2, w_max: 2}, start: [764.17743447710154, 222.01406802409238, 3.4243359924128747], behavior: go45}
  - {name: r46, model: {type: unicycle, v_max: 2, w_max: 2}, start: [762.76740391701082, 226.81112249251515, 3.4306191777200539], behavior: go46}
  - {name: r47, model: {type: unicycle, v_max: 2, w_max: 2}, start: [761.3272606058805, 231.5992228461848, 3.4369023630272335], behavior: go47}
  - {name: r48, model: {type: unicycle, v_max: 2, w_max: 2}, start: [759.85706139810259, 236.3781800590979, 3.4431855483344131], behavior: go48}
  - {name: r49, model: {type: unicycle, v_max: 2, w_max: 2}, start: [758.35686433462433, 241.14780546620651, 3.4494687336415928], behavior: go49}
  - {name: r50, model: {type: unicycle, v_max: 2, w_max: 2}, start: [756.82672864065705, 245.90791077086649, 3.4557519189487724], behavior: go50}
  - {name: r51, model: {type: unicycle, v_max: 2, w_max: 2}, start: [755.26671472333794, 250.65830805227102, 3.4620351042559521], behavior: go51}
  - {name: r52, model: {type: unicycle, v_max: 2, w_max: 2}, start: [753.67688416934527, 255.3988097728695, 3.4683182895631317], behavior: go52}
  - {name: r53, model: {type: unicycle, v_max: 2, w_max: 2}, start: [752.05729974246719, 260.12922878577081, 3.4746014748703113], behavior: go53}
  - {name: r54, model: {type: unicycle, v_max: 2, w_max: 2}, start: [750.40802538112371, 264.84937834213235, 3.480884660177491], behavior: go54}
  - {name: r55, model: {type: unicycle, v_max: 2, w_max: 2}, start: [748.72912619584247, 269.55907209853171, 3.4871678454846702], behavior: go55}
  - {name: r56, model: {type: unicycle, v_max: 2, w_max: 2}, start: [747.02066846668856, 274.25812412432361, 3.4934510307918498], behavior: go56}
  - {name: r57, model: {type: unicycle, v_max: 2, w_max: 2}, start: [745.282719640648, 278.94634890898021, 3.4997342160990295], behavior: go57}
  - {name: r58, model: {type: unicycle, v_max: 2, w_max: 2}, start: [743.51534832896425, 283.62356136941463, 3.5060174014062091], behavior: go58}
  - {name: r59, model: {type: unicycle, v_max: 2, w_max: 2}, start: [741.7186243044307, 288.28957685728739, 3.5123005867133887], behavior: go59}
  - {name: r60, model: {type: unicycle, v_max: 2, w_max: 2}, start: [739.89261849863544, 292.94421116629672, 3.5185837720205684], behavior: go60}
  - {name: r61, model: {type: unicycle, v_max: 2, w_max: 2}, start: [738.0374029991608, 297.58728053945009, 3.524866957327748], behavior: go61}
  - {name: r62, model: {type: unicycle, v_max: 2, w_max: 2}, start: [736.15305104673837, 302.21860167631866, 3.5311501426349272], behavior: go62}
  - {name: r63, model: {type: unicycle, v_max: 2, w_max: 2}, start: [734.23963703235643, 306.83799174027433, 3.5374333279421073], behavior: go63}
  - {name: r64, model: {type: unicycle, v_max: 2, w_max: 2}, start: [732.29723649432412, 311.4452683657068, 3.5437165132492865], behavior: go64}
  - {name: r65, model: {type: unicycle, v_max: 2, w_max: 2}, start: [730.32592611528867, 316.04024966522388, 3.5499996985564661], behavior: go65}
  - {name: r66, model: {type: unicycle, v_max: 2, w_max: 2}, start: [728.32578371920852, 320.62275423683184, 3.5562828838636458], behavior: go66}
  - {name: r67, model: {type: unicycle, v_max: 2, w_max: 2}, start: [726.29688826828055, 325.19260117109661, 3.5625660691708254], behavior: go67}
  - {name: r68, model: {type: unicycle, v_max: 2, w_max: 2}, start: [724.23931985982324, 329.74961005828607, 3.5688492544780051], behavior: go68}
  - {name: r69, model: {type: unicycle, v_max: 2, w_max: 2}, start: [722.1531597231143, 334.29360099549211, 3.5751324397851847], behavior: go69}
  - {name: r70, model: {type: unicycle, v_max: 2, w_max: 2}, start: [720.03849021618373, 338.8243945937333, 3.5814156250923643], behavior: go70}
  - {name: r71, model: {type: unicycle, v_max: 2, w_max: 2}, start: [717.89539482256282, 343.34181198503614, 3.5876988103995435], behavior: go71}
  - {name: r72, model: {type: unicycle, v_max: 2, w_max: 2}, start: [715.72395814798801, 347.84567482949717, 3.5939819957067232], behavior: go72}
  - {name: r73, model: {type: unicycle, v_max: 2, w_max: 2}, start: [713.52426591706126, 352.3358053223231, 3.6002651810139028], behavior: go73}
  - {name: r74, model: {type: unicycle, v_max: 2, w_max: 2}, start: [711.29640496986542, 356.81202620085048, 3.6065483663210824], behavior: go74}
  - {name: r75, model: {type: unicycle, v_max: 2, w_max: 2}, start: [709.04046325853585, 361.27416075154343, 3.6128315516282621], behavior: go75}
  - {name: r76, model: {type: unicycle, v_max: 2, w_max: 2}, start: [706.7565298437886, 365.72203281697045, 3.6191147369354417], behavior: go76}
  - {name: r77, model: {type: unicycle, v_max: 2, w_max: 2}, start: [704.44469489140408, 370.15546680275821, 3.6253979222426214], behavior: go77}
  - {name: r78, model: {type: unicycle, v_max: 2, w_max: 2}, start: [702.10504966866768, 374.57428768452434, 3.631681107549801], behavior: go78}
  - {name: r79, model: {type: unicycle, v_max: 2, w_max: 2}, start: [699.73768654076684, 378.97832101478656, 3.6379642928569806], behavior: go79}
  - {name: r80, model: {type: unicycle, v_max: 2, w_max: 2}, start: [697.34269896714432, 383.36739292984998, 3.6442474781641598], behavior: go80}
  - {name: r81, model: {type: unicycle, v_max: 2, w_max: 2}, start: [694.92018149780836, 387.74133015667053, 3.6505306634713395], behavior: go81}
  - {name: r82, model: {type: unicycle, v_max: 2, w_max: 2}, start: [692.47022976960091, 392.09996001969608, 3.6568138487785191], behavior: go82}
  - {name: r83, model: {type: unicycle, v_max: 2, w_max: 2}, start: [689.99294050242099, 396.44311044768284, 3.6630970340856988], behavior: go83}
  - {name: r84, model: {type: unicycle, v_max: 2, w_max: 2}, start: [687.48841149540726, 400.77060998048825, 3.6693802193928784], behavior: go84}
  - {name: r85, model: {type: unicycle, v_max: 2, w_max: 2}, start: [684.95674162307648, 405.08228777584094, 3.675663404700058], behavior: go85}
  - {name: r86, model: {type: unicycle, v_max: 2, w_max: 2}, start: [682.3980308314201, 409.37797361608415, 3.6819465900072377], behavior: go86}
  - {name: r87, model: {type: unicycle, v_max: 2, w_max: 2}, start: [679.81238013395921, 413.6574979148964, 3.6882297753144169], behavior: go87}
  - {name: r88, model: {type: unicycle, v_max: 2, w_max: 2}, start: [677.19989160775583, 417.92069172398601, 3.6945129606215965], behavior: go88}
  - {name: r89, model: {type: unicycle, v_max: 2, w_max: 2}, start: [674.56066838938364, 422.1673867397613, 3.7007961459287761], behavior: go89}
  - {name: r90, model: {type: unicycle, v_max: 2, w_max: 2}, start: [671.89481467085636, 426.39741530997446, 3.7070793312359558], behavior: go90}
  - {name: r91, model: {type: unicycle, v_max: 2, w_max: 2}, start: [669.20243569551405, 430.61061044034034, 3.7133625165431354], behavior: go91}
  - {name: r92, model: {type: unicycle, v_max: 2, w_max: 2}, start: [666.48363775386861, 434.80680580112966, 3.7196457018503151], behavior: go92}
  - {name: r93, model: {type: unicycle, v_max: 2, w_max: 2}, start: [663.73852817940735, 438.98583573373435, 3.7259288871574947], behavior: go93}
  - {name: r94, model: {type: unicycle, v_max: 2, w_max: 2}, start: [660.96721534435608, 443.14753525720846, 3.7322120724646743], behavior: go94}
  - {name: r95, model: {type: unicycle, v_max: 2, w_max: 2}, start: [658.16980865540006, 447.29174007478076, 3.738495257771854], behavior: go95}
  - {name: r96, model: {type: unicycle, v_max: 2, w_max: 2}, start: [655.34641854936558, 451.41828658034103, 3.7447784430790332], behavior: go96}
  - {name: r97, model: {type: unicycle, v_max: 2, w_max: 2}, start: [652.49715648885967, 455.52701186489895, 3.7510616283862128], behavior: go97}
  - {name: r98, model: {type: unicycle, v_max: 2, w_max: 2}, start: [649.62213495786943, 459.61775372301577, 3.7573448136933925], behavior: go98}
  - {name: r99, model: {type: unicycle, v_max: 2, w_max: 2}, start: [646.72146745732255, 463.69035065920718, 3.7636279990005721], behavior: go99}
  - {name: r100, model: {type: unicycle, v_max: 2, w_max: 2}, start: [643.79526850060495, 467.74464189431956, 3.7699111843077517], behavior: go100}
  - {name: r101, model: {type: unicycle, v_max: 2, w_max: 2}, start: [640.84365360904087, 471.78046737187708, 3.7761943696149314], behavior: go101}
  - {name: r102, model: {type: unicycle, v_max: 2, w_max: 2}, start: [637.86673930733252, 475.79766776440033, 3.782477554922111], behavior: go102}
  - {name: r103, model: {type: unicycle, v_max: 2, w_max: 2}, start: [634.86464311895918, 479.79608447969633, 3.7887607402292902], behavior: go103}
  - {name: r104, model: {type: unicycle, v_max: 2, w_max: 2}, start: [631.83748356153762, 483.77555966711969, 3.7950439255364703], behavior: go104}
  - {name: r105, model: {type: unicycle, v_max: 2, w_max: 2}, start: [628.78538014214428, 487.73593622380361, 3.8013271108436495], behavior: go105}
  - {name: r106, model: {type: unicycle, v_max: 2, w_max: 2}, start: [625.70845335259605, 491.67705780086317, 3.8076102961508291], behavior: go106}
  - {name: r107, model: {type: unicycle, v_max: 2, w_max: 2}, start: [622.6068246646937, 495.59876880956682, 3.8138934814580088], behavior: go107}
  - {name: r108, model: {type: unicycle, v_max: 2, w_max: 2}, start: [619.48061652542742, 499.50091442747879, 3.8201766667651884], behavior: go108}
  - {name: r109, model: {type: unicycle, v_max: 2, w_max: 2}, start: [616.3299523521415, 503.38334060457174, 3.8264598520723681], behavior: go109}
  - {name: r110, model: {type: unicycle, v_max: 2, w_max: 2}, start: [613.15495652766231, 507.24589406930801, 3.8327430373795477], behavior: go110}
  - {name: r111, model: {type: unicycle, v_max: 2, w_max: 2}, start: [609.95575439538914, 511.08842233469045, 3.8390262226867273], behavior: go111}
  - {name: r112, model: {type: unicycle, v_max: 2, w_max: 2}, start: [606.73247225434386, 514.91077370428263, 3.8453094079939065], behavior: go112}
  - {name: r113, model: {type: unicycle, v_max: 2, w_max: 2}, start: [603.48523735418644, 518.71279727819751, 3.8515925933010866], behavior: go113}
  - {name: r114, model: {type: unicycle, v_max: 2, w_max: 2}, start: [600.21417789019051, 522.49434295905439, 3.8578757786082658], behavior: go114}
  - {name: r115, model: {type: unicycle, v_max: 2, w_max: 2}, start: [596.91942299818277, 526.25526145790479, 3.8641589639154454], behavior: go115}
  - {name: r116, model: {type: unicycle, v_max: 2, w_max: 2}, start: [593.60110274944464, 529.99540430012632, 3.8704421492226251], behavior: go116}
  - {name: r117, model: {type: unicycle, v_max: 2, w_max: 2}, start: [590.25934814557809, 533.71462383128346, 3.8767253345298047], behavior: go117}
  - {name: r118, model: {type: unicycle, v_max: 2, w_max: 2}, start: [586.89429111333254, 537.41277322295753, 3.8830085198369844], behavior: go118}
  - {name: r119, model: {type: unicycle, v_max: 2, w_max: 2}, start: [583.50606449939778, 541.08970647854301, 3.889291705144164], behavior: go119}
  - {name: r120, model: {type: unicycle, v_max: 2, w_max: 2}, start: [580.09480206515912, 544.74527843901046, 3.8955748904513436], behavior: go120}
  - {name: r121, model: {type: unicycle, v_max: 2, w_max: 2}, start: [576.66063848141619, 548.3793447886386, 3.9018580757585228], behavior: go121}
  - {name: r122, model: {type: unicycle, v_max: 2, w_max: 2}, start: [573.20370932306719, 551.99176206071036, 3.9081412610657029], behavior: go122}
  - {name: r123, model: {type: unicycle, v_max: 2, w_max: 2}, start: [569.72415106375627, 555.58238764317707, 3.9144244463728821], behavior: go123}
  - {name: r124, model: {type: unicycle, v_max: 2, w_max: 2}, start: [566.22210107048522, 559.1510797842891, 3.9207076316800618], behavior: go124}
  - {name: r125, model: {type: unicycle, v_max: 2, w_max: 2}, start: [562.69769759819133, 562.69769759819133, 3.9269908169872414], behavior: go125}
  - {name: r126, model: {type: unicycle, v_max: 2, w_max: 2}, start: [559.1510797842891, 566.22210107048511, 3.933274002294421], behavior: go126}
  - {name: r127, model: {type: unicycle, v_max: 2, w_max: 2}, start: [555.58238764317707, 569.72415106375615, 3.9395571876016007], behavior: go127}
  - {name: r128, model: {type: unicycle, v_max: 2, w_max: 2}, start: [551.99176206071024, 573.2037093230673, 3.9458403729087803], behavior: go128}
  - {name: r129, model: {type: unicycle, v_max: 2, w_max: 2}, start: [548.3793447886386, 576.66063848141619, 3.95212355821596], behavior: go129}
  - {name: r130, model: {type: unicycle, v_max: 2, w_max: 2}, start: [544.74527843901058, 580.094802065159, 3.9584067435231391], behavior: go130}
  - {name: r131, model: {type: unicycle, v_max: 2, w_max: 2}, start: [541.08970647854289, 583.50606449939778, 3.9646899288303192], behavior: go131}
  - {name: r132, model: {type: unicycle, v_max: 2, w_max: 2}, start: [537.41277322295764, 586.89429111333254, 3.9709731141374984], behavior: go132}
  - {name: r133, model: {type: unicycle, v_max: 2, w_max: 2}, start: [533.71462383128357, 590.25934814557809, 3.9772562994446781], behavior: go133}
  - {name: r134, model: {type: unicycle, v_max: 2, w_max: 2}, start: [529.99540430012632, 593.60110274944464, 3.9835394847518577], behavior: go134}
  - {name: r135, model: {type: unicycle, v_max: 2, w_max: 2}, start: [526.25526145790491, 596.91942299818265, 3.9898226700590373], behavior: go135}
  - {name: r136, model: {type: unicycle, v_max: 2, w_max: 2}, start: [522.49434295905439, 600.2141778901904, 3.996105855366217], behavior: go136}
  - {name: r137, model: {type: unicycle, v_max: 2, w_max: 2}, start: [518.71279727819751, 603.48523735418644, 4.0023890406733962], behavior: go137}
  - {name: r138, model: {type: unicycle, v_max: 2, w_max: 2}, start: [514.91077370428263, 606.73247225434386, 4.0086722259805763], behavior: go138}
  - {name: r139, model: {type: unicycle, v_max: 2, w_max: 2}, start: [511.08842233469045, 609.95575439538914, 4.0149554112877555], behavior: go139}
  - {name: r140, model: {type: unicycle, v_max: 2, w_max: 2}, start: [507.24589406930801, 613.15495652766242, 4.0212385965949355], behavior: go140}
  - {name: r141, model: {type: unicycle, v_max: 2, w_max: 2}, start: [503.3833406045718, 616.32995235214139, 4.0275217819021147], behavior: go141}
  - {name: r142, model: {type: unicycle, v_max: 2, w_max: 2}, start: [499.50091442747879, 619.48061652542742, 4.0338049672092939], behavior: go142}
  - {name: r143, model: {type: unicycle, v_max: 2, w_max: 2}, start: [495.59876880956676, 622.6068246646937, 4.040088152516474], behavior: go143}
  - {name: r144, model: {type: unicycle, v_max: 2, w_max: 2}, start: [491.67705780086317, 625.70845335259605, 4.0463713378236532], behavior: go144}
  - {name: r145, model: {type: unicycle, v_max: 2, w_max: 2}, start: [487.73593622380372, 628.78538014214428, 4.0526545231308333], behavior: go145}
  - {name: r146, model: {type: unicycle, v_max: 2, w_max: 2}, start: [483.77555966711958, 631.83748356153762, 4.0589377084380125], behavior: go146}
  - {name: r147, model: {type: unicycle, v_max: 2, w_max: 2}, start: [479.79608447969633, 634.86464311895907, 4.0652208937451926], behavior: go147}
  - {name: r148, model: {type: unicycle, v_max: 2, w_max: 2}, start: [475.79766776440039, 637.86673930733241, 4.0715040790523718], behavior: go148}
  - {name: r149, model: {type: unicycle, v_max: 2, w_max: 2}, start: [471.78046737187708, 640.84365360904087, 4.0777872643595519], behavior: go149}
  - {name: r150, model: {type: unicycle, v_max: 2, w_max: 2}, start: [467.74464189431956, 643.79526850060495, 4.0840704496667311], behavior: go150}
  - {name: r151, model: {type: unicycle, v_max: 2, w_max: 2}, start: [463.69035065920718, 646.72146745732255, 4.0903536349739102], behavior: go151}
  - {name: r152, model: {type: unicycle, v_max: 2, w_max: 2}, start: [459.61775372301577, 649.62213495786943, 4.0966368202810903], behavior: go152}
  - {name: r153, model: {type: unicycle, v_max: 2, w_max: 2}, start: [455.52701186489901, 652.49715648885967, 4.1029200055882695], behavior: go153}
  - {name: r154, model: {type: unicycle, v_max: 2, w_max: 2}, start: [451.41828658034103, 655.34641854936558, 4.1092031908954496], behavior: go154}
  - {name: r155, model: {type: unicycle, v_max: 2, w_max: 2}, start: [447.29174007478076, 658.16980865540006, 4.1154863762026288], behavior: go155}
  - {name: r156, model: {type: unicycle, v_max: 2, w_max: 2}, start: [443.14753525720857, 660.96721534435596, 4.1217695615098089], behavior: go156}
  - {name: r157, model: {type: unicycle, v_max: 2, w_max: 2}, start: [438.9858357337344, 663.73852817940735, 4.1280527468169881], behavior: go157}
  - {name: r158, model: {type: unicycle, v_max: 2, w_max: 2}, start: [434.8068058011296, 666.48363775386861, 4.1343359321241682], behavior: go158}
  - {name: r159, model: {type: unicycle, v_max: 2, w_max: 2}, start: [430.61061044034045, 669.20243569551394, 4.1406191174313474], behavior: go159}
  - {name: r160, model: {type: unicycle, v_max: 2, w_max: 2}, start: [426.39741530997435, 671.89481467085636, 4.1469023027385266], behavior: go160}
  - {name: r161, model: {type: unicycle, v_max: 2, w_max: 2}, start: [422.16738673976141, 674.56066838938352, 4.1531854880457066], behavior: go161}
  - {name: r162, model: {type: unicycle, v_max: 2, w_max: 2}, start: [417.92069172398607, 677.19989160775572, 4.1594686733528858], behavior: go162}
  - {name: r163, model: {type: unicycle, v_max: 2, w_max: 2}, start: [413.6574979148964, 679.81238013395921, 4.1657518586600659], behavior: go163}
  - {name: r164, model: {type: unicycle, v_max: 2, w_max: 2}, start: [409.37797361608432, 682.3980308314201, 4.1720350439672451], behavior: go164}
  - {name: r165, model: {type: unicycle, v_max: 2, w_max: 2}, start: [405.082287775841, 684.95674162307637, 4.1783182292744243], behavior: go165}
  - {name: r166, model: {type: unicycle, v_max: 2, w_max: 2}, start: [400.77060998048813, 687.48841149540738, 4.1846014145816044], behavior: go166}
  - {name: r167, model: {type: unicycle, v_max: 2, w_max: 2}, start: [396.44311044768278, 689.99294050242099, 4.1908845998887845], behavior: go167}
  - {name: r168, model: {type: unicycle, v_max: 2, w_max: 2}, start: [392.09996001969614, 692.47022976960091, 4.1971677851959637], behavior: go168}
  - {name: r169, model: {type: unicycle, v_max: 2, w_max: 2}, start: [387.74133015667053, 694.92018149780836, 4.2034509705031429], behavior: go169}
  - {name: r170, model: {type: unicycle, v_max: 2, w_max: 2}, start: [383.36739292984998, 697.34269896714432, 4.209734155810323], behavior: go170}
  - {name: r171, model: {type: unicycle, v_max: 2, w_max: 2}, start: [378.97832101478656, 699.73768654076684, 4.2160173411175021], behavior: go171}
  - {name: r172, model: {type: unicycle, v_max: 2, w_max: 2}, start: [374.57428768452434, 702.10504966866768, 4.2223005264246822], behavior: go172}
  - {name: r173, model: {type: unicycle, v_max: 2, w_max: 2}, start: [370.15546680275838, 704.44469489140397, 4.2285837117318614], behavior: go173}
  - {name: r174, model: {type: unicycle, v_max: 2, w_max: 2}, start: [365.72203281697051, 706.75652984378848, 4.2348668970390406], behavior: go174}
  - {name: r175, model: {type: unicycle, v_max: 2, w_max: 2}, start: [361.27416075154349, 709.04046325853574, 4.2411500823462207], behavior: go175}
  - {name: r176, model: {type: unicycle, v_max: 2, w_max: 2}, start: [356.81202620085065, 711.29640496986531, 4.2474332676533999], behavior: go176}
  - {name: r177, model: {type: unicycle, v_max: 2, w_max: 2}, start: [352.3358053223231, 713.52426591706126, 4.25371645296058], behavior: go177}
  - {name: r178, model: {type: unicycle, v_max: 2, w_max: 2}, start: [347.84567482949711, 715.72395814798801, 4.2599996382677592], behavior: go178}
  - {name: r179, model: {type: unicycle, v_max: 2, w_max: 2}, start: [343.34181198503614, 717.89539482256282, 4.2662828235749393], behavior: go179}
  - {name: r180, model: {type: unicycle, v_max: 2, w_max: 2}, start: [338.8243945937333, 720.03849021618373, 4.2725660088821185], behavior: go180}
  - {name: r181, model: {type: unicycle, v_max: 2, w_max: 2}, start: [334.29360099549211, 722.15315972311441, 4.2788491941892985], behavior: go181}
  - {name: r182, model: {type: unicycle, v_max: 2, w_max: 2}, start: [329.74961005828612, 724.23931985982324, 4.2851323794964777], behavior: go182}
  - {name: r183, model: {type: unicycle, v_max: 2, w_max: 2}, start: [325.19260117109667, 726.29688826828055, 4.2914155648036569], behavior: go183}
  - {name: r184, model: {type: unicycle, v_max: 2, w_max: 2}, start: [320.6227542368319, 728.32578371920852, 4.297698750110837], behavior: go184}
  - {name: r185, model: {type: unicycle, v_max: 2, w_max: 2}, start: [316.04024966522405, 730.32592611528855, 4.3039819354180162], behavior: go185}
  - {name: r186, model: {type: unicycle, v_max: 2, w_max: 2}, start: [311.44526836570691, 732.29723649432401, 4.3102651207251963], behavior: go186}
  - {name: r187, model: {type: unicycle, v_max: 2, w_max: 2}, start: [306.83799174027422, 734.23963703235643, 4.3165483060323755], behavior: go187}
  - {name: r188, model: {type: unicycle, v_max: 2, w_max: 2}, start: [302.21860167631871, 736.15305104673837, 4.3228314913395556], behavior: go188}
  - {name: r189, model: {type: unicycle, v_max: 2, w_max: 2}, start: [297.58728053945003, 738.03740299916092, 4.3291146766467348], behavior: go189}
  - {name: r190, model: {type: unicycle, v_max: 2, w_max: 2}, start: [292.94421116629667, 739.89261849863544, 4.3353978619539149], behavior: go190}
  - {name: r191, model: {type: unicycle, v_max: 2, w_max: 2}, start: [288.2895768572875, 741.7186243044307, 4.3416810472610941], behavior: go191}
  - {name: r192, model: {type: unicycle, v_max: 2, w_max: 2}, start: [283.62356136941463, 743.51534832896425, 4.3479642325682732], behavior: go192}
  - {name: r193, model: {type: unicycle, v_max: 2, w_max: 2}, start: [278.94634890898021, 745.282719640648, 4.3542474178754533], behavior: go193}
  - {name: r194, model: {type: unicycle, v_max: 2, w_max: 2}, start: [274.25812412432373, 747.02066846668856, 4.3605306031826325], behavior: go194}
  - {name: r195, model: {type: unicycle, v_max: 2, w_max: 2}, start: [269.55907209853177, 748.72912619584247, 4.3668137884898126], behavior: go195}
  - {name: r196, model: {type: unicycle, v_max: 2, w_max: 2}, start: [264.84937834213235, 750.40802538112371, 4.3730969737969918], behavior: go196}
  - {name: r197, model: {type: unicycle, v_max: 2, w_max: 2}, start: [260.12922878577103, 752.05729974246719, 4.379380159104171], behavior: go197}
  - {name: r198, model: {type: unicycle, v_max: 2, w_max: 2}, start: [255.39880977286941, 753.67688416934539, 4.3856633444113511], behavior: go198}
  - {name: r199, model: {type: unicycle, v_max: 2, w_max: 2}, start: [250.65830805227094, 755.26671472333794, 4.3919465297185312], behavior: go199}
  - {name: r200, model: {type: unicycle, v_max: 2, w_max: 2}, start: [245.90791077086652, 756.82672864065705, 4.3982297150257104], behavior: go200}
  - {name: r201, model: {type: unicycle, v_max: 2, w_max: 2}, start: [241.14780546620653, 758.35686433462433, 4.4045129003328896], behavior: go201}
  - {name: r202, model: {type: unicycle, v_max: 2, w_max: 2}, start: [236.37818005909787, 759.85706139810259, 4.4107960856400696], behavior: go202}
  - {name: r203, model: {type: unicycle, v_max: 2, w_max: 2}, start: [231.59922284618492, 761.3272606058805, 4.4170792709472488], behavior: go203}
  - {name: r204, model: {type: unicycle, v_max: 2, w_max: 2}, start: [226.81112249251521, 762.76740391701082, 4.4233624562544289], behavior: go204}
  - {name: r205, model: {type: unicycle, v_max: 2, w_max: 2}, start: [222.01406802409238, 764.17743447710154, 4.4296456415616081], behavior: go205}
  - {name: r206, model: {type: unicycle, v_max: 2, w_max: 2}, start: [217.20824882041305, 765.55729662056035, 4.4359288268687873], behavior: go206}
  - {name: r207, model: {type: unicycle, v_max: 2, w_max: 2}, start: [212.39385460699026, 766.90693587279281, 4.4422120121759674], behavior: go207}
  - {name: r208, model: {type: unicycle, v_max: 2, w_max: 2}, start: [207.5710754478639, 768.22629895235184, 4.4484951974831475], behavior: go208}
  - {name: r209, model: {type: unicycle, v_max: 2, w_max: 2}, start: [202.74010173809785, 769.51533377304236, 4.4547783827903267], behavior: go209}
  - {name: r210, model: {type: unicycle, v_max: 2, w_max: 2}, start: [197.90112419626166, 770.77398944597689, 4.4610615680975059], behavior: go210}
  - {name: r211, model: {type: unicycle, v_max: 2, w_max: 2}, start: [193.05433385690321, 772.00221628158465, 4.467344753404686], behavior: go211}
  - {name: r212, model: {type: unicycle, v_max: 2, w_max: 2}, start: [188.1999220630062, 773.19996579157294, 4.4736279387118651], behavior: go212}
  - {name: r213, model: {type: unicycle, v_max: 2, w_max: 2}, start: [183.33808045843588, 774.36719069084222, 4.4799111240190452], behavior: go213}
  - {name: r214, model: {type: unicycle, v_max: 2, w_max: 2}, start: [178.46900098037412, 775.50384489935209, 4.4861943093262244], behavior: go214}
  - {name: r215, model: {type: unicycle, v_max: 2, w_max: 2}, start: [173.59287585174172, 776.60988354394055, 4.4924774946334036], behavior: go215}
  - {name: r216, model: {type: unicycle, v_max: 2, w_max: 2}, start: [168.70989757360911, 777.68526296009588, 4.4987606799405837], behavior: go216}
  - {name: r217, model: {type: unicycle, v_max: 2, w_max: 2}, start: [163.82025891759793, 778.72994069367996, 4.5050438652477638], behavior: go217}
  - {name: r218, model: {type: unicycle, v_max: 2, w_max: 2}, start: [158.92415291827004, 779.74387550260474, 4.511327050554943], behavior: go218}
  - {name: r219, model: {type: unicycle, v_max: 2, w_max: 2}, start: [154.02177286550634, 780.72702735845996, 4.5176102358621222], behavior: go219}
  - {name: r220, model: {type: unicycle, v_max: 2, w_max: 2}, start: [149.11331229687764, 781.67935744809392, 4.5238934211693023], behavior: go220}
  - {name: r221, model: {type: unicycle, v_max: 2, w_max: 2}, start: [144.19896499000245, 782.60082817514524, 4.5301766064764815], behavior: go221}
  - {name: r222, model: {type: unicycle, v_max: 2, w_max: 2}, start: [139.27892495489749, 783.49140316152739, 4.5364597917836615], behavior: go222}
  - {name: r223, model: {type: unicycle, v_max: 2, w_max: 2}, start: [134.35338642631905, 784.35104724886503, 4.5427429770908407], behavior: go223}
  - {name: r224, model: {type: unicycle, v_max: 2, w_max: 2}, start: [129.42254385609451, 785.17972649988133, 4.5490261623980199], behavior: go224}
  - {name: r225, model: {type: unicycle, v_max: 2, w_max: 2}, start: [124.48659190544522, 785.97740819973853, 4.5553093477052], behavior: go225}
  - {name: r226, model: {type: unicycle, v_max: 2, w_max: 2}, start: [119.54572543730272, 786.7440608573288, 4.5615925330123801], behavior: go226}
  - {name: r227, model: {type: unicycle, v_max: 2, w_max: 2}, start: [114.60013950861517, 787.47965420651792, 4.5678757183195593], behavior: go227}
  - {name: r228, model: {type: unicycle, v_max: 2, w_max: 2}, start: [109.65002936264655, 788.18415920734026, 4.5741589036267385], behavior: go228}
  - {name: r229, model: {type: unicycle, v_max: 2, w_max: 2}, start: [104.69559042126957, 788.85754804714452, 4.5804420889339186], behavior: go229}
  - {name: r230, model: {type: unicycle, v_max: 2, w_max: 2}, start: [99.737018277250357, 789.4997941416924, 4.5867252742410978], behavior: go230}
  - {name: r231, model: {type: unicycle, v_max: 2, w_max: 2}, start: [94.774508686526687, 790.1108721362076, 4.5930084595482779], behavior: go231}
  - {name: r232, model: {type: unicycle, v_max: 2, w_max: 2}, start: [89.808257560480016, 790.69075790637748, 4.5992916448554571], behavior: go232}
  - {name: r233, model: {type: unicycle, v_max: 2, w_max: 2}, start: [84.838460958201395, 791.23942855930466, 4.6055748301626362], behavior: go233}
  - {name: r234, model: {type: unicycle, v_max: 2, w_max: 2}, start: [79.865315078750683, 791.75686243441112, 4.6118580154698163], behavior: go234}
  - {name: r235, model: {type: unicycle, v_max: 2, w_max: 2}, start: [74.889016253411995, 792.24303910429364, 4.6181412007769964], behavior: go235}
  - {name: r236, model: {type: unicycle, v_max: 2, w_max: 2}, start: [69.909760937942323, 792.6979393755297, 4.6244243860841756], behavior: go236}
  - {name: r237, model: {type: unicycle, v_max: 2, w_max: 2}, start: [64.927745704815337, 793.1215452894354, 4.6307075713913548], behavior: go237}
  - {name: r238, model: {type: unicycle, v_max: 2, w_max: 2}, start: [59.94316723546202, 793.51384012277481, 4.6369907566985349], behavior: go238}
  - {name: r239, model: {type: unicycle, v_max: 2, w_max: 2}, start: [54.956222312505581, 793.87480838841941, 4.6432739420057141], behavior: go239}
  - {name: r240, model: {type: unicycle, v_max: 2, w_max: 2}, start: [49.967107811992186, 794.20443583596023, 4.6495571273128942], behavior: go240}
  - {name: r241, model: {type: unicycle, v_max: 2, w_max: 2}, start: [44.976020695619596, 794.5027094522701, 4.6558403126200734], behavior: go241}
  - {name: r242, model: {type: unicycle, v_max: 2, w_max: 2}, start: [39.983158002961567, 794.76961746201732, 4.6621234979272526], behavior: go242}
  - {name: r243, model: {type: unicycle, v_max: 2, w_max: 2}, start: [34.988716843687541, 795.00514932813076, 4.6684066832344326], behavior: go243}
  - {name: r244, model: {type: unicycle, v_max: 2, w_max: 2}, start: [29.992894389782805, 795.20929575221544, 4.6746898685416127], behavior: go244}
  - {name: r245, model: {type: unicycle, v_max: 2, w_max: 2}, start: [24.995887867763802, 795.38204867492038, 4.6809730538487919], behavior: go245}
  - {name: r246, model: {type: unicycle, v_max: 2, w_max: 2}, start: [19.997894550891417, 795.52340127625564, 4.6872562391559711], behavior: go246}
  - {name: r247, model: {type: unicycle, v_max: 2, w_max: 2}, start: [14.999111751384042, 795.63334797586299, 4.6935394244631512], behavior: go247}
  - {name: r248, model: {type: unicycle, v_max: 2, w_max: 2}, start: [9.999736812627491, 795.71188443323467, 4.6998226097703304], behavior: go248}
  - {name: r249, model: {type: unicycle, v_max: 2, w_max: 2}, start: [4.9999671013836942, 795.75900754788586, 4.7061057950775105], behavior: go249}
  - {name: r250, model: {type: unicycle, v_max: 2, w_max: 2}, start: [4.8727147906492196e-14, 795.77471545947674, 4.7123889803846897], behavior: go250}
  - {name: r251, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-4.9999671013835965, 795.75900754788586, 4.7186721656918689], behavior: go251}
  - {name: r252, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-9.9997368126273933, 795.71188443323467, 4.724955350999049], behavior: go252}
  - {name: r253, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-14.999111751384122, 795.63334797586299, 4.731238536306229], behavior: go253}
  - {name: r254, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-19.997894550891317, 795.52340127625564, 4.7375217216134082], behavior: go254}
  - {name: r255, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-24.995887867763706, 795.38204867492038, 4.7438049069205874], behavior: go255}
  - {name: r256, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-29.992894389782887, 795.20929575221544, 4.7500880922277675], behavior: go256}
  - {name: r257, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-34.988716843687442, 795.00514932813076, 4.7563712775349467], behavior: go257}
  - {name: r258, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-39.983158002961467, 794.76961746201732, 4.7626544628421268], behavior: go258}
  - {name: r259, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-44.976020695619667, 794.5027094522701, 4.768937648149306], behavior: go259}
  - {name: r260, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-49.967107811991916, 794.20443583596023, 4.7752208334564852], behavior: go260}
  - {name: r261, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-54.956222312505311, 793.87480838841941, 4.7815040187636653], behavior: go261}
  - {name: r262, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-59.943167235462099, 793.51384012277481, 4.7877872040708453], behavior: go262}
  - {name: r263, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-64.927745704815237, 793.1215452894354, 4.7940703893780245], behavior: go263}
  - {name: r264, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-69.909760937942224, 792.6979393755297, 4.8003535746852037], behavior: go264}
  - {name: r265, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-74.889016253412066, 792.24303910429364, 4.8066367599923838], behavior: go265}
  - {name: r266, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-79.865315078750584, 791.75686243441112, 4.812919945299563], behavior: go266}
  - {name: r267, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-84.838460958201296, 791.23942855930466, 4.8192031306067431], behavior: go267}
  - {name: r268, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-89.808257560480087, 790.69075790637748, 4.8254863159139223], behavior: go268}
  - {name: r269, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-94.774508686526588, 790.1108721362076, 4.8317695012211015], behavior: go269}
  - {name: r270, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-99.737018277250272, 789.4997941416924, 4.8380526865282816], behavior: go270}
  - {name: r271, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-104.69559042126949, 788.85754804714452, 4.8443358718354608], behavior: go271}
  - {name: r272, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-109.65002936264644, 788.18415920734026, 4.8506190571426409], behavior: go272}
  - {name: r273, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-114.60013950861509, 787.47965420651792, 4.8569022424498201], behavior: go273}
  - {name: r274, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-119.54572543730278, 786.74406085732869, 4.8631854277570001], behavior: go274}
  - {name: r275, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-124.48659190544514, 785.97740819973853, 4.8694686130641793], behavior: go275}
  - {name: r276, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-129.42254385609439, 785.17972649988133, 4.8757517983713594], behavior: go276}
  - {name: r277, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-134.3533864263191, 784.35104724886503, 4.8820349836785386], behavior: go277}
  - {name: r278, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-139.27892495489741, 783.4914031615275, 4.8883181689857178], behavior: go278}
  - {name: r279, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-144.19896499000237, 782.60082817514524, 4.8946013542928979], behavior: go279}
  - {name: r280, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-149.11331229687769, 781.67935744809392, 4.9008845396000771], behavior: go280}
  - {name: r281, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-154.02177286550625, 780.72702735845996, 4.9071677249072572], behavior: go281}
  - {name: r282, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-158.92415291826978, 779.74387550260474, 4.9134509102144364], behavior: go282}
  - {name: r283, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-163.82025891759801, 778.72994069367996, 4.9197340955216164], behavior: go283}
  - {name: r284, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-168.709897573609, 777.68526296009588, 4.9260172808287956], behavior: go284}
  - {name: r285, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-173.59287585174161, 776.60988354394067, 4.9323004661359757], behavior: go285}
  - {name: r286, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-178.4690009803742, 775.50384489935209, 4.9385836514431549], behavior: go286}
  - {name: r287, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-183.33808045843577, 774.36719069084234, 4.9448668367503341], behavior: go287}
  - {name: r288, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-188.19992206300611, 773.19996579157294, 4.9511500220575142], behavior: go288}
  - {name: r289, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-193.05433385690327, 772.00221628158454, 4.9574332073646934], behavior: go289}
  - {name: r290, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-197.90112419626158, 770.77398944597701, 4.9637163926718735], behavior: go290}
  - {name: r291, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-202.74010173809776, 769.51533377304247, 4.9699995779790527], behavior: go291}
  - {name: r292, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-207.57107544786402, 768.22629895235184, 4.9762827632862319], behavior: go292}
  - {name: r293, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-212.39385460698998, 766.90693587279281, 4.982565948593412], behavior: go293}
  - {name: r294, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-217.20824882041296, 765.55729662056046, 4.988849133900592], behavior: go294}
  - {name: r295, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-222.01406802409241, 764.17743447710154, 4.9951323192077712], behavior: go295}
  - {name: r296, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-226.81112249251512, 762.76740391701094, 5.0014155045149504], behavior: go296}
  - {name: r297, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-231.5992228461848, 761.3272606058805, 5.0076986898221305], behavior: go297}
  - {name: r298, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-236.37818005909796, 759.85706139810259, 5.0139818751293097], behavior: go298}
  - {name: r299, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-241.14780546620639, 758.35686433462433, 5.0202650604364898], behavior: go299}
  - {name: r300, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-245.90791077086644, 756.82672864065705, 5.026548245743669], behavior: go300}
  - {name: r301, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-250.65830805227102, 755.26671472333794, 5.0328314310508482], behavior: go301}
  - {name: r302, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-255.39880977286933, 753.67688416934539, 5.0391146163580283], behavior: go302}
  - {name: r303, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-260.12922878577075, 752.05729974246731, 5.0453978016652075], behavior: go303}
  - {name: r304, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-264.8493783421323, 750.40802538112371, 5.0516809869723875], behavior: go304}
  - {name: r305, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-269.55907209853166, 748.72912619584247, 5.0579641722795667], behavior: go305}
  - {name: r306, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-274.25812412432361, 747.02066846668856, 5.0642473575867468], behavior: go306}
  - {name: r307, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-278.94634890898033, 745.28271964064788, 5.070530542893926], behavior: go307}
  - {name: r308, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-283.62356136941457, 743.51534832896436, 5.0768137282011061], behavior: go308}
  - {name: r309, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-288.28957685728739, 741.7186243044307, 5.0830969135082853], behavior: go309}
  - {name: r310, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-292.94421116629678, 739.89261849863544, 5.0893800988154645], behavior: go310}
  - {name: r311, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-297.58728053944992, 738.03740299916092, 5.0956632841226446], behavior: go311}
  - {name: r312, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-302.21860167631866, 736.15305104673837, 5.1019464694298238], behavior: go312}
  - {name: r313, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-306.83799174027428, 734.23963703235643, 5.1082296547370039], behavior: go313}
  - {name: r314, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-311.44526836570662, 732.29723649432412, 5.1145128400441831], behavior: go314}
  - {name: r315, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-316.040249665224, 730.32592611528867, 5.1207960253513631], behavior: go315}
  - {name: r316, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-320.62275423683195, 728.32578371920852, 5.1270792106585423], behavior: go316}
  - {name: r317, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-325.19260117109656, 726.29688826828067, 5.1333623959657224], behavior: go317}
  - {name: r318, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-329.74961005828607, 724.23931985982324, 5.1396455812729016], behavior: go318}
  - {name: r319, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-334.29360099549217, 722.1531597231143, 5.1459287665800808], behavior: go319}
  - {name: r320, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-338.8243945937333, 720.03849021618362, 5.1522119518872609], behavior: go320}
  - {name: r321, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-343.34181198503592, 717.89539482256282, 5.1584951371944401], behavior: go321}
  - {name: r322, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-347.845674829497, 715.72395814798813, 5.1647783225016202], behavior: go322}
  - {name: r323, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-352.33580532232298, 713.52426591706137, 5.1710615078087994], behavior: go323}
  - {name: r324, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-356.81202620085037, 711.29640496986542, 5.1773446931159786], behavior: go324}
  - {name: r325, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-361.27416075154343, 709.04046325853585, 5.1836278784231586], behavior: go325}
  - {name: r326, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-365.72203281697045, 706.7565298437886, 5.1899110637303387], behavior: go326}
  - {name: r327, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-370.15546680275827, 704.44469489140408, 5.1961942490375179], behavior: go327}
  - {name: r328, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-374.57428768452411, 702.1050496686679, 5.2024774343446971], behavior: go328}
  - {name: r329, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-378.97832101478667, 699.73768654076684, 5.2087606196518772], behavior: go329}
  - {name: r330, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-383.36739292984976, 697.34269896714432, 5.2150438049590564], behavior: go330}
  - {name: r331, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-387.74133015667047, 694.92018149780847, 5.2213269902662365], behavior: go331}
  - {name: r332, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-392.09996001969637, 692.47022976960079, 5.2276101755734157], behavior: go332}
  - {name: r333, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-396.44311044768267, 689.99294050242111, 5.2338933608805949], behavior: go333}
  - {name: r334, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-400.77060998048825, 687.48841149540738, 5.240176546187775], behavior: go334}
  - {name: r335, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-405.08228777584094, 684.95674162307648, 5.246459731494955], behavior: go335}
  - {name: r336, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-409.3779736160842, 682.3980308314201, 5.2527429168021342], behavior: go336}
  - {name: r337, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-413.65749791489623, 679.81238013395932, 5.2590261021093134], behavior: go337}
  - {name: r338, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-417.92069172398618, 677.19989160775572, 5.2653092874164935], behavior: go338}
  - {name: r339, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-422.16738673976113, 674.56066838938375, 5.2715924727236727], behavior: go339}
  - {name: r340, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-426.39741530997429, 671.89481467085636, 5.2778756580308528], behavior: go340}
  - {name: r341, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-430.61061044034034, 669.20243569551405, 5.284158843338032], behavior: go341}
  - {name: r342, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-434.8068058011296, 666.48363775386861, 5.2904420286452112], behavior: go342}
  - {name: r343, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-438.98583573373435, 663.73852817940735, 5.2967252139523913], behavior: go343}
  - {name: r344, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-443.14753525720857, 660.96721534435608, 5.3030083992595713], behavior: go344}
  - {name: r345, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-447.29174007478088, 658.16980865539995, 5.3092915845667505], behavior: go345}
  - {name: r346, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-451.41828658034086, 655.34641854936569, 5.3155747698739297], behavior: go346}
  - {name: r347, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-455.52701186489912, 652.49715648885956, 5.3218579551811098], behavior: go347}
  - {name: r348, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-459.6177537230156, 649.62213495786955, 5.328141140488289], behavior: go348}
  - {name: r349, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-463.69035065920701, 646.72146745732266, 5.3344243257954691], behavior: go349}
  - {name: r350, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-467.74464189431944, 643.79526850060495, 5.3407075111026483], behavior: go350}
  - {name: r351, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-471.78046737187708, 640.84365360904087, 5.3469906964098275], behavior: go351}
  - {name: r352, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-475.79766776440005, 637.86673930733275, 5.3532738817170067], behavior: go352}
  - {name: r353, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-479.79608447969645, 634.86464311895907, 5.3595570670241877], behavior: go353}
  - {name: r354, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-483.77555966711969, 631.83748356153762, 5.3658402523313669], behavior: go354}
  - {name: r355, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-487.73593622380344, 628.7853801421445, 5.3721234376385461], behavior: go355}
  - {name: r356, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-491.67705780086334, 625.70845335259594, 5.3784066229457261], behavior: go356}
  - {name: r357, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-495.59876880956665, 622.60682466469382, 5.3846898082529053], behavior: go357}
  - {name: r358, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-499.50091442747868, 619.48061652542742, 5.3909729935600854], behavior: go358}
  - {name: r359, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-503.38334060457174, 616.32995235214139, 5.3972561788672646], behavior: go359}
  - {name: r360, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-507.24589406930801, 613.15495652766242, 5.4035393641744438], behavior: go360}
  - {name: r361, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-511.08842233469022, 609.95575439538936, 5.409822549481623], behavior: go361}
  - {name: r362, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-514.91077370428275, 606.73247225434386, 5.416105734788804], behavior: go362}
  - {name: r363, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-518.71279727819763, 603.48523735418632, 5.4223889200959832], behavior: go363}
  - {name: r364, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-522.49434295905428, 600.21417789019063, 5.4286721054031624], behavior: go364}
  - {name: r365, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-526.25526145790502, 596.91942299818254, 5.4349552907103424], behavior: go365}
  - {name: r366, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-529.99540430012632, 593.60110274944475, 5.4412384760175216], behavior: go366}
  - {name: r367, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-533.71462383128346, 590.25934814557809, 5.4475216613247017], behavior: go367}
  - {name: r368, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-537.41277322295764, 586.89429111333254, 5.4538048466318809], behavior: go368}
  - {name: r369, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-541.08970647854301, 583.50606449939778, 5.4600880319390601], behavior: go369}
  - {name: r370, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-544.74527843901024, 580.09480206515923, 5.4663712172462393], behavior: go370}
  - {name: r371, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-548.37934478863872, 576.66063848141619, 5.4726544025534203], behavior: go371}
  - {name: r372, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-551.99176206071013, 573.20370932306741, 5.4789375878605995], behavior: go372}
  - {name: r373, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-555.58238764317696, 569.72415106375627, 5.4852207731677787], behavior: go373}
  - {name: r374, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-559.15107978428932, 566.222101070485, 5.4915039584749588], behavior: go374}
  - {name: r375, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-562.69769759819133, 562.69769759819133, 5.497787143782138], behavior: go375}
  - {name: r376, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-566.22210107048511, 559.1510797842891, 5.504070329089318], behavior: go376}
  - {name: r377, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-569.72415106375627, 555.58238764317707, 5.5103535143964972], behavior: go377}
  - {name: r378, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-573.2037093230673, 551.99176206071024, 5.5166366997036764], behavior: go378}
  - {name: r379, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-576.66063848141607, 548.37934478863883, 5.5229198850108556], behavior: go379}
  - {name: r380, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-580.09480206515923, 544.74527843901035, 5.5292030703180366], behavior: go380}
  - {name: r381, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-583.50606449939767, 541.08970647854312, 5.5354862556252158], behavior: go381}
  - {name: r382, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-586.89429111333243, 537.41277322295775, 5.541769440932395], behavior: go382}
  - {name: r383, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-590.25934814557797, 533.71462383128357, 5.5480526262395742], behavior: go383}
  - {name: r384, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-593.60110274944464, 529.99540430012632, 5.5543358115467543], behavior: go384}
  - {name: r385, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-596.91942299818277, 526.25526145790479, 5.5606189968539343], behavior: go385}
  - {name: r386, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-600.21417789019051, 522.49434295905439, 5.5669021821611135], behavior: go386}
  - {name: r387, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-603.48523735418644, 518.71279727819751, 5.5731853674682927], behavior: go387}
  - {name: r388, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-606.73247225434375, 514.91077370428286, 5.5794685527754719], behavior: go388}
  - {name: r389, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-609.95575439538925, 511.08842233469028, 5.5857517380826529], behavior: go389}
  - {name: r390, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-613.15495652766231, 507.24589406930806, 5.5920349233898321], behavior: go390}
  - {name: r391, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-616.32995235214128, 503.3833406045718, 5.5983181086970113], behavior: go391}
  - {name: r392, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-619.48061652542742, 499.50091442747885, 5.6046012940041905], behavior: go392}
  - {name: r393, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-622.6068246646937, 495.59876880956682, 5.6108844793113706], behavior: go393}
  - {name: r394, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-625.70845335259571, 491.67705780086345, 5.6171676646185498], behavior: go394}
  - {name: r395, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-628.78538014214439, 487.73593622380349, 5.6234508499257299], behavior: go395}
  - {name: r396, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-631.83748356153774, 483.77555966711952, 5.6297340352329091], behavior: go396}
  - {name: r397, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-634.86464311895895, 479.7960844796965, 5.6360172205400882], behavior: go397}
  - {name: r398, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-637.86673930733264, 475.79766776440022, 5.6423004058472692], behavior: go398}
  - {name: r399, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-640.84365360904087, 471.78046737187719, 5.6485835911544484], behavior: go399}
  - {name: r400, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-643.79526850060483, 467.74464189431967, 5.6548667764616276], behavior: go400}
  - {name: r401, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-646.72146745732255, 463.69035065920718, 5.6611499617688068], behavior: go401}
  - {name: r402, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-649.62213495786943, 459.61775372301577, 5.6674331470759869], behavior: go402}
  - {name: r403, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-652.49715648885945, 455.52701186489929, 5.6737163323831661], behavior: go403}
  - {name: r404, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-655.34641854936558, 451.41828658034098, 5.6799995176903462], behavior: go404}
  - {name: r405, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-658.16980865539995, 447.29174007478093, 5.6862827029975254], behavior: go405}
  - {name: r406, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-660.96721534435596, 443.14753525720863, 5.6925658883047046], behavior: go406}
  - {name: r407, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-663.73852817940747, 438.98583573373418, 5.6988490736118855], behavior: go407}
  - {name: r408, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-666.48363775386849, 434.80680580112977, 5.7051322589190647], behavior: go408}
  - {name: r409, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-669.20243569551394, 430.61061044034045, 5.7114154442262439], behavior: go409}
  - {name: r410, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-671.89481467085636, 426.39741530997446, 5.7176986295334231], behavior: go410}
  - {name: r411, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-674.56066838938364, 422.1673867397613, 5.7239818148406032], behavior: go411}
  - {name: r412, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-677.19989160775572, 417.92069172398635, 5.7302650001477824], behavior: go412}
  - {name: r413, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-679.81238013395921, 413.65749791489628, 5.7365481854549625], behavior: go413}
  - {name: r414, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-682.39803083141999, 409.37797361608432, 5.7428313707621417], behavior: go414}
  - {name: r415, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-684.95674162307637, 405.082287775841, 5.7491145560693209], behavior: go415}
  - {name: r416, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-687.48841149540749, 400.77060998048808, 5.7553977413765018], behavior: go416}
  - {name: r417, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-689.99294050242099, 396.44311044768284, 5.761680926683681], behavior: go417}
  - {name: r418, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-692.47022976960091, 392.0999600196962, 5.7679641119908602], behavior: go418}
  - {name: r419, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-694.92018149780836, 387.74133015667053, 5.7742472972980394], behavior: go419}
  - {name: r420, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-697.34269896714432, 383.36739292984993, 5.7805304826052195], behavior: go420}
  - {name: r421, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-699.73768654076673, 378.97832101478679, 5.7868136679123987], behavior: go421}
  - {name: r422, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-702.10504966866779, 374.57428768452422, 5.7930968532195788], behavior: go422}
  - {name: r423, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-704.44469489140397, 370.15546680275844, 5.799380038526758], behavior: go423}
  - {name: r424, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-706.75652984378848, 365.72203281697057, 5.8056632238339372], behavior: go424}
  - {name: r425, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-709.04046325853574, 361.27416075154355, 5.8119464091411173], behavior: go425}
  - {name: r426, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-711.29640496986542, 356.81202620085054, 5.8182295944482973], behavior: go426}
  - {name: r427, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-713.52426591706126, 352.33580532232315, 5.8245127797554765], behavior: go427}
  - {name: r428, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-715.72395814798801, 347.84567482949717, 5.8307959650626557], behavior: go428}
  - {name: r429, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-717.89539482256282, 343.34181198503603, 5.8370791503698358], behavior: go429}
  - {name: r430, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-720.03849021618362, 338.82439459373347, 5.843362335677015], behavior: go430}
  - {name: r431, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-722.15315972311441, 334.293600995492, 5.8496455209841951], behavior: go431}
  - {name: r432, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-724.23931985982324, 329.74961005828618, 5.8559287062913743], behavior: go432}
  - {name: r433, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-726.29688826828055, 325.19260117109667, 5.8622118915985535], behavior: go433}
  - {name: r434, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-728.32578371920852, 320.62275423683195, 5.8684950769057336], behavior: go434}
  - {name: r435, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-730.32592611528867, 316.04024966522394, 5.8747782622129137], behavior: go435}
  - {name: r436, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-732.29723649432401, 311.44526836570714, 5.8810614475200929], behavior: go436}
  - {name: r437, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-734.23963703235643, 306.83799174027428, 5.8873446328272721], behavior: go437}
  - {name: r438, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-736.15305104673848, 302.21860167631866, 5.8936278181344521], behavior: go438}
  - {name: r439, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-738.0374029991608, 297.58728053945026, 5.8999110034416313], behavior: go439}
  - {name: r440, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-739.89261849863544, 292.94421116629661, 5.9061941887488114], behavior: go440}
  - {name: r441, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-741.7186243044307, 288.2895768572875, 5.9124773740559906], behavior: go441}
  - {name: r442, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-743.51534832896425, 283.62356136941469, 5.9187605593631698], behavior: go442}
  - {name: r443, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-745.28271964064788, 278.94634890898027, 5.9250437446703499], behavior: go443}
  - {name: r444, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-747.02066846668856, 274.25812412432361, 5.93132692997753], behavior: go444}
  - {name: r445, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-748.72912619584235, 269.559072098532, 5.9376101152847092], behavior: go445}
  - {name: r446, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-750.40802538112371, 264.84937834213224, 5.9438933005918884], behavior: go446}
  - {name: r447, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-752.05729974246719, 260.12922878577103, 5.9501764858990676], behavior: go447}
  - {name: r448, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-753.67688416934527, 255.39880977286964, 5.9564596712062476], behavior: go448}
  - {name: r449, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-755.26671472333805, 250.65830805227085, 5.9627428565134277], behavior: go449}
  - {name: r450, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-756.82672864065705, 245.90791077086658, 5.9690260418206069], behavior: go450}
  - {name: r451, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-758.35686433462422, 241.14780546620659, 5.9753092271277861], behavior: go451}
  - {name: r452, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-759.85706139810259, 236.3781800590979, 5.9815924124349662], behavior: go452}
  - {name: r453, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-761.32726060588061, 231.59922284618477, 5.9878755977421463], behavior: go453}
  - {name: r454, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-762.76740391701082, 226.81112249251541, 5.9941587830493255], behavior: go454}
  - {name: r455, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-764.17743447710154, 222.01406802409224, 6.0004419683565047], behavior: go455}
  - {name: r456, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-765.55729662056035, 217.2082488204131, 6.0067251536636839], behavior: go456}
  - {name: r457, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-766.90693587279281, 212.39385460699029, 6.013008338970864], behavior: go457}
  - {name: r458, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-768.22629895235184, 207.57107544786413, 6.019291524278044], behavior: go458}
  - {name: r459, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-769.51533377304236, 202.74010173809793, 6.0255747095852232], behavior: go459}
  - {name: r460, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-770.77398944597689, 197.90112419626172, 6.0318578948924024], behavior: go460}
  - {name: r461, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-772.00221628158454, 193.05433385690324, 6.0381410801995825], behavior: go461}
  - {name: r462, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-773.19996579157294, 188.19992206300608, 6.0444242655067626], behavior: go462}
  - {name: r463, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-774.36719069084222, 183.33808045843608, 6.0507074508139418], behavior: go463}
  - {name: r464, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-775.5038448993522, 178.46900098037401, 6.056990636121121], behavior: go464}
  - {name: r465, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-776.60988354394055, 173.59287585174175, 6.0632738214283002], behavior: go465}
  - {name: r466, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-777.68526296009588, 168.70989757360917, 6.0695570067354803], behavior: go466}
  - {name: r467, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-778.72994069367996, 163.82025891759795, 6.0758401920426603], behavior: go467}
  - {name: r468, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-779.74387550260474, 158.92415291826993, 6.0821233773498395], behavior: go468}
  - {name: r469, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-780.72702735845985, 154.02177286550673, 6.0884065626570187], behavior: go469}
  - {name: r470, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-781.67935744809392, 149.11331229687767, 6.0946897479641988], behavior: go470}
  - {name: r471, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-782.60082817514524, 144.19896499000234, 6.1009729332713789], behavior: go471}
  - {name: r472, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-783.49140316152739, 139.27892495489772, 6.1072561185785581], behavior: go472}
  - {name: r473, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-784.35104724886503, 134.35338642631891, 6.1135393038857373], behavior: go473}
  - {name: r474, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-785.17972649988133, 129.42254385609456, 6.1198224891929165], behavior: go474}
  - {name: r475, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-785.97740819973842, 124.48659190544527, 6.1261056745000966], behavior: go475}
  - {name: r476, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-786.74406085732869, 119.54572543730276, 6.1323888598072767], behavior: go476}
  - {name: r477, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-787.47965420651792, 114.60013950861504, 6.1386720451144559], behavior: go477}
  - {name: r478, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-788.18415920734026, 109.65002936264676, 6.1449552304216351], behavior: go478}
  - {name: r479, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-788.85754804714452, 104.69559042126944, 6.1512384157288151], behavior: go479}
  - {name: r480, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-789.49979414169229, 99.737018277250584, 6.1575216010359943], behavior: go480}
  - {name: r481, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-790.1108721362076, 94.7745086865269, 6.1638047863431744], behavior: go481}
  - {name: r482, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-790.69075790637748, 89.808257560479873, 6.1700879716503536], behavior: go482}
  - {name: r483, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-791.23942855930466, 84.838460958201438, 6.1763711569575328], behavior: go483}
  - {name: r484, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-791.75686243441112, 79.86531507875074, 6.1826543422647129], behavior: go484}
  - {name: r485, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-792.24303910429364, 74.889016253412038, 6.188937527571893], behavior: go485}
  - {name: r486, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-792.6979393755297, 69.909760937942195, 6.1952207128790722], behavior: go486}
  - {name: r487, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-793.1215452894354, 64.927745704815564, 6.2015038981862514], behavior: go487}
  - {name: r488, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-793.51384012277481, 59.9431672354619, 6.2077870834934314], behavior: go488}
  - {name: r489, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-793.87480838841941, 54.956222312505631, 6.2140702688006106], behavior: go489}
  - {name: r490, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-794.20443583596023, 49.967107811992236, 6.2203534541077907], behavior: go490}
  - {name: r491, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-794.5027094522701, 44.976020695619461, 6.2266366394149699], behavior: go491}
  - {name: r492, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-794.76961746201732, 39.983158002961616, 6.2329198247221491], behavior: go492}
  - {name: r493, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-795.00514932813076, 34.988716843687591, 6.2392030100293292], behavior: go493}
  - {name: r494, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-795.20929575221544, 29.992894389782855, 6.2454861953365093], behavior: go494}
  - {name: r495, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-795.38204867492038, 24.995887867763674, 6.2517693806436885], behavior: go495}
  - {name: r496, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-795.52340127625564, 19.99789455089164, 6.2580525659508677], behavior: go496}
  - {name: r497, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-795.63334797586299, 14.999111751383914, 6.2643357512580478], behavior: go497}
  - {name: r498, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-795.71188443323467, 9.999736812627539, 6.270618936565227], behavior: go498}
  - {name: r499, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-795.75900754788586, 4.999967101383743, 6.276902121872407], behavior: go499}
  - {name: r500, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-795.77471545947674, 9.7454295812984392e-14, 6.2831853071795862], behavior: go500}
  - {name: r501, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-795.75900754788586, -4.9999671013835476, 6.2894684924867654], behavior: go501}
  - {name: r502, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-795.71188443323467, -9.9997368126273454, 6.2957516777939455], behavior: go502}
  - {name: r503, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-795.63334797586299, -14.999111751384072, 6.3020348631011256], behavior: go503}
  - {name: r504, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-795.52340127625564, -19.997894550891449, 6.3083180484083048], behavior: go504}
  - {name: r505, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-795.38204867492038, -24.995887867763479, 6.314601233715484], behavior: go505}
  - {name: r506, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-795.20929575221544, -29.992894389783014, 6.3208844190226641], behavior: go506}
  - {name: r507, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-795.00514932813076, -34.988716843687392, 6.3271676043298433], behavior: go507}
  - {name: r508, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-794.76961746201732, -39.983158002961424, 6.3334507896370233], behavior: go508}
  - {name: r509, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-794.5027094522701, -44.976020695619617, 6.3397339749442025], behavior: go509}
  - {name: r510, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-794.20443583596023, -49.967107811992044, 6.3460171602513817], behavior: go510}
  - {name: r511, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-793.87480838841941, -54.956222312505091, 6.3523003455585609], behavior: go511}
  - {name: r512, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-793.51384012277481, -59.943167235462056, 6.3585835308657419], behavior: go512}
  - {name: r513, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-793.1215452894354, -64.927745704815365, 6.3648667161729211], behavior: go513}
  - {name: r514, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-792.6979393755297, -69.909760937941996, 6.3711499014801003], behavior: go514}
  - {name: r515, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-792.24303910429364, -74.889016253412194, 6.3774330867872804], behavior: go515}
  - {name: r516, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-791.75686243441112, -79.865315078750541, 6.3837162720944596], behavior: go516}
  - {name: r517, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-791.23942855930466, -84.838460958201239, 6.3899994574016397], behavior: go517}
  - {name: r518, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-790.69075790637748, -89.808257560480044, 6.3962826427088189], behavior: go518}
  - {name: r519, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-790.1108721362076, -94.774508686526701, 6.4025658280159981], behavior: go519}
  - {name: r520, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-789.4997941416924, -99.73701827725003, 6.4088490133231772], behavior: go520}
  - {name: r521, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-788.85754804714452, -104.69559042126963, 6.4151321986303582], behavior: go521}
  - {name: r522, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-788.18415920734037, -109.65002936264621, 6.4214153839375374], behavior: go522}
  - {name: r523, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-787.47965420651803, -114.60013950861487, 6.4276985692447166], behavior: go523}
  - {name: r524, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-786.74406085732869, -119.54572543730292, 6.4339817545518967], behavior: go524}
  - {name: r525, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-785.97740819973853, -124.48659190544507, 6.4402649398590759], behavior: go525}
  - {name: r526, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-785.17972649988133, -129.42254385609436, 6.446548125166256], behavior: go526}
  - {name: r527, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-784.35104724886503, -134.35338642631908, 6.4528313104734352], behavior: go527}
  - {name: r528, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-783.49140316152739, -139.27892495489755, 6.4591144957806144], behavior: go528}
  - {name: r529, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-782.60082817514524, -144.19896499000214, 6.4653976810877936], behavior: go529}
  - {name: r530, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-781.67935744809381, -149.11331229687784, 6.4716808663949745], behavior: go530}
  - {name: r531, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-780.72702735845996, -154.02177286550622, 6.4779640517021537], behavior: go531}
  - {name: r532, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-779.74387550260474, -158.92415291826973, 6.4842472370093329], behavior: go532}
  - {name: r533, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-778.72994069368008, -163.82025891759778, 6.4905304223165121], behavior: go533}
  - {name: r534, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-777.68526296009588, -168.70989757360897, 6.4968136076236922], behavior: go534}
  - {name: r535, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-776.60988354394067, -173.59287585174155, 6.5030967929308723], behavior: go535}
  - {name: r536, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-775.50384489935209, -178.46900098037415, 6.5093799782380515], behavior: go536}
  - {name: r537, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-774.36719069084222, -183.33808045843591, 6.5156631635452307], behavior: go537}
  - {name: r538, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-773.19996579157294, -188.19992206300589, 6.5219463488524099], behavior: go538}
  - {name: r539, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-772.00221628158454, -193.05433385690341, 6.5282295341595908], behavior: go539}
  - {name: r540, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-770.77398944597701, -197.90112419626152, 6.53451271946677], behavior: go540}
  - {name: r541, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-769.51533377304247, -202.74010173809771, 6.5407959047739492], behavior: go541}
  - {name: r542, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-768.22629895235184, -207.57107544786396, 6.5470790900811284], behavior: go542}
  - {name: r543, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-766.90693587279281, -212.39385460699012, 6.5533622753883085], behavior: go543}
  - {name: r544, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-765.55729662056046, -217.2082488204129, 6.5596454606954886], behavior: go544}
  - {name: r545, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-764.17743447710154, -222.01406802409238, 6.5659286460026678], behavior: go545}
  - {name: r546, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-762.76740391701082, -226.81112249251524, 6.572211831309847], behavior: go546}
  - {name: r547, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-761.32726060588061, -231.5992228461846, 6.5784950166170262], behavior: go547}
  - {name: r548, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-759.85706139810259, -236.37818005909804, 6.5847782019242072], behavior: go548}
  - {name: r549, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-758.35686433462433, -241.14780546620636, 6.5910613872313863], behavior: go549}
  - {name: r550, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-756.82672864065705, -245.90791077086641, 6.5973445725385655], behavior: go550}
  - {name: r551, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-755.26671472333794, -250.658308052271, 6.6036277578457447], behavior: go551}
  - {name: r552, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-753.67688416934539, -255.39880977286944, 6.6099109431529248], behavior: go552}
  - {name: r553, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-752.05729974246731, -260.12922878577052, 6.616194128460104], behavior: go553}
  - {name: r554, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-750.40802538112371, -264.84937834213241, 6.6224773137672841], behavior: go554}
  - {name: r555, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-748.72912619584247, -269.55907209853177, 6.6287604990744633], behavior: go555}
  - {name: r556, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-747.02066846668868, -274.25812412432344, 6.6350436843816425], behavior: go556}
  - {name: r557, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-745.28271964064788, -278.94634890898044, 6.6413268696888235], behavior: go557}
  - {name: r558, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-743.51534832896436, -283.62356136941452, 6.6476100549960027], behavior: go558}
  - {name: r559, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-741.7186243044307, -288.28957685728733, 6.6538932403031819], behavior: go559}
  - {name: r560, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-739.89261849863544, -292.94421116629672, 6.6601764256103611], behavior: go560}
  - {name: r561, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-738.0374029991608, -297.58728053945009, 6.6664596109175411], behavior: go561}
  - {name: r562, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-736.15305104673848, -302.21860167631843, 6.6727427962247203], behavior: go562}
  - {name: r563, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-734.23963703235643, -306.83799174027439, 6.6790259815319004], behavior: go563}
  - {name: r564, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-732.29723649432424, -311.44526836570657, 6.6853091668390796], behavior: go564}
  - {name: r565, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-730.32592611528878, -316.04024966522377, 6.6915923521462588], behavior: go565}
  - {name: r566, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-728.3257837192084, -320.62275423683207, 6.6978755374534398], behavior: go566}
  - {name: r567, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-726.29688826828067, -325.1926011710965, 6.704158722760619], behavior: go567}
  - {name: r568, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-724.23931985982324, -329.74961005828601, 6.7104419080677982], behavior: go568}
  - {name: r569, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-722.15315972311441, -334.29360099549211, 6.7167250933749774], behavior: go569}
  - {name: r570, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-720.03849021618362, -338.8243945937333, 6.7230082786821574], behavior: go570}
  - {name: r571, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-717.89539482256282, -343.34181198503586, 6.7292914639893366], behavior: go571}
  - {name: r572, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-715.7239581479879, -347.84567482949728, 6.7355746492965167], behavior: go572}
  - {name: r573, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-713.52426591706137, -352.33580532232298, 6.7418578346036959], behavior: go573}
  - {name: r574, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-711.29640496986542, -356.81202620085031, 6.7481410199108751], behavior: go574}
  - {name: r575, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-709.04046325853585, -361.27416075154343, 6.7544242052180552], behavior: go575}
  - {name: r576, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-706.7565298437886, -365.7220328169704, 6.7607073905252353], behavior: go576}
  - {name: r577, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-704.44469489140408, -370.15546680275821, 6.7669905758324145], behavior: go577}
  - {name: r578, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-702.10504966866768, -374.57428768452439, 6.7732737611395937], behavior: go578}
  - {name: r579, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-699.73768654076684, -378.97832101478662, 6.7795569464467738], behavior: go579}
  - {name: r580, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-697.34269896714432, -383.36739292984976, 6.785840131753953], behavior: go580}
  - {name: r581, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-694.92018149780824, -387.74133015667076, 6.792123317061133], behavior: go581}
  - {name: r582, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-692.47022976960102, -392.09996001969597, 6.7984065023683122], behavior: go582}
  - {name: r583, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-689.99294050242111, -396.44311044768261, 6.8046896876754914], behavior: go583}
  - {name: r584, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-687.48841149540738, -400.77060998048825, 6.8109728729826715], behavior: go584}
  - {name: r585, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-684.95674162307648, -405.08228777584083, 6.8172560582898516], behavior: go585}
  - {name: r586, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-682.39803083142033, -409.37797361608386, 6.8235392435970308], behavior: go586}
  - {name: r587, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-679.81238013395921, -413.65749791489645, 6.82982242890421], behavior: go587}
  - {name: r588, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-677.19989160775572, -417.92069172398618, 6.8361056142113901], behavior: go588}
  - {name: r589, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-674.56066838938375, -422.16738673976113, 6.8423887995185693], behavior: go589}
  - {name: r590, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-671.89481467085625, -426.39741530997452, 6.8486719848257493], behavior: go590}
  - {name: r591, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-669.20243569551405, -430.61061044034028, 6.8549551701329285], behavior: go591}
  - {name: r592, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-666.48363775386861, -434.8068058011296, 6.8612383554401077], behavior: go592}
  - {name: r593, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-663.73852817940735, -438.98583573373435, 6.8675215407472878], behavior: go593}
  - {name: r594, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-660.96721534435608, -443.14753525720846, 6.8738047260544679], behavior: go594}
  - {name: r595, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-658.16980865540029, -447.29174007478048, 6.8800879113616471], behavior: go595}
  - {name: r596, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-655.34641854936547, -451.41828658034103, 6.8863710966688263], behavior: go596}
  - {name: r597, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-652.49715648885967, -455.52701186489884, 6.8926542819760055], behavior: go597}
  - {name: r598, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-649.62213495786955, -459.6177537230156, 6.8989374672831856], behavior: go598}
  - {name: r599, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-646.72146745732243, -463.69035065920724, 6.9052206525903657], behavior: go599}
  - {name: r600, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-643.79526850060495, -467.74464189431944, 6.9115038378975449], behavior: go600}
  - {name: r601, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-640.84365360904087, -471.78046737187697, 6.9177870232047241], behavior: go601}
  - {name: r602, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-637.86673930733252, -475.79766776440033, 6.9240702085119041], behavior: go602}
  - {name: r603, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-634.86464311895907, -479.79608447969633, 6.9303533938190842], behavior: go603}
  - {name: r604, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-631.83748356153785, -483.7755596671193, 6.9366365791262634], behavior: go604}
  - {name: r605, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-628.78538014214428, -487.73593622380372, 6.9429197644334426], behavior: go605}
  - {name: r606, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-625.70845335259605, -491.677057800863, 6.9492029497406218], behavior: go606}
  - {name: r607, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-622.60682466469382, -495.59876880956665, 6.9554861350478019], behavior: go607}
  - {name: r608, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-619.48061652542754, -499.50091442747868, 6.961769320354982], behavior: go608}
  - {name: r609, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-616.3299523521415, -503.38334060457163, 6.9680525056621612], behavior: go609}
  - {name: r610, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-613.15495652766242, -507.24589406930789, 6.9743356909693404], behavior: go610}
  - {name: r611, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-609.95575439538914, -511.08842233469045, 6.9806188762765204], behavior: go611}
  - {name: r612, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-606.73247225434386, -514.91077370428263, 6.9869020615837005], behavior: go612}
  - {name: r613, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-603.48523735418667, -518.71279727819729, 6.9931852468908797], behavior: go613}
  - {name: r614, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-600.2141778901904, -522.49434295905451, 6.9994684321980589], behavior: go614}
  - {name: r615, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-596.91942299818277, -526.25526145790479, 7.0057516175052381], behavior: go615}
  - {name: r616, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-593.60110274944475, -529.99540430012621, 7.0120348028124182], behavior: go616}
  - {name: r617, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-590.25934814557809, -533.71462383128335, 7.0183179881195983], behavior: go617}
  - {name: r618, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-586.89429111333254, -537.41277322295753, 7.0246011734267775], behavior: go618}
  - {name: r619, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-583.50606449939778, -541.08970647854301, 7.0308843587339567], behavior: go619}
  - {name: r620, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-580.09480206515912, -544.74527843901058, 7.0371675440411368], behavior: go620}
  - {name: r621, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-576.66063848141619, -548.3793447886386, 7.0434507293483168], behavior: go621}
  - {name: r622, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-573.20370932306741, -551.99176206071002, 7.049733914655496], behavior: go622}
  - {name: r623, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-569.72415106375604, -555.58238764317719, 7.0560170999626752], behavior: go623}
  - {name: r624, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-566.22210107048522, -559.1510797842891, 7.0623002852698544], behavior: go624}
  - {name: r625, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-562.69769759819144, -562.69769759819133, 7.0685834705770345], behavior: go625}
  - {name: r626, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-559.15107978428921, -566.222101070485, 7.0748666558842146], behavior: go626}
  - {name: r627, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-555.58238764317707, -569.72415106375615, 7.0811498411913938], behavior: go627}
  - {name: r628, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-551.99176206071047, -573.20370932306707, 7.087433026498573], behavior: go628}
  - {name: r629, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-548.3793447886386, -576.66063848141619, 7.0937162118057531], behavior: go629}
  - {name: r630, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-544.74527843901046, -580.09480206515912, 7.0999993971129332], behavior: go630}
  - {name: r631, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-541.08970647854312, -583.50606449939767, 7.1062825824201123], behavior: go631}
  - {name: r632, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-537.41277322295753, -586.89429111333266, 7.1125657677272915], behavior: go632}
  - {name: r633, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-533.71462383128357, -590.25934814557797, 7.1188489530344707], behavior: go633}
  - {name: r634, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-529.99540430012632, -593.60110274944464, 7.1251321383416508], behavior: go634}
  - {name: r635, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-526.25526145790491, -596.91942299818265, 7.1314153236488309], behavior: go635}
  - {name: r636, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-522.49434295905439, -600.2141778901904, 7.1376985089560101], behavior: go636}
  - {name: r637, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-518.71279727819774, -603.48523735418621, 7.1439816942631893], behavior: go637}
  - {name: r638, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-514.91077370428263, -606.73247225434386, 7.1502648795703694], behavior: go638}
  - {name: r639, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-511.08842233469062, -609.95575439538891, 7.1565480648775486], behavior: go639}
  - {name: r640, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-507.24589406930784, -613.15495652766253, 7.1628312501847287], behavior: go640}
  - {name: r641, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-503.38334060457191, -616.32995235214128, 7.1691144354919079], behavior: go641}
  - {name: r642, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-499.50091442747913, -619.48061652542708, 7.1753976207990871], behavior: go642}
  - {name: r643, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-495.59876880956682, -622.6068246646937, 7.1816808061062671], behavior: go643}
  - {name: r644, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-491.67705780086357, -625.70845335259571, 7.1879639914134463], behavior: go644}
  - {name: r645, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-487.73593622380361, -628.78538014214439, 7.1942471767206264], behavior: go645}
  - {name: r646, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-483.77555966711986, -631.8374835615374, 7.2005303620278056], behavior: go646}
  - {name: r647, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-479.79608447969622, -634.86464311895918, 7.2068135473349857], behavior: go647}
  - {name: r648, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-475.7976677644005, -637.86673930733241, 7.2130967326421649], behavior: go648}
  - {name: r649, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-471.78046737187691, -640.84365360904098, 7.219379917949345], behavior: go649}
  - {name: r650, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-467.74464189431967, -643.79526850060483, 7.2256631032565242], behavior: go650}
  - {name: r651, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-463.69035065920752, -646.72146745732232, 7.2319462885637034], behavior: go651}
  - {name: r652, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-459.61775372301577, -649.62213495786943, 7.2382294738708834], behavior: go652}
  - {name: r653, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-455.52701186489872, -652.49715648885979, 7.2445126591780635], behavior: go653}
  - {name: r654, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-451.41828658034098, -655.34641854936558, 7.2507958444852427], behavior: go654}
  - {name: r655, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-447.29174007478105, -658.16980865539983, 7.2570790297924219], behavior: go655}
  - {name: r656, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-443.14753525720897, -660.96721534435574, 7.2633622150996011], behavior: go656}
  - {name: r657, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-438.98583573373452, -663.73852817940724, 7.2696454004067812], behavior: go657}
  - {name: r658, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-434.80680580112949, -666.48363775386872, 7.2759285857139613], behavior: go658}
  - {name: r659, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-430.61061044034045, -669.20243569551394, 7.2822117710211405], behavior: go659}
  - {name: r660, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-426.3974153099748, -671.89481467085614, 7.2884949563283197], behavior: go660}
  - {name: r661, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-422.1673867397613, -674.56066838938364, 7.2947781416354998], behavior: go661}
  - {name: r662, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-417.92069172398635, -677.1998916077556, 7.301061326942679], behavior: go662}
  - {name: r663, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-413.65749791489702, -679.81238013395887, 7.3073445122498581], behavior: go663}
  - {name: r664, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-409.37797361608381, -682.39803083142033, 7.3136276975570391], behavior: go664}
  - {name: r665, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-405.08228777584077, -684.9567416230766, 7.3199108828642183], behavior: go665}
  - {name: r666, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-400.77060998048842, -687.48841149540726, 7.3261940681713975], behavior: go666}
  - {name: r667, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-396.44311044768318, -689.99294050242088, 7.3324772534785767], behavior: go667}
  - {name: r668, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-392.0999600196962, -692.47022976960079, 7.3387604387857568], behavior: go668}
  - {name: r669, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-387.74133015667093, -694.92018149780824, 7.345043624092936], behavior: go669}
  - {name: r670, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-383.36739292984993, -697.34269896714432, 7.3513268094001161], behavior: go670}
  - {name: r671, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-378.97832101478684, -699.73768654076673, 7.3576099947072953], behavior: go671}
  - {name: r672, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-374.57428768452428, -702.10504966866779, 7.3638931800144753], behavior: go672}
  - {name: r673, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-370.15546680275844, -704.44469489140397, 7.3701763653216545], behavior: go673}
  - {name: r674, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-365.72203281697091, -706.75652984378826, 7.3764595506288337], behavior: go674}
  - {name: r675, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-361.2741607515436, -709.04046325853574, 7.3827427359360138], behavior: go675}
  - {name: r676, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-356.81202620085026, -711.29640496986542, 7.3890259212431939], behavior: go676}
  - {name: r677, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-352.33580532232321, -713.52426591706126, 7.3953091065503731], behavior: go677}
  - {name: r678, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-347.84567482949751, -715.7239581479879, 7.4015922918575523], behavior: go678}
  - {name: r679, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-343.34181198503609, -717.89539482256282, 7.4078754771647324], behavior: go679}
  - {name: r680, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-338.82439459373347, -720.03849021618362, 7.4141586624719116], behavior: go680}
  - {name: r681, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-334.29360099549268, -722.15315972311407, 7.4204418477790908], behavior: go681}
  - {name: r682, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-329.74961005828624, -724.23931985982324, 7.4267250330862709], behavior: go682}
  - {name: r683, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-325.19260117109644, -726.29688826828067, 7.4330082183934509], behavior: go683}
  - {name: r684, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-320.62275423683195, -728.32578371920852, 7.4392914037006301], behavior: go684}
  - {name: r685, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-316.04024966522434, -730.32592611528855, 7.4455745890078093], behavior: go685}
  - {name: r686, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-311.4452683657068, -732.29723649432412, 7.4518577743149894], behavior: go686}
  - {name: r687, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-306.83799174027462, -734.23963703235631, 7.4581409596221686], behavior: go687}
  - {name: r688, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-302.21860167631866, -736.15305104673837, 7.4644241449293487], behavior: go688}
  - {name: r689, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-297.58728053945032, -738.0374029991608, 7.4707073302365279], behavior: go689}
  - {name: r690, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-292.94421116629661, -739.89261849863544, 7.476990515543708], behavior: go690}
  - {name: r691, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-288.28957685728756, -741.7186243044307, 7.4832737008508872], behavior: go691}
  - {name: r692, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-283.62356136941503, -743.51534832896402, 7.4895568861580664], behavior: go692}
  - {name: r693, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-278.94634890898095, -745.28271964064766, 7.4958400714652456], behavior: go693}
  - {name: r694, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-274.25812412432333, -747.02066846668868, 7.5021232567724265], behavior: go694}
  - {name: r695, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-269.55907209853166, -748.72912619584247, 7.5084064420796057], behavior: go695}
  - {name: r696, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-264.84937834213264, -750.40802538112359, 7.5146896273867849], behavior: go696}
  - {name: r697, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-260.12922878577075, -752.05729974246731, 7.520972812693965], behavior: go697}
  - {name: r698, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-255.39880977286967, -753.67688416934527, 7.5272559980011442], behavior: go698}
  - {name: r699, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-250.65830805227156, -755.26671472333783, 7.5335391833083234], behavior: go699}
  - {name: r700, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-245.90791077086661, -756.82672864065705, 7.5398223686155035], behavior: go700}
  - {name: r701, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-241.14780546620628, -758.35686433462445, 7.5461055539226836], behavior: go701}
  - {name: r702, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-236.37818005909796, -759.85706139810259, 7.5523887392298628], behavior: go702}
  - {name: r703, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-231.59922284618517, -761.32726060588038, 7.558671924537042], behavior: go703}
  - {name: r704, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-226.81112249251581, -762.76740391701071, 7.5649551098442211], behavior: go704}
  - {name: r705, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-222.01406802409264, -764.17743447710143, 7.5712382951514012], behavior: go705}
  - {name: r706, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-217.20824882041282, -765.55729662056046, 7.5775214804585813], behavior: go706}
  - {name: r707, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-212.39385460699035, -766.9069358727927, 7.5838046657657605], behavior: go707}
  - {name: r708, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-207.57107544786382, -768.22629895235195, 7.5900878510729406], behavior: go708}
  - {name: r709, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-202.74010173809796, -769.51533377304236, 7.5963710363801198], behavior: go709}
  - {name: r710, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-197.90112419626209, -770.77398944597678, 7.602654221687299], behavior: go710}
  - {name: r711, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-193.05433385690398, -772.00221628158442, 7.6089374069944782], behavior: go711}
  - {name: r712, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-188.1999220630058, -773.19996579157305, 7.6152205923016592], behavior: go712}
  - {name: r713, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-183.3380804584358, -774.36719069084234, 7.6215037776088383], behavior: go713}
  - {name: r714, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-178.4690009803744, -775.50384489935209, 7.6277869629160175], behavior: go714}
  - {name: r715, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-173.59287585174144, -776.60988354394067, 7.6340701482231976], behavior: go715}
  - {name: r716, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-168.7098975736092, -777.68526296009588, 7.6403533335303768], behavior: go716}
  - {name: r717, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-163.82025891759835, -778.72994069367985, 7.646636518837556], behavior: go717}
  - {name: r718, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-158.92415291826995, -779.74387550260474, 7.6529197041447361], behavior: go718}
  - {name: r719, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-154.02177286550611, -780.72702735846008, 7.6592028894519162], behavior: go719}
  - {name: r720, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-149.11331229687772, -781.67935744809392, 7.6654860747590954], behavior: go720}
  - {name: r721, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-144.19896499000274, -782.60082817514524, 7.6717692600662746], behavior: go721}
  - {name: r722, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-139.27892495489812, -783.49140316152739, 7.6780524453734538], behavior: go722}
  - {name: r723, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-134.3533864263193, -784.35104724886503, 7.6843356306806339], behavior: go723}
  - {name: r724, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-129.42254385609425, -785.17972649988144, 7.6906188159878139], behavior: go724}
  - {name: r725, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-124.48659190544531, -785.97740819973842, 7.6969020012949931], behavior: go725}
  - {name: r726, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-119.54572543730245, -786.7440608573288, 7.7031851866021732], behavior: go726}
  - {name: r727, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-114.60013950861511, -787.47965420651792, 7.7094683719093524], behavior: go727}
  - {name: r728, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-109.6500293626468, -788.18415920734026, 7.7157515572165316], behavior: go728}
  - {name: r729, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-104.6955904212702, -788.85754804714441, 7.7220347425237108], behavior: go729}
  - {name: r730, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-99.737018277249945, -789.4997941416924, 7.7283179278308918], behavior: go730}
  - {name: r731, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-94.774508686526602, -790.1108721362076, 7.734601113138071], behavior: go731}
  - {name: r732, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-89.808257560480271, -790.69075790637748, 7.7408842984452502], behavior: go732}
  - {name: r733, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-84.838460958201836, -791.23942855930454, 7.7471674837524294], behavior: go733}
  - {name: r734, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-79.865315078750783, -791.75686243441112, 7.7534506690596094], behavior: go734}
  - {name: r735, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-74.889016253412436, -792.24303910429364, 7.7597338543667886], behavior: go735}
  - {name: r736, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-69.909760937942238, -792.6979393755297, 7.7660170396739687], behavior: go736}
  - {name: r737, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-64.92774570481491, -793.1215452894354, 7.7723002249811488], behavior: go737}
  - {name: r738, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-59.943167235461949, -793.51384012277481, 7.778583410288328], behavior: go738}
  - {name: r739, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-54.956222312505673, -793.87480838841941, 7.7848665955955072], behavior: go739}
  - {name: r740, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-49.967107811992641, -794.20443583596023, 7.7911497809026864], behavior: go740}
  - {name: r741, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-44.976020695619866, -794.5027094522701, 7.7974329662098665], behavior: go741}
  - {name: r742, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-39.983158002961311, -794.76961746201732, 7.8037161515170466], behavior: go742}
  - {name: r743, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-34.988716843687641, -795.00514932813076, 7.8099993368242258], behavior: go743}
  - {name: r744, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-29.99289438978326, -795.20929575221544, 7.816282522131405], behavior: go744}
  - {name: r745, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-24.995887867763724, -795.38204867492038, 7.822565707438585], behavior: go745}
  - {name: r746, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-19.99789455089169, -795.52340127625564, 7.8288488927457642], behavior: go746}
  - {name: r747, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-14.999111751384667, -795.63334797586299, 7.8351320780529434], behavior: go747}
  - {name: r748, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-9.9997368126268817, -795.71188443323467, 7.8414152633601244], behavior: go748}
  - {name: r749, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-4.9999671013834375, -795.75900754788586, 7.8476984486673036], behavior: go749}
  - {name: r750, model: {type: unicycle, v_max: 2, w_max: 2}, start: [-1.4618144371947658e-13, -795.77471545947674, 7.8539816339744828], behavior: go750}
  - {name: r751, model: {type: unicycle, v_max: 2, w_max: 2}, start: [4.9999671013831453, -795.75900754788586, 7.860264819281662], behavior: go751}
  - {name: r752, model: {type: unicycle, v_max: 2, w_max: 2}, start: [9.9997368126272974, -795.71188443323467, 7.8665480045888421], behavior: go752}
  - {name: r753, model: {type: unicycle, v_max: 2, w_max: 2}, start: [14.999111751383669, -795.63334797586299, 7.8728311898960213], behavior: go753}
  - {name: r754, model: {type: unicycle, v_max: 2, w_max: 2}, start: [19.997894550891399, -795.52340127625564, 7.8791143752032013], behavior: go754}
  - {name: r755, model: {type: unicycle, v_max: 2, w_max: 2}, start: [24.995887867763429, -795.38204867492038, 7.8853975605103805], behavior: go755}
  - {name: r756, model: {type: unicycle, v_max: 2, w_max: 2}, start: [29.992894389782965, -795.20929575221544, 7.8916807458175606], behavior: go756}
  - {name: r757, model: {type: unicycle, v_max: 2, w_max: 2}, start: [34.988716843687342, -795.00514932813076, 7.8979639311247398], behavior: go757}
  - {name: r758, model: {type: unicycle, v_max: 2, w_max: 2}, start: [39.983158002961019, -794.76961746201744, 7.904247116431919], behavior: go758}
  - {name: r759, model: {type: unicycle, v_max: 2, w_max: 2}, start: [44.976020695619567, -794.5027094522701, 7.9105303017390991], behavior: go759}
  - {name: r760, model: {type: unicycle, v_max: 2, w_max: 2}, start: [49.967107811992342, -794.20443583596023, 7.9168134870462792], behavior: go760}
  - {name: r761, model: {type: unicycle, v_max: 2, w_max: 2}, start: [54.956222312505389, -793.87480838841941, 7.9230966723534584], behavior: go761}
  - {name: r762, model: {type: unicycle, v_max: 2, w_max: 2}, start: [59.943167235461658, -793.51384012277481, 7.9293798576606376], behavior: go762}
  - {name: r763, model: {type: unicycle, v_max: 2, w_max: 2}, start: [64.927745704815308, -793.1215452894354, 7.9356630429678177], behavior: go763}
  - {name: r764, model: {type: unicycle, v_max: 2, w_max: 2}, start: [69.909760937941954, -792.6979393755297, 7.9419462282749969], behavior: go764}
  - {name: r765, model: {type: unicycle, v_max: 2, w_max: 2}, start: [74.889016253411441, -792.24303910429376, 7.9482294135821761], behavior: go765}
  - {name: r766, model: {type: unicycle, v_max: 2, w_max: 2}, start: [79.865315078750498, -791.75686243441112, 7.9545125988893561], behavior: go766}
  - {name: r767, model: {type: unicycle, v_max: 2, w_max: 2}, start: [84.838460958201551, -791.23942855930454, 7.9607957841965362], behavior: go767}
  - {name: r768, model: {type: unicycle, v_max: 2, w_max: 2}, start: [89.808257560479987, -790.69075790637748, 7.9670789695037154], behavior: go768}
  - {name: r769, model: {type: unicycle, v_max: 2, w_max: 2}, start: [94.774508686526303, -790.1108721362076, 7.9733621548108946], behavior: go769}
  - {name: r770, model: {type: unicycle, v_max: 2, w_max: 2}, start: [99.737018277250343, -789.4997941416924, 7.9796453401180747], behavior: go770}
  - {name: r771, model: {type: unicycle, v_max: 2, w_max: 2}, start: [104.69559042126923, -788.85754804714452, 7.9859285254252539], behavior: go771}
  - {name: r772, model: {type: unicycle, v_max: 2, w_max: 2}, start: [109.65002936264652, -788.18415920734026, 7.992211710732434], behavior: go772}
  - {name: r773, model: {type: unicycle, v_max: 2, w_max: 2}, start: [114.6001395086148, -787.47965420651803, 7.9984948960396132], behavior: go773}
  - {name: r774, model: {type: unicycle, v_max: 2, w_max: 2}, start: [119.54572543730288, -786.74406085732869, 8.0047780813467924], behavior: go774}
  - {name: r775, model: {type: unicycle, v_max: 2, w_max: 2}, start: [124.48659190544502, -785.97740819973853, 8.0110612666539716], behavior: go775}
  - {name: r776, model: {type: unicycle, v_max: 2, w_max: 2}, start: [129.42254385609397, -785.17972649988144, 8.0173444519611508], behavior: go776}
  - {name: r777, model: {type: unicycle, v_max: 2, w_max: 2}, start: [134.35338642631834, -784.35104724886514, 8.0236276372683299], behavior: go777}
  - {name: r778, model: {type: unicycle, v_max: 2, w_max: 2}, start: [139.27892495489783, -783.49140316152739, 8.0299108225755127], behavior: go778}
  - {name: r779, model: {type: unicycle, v_max: 2, w_max: 2}, start: [144.19896499000245, -782.60082817514524, 8.0361940078826919], behavior: go779}
  - {name: r780, model: {type: unicycle, v_max: 2, w_max: 2}, start: [149.11331229687744, -781.67935744809392, 8.0424771931898711], behavior: go780}
  - {name: r781, model: {type: unicycle, v_max: 2, w_max: 2}, start: [154.02177286550651, -780.72702735845996, 8.0487603784970503], behavior: go781}
  - {name: r782, model: {type: unicycle, v_max: 2, w_max: 2}, start: [158.92415291826967, -779.74387550260485, 8.0550435638042295], behavior: go782}
  - {name: r783, model: {type: unicycle, v_max: 2, w_max: 2}, start: [163.82025891759739, -778.72994069368019, 8.0613267491114087], behavior: go783}
  - {name: r784, model: {type: unicycle, v_max: 2, w_max: 2}, start: [168.70989757360891, -777.68526296009588, 8.0676099344185879], behavior: go784}
  - {name: r785, model: {type: unicycle, v_max: 2, w_max: 2}, start: [173.59287585174187, -776.60988354394055, 8.0738931197257688], behavior: go785}
  - {name: r786, model: {type: unicycle, v_max: 2, w_max: 2}, start: [178.46900098037412, -775.50384489935209, 8.080176305032948], behavior: go786}
  - {name: r787, model: {type: unicycle, v_max: 2, w_max: 2}, start: [183.33808045843551, -774.36719069084234, 8.0864594903401272], behavior: go787}
  - {name: r788, model: {type: unicycle, v_max: 2, w_max: 2}, start: [188.19992206300549, -773.19996579157305, 8.0927426756473064], behavior: go788}
  - {name: r789, model: {type: unicycle, v_max: 2, w_max: 2}, start: [193.05433385690301, -772.00221628158465, 8.0990258609544874], behavior: go789}
  - {name: r790, model: {type: unicycle, v_max: 2, w_max: 2}, start: [197.9011241962618, -770.77398944597689, 8.1053090462616666], behavior: go790}
  - {name: r791, model: {type: unicycle, v_max: 2, w_max: 2}, start: [202.74010173809765, -769.51533377304247, 8.1115922315688458], behavior: go791}
  - {name: r792, model: {type: unicycle, v_max: 2, w_max: 2}, start: [207.57107544786427, -768.22629895235173, 8.117875416876025], behavior: go792}
  - {name: r793, model: {type: unicycle, v_max: 2, w_max: 2}, start: [212.39385460699009, -766.90693587279281, 8.1241586021832042], behavior: go793}
  - {name: r794, model: {type: unicycle, v_max: 2, w_max: 2}, start: [217.20824882041251, -765.55729662056058, 8.1304417874903834], behavior: go794}
  - {name: r795, model: {type: unicycle, v_max: 2, w_max: 2}, start: [222.01406802409167, -764.17743447710177, 8.1367249727975626], behavior: go795}
  - {name: r796, model: {type: unicycle, v_max: 2, w_max: 2}, start: [226.81112249251555, -762.76740391701071, 8.1430081581047453], behavior: go796}
  - {name: r797, model: {type: unicycle, v_max: 2, w_max: 2}, start: [231.59922284618492, -761.3272606058805, 8.1492913434119245], behavior: go797}
  - {name: r798, model: {type: unicycle, v_max: 2, w_max: 2}, start: [236.3781800590977, -759.8570613981027, 8.1555745287191037], behavior: go798}
  - {name: r799, model: {type: unicycle, v_max: 2, w_max: 2}, start: [241.14780546620599, -758.35686433462456, 8.1618577140262829], behavior: go799}
  - {name: r800, model: {type: unicycle, v_max: 2, w_max: 2}, start: [245.90791077086635, -756.82672864065705, 8.1681408993334621], behavior: go800}
  - {name: r801, model: {type: unicycle, v_max: 2, w_max: 2}, start: [250.6583080522706, -755.26671472333817, 8.1744240846406413], behavior: go801}
  - {name: r802, model: {type: unicycle, v_max: 2, w_max: 2}, start: [255.39880977286941, -753.67688416934539, 8.1807072699478205], behavior: go802}
  - {name: r803, model: {type: unicycle, v_max: 2, w_max: 2}, start: [260.12922878577115, -752.05729974246719, 8.1869904552550015], behavior: go803}
  - {name: r804, model: {type: unicycle, v_max: 2, w_max: 2}, start: [264.84937834213235, -750.40802538112371, 8.1932736405621807], behavior: go804}
  - {name: r805, model: {type: unicycle, v_max: 2, w_max: 2}, start: [269.55907209853137, -748.72912619584247, 8.1995568258693599], behavior: go805}
  - {name: r806, model: {type: unicycle, v_max: 2, w_max: 2}, start: [274.25812412432305, -747.02066846668879, 8.2058400111765391], behavior: go806}
  - {name: r807, model: {type: unicycle, v_max: 2, w_max: 2}, start: [278.94634890898004, -745.282719640648, 8.21212319648372], behavior: go807}
  - {name: r808, model: {type: unicycle, v_max: 2, w_max: 2}, start: [283.6235613694148, -743.51534832896425, 8.2184063817908992], behavior: go808}
  - {name: r809, model: {type: unicycle, v_max: 2, w_max: 2}, start: [288.28957685728733, -741.71862430443082, 8.2246895670980784], behavior: go809}
  - {name: r810, model: {type: unicycle, v_max: 2, w_max: 2}, start: [292.94421116629633, -739.89261849863556, 8.2309727524052576], behavior: go810}
  - {name: r811, model: {type: unicycle, v_max: 2, w_max: 2}, start: [297.58728053945003, -738.03740299916092, 8.2372559377124368], behavior: go811}
  - {name: r812, model: {type: unicycle, v_max: 2, w_max: 2}, start: [302.21860167631837, -736.15305104673848, 8.243539123019616], behavior: go812}
  - {name: r813, model: {type: unicycle, v_max: 2, w_max: 2}, start: [306.83799174027371, -734.23963703235665, 8.2498223083267952], behavior: go813}
  - {name: r814, model: {type: unicycle, v_max: 2, w_max: 2}, start: [311.44526836570719, -732.29723649432401, 8.2561054936339779], behavior: go814}
  - {name: r815, model: {type: unicycle, v_max: 2, w_max: 2}, start: [316.040249665224, -730.32592611528855, 8.2623886789411571], behavior: go815}
  - {name: r816, model: {type: unicycle, v_max: 2, w_max: 2}, start: [320.62275423683172, -728.32578371920852, 8.2686718642483363], behavior: go816}
  - {name: r817, model: {type: unicycle, v_max: 2, w_max: 2}, start: [325.19260117109616, -726.29688826828078, 8.2749550495555155], behavior: go817}
  - {name: r818, model: {type: unicycle, v_max: 2, w_max: 2}, start: [329.74961005828595, -724.23931985982335, 8.2812382348626947], behavior: go818}
  - {name: r819, model: {type: unicycle, v_max: 2, w_max: 2}, start: [334.29360099549177, -722.15315972311441, 8.2875214201698739], behavior: go819}
  - {name: r820, model: {type: unicycle, v_max: 2, w_max: 2}, start: [338.82439459373325, -720.03849021618373, 8.2938046054770531], behavior: go820}
  - {name: r821, model: {type: unicycle, v_max: 2, w_max: 2}, start: [343.3418119850358, -717.89539482256293, 8.3000877907842323], behavior: go821}
  - {name: r822, model: {type: unicycle, v_max: 2, w_max: 2}, start: [347.84567482949723, -715.7239581479879, 8.3063709760914133], behavior: go822}
  - {name: r823, model: {type: unicycle, v_max: 2, w_max: 2}, start: [352.33580532232293, -713.52426591706137, 8.3126541613985925], behavior: go823}
  - {name: r824, model: {type: unicycle, v_max: 2, w_max: 2}, start: [356.81202620084997, -711.29640496986565, 8.3189373467057717], behavior: go824}
  - {name: r825, model: {type: unicycle, v_max: 2, w_max: 2}, start: [361.27416075154338, -709.04046325853596, 8.3252205320129526], behavior: go825}
  - {name: r826, model: {type: unicycle, v_max: 2, w_max: 2}, start: [365.72203281697068, -706.75652984378837, 8.3315037173201318], behavior: go826}
  - {name: r827, model: {type: unicycle, v_max: 2, w_max: 2}, start: [370.15546680275821, -704.44469489140408, 8.337786902627311], behavior: go827}
  - {name: r828, model: {type: unicycle, v_max: 2, w_max: 2}, start: [374.57428768452399, -702.1050496686679, 8.3440700879344902], behavior: go828}
  - {name: r829, model: {type: unicycle, v_max: 2, w_max: 2}, start: [378.97832101478656, -699.73768654076684, 8.3503532732416694], behavior: go829}
  - {name: r830, model: {type: unicycle, v_max: 2, w_max: 2}, start: [383.3673929298497, -697.34269896714443, 8.3566364585488486], behavior: go830}
  - {name: r831, model: {type: unicycle, v_max: 2, w_max: 2}, start: [387.74133015667007, -694.92018149780858, 8.3629196438560278], behavior: go831}
  - {name: r832, model: {type: unicycle, v_max: 2, w_max: 2}, start: [392.0999600196966, -692.47022976960068, 8.3692028291632106], behavior: go832}
  - {name: r833, model: {type: unicycle, v_max: 2, w_max: 2}, start: [396.4431104476829, -689.99294050242099, 8.3754860144703898], behavior: go833}
  - {name: r834, model: {type: unicycle, v_max: 2, w_max: 2}, start: [400.77060998048813, -687.48841149540738, 8.381769199777569], behavior: go834}
  - {name: r835, model: {type: unicycle, v_max: 2, w_max: 2}, start: [405.0822877758406, -684.95674162307671, 8.3880523850847482], behavior: go835}
  - {name: r836, model: {type: unicycle, v_max: 2, w_max: 2}, start: [409.37797361608415, -682.39803083142021, 8.3943355703919273], behavior: go836}
  - {name: r837, model: {type: unicycle, v_max: 2, w_max: 2}, start: [413.65749791489611, -679.81238013395932, 8.4006187556991065], behavior: go837}
  - {name: r838, model: {type: unicycle, v_max: 2, w_max: 2}, start: [417.92069172398607, -677.19989160775572, 8.4069019410062857], behavior: go838}
  - {name: r839, model: {type: unicycle, v_max: 2, w_max: 2}, start: [422.16738673976107, -674.56066838938375, 8.4131851263134649], behavior: go839}
  - {name: r840, model: {type: unicycle, v_max: 2, w_max: 2}, start: [426.39741530997452, -671.89481467085625, 8.4194683116206459], behavior: go840}
  - {name: r841, model: {type: unicycle, v_max: 2, w_max: 2}, start: [430.61061044034028, -669.20243569551417, 8.4257514969278251], behavior: go841}
  - {name: r842, model: {type: unicycle, v_max: 2, w_max: 2}, start: [434.80680580112926, -666.48363775386883, 8.4320346822350043], behavior: go842}
  - {name: r843, model: {type: unicycle, v_max: 2, w_max: 2}, start: [438.98583573373435, -663.73852817940735, 8.4383178675421853], behavior: go843}
  - {name: r844, model: {type: unicycle, v_max: 2, w_max: 2}, start: [443.14753525720874, -660.96721534435585, 8.4446010528493645], behavior: go844}
  - {name: r845, model: {type: unicycle, v_max: 2, w_max: 2}, start: [447.29174007478076, -658.16980865540006, 8.4508842381565437], behavior: go845}
  - {name: r846, model: {type: unicycle, v_max: 2, w_max: 2}, start: [451.4182865803408, -655.34641854936581, 8.4571674234637229], behavior: go846}
  - {name: r847, model: {type: unicycle, v_max: 2, w_max: 2}, start: [455.52701186489912, -652.49715648885956, 8.4634506087709021], behavior: go847}
  - {name: r848, model: {type: unicycle, v_max: 2, w_max: 2}, start: [459.61775372301548, -649.62213495786966, 8.4697337940780812], behavior: go848}
  - {name: r849, model: {type: unicycle, v_max: 2, w_max: 2}, start: [463.69035065920667, -646.72146745732289, 8.4760169793852604], behavior: go849}
  - {name: r850, model: {type: unicycle, v_max: 2, w_max: 2}, start: [467.74464189431939, -643.79526850060495, 8.4823001646924414], behavior: go850}
  - {name: r851, model: {type: unicycle, v_max: 2, w_max: 2}, start: [471.78046737187725, -640.84365360904076, 8.4885833499996224], behavior: go851}
  - {name: r852, model: {type: unicycle, v_max: 2, w_max: 2}, start: [475.79766776440033, -637.86673930733252, 8.4948665353068016], behavior: go852}
  - {name: r853, model: {type: unicycle, v_max: 2, w_max: 2}, start: [479.79608447969605, -634.86464311895929, 8.5011497206139808], behavior: go853}
  - {name: r854, model: {type: unicycle, v_max: 2, w_max: 2}, start: [483.77555966711958, -631.83748356153762, 8.50743290592116], behavior: go854}
  - {name: r855, model: {type: unicycle, v_max: 2, w_max: 2}, start: [487.73593622380332, -628.7853801421445, 8.5137160912283392], behavior: go855}
  - {name: r856, model: {type: unicycle, v_max: 2, w_max: 2}, start: [491.67705780086328, -625.70845335259594, 8.5199992765355184], behavior: go856}
  - {name: r857, model: {type: unicycle, v_max: 2, w_max: 2}, start: [495.59876880956659, -622.60682466469393, 8.5262824618426976], behavior: go857}
  - {name: r858, model: {type: unicycle, v_max: 2, w_max: 2}, start: [499.50091442747896, -619.48061652542742, 8.5325656471498785], behavior: go858}
  - {name: r859, model: {type: unicycle, v_max: 2, w_max: 2}, start: [503.38334060457163, -616.3299523521415, 8.5388488324570577], behavior: go859}
  - {name: r860, model: {type: unicycle, v_max: 2, w_max: 2}, start: [507.24589406930767, -613.15495652766265, 8.5451320177642369], behavior: go860}
  - {name: r861, model: {type: unicycle, v_max: 2, w_max: 2}, start: [511.08842233468982, -609.9557543953897, 8.5514152030714161], behavior: go861}
  - {name: r862, model: {type: unicycle, v_max: 2, w_max: 2}, start: [514.91077370428297, -606.73247225434363, 8.5576983883785971], behavior: go862}
  - {name: r863, model: {type: unicycle, v_max: 2, w_max: 2}, start: [518.71279727819751, -603.48523735418632, 8.5639815736857763], behavior: go863}
  - {name: r864, model: {type: unicycle, v_max: 2, w_max: 2}, start: [522.49434295905417, -600.21417789019074, 8.5702647589929555], behavior: go864}
  - {name: r865, model: {type: unicycle, v_max: 2, w_max: 2}, start: [526.25526145790491, -596.91942299818265, 8.5765479443001347], behavior: go865}
  - {name: r866, model: {type: unicycle, v_max: 2, w_max: 2}, start: [529.99540430012621, -593.60110274944486, 8.5828311296073139], behavior: go866}
  - {name: r867, model: {type: unicycle, v_max: 2, w_max: 2}, start: [533.71462383128312, -590.25934814557843, 8.5891143149144931], behavior: go867}
  - {name: r868, model: {type: unicycle, v_max: 2, w_max: 2}, start: [537.41277322295753, -586.89429111333266, 8.595397500221674], behavior: go868}
  - {name: r869, model: {type: unicycle, v_max: 2, w_max: 2}, start: [541.08970647854312, -583.50606449939755, 8.601680685528855], behavior: go869}
  - {name: r870, model: {type: unicycle, v_max: 2, w_max: 2}, start: [544.74527843901046, -580.09480206515912, 8.6079638708360342], behavior: go870}
  - {name: r871, model: {type: unicycle, v_max: 2, w_max: 2}, start: [548.37934478863838, -576.66063848141641, 8.6142470561432134], behavior: go871}
  - {name: r872, model: {type: unicycle, v_max: 2, w_max: 2}, start: [551.99176206070979, -573.20370932306776, 8.6205302414503926], behavior: go872}
  - {name: r873, model: {type: unicycle, v_max: 2, w_max: 2}, start: [555.58238764317684, -569.72415106375638, 8.6268134267575718], behavior: go873}
  - {name: r874, model: {type: unicycle, v_max: 2, w_max: 2}, start: [559.15107978428921, -566.222101070485, 8.633096612064751], behavior: go874}
  - {name: r875, model: {type: unicycle, v_max: 2, w_max: 2}, start: [562.69769759819121, -562.69769759819144, 8.6393797973719302], behavior: go875}
  - {name: r876, model: {type: unicycle, v_max: 2, w_max: 2}, start: [566.22210107048534, -559.15107978428898, 8.6456629826791112], behavior: go876}
  - {name: r877, model: {type: unicycle, v_max: 2, w_max: 2}, start: [569.72415106375615, -555.58238764317707, 8.6519461679862903], behavior: go877}
  - {name: r878, model: {type: unicycle, v_max: 2, w_max: 2}, start: [573.20370932306696, -551.99176206071058, 8.6582293532934695], behavior: go878}
  - {name: r879, model: {type: unicycle, v_max: 2, w_max: 2}, start: [576.66063848141573, -548.37934478863917, 8.6645125386006487], behavior: go879}
  - {name: r880, model: {type: unicycle, v_max: 2, w_max: 2}, start: [580.09480206515934, -544.74527843901024, 8.6707957239078297], behavior: go880}
  - {name: r881, model: {type: unicycle, v_max: 2, w_max: 2}, start: [583.50606449939778, -541.08970647854289, 8.6770789092150089], behavior: go881}
  - {name: r882, model: {type: unicycle, v_max: 2, w_max: 2}, start: [586.89429111333232, -537.41277322295787, 8.6833620945221881], behavior: go882}
  - {name: r883, model: {type: unicycle, v_max: 2, w_max: 2}, start: [590.25934814557775, -533.71462383128392, 8.6896452798293673], behavior: go883}
  - {name: r884, model: {type: unicycle, v_max: 2, w_max: 2}, start: [593.60110274944464, -529.99540430012644, 8.6959284651365465], behavior: go884}
  - {name: r885, model: {type: unicycle, v_max: 2, w_max: 2}, start: [596.91942299818243, -526.25526145790514, 8.7022116504437257], behavior: go885}
  - {name: r886, model: {type: unicycle, v_max: 2, w_max: 2}, start: [600.2141778901904, -522.49434295905451, 8.7084948357509067], behavior: go886}
  - {name: r887, model: {type: unicycle, v_max: 2, w_max: 2}, start: [603.48523735418667, -518.71279727819729, 8.7147780210580876], behavior: go887}
  - {name: r888, model: {type: unicycle, v_max: 2, w_max: 2}, start: [606.73247225434386, -514.91077370428263, 8.7210612063652668], behavior: go888}
  - {name: r889, model: {type: unicycle, v_max: 2, w_max: 2}, start: [609.95575439538891, -511.08842233469062, 8.727344391672446], behavior: go889}
  - {name: r890, model: {type: unicycle, v_max: 2, w_max: 2}, start: [613.15495652766197, -507.24589406930846, 8.7336275769796252], behavior: go890}
  - {name: r891, model: {type: unicycle, v_max: 2, w_max: 2}, start: [616.32995235214128, -503.38334060457191, 8.7399107622868044], behavior: go891}
  - {name: r892, model: {type: unicycle, v_max: 2, w_max: 2}, start: [619.48061652542754, -499.50091442747862, 8.7461939475939836], behavior: go892}
  - {name: r893, model: {type: unicycle, v_max: 2, w_max: 2}, start: [622.6068246646937, -495.59876880956693, 8.7524771329011628], behavior: go893}
  - {name: r894, model: {type: unicycle, v_max: 2, w_max: 2}, start: [625.70845335259571, -491.67705780086357, 8.758760318208342], behavior: go894}
  - {name: r895, model: {type: unicycle, v_max: 2, w_max: 2}, start: [628.78538014214428, -487.73593622380361, 8.765043503515523], behavior: go895}
  - {name: r896, model: {type: unicycle, v_max: 2, w_max: 2}, start: [631.8374835615374, -483.77555966711986, 8.7713266888227022], behavior: go896}
  - {name: r897, model: {type: unicycle, v_max: 2, w_max: 2}, start: [634.86464311895872, -479.79608447969684, 8.7776098741298814], behavior: go897}
  - {name: r898, model: {type: unicycle, v_max: 2, w_max: 2}, start: [637.86673930733275, -475.79766776439993, 8.7838930594370623], behavior: go898}
  - {name: r899, model: {type: unicycle, v_max: 2, w_max: 2}, start: [640.84365360904098, -471.78046737187697, 8.7901762447442415], behavior: go899}
  - {name: r900, model: {type: unicycle, v_max: 2, w_max: 2}, start: [643.79526850060483, -467.74464189431973, 8.7964594300514207], behavior: go900}
  - {name: r901, model: {type: unicycle, v_max: 2, w_max: 2}, start: [646.72146745732232, -463.69035065920752, 8.8027426153585999], behavior: go901}
  - {name: r902, model: {type: unicycle, v_max: 2, w_max: 2}, start: [649.62213495786943, -459.61775372301588, 8.8090258006657791], behavior: go902}
  - {name: r903, model: {type: unicycle, v_max: 2, w_max: 2}, start: [652.49715648885933, -455.52701186489935, 8.8153089859729583], behavior: go903}
  - {name: r904, model: {type: unicycle, v_max: 2, w_max: 2}, start: [655.34641854936558, -451.41828658034103, 8.8215921712801393], behavior: go904}
  - {name: r905, model: {type: unicycle, v_max: 2, w_max: 2}, start: [658.16980865539983, -447.29174007478105, 8.8278753565873185], behavior: go905}
  - {name: r906, model: {type: unicycle, v_max: 2, w_max: 2}, start: [660.96721534435608, -443.14753525720846, 8.8341585418944995], behavior: go906}
  - {name: r907, model: {type: unicycle, v_max: 2, w_max: 2}, start: [663.73852817940724, -438.98583573373463, 8.8404417272016786], behavior: go907}
  - {name: r908, model: {type: unicycle, v_max: 2, w_max: 2}, start: [666.48363775386827, -434.80680580113011, 8.8467249125088578], behavior: go908}
  - {name: r909, model: {type: unicycle, v_max: 2, w_max: 2}, start: [669.20243569551394, -430.61061044034051, 8.853008097816037], behavior: go909}
  - {name: r910, model: {type: unicycle, v_max: 2, w_max: 2}, start: [671.89481467085648, -426.39741530997418, 8.8592912831232162], behavior: go910}
  - {name: r911, model: {type: unicycle, v_max: 2, w_max: 2}, start: [674.56066838938364, -422.16738673976141, 8.8655744684303954], behavior: go911}
  - {name: r912, model: {type: unicycle, v_max: 2, w_max: 2}, start: [677.1998916077556, -417.92069172398647, 8.8718576537375746], behavior: go912}
  - {name: r913, model: {type: unicycle, v_max: 2, w_max: 2}, start: [679.81238013395921, -413.6574979148964, 8.8781408390447556], behavior: go913}
  - {name: r914, model: {type: unicycle, v_max: 2, w_max: 2}, start: [682.39803083141999, -409.37797361608443, 8.8844240243519348], behavior: go914}
  - {name: r915, model: {type: unicycle, v_max: 2, w_max: 2}, start: [684.95674162307614, -405.08228777584145, 8.890707209659114], behavior: go915}
  - {name: r916, model: {type: unicycle, v_max: 2, w_max: 2}, start: [687.48841149540726, -400.77060998048842, 8.896990394966295], behavior: go916}
  - {name: r917, model: {type: unicycle, v_max: 2, w_max: 2}, start: [689.99294050242111, -396.44311044768261, 8.9032735802734742], behavior: go917}
  - {name: r918, model: {type: unicycle, v_max: 2, w_max: 2}, start: [692.47022976960079, -392.0999600196962, 8.9095567655806533], behavior: go918}
  - {name: r919, model: {type: unicycle, v_max: 2, w_max: 2}, start: [694.92018149780824, -387.74133015667093, 8.9158399508878325], behavior: go919}
  - {name: r920, model: {type: unicycle, v_max: 2, w_max: 2}, start: [697.34269896714432, -383.36739292984998, 8.9221231361950117], behavior: go920}
  - {name: r921, model: {type: unicycle, v_max: 2, w_max: 2}, start: [699.73768654076673, -378.9783210147869, 8.9284063215021909], behavior: go921}
  - {name: r922, model: {type: unicycle, v_max: 2, w_max: 2}, start: [702.10504966866768, -374.57428768452434, 8.9346895068093719], behavior: go922}
  - {name: r923, model: {type: unicycle, v_max: 2, w_max: 2}, start: [704.44469489140386, -370.1554668027585, 8.9409726921165511], behavior: go923}
  - {name: r924, model: {type: unicycle, v_max: 2, w_max: 2}, start: [706.7565298437886, -365.72203281697034, 8.9472558774237321], behavior: go924}
  - {name: r925, model: {type: unicycle, v_max: 2, w_max: 2}, start: [709.04046325853574, -361.27416075154366, 8.9535390627309113], behavior: go925}
  - {name: r926, model: {type: unicycle, v_max: 2, w_max: 2}, start: [711.29640496986519, -356.81202620085094, 8.9598222480380905], behavior: go926}
  - {name: r927, model: {type: unicycle, v_max: 2, w_max: 2}, start: [713.52426591706092, -352.33580532232384, 8.9661054333452697], behavior: go927}
  - {name: r928, model: {type: unicycle, v_max: 2, w_max: 2}, start: [715.72395814798813, -347.84567482949689, 8.9723886186524489], behavior: go928}
  - {name: r929, model: {type: unicycle, v_max: 2, w_max: 2}, start: [717.89539482256282, -343.34181198503614, 8.9786718039596281], behavior: go929}
  - {name: r930, model: {type: unicycle, v_max: 2, w_max: 2}, start: [720.03849021618362, -338.82439459373353, 8.9849549892668072], behavior: go930}
  - {name: r931, model: {type: unicycle, v_max: 2, w_max: 2}, start: [722.15315972311441, -334.29360099549211, 8.9912381745739882], behavior: go931}
  - {name: r932, model: {type: unicycle, v_max: 2, w_max: 2}, start: [724.23931985982324, -329.74961005828629, 8.9975213598811674], behavior: go932}
  - {name: r933, model: {type: unicycle, v_max: 2, w_max: 2}, start: [726.29688826828033, -325.19260117109712, 9.0038045451883466], behavior: go933}
  - {name: r934, model: {type: unicycle, v_max: 2, w_max: 2}, start: [728.32578371920852, -320.62275423683201, 9.0100877304955276], behavior: go934}
  - {name: r935, model: {type: unicycle, v_max: 2, w_max: 2}, start: [730.32592611528878, -316.04024966522371, 9.0163709158027068], behavior: go935}
  - {name: r936, model: {type: unicycle, v_max: 2, w_max: 2}, start: [732.29723649432401, -311.44526836570685, 9.022654101109886], behavior: go936}
  - {name: r937, model: {type: unicycle, v_max: 2, w_max: 2}, start: [734.23963703235631, -306.83799174027467, 9.0289372864170652], behavior: go937}
  - {name: r938, model: {type: unicycle, v_max: 2, w_max: 2}, start: [736.15305104673814, -302.21860167631934, 9.0352204717242444], behavior: go938}
  - {name: r939, model: {type: unicycle, v_max: 2, w_max: 2}, start: [738.0374029991608, -297.58728053945032, 9.0415036570314236], behavior: go939}
  - {name: r940, model: {type: unicycle, v_max: 2, w_max: 2}, start: [739.89261849863544, -292.94421116629667, 9.0477868423386045], behavior: go940}
  - {name: r941, model: {type: unicycle, v_max: 2, w_max: 2}, start: [741.7186243044307, -288.28957685728761, 9.0540700276457837], behavior: go941}
  - {name: r942, model: {type: unicycle, v_max: 2, w_max: 2}, start: [743.51534832896436, -283.6235613694144, 9.0603532129529647], behavior: go942}
  - {name: r943, model: {type: unicycle, v_max: 2, w_max: 2}, start: [745.28271964064788, -278.94634890898038, 9.0666363982601439], behavior: go943}
  - {name: r944, model: {type: unicycle, v_max: 2, w_max: 2}, start: [747.02066846668845, -274.25812412432401, 9.0729195835673231], behavior: go944}
  - {name: r945, model: {type: unicycle, v_max: 2, w_max: 2}, start: [748.72912619584213, -269.5590720985324, 9.0792027688745023], behavior: go945}
  - {name: r946, model: {type: unicycle, v_max: 2, w_max: 2}, start: [750.40802538112382, -264.84937834213201, 9.0854859541816815], behavior: go946}
  - {name: r947, model: {type: unicycle, v_max: 2, w_max: 2}, start: [752.05729974246719, -260.12922878577081, 9.0917691394888607], behavior: go947}
  - {name: r948, model: {type: unicycle, v_max: 2, w_max: 2}, start: [753.67688416934527, -255.39880977286973, 9.0980523247960399], behavior: go948}
  - {name: r949, model: {type: unicycle, v_max: 2, w_max: 2}, start: [755.26671472333783, -250.65830805227162, 9.1043355101032191], behavior: go949}
  - {name: r950, model: {type: unicycle, v_max: 2, w_max: 2}, start: [756.82672864065705, -245.90791077086666, 9.1106186954104], behavior: go950}
  - {name: r951, model: {type: unicycle, v_max: 2, w_max: 2}, start: [758.35686433462422, -241.14780546620699, 9.1169018807175792], behavior: go951}
  - {name: r952, model: {type: unicycle, v_max: 2, w_max: 2}, start: [759.85706139810259, -236.37818005909799, 9.1231850660247602], behavior: go952}
  - {name: r953, model: {type: unicycle, v_max: 2, w_max: 2}, start: [761.32726060588061, -231.59922284618455, 9.1294682513319394], behavior: go953}
  - {name: r954, model: {type: unicycle, v_max: 2, w_max: 2}, start: [762.76740391701082, -226.81112249251521, 9.1357514366391186], behavior: go954}
  - {name: r955, model: {type: unicycle, v_max: 2, w_max: 2}, start: [764.17743447710143, -222.01406802409269, 9.1420346219462978], behavior: go955}
  - {name: r956, model: {type: unicycle, v_max: 2, w_max: 2}, start: [765.55729662056024, -217.20824882041353, 9.148317807253477], behavior: go956}
  - {name: r957, model: {type: unicycle, v_max: 2, w_max: 2}, start: [766.9069358727927, -212.39385460699037, 9.1546009925606562], behavior: go957}
  - {name: r958, model: {type: unicycle, v_max: 2, w_max: 2}, start: [768.22629895235184, -207.5710754478639, 9.1608841778678372], behavior: go958}
  - {name: r959, model: {type: unicycle, v_max: 2, w_max: 2}, start: [769.51533377304236, -202.74010173809802, 9.1671673631750163], behavior: go959}
  - {name: r960, model: {type: unicycle, v_max: 2, w_max: 2}, start: [770.77398944597678, -197.90112419626215, 9.1734505484821955], behavior: go960}
  - {name: r961, model: {type: unicycle, v_max: 2, w_max: 2}, start: [772.00221628158454, -193.05433385690336, 9.1797337337893765], behavior: go961}
  - {name: r962, model: {type: unicycle, v_max: 2, w_max: 2}, start: [773.19996579157294, -188.19992206300651, 9.1860169190965557], behavior: go962}
  - {name: r963, model: {type: unicycle, v_max: 2, w_max: 2}, start: [774.36719069084211, -183.33808045843654, 9.1923001044037349], behavior: go963}
  - {name: r964, model: {type: unicycle, v_max: 2, w_max: 2}, start: [775.5038448993522, -178.46900098037375, 9.1985832897109141], behavior: go964}
  - {name: r965, model: {type: unicycle, v_max: 2, w_max: 2}, start: [776.60988354394067, -173.5928758517415, 9.2048664750180933], behavior: go965}
  - {name: r966, model: {type: unicycle, v_max: 2, w_max: 2}, start: [777.68526296009588, -168.70989757360925, 9.2111496603252725], behavior: go966}
  - {name: r967, model: {type: unicycle, v_max: 2, w_max: 2}, start: [778.72994069367985, -163.82025891759841, 9.2174328456324517], behavior: go967}
  - {name: r968, model: {type: unicycle, v_max: 2, w_max: 2}, start: [779.74387550260474, -158.92415291827004, 9.2237160309396327], behavior: go968}
  - {name: r969, model: {type: unicycle, v_max: 2, w_max: 2}, start: [780.72702735845985, -154.02177286550685, 9.2299992162468119], behavior: go969}
  - {name: r970, model: {type: unicycle, v_max: 2, w_max: 2}, start: [781.67935744809392, -149.11331229687775, 9.2362824015539928], behavior: go970}
  - {name: r971, model: {type: unicycle, v_max: 2, w_max: 2}, start: [782.60082817514524, -144.19896499000208, 9.242565586861172], behavior: go971}
  - {name: r972, model: {type: unicycle, v_max: 2, w_max: 2}, start: [783.4914031615275, -139.27892495489749, 9.2488487721683512], behavior: go972}
  - {name: r973, model: {type: unicycle, v_max: 2, w_max: 2}, start: [784.35104724886503, -134.35338642631936, 9.2551319574755304], behavior: go973}
  - {name: r974, model: {type: unicycle, v_max: 2, w_max: 2}, start: [785.17972649988121, -129.42254385609499, 9.2614151427827096], behavior: go974}
  - {name: r975, model: {type: unicycle, v_max: 2, w_max: 2}, start: [785.97740819973842, -124.48659190544538, 9.2676983280898888], behavior: go975}
  - {name: r976, model: {type: unicycle, v_max: 2, w_max: 2}, start: [786.7440608573288, -119.54572543730249, 9.2739815133970698], behavior: go976}
  - {name: r977, model: {type: unicycle, v_max: 2, w_max: 2}, start: [787.47965420651792, -114.60013950861516, 9.280264698704249], behavior: go977}
  - {name: r978, model: {type: unicycle, v_max: 2, w_max: 2}, start: [788.18415920734026, -109.65002936264685, 9.2865478840114282], behavior: go978}
  - {name: r979, model: {type: unicycle, v_max: 2, w_max: 2}, start: [788.85754804714452, -104.69559042126956, 9.2928310693186091], behavior: go979}
  - {name: r980, model: {type: unicycle, v_max: 2, w_max: 2}, start: [789.49979414169229, -99.737018277250669, 9.2991142546257883], behavior: go980}
  - {name: r981, model: {type: unicycle, v_max: 2, w_max: 2}, start: [790.1108721362076, -94.774508686527355, 9.3053974399329675], behavior: go981}
  - {name: r982, model: {type: unicycle, v_max: 2, w_max: 2}, start: [790.6907579063776, -89.808257560479632, 9.3116806252401467], behavior: go982}
  - {name: r983, model: {type: unicycle, v_max: 2, w_max: 2}, start: [791.23942855930466, -84.838460958201196, 9.3179638105473259], behavior: go983}
  - {name: r984, model: {type: unicycle, v_max: 2, w_max: 2}, start: [791.75686243441112, -79.865315078750825, 9.3242469958545051], behavior: go984}
  - {name: r985, model: {type: unicycle, v_max: 2, w_max: 2}, start: [792.24303910429364, -74.889016253412493, 9.3305301811616843], behavior: go985}
  - {name: r986, model: {type: unicycle, v_max: 2, w_max: 2}, start: [792.6979393755297, -69.909760937942295, 9.3368133664688653], behavior: go986}
  - {name: r987, model: {type: unicycle, v_max: 2, w_max: 2}, start: [793.1215452894354, -64.927745704815663, 9.3430965517760445], behavior: go987}
  - {name: r988, model: {type: unicycle, v_max: 2, w_max: 2}, start: [793.51384012277481, -59.943167235461999, 9.3493797370832255], behavior: go988}
  - {name: r989, model: {type: unicycle, v_max: 2, w_max: 2}, start: [793.87480838841941, -54.95622231250573, 9.3556629223904046], behavior: go989}
  - {name: r990, model: {type: unicycle, v_max: 2, w_max: 2}, start: [794.20443583596023, -49.96710781199198, 9.3619461076975838], behavior: go990}
  - {name: r991, model: {type: unicycle, v_max: 2, w_max: 2}, start: [794.5027094522701, -44.976020695619916, 9.368229293004763], behavior: go991}
  - {name: r992, model: {type: unicycle, v_max: 2, w_max: 2}, start: [794.76961746201732, -39.983158002962064, 9.3745124783119422], behavior: go992}
  - {name: r993, model: {type: unicycle, v_max: 2, w_max: 2}, start: [795.00514932813076, -34.988716843687691, 9.3807956636191214], behavior: go993}
  - {name: r994, model: {type: unicycle, v_max: 2, w_max: 2}, start: [795.20929575221544, -29.992894389782602, 9.3870788489263024], behavior: go994}
  - {name: r995, model: {type: unicycle, v_max: 2, w_max: 2}, start: [795.38204867492038, -24.995887867763773, 9.3933620342334816], behavior: go995}
  - {name: r996, model: {type: unicycle, v_max: 2, w_max: 2}, start: [795.52340127625564, -19.99789455089174, 9.3996452195406608], behavior: go996}
  - {name: r997, model: {type: unicycle, v_max: 2, w_max: 2}, start: [795.63334797586299, -14.99911175138401, 9.4059284048478418], behavior: go997}
  - {name: r998, model: {type: unicycle, v_max: 2, w_max: 2}, start: [795.71188443323467, -9.9997368126276385, 9.412211590155021], behavior: go998}
  - {name: r999, model: {type: unicycle, v_max: 2, w_max: 2}, start: [795.75900754788586, -4.9999671013841933, 9.4184947754622002], behavior: go999}
