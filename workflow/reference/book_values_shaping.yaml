# Published numbers of the book (Wang & Li 2021) for the input-shaping stage (chapter 5).
# Reference data for the validation report only; never used as an output.
# 5.3.2: "when the variable amplitude ZV shaper is used, the residual vibration of the solar wing
# increases significantly when there is damping uncertainty. For the first-order modal
# coordinates, the residual vibration amplitude is about 0.02" (plant damping 0.01, Fig 5.20)
zv_residual_eta1_at_damping_0_01: 0.02   # kg^0.5 m, "about"
