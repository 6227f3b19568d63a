# Book values of the hub-plate system (read by the rules that compare with them, never outputs).
# The book's hub-plate table (Table 6.1, 6.2.2.1) is on the missing pages; these are the chapter 7
# testbed values (7.2), which the guide (2.3) shows the 6.3.2.1 results are consistent with.
hub_plate:
  J_hub: 7.33        # kg m^2, platform about the vertical axis (7.2)
  J_total: 10.00     # kg m^2, total inertia about the axis (7.2)
attitude_hinf: {}    # the H-infinity simulations of 6.2.2 (Figs 6.2-6.7) are lost: no printed values
