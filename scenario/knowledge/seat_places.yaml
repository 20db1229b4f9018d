# Where tableware goes at a seat (thesis Table 1.2) and the named seat regions (Figure 1.5).
# Seat frame (a seat site in kitchen.xml): origin at the centre of the place setting on the
# table top, +x away from the person ("behind"), +y to the person's left; metres.
# A region constrains where the CENTRE of the object comes to lie along one or both axes; a
# destination with several regions (cup: right and behind) is their intersection, and an axis
# no region constrains uses `neutral`.
seat-area: {x: [-0.2, 0.2], y: [-0.3, 0.3]}
neutral: {x: [-0.06, 0.06], y: [-0.06, 0.06]}
regions:
  center: {x: [-0.04, 0.04], y: [-0.04, 0.04]}
  left: {y: [0.17, 0.26]}
  right: {y: [-0.26, -0.17]}
  front: {x: [-0.17, -0.11]}
  behind: {x: [0.1, 0.16]}
places:
  bowl: [center]
  spoon: [left]
  cup: [right, behind]
  plate: [center]
  butter_knife: [left]
  fish_knife: [left]
# "Unmentioned objects can go anywhere free": anywhere on the seat's table outside the seat areas.
anywhere: [muesli_box, milk_box]
