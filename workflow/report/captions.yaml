# Captions of Snakemake's HTML report (`snakemake --report report.html`): one entry per book
# figure or table file (by its file name): chapter, section (the report's subcategory of a
# figure; every table goes under "Tables" of its chapter), label (the book's number, or the
# project's name of an extra result) and caption (what is plotted, the book figure it
# reproduces; "project's own scenario" where the book's figure does not survive).
# Read by workflow/rules/common.smk (report_file, report_caption); a figure or table of the
# default targets without an entry here fails the parse of the Snakefile.

# --- Chapter 3: dynamic characteristics -----------------------------------------------------
mode_phases_example_3.csv: {chapter: 3, section: "3.2.1 Spinning beams", label: "mode phases",
  caption: "Phases between the y bending, z bending and torsion parts of Example III's complex modes at the free end, Omega* = 1 (3.2.1.3, Fig 3.3)."}
errata_table_3_1.csv: {chapter: 3, section: "3.2.1 Spinning beams", label: "Table 3.1 (errata)",
  caption: "Errata of Table 3.1 (beam data of Examples I-III): the printed values, the corrected ones and the evidence (docs/spinning_beam.md)."}
table_3_2.csv: {chapter: 3, section: "3.2.1 Spinning beams", label: "Table 3.2",
  caption: "Table 3.2: natural frequencies of the symmetric spinning beam versus spin speed, book against computed (7-DOF spinning-beam FE)."}
table_3_3.csv: {chapter: 3, section: "3.2.1 Spinning beams", label: "Table 3.3",
  caption: "Table 3.3: natural frequencies of Examples I and II with and without warping, book against computed."}
table_3_3_saint_venant.csv: {chapter: 3, section: "3.2.1 Spinning beams", label: "Table 3.3 (Saint-Venant)",
  caption: "Table 3.3 recomputed with Saint-Venant torsion (no warping degree of freedom): the project's check of the book's 'without warping' column."}
table_3_4.csv: {chapter: 3, section: "3.2.1 Spinning beams", label: "Table 3.4",
  caption: "Table 3.4: natural frequencies of Example III versus spin speed, book against computed."}
table_3_5.csv: {chapter: 3, section: "3.2.1 Spinning beams", label: "Table 3.5",
  caption: "Table 3.5: natural frequencies of Example I versus spin speed, book against computed."}
table_3_6.csv: {chapter: 3, section: "3.2.1 Spinning beams", label: "Table 3.6",
  caption: "Table 3.6: natural frequencies of Example II versus spin speed, book against computed."}
fig_3_2.png: {chapter: 3, section: "3.2.1 Spinning beams", label: "Fig 3.2",
  caption: "Fig 3.2: mode shapes (bending y, z and torsion) of Example III at the first spin speed of the figure."}
fig_3_3.png: {chapter: 3, section: "3.2.1 Spinning beams", label: "Fig 3.3",
  caption: "Fig 3.3: mode shapes of Example III at the second spin speed of the figure."}
fig_3_4.png: {chapter: 3, section: "3.2.1 Spinning beams", label: "Fig 3.4",
  caption: "Fig 3.4: natural frequencies of Example I versus the dimensionless spin speed."}
fig_3_5.png: {chapter: 3, section: "3.2.1 Spinning beams", label: "Fig 3.5",
  caption: "Fig 3.5: natural frequencies of Example II versus the dimensionless spin speed."}
fig_3_6.png: {chapter: 3, section: "3.2.1 Spinning beams", label: "Fig 3.6",
  caption: "Fig 3.6: effect of warping on the spin curves of Example I (solid: warping, dashed: no warping)."}
fig_3_7.png: {chapter: 3, section: "3.2.1 Spinning beams", label: "Fig 3.7",
  caption: "Fig 3.7: effect of warping on the spin curves of Example II (solid: warping, dashed: no warping)."}
table_3_8.csv: {chapter: 3, section: "3.2.2 Solar wing", label: "Table 3.8",
  caption: "Table 3.8: cantilever natural frequencies of the solar wing, book against computed with the calibrated geometry (the book's Fig 3.8 gives none)."}
wing_spin_sweep.csv: {chapter: 3, section: "3.2.2 Solar wing", label: "wing spin sweep",
  caption: "Natural frequencies of the solar wing versus spin speed (the data of Figs 3.10-3.15)."}
table_3_8_extended.csv: {chapter: 3, section: "3.2.2 Solar wing", label: "Table 3.8 (modes 7-10)",
  caption: "Table 3.8 modes 7-10 against the calibrated layout (project's study beyond the book)."}
wing_mode_sensitivity.csv: {chapter: 3, section: "3.2.2 Solar wing", label: "wing mode sensitivity",
  caption: "Sensitivity of the solar-wing modes to the calibrated geometry parameters (project's study beyond the book)."}
fig_3_9.png: {chapter: 3, section: "3.2.2 Solar wing", label: "Fig 3.9",
  caption: "Fig 3.9: the first mode shapes of the cantilevered solar wing (plate FE)."}
fig_3_10.png: {chapter: 3, section: "3.2.2 Solar wing", label: "Fig 3.10",
  caption: "Fig 3.10: influence of the spin speed on the first natural frequency of the solar wing."}
fig_3_11.png: {chapter: 3, section: "3.2.2 Solar wing", label: "Fig 3.11",
  caption: "Fig 3.11: influence of the spin speed on the second natural frequency of the solar wing."}
fig_3_12.png: {chapter: 3, section: "3.2.2 Solar wing", label: "Fig 3.12",
  caption: "Fig 3.12: influence of the spin speed on the third natural frequency of the solar wing."}
fig_3_13.png: {chapter: 3, section: "3.2.2 Solar wing", label: "Fig 3.13",
  caption: "Fig 3.13: influence of the spin speed on the out-of-plane bending modes of the solar wing."}
fig_3_14.png: {chapter: 3, section: "3.2.2 Solar wing", label: "Fig 3.14",
  caption: "Fig 3.14: influence of the spin speed on the in-plane bending modes of the solar wing."}
fig_3_15.png: {chapter: 3, section: "3.2.2 Solar wing", label: "Fig 3.15",
  caption: "Fig 3.15: influence of the spin speed on the torsion modes of the solar wing."}
table_3_9.csv: {chapter: 3, section: "3.3 Spacecraft with rotating wings", label: "Table 3.9",
  caption: "Table 3.9: natural frequencies of the spacecraft with two wings versus the wing angle, book against computed."}
table_3_9_fem.csv: {chapter: 3, section: "3.3 Spacecraft with rotating wings", label: "Table 3.9 (FE set)",
  caption: "Table 3.9 recomputed from the plate-FE wing (the fe parameter set) instead of the book's Eq 3.4/3.5 (project's study)."}
spacecraft_parameters.csv: {chapter: 3, section: "3.3 Spacecraft with rotating wings", label: "Eq 3.4/3.5",
  caption: "Spacecraft parameters (Eq 3.4, 3.5: inertia and coupling matrices), book against the FE wing."}
first_vs_zero_order.csv: {chapter: 3, section: "3.3 Spacecraft with rotating wings", label: "first vs zero order",
  caption: "First-order against zero-order model (Eq 2.132-2.135): the largest differences of the zero-input responses (Figs 3.21-3.28)."}
zero_input_deflection.csv: {chapter: 3, section: "3.3 Spacecraft with rotating wings", label: "zero-input deflection",
  caption: "Largest elastic tip deflection of the wing in the zero-input runs, first- and zero-order models, beside the initial 0.1 m (3.3.4)."}
momentum_drift.csv: {chapter: 3, section: "3.3 Spacecraft with rotating wings", label: "momentum drift",
  caption: "Drift of the system angular momentum of the zero-input simulations (a check of the integrator, project's own)."}
fig_3_16.png: {chapter: 3, section: "3.3 Spacecraft with rotating wings", label: "Fig 3.16",
  caption: "Fig 3.16: the spacecraft with two rotating solar wings (FE wing, wings turning about x_s)."}
fig_3_17.png: {chapter: 3, section: "3.3 Spacecraft with rotating wings", label: "Fig 3.17",
  caption: "Fig 3.17: influence of the wing rotation on the spacecraft inertia (diagonal and product entries against the wing angle)."}
fig_3_18.png: {chapter: 3, section: "3.3 Spacecraft with rotating wings", label: "Fig 3.18",
  caption: "Fig 3.18: rigid-flexible coupling coefficients D_y1, D_y4, D_y5 and D_z2 during the wing rotation."}
fig_3_19.png: {chapter: 3, section: "3.3 Spacecraft with rotating wings", label: "Fig 3.19",
  caption: "Fig 3.19: mode shapes of the spacecraft with the FE wings at wing angle 0."}
fig_3_20.png: {chapter: 3, section: "3.3 Spacecraft with rotating wings", label: "Fig 3.20",
  caption: "Fig 3.20: singular-value Bode diagram from the torques to the attitude angles at the wing angles of the figure."}
fig_3_21.png: {chapter: 3, section: "3.3 Spacecraft with rotating wings", label: "Fig 3.21",
  caption: "Fig 3.21: wing-tip (point A) displacements, first-order (solid) and zero-order (dashed) model, first wing rate."}
fig_3_22.png: {chapter: 3, section: "3.3 Spacecraft with rotating wings", label: "Fig 3.22",
  caption: "Fig 3.22: angular velocities of the spacecraft, first- and zero-order model, first wing rate."}
fig_3_23.png: {chapter: 3, section: "3.3 Spacecraft with rotating wings", label: "Fig 3.23",
  caption: "Fig 3.23: Euler angles (3-2-1, from the quaternion) of the spacecraft, first- and zero-order model, first wing rate."}
fig_3_24.png: {chapter: 3, section: "3.3 Spacecraft with rotating wings", label: "Fig 3.24",
  caption: "Fig 3.24: Euler-angle deviation first-order minus zero-order model, first wing rate."}
fig_3_25.png: {chapter: 3, section: "3.3 Spacecraft with rotating wings", label: "Fig 3.25",
  caption: "Fig 3.25: wing-tip (point A) displacements, first- and zero-order model, second wing rate."}
fig_3_26.png: {chapter: 3, section: "3.3 Spacecraft with rotating wings", label: "Fig 3.26",
  caption: "Fig 3.26: angular velocities of the spacecraft, first- and zero-order model, second wing rate."}
fig_3_27.png: {chapter: 3, section: "3.3 Spacecraft with rotating wings", label: "Fig 3.27",
  caption: "Fig 3.27: Euler angles (3-2-1) of the spacecraft, first- and zero-order model, second wing rate."}
fig_3_28.png: {chapter: 3, section: "3.3 Spacecraft with rotating wings", label: "Fig 3.28",
  caption: "Fig 3.28: Euler-angle deviation first-order minus zero-order model, second wing rate."}

# --- Chapter 4: vibration control of the spinning smart beam --------------------------------
saturated_cases.csv: {chapter: 4, section: "4.2 Saturated LQR", label: "saturated cases",
  caption: "Settling times and peaks of the saturated-LQR Cases I-III (Figs 4.2-4.4), the numbers quoted in 4.2.3.2."}
smc_vs_lqr.csv: {chapter: 4, section: "4.4 Sliding-mode control", label: "SMC vs LQR",
  caption: "Sliding-mode control against LQR under the voltage saturation: settling, peak tip deflections, peak voltage, control energy (project's comparison)."}
ppf_impulse.csv: {chapter: 4, section: "4.3 PPF control", label: "PPF impulse",
  caption: "Tip response to an impulse with and without PPF control (the data of Fig 4.5)."}
ppf_random.csv: {chapter: 4, section: "4.3 PPF control", label: "PPF random",
  caption: "Tip response to a random load with and without PPF control (the data of Fig 4.6)."}
ppf_gains.csv: {chapter: 4, section: "4.3 PPF control", label: "PPF gains",
  caption: "PPF filter gains, frequencies and damping of the invariable and the scheduled (variable) design."}
spin_ramp_settling.csv: {chapter: 4, section: "4.3 PPF control", label: "spin-ramp settling",
  caption: "Settling times of the spin-ramp response under the invariable and the variable PPF (Fig 4.7)."}
ppf_damping_models.csv: {chapter: 4, section: "4.3 PPF control", label: "PPF damping models",
  caption: "PPF results under alternative structural-damping models (project's study of a gap in the book)."}
ppf_random_readings.csv: {chapter: 4, section: "4.3 PPF control", label: "PPF random readings",
  caption: "Readings of the random-load PPF reduction under the interpretations of the book's text (project's study of a gap in the book)."}
sec_4_3_2_readings.csv: {chapter: 4, section: "4.3 PPF control", label: "4.3.2 design-speed readings",
  caption: "Readings of the Example III beam: critical spin speed, frequencies at 1.2 pi rad/s and at the speed of the book's first filter, against the book's printed vector (evidence of the 4.3.2 erratum)."}
sec_4_3_2_book_rule.csv: {chapter: 4, section: "4.3 PPF control", label: "4.3.2 book rule",
  caption: "The book's own filter rule K_c = (2 pi f)^2, C_c = 2 zeta_c 2 pi f on its printed 1.2 pi rad/s frequencies, against its printed K_c, C_c."}
sec_4_3_2_speed_cases.csv: {chapter: 4, section: "4.3 PPF control", label: "4.3.2 speed cases",
  caption: "The PPF design and impulse case at the run speed and at the speed where the first mode is the book's first filter frequency."}
sec_4_3_2_book_gains.csv: {chapter: 4, section: "4.3 PPF control", label: "4.3.2 book gains",
  caption: "The book's printed design-speed compensator (K_c, C_c, common multiples of G) run on this model, and the ratio of the book's G to this model's gains."}
spin_ramp_study.csv: {chapter: 4, section: "4.3 PPF control", label: "spin-ramp study",
  caption: "Spin-ramp settling over ramp rates and schedules (project's study of a gap in the book)."}
fig_4_2.png: {chapter: 4, section: "4.2 Saturated LQR", label: "Fig 4.2",
  caption: "Fig 4.2: the time-varying parameter alpha of Case III of the saturated LQR."}
fig_4_3.png: {chapter: 4, section: "4.2 Saturated LQR", label: "Fig 4.3",
  caption: "Fig 4.3: actuator voltages of the saturated-LQR Cases I-III."}
fig_4_4.png: {chapter: 4, section: "4.2 Saturated LQR", label: "Fig 4.4",
  caption: "Fig 4.4: tip deflections of the spinning smart beam under the saturated-LQR Cases I-III."}
fig_4_5.png: {chapter: 4, section: "4.3 PPF control", label: "Fig 4.5",
  caption: "Fig 4.5: tip response to an impulse, without control and with PPF."}
fig_4_6.png: {chapter: 4, section: "4.3 PPF control", label: "Fig 4.6",
  caption: "Fig 4.6: tip response to a random load, without control and with PPF."}
fig_4_7.png: {chapter: 4, section: "4.3 PPF control", label: "Fig 4.7",
  caption: "Fig 4.7: tip response during a spin ramp under the invariable and the variable (scheduled) PPF."}
fig_smc_vs_lqr.png: {chapter: 4, section: "4.4 Sliding-mode control", label: "SMC vs LQR",
  caption: "Sliding-mode control against LQR under the +-1000 V saturation: tip deflections and voltages (project's comparison, no book figure)."}

# --- Chapter 5: input shaping --------------------------------------------------------------
shaping_residuals.csv: {chapter: 5, section: "5.3 Shaped slews", label: "residual vibration",
  caption: "Residual vibration of the slews of every shaper on the nominal and the perturbed plants (frequency error, damping)."}
shaping_sweep.csv: {chapter: 5, section: "5.4 Robustness", label: "sensitivity sweep",
  caption: "Residual vibration of the ZV, ZVD, ZVDD shapers over the frequency-error sweep (the data of the sensitivity figure)."}
shaping_tradeoff.csv: {chapter: 5, section: "5.4 Robustness", label: "maneuver-time trade-off",
  caption: "Maneuver time against residual vibration of the shapers (project's trade-off study)."}
shaping_robustness_variants.csv: {chapter: 5, section: "5.4 Robustness", label: "robustness variants",
  caption: "Robustness of the shapers under the variants of the book's perturbation (project's study of a gap in the book)."}
shaping_robustness_ordering.csv: {chapter: 5, section: "5.4 Robustness", label: "robustness ordering",
  caption: "Ordering of the shapers by residual vibration under each perturbation variant (project's study of a gap in the book)."}
fig_5_13.png: {chapter: 5, section: "5.3 Shaped slews", label: "Fig 5.13",
  caption: "Fig 5.13: control torques of the unshaped and the ZV-shaped slew."}
fig_5_14.png: {chapter: 5, section: "5.3 Shaped slews", label: "Fig 5.14",
  caption: "Fig 5.14: angular velocities of the unshaped and the ZV-shaped slew."}
fig_5_15.png: {chapter: 5, section: "5.3 Shaped slews", label: "Fig 5.15",
  caption: "Fig 5.15: modal coordinates of the solar array, unshaped and ZV-shaped slew."}
fig_5_16.png: {chapter: 5, section: "5.3 Shaped slews", label: "Fig 5.16",
  caption: "Fig 5.16: tip displacement of the solar array (floating frame), unshaped and ZV-shaped slew."}
fig_5_17.png: {chapter: 5, section: "5.3 Shaped slews", label: "Fig 5.17",
  caption: "Fig 5.17: attitude (Euler angles 3-2-1, from the quaternion), unshaped and ZV-shaped slew."}
fig_5_18.png: {chapter: 5, section: "5.3 Shaped slews", label: "Fig 5.18",
  caption: "Fig 5.18: attitude error from the target, unshaped and ZV-shaped slew."}
fig_5_19.png: {chapter: 5, section: "5.4 Robustness", label: "Fig 5.19",
  caption: "Fig 5.19: variable-amplitude ZV shaper, modal coordinates with frequency errors."}
fig_5_20.png: {chapter: 5, section: "5.4 Robustness", label: "Fig 5.20",
  caption: "Fig 5.20: variable-amplitude ZV shaper, modal coordinates with damping."}
fig_5_21.png: {chapter: 5, section: "5.3 Shaped slews", label: "Fig 5.21",
  caption: "Fig 5.21: the ZVD input shaper (impulse amplitudes and times)."}
fig_5_22.png: {chapter: 5, section: "5.3 Shaped slews", label: "Fig 5.22",
  caption: "Fig 5.22: the ZVDD input shaper (impulse amplitudes and times)."}
fig_5_23.png: {chapter: 5, section: "5.3 Shaped slews", label: "Fig 5.23",
  caption: "Fig 5.23: control torques of the ZV, ZVD and ZVDD slews."}
fig_5_24.png: {chapter: 5, section: "5.3 Shaped slews", label: "Fig 5.24",
  caption: "Fig 5.24: angular velocities of the ZV, ZVD and ZVDD slews."}
fig_5_25.png: {chapter: 5, section: "5.3 Shaped slews", label: "Fig 5.25",
  caption: "Fig 5.25: tip deflection of the ZV, ZVD and ZVDD slews."}
fig_5_26.png: {chapter: 5, section: "5.4 Robustness", label: "Fig 5.26",
  caption: "Fig 5.26: variable-amplitude ZVD shaper, first modal coordinate with frequency errors."}
fig_5_27.png: {chapter: 5, section: "5.4 Robustness", label: "Fig 5.27",
  caption: "Fig 5.27: variable-amplitude ZVDD shaper, first modal coordinate with frequency errors."}
fig_5_28.png: {chapter: 5, section: "5.4 Robustness", label: "Fig 5.28",
  caption: "Fig 5.28: tip deflection of the three shapers at the largest frequency error."}
fig_5_29.png: {chapter: 5, section: "5.4 Robustness", label: "Fig 5.29",
  caption: "Fig 5.29: variable-amplitude ZVD shaper, first modal coordinate with damping."}
fig_5_30.png: {chapter: 5, section: "5.4 Robustness", label: "Fig 5.30",
  caption: "Fig 5.30: variable-amplitude ZVDD shaper, first modal coordinate with damping."}
fig_5_31.png: {chapter: 5, section: "5.4 Robustness", label: "Fig 5.31",
  caption: "Fig 5.31: tip deflection of the three shapers at the largest damping."}
shaping_sensitivity.png: {chapter: 5, section: "5.4 Robustness", label: "sensitivity curves",
  caption: "Residual vibration of the ZV, ZVD and ZVDD shapers against the frequency error (project's sensitivity curves, no book figure)."}
shaping_tradeoff.png: {chapter: 5, section: "5.4 Robustness", label: "trade-off",
  caption: "Maneuver time against residual vibration of the shapers (project's trade-off figure, no book figure)."}

# --- Chapter 6: attitude control and coupling control ---------------------------------------
hub_plate_parameters.csv: {chapter: 6, section: "6.2.2.1 Hub-plate model", label: "hub-plate parameters",
  caption: "Parameters of the hub-plate model (plate FE: inertia, coupling coefficients, modal frequencies)."}
hub_plate_calibration.csv: {chapter: 6, section: "6.2.2.1 Hub-plate model", label: "hub-plate calibration",
  caption: "Calibration of the hub-plate model against the frequencies the book quotes."}
hub_plate_convergence.csv: {chapter: 6, section: "6.2.2.1 Hub-plate model", label: "hub-plate convergence",
  caption: "Mesh convergence of the hub-plate frequencies."}
fig_6_2.png: {chapter: 6, section: "6.2 H-infinity control", label: "Fig 6.2",
  caption: "Fig 6.2 (project's own scenario: the book's 6.2.2 is lost): hub-plate, H-infinity output feedback (DGKF), 10 deg rest-to-rest slew: hub angle, rate, torque."}
fig_6_3.png: {chapter: 6, section: "6.2 H-infinity control", label: "Fig 6.3",
  caption: "Fig 6.3 (project's own scenario): hub-plate, H-infinity 10 deg slew: plate-tip flexural displacement and root strain."}
fig_6_4.png: {chapter: 6, section: "6.2 H-infinity control", label: "Fig 6.4",
  caption: "Fig 6.4 (project's own scenario): hub-plate under H-infinity control at rest, response to a disturbance-torque pulse."}
fig_6_5.png: {chapter: 6, section: "6.2 H-infinity control", label: "Fig 6.5",
  caption: "Fig 6.5 (project's own scenario): spacecraft, small three-axis slew, Euler angles (3-2-1); wings held at 45 deg (constant design) and turning at 2 deg/s (robust design)."}
fig_6_6.png: {chapter: 6, section: "6.2 H-infinity control", label: "Fig 6.6",
  caption: "Fig 6.6 (project's own scenario): spacecraft, wings turning at 2 deg/s with a disturbance pulse: torques and wing-tip displacement, robust against constant design."}
fig_6_7.png: {chapter: 6, section: "6.2 H-infinity control", label: "Fig 6.7",
  caption: "Fig 6.7 (project's own scenario): frozen wing-angle check, closed-loop H-infinity norm and spectral abscissa against gamma."}
table_6_2.csv: {chapter: 6, section: "6.3 Sliding-mode control", label: "Table 6.2",
  caption: "Table 6.2: the target attitude of the three-axis SMC slew (quaternion, MRP, Euler angles), book against computed."}
attitude_metrics.csv: {chapter: 6, section: "6.3 Sliding-mode control", label: "attitude metrics",
  caption: "Settling times, peaks and residual vibration of the five attitude cases (H-infinity and SMC, hub-plate and spacecraft)."}
fig_6_8.png: {chapter: 6, section: "6.3 Sliding-mode control", label: "Fig 6.8",
  caption: "Fig 6.8: hub-plate under adaptive sliding-mode control on MRPs, control torque."}
fig_6_9.png: {chapter: 6, section: "6.3 Sliding-mode control", label: "Fig 6.9",
  caption: "Fig 6.9: hub-plate SMC, hub angular velocity."}
fig_6_10.png: {chapter: 6, section: "6.3 Sliding-mode control", label: "Fig 6.10",
  caption: "Fig 6.10: hub-plate SMC, hub attitude angle."}
fig_6_11.png: {chapter: 6, section: "6.3 Sliding-mode control", label: "Fig 6.11",
  caption: "Fig 6.11: hub-plate SMC, hub MRP."}
fig_6_12.png: {chapter: 6, section: "6.3 Sliding-mode control", label: "Fig 6.12",
  caption: "Fig 6.12: hub-plate SMC, switching function."}
fig_6_13.png: {chapter: 6, section: "6.3 Sliding-mode control", label: "Fig 6.13",
  caption: "Fig 6.13: hub-plate SMC, plate-tip displacement."}
fig_6_14.png: {chapter: 6, section: "6.3 Sliding-mode control", label: "Fig 6.14",
  caption: "Fig 6.14: spacecraft with rotating wings under three-axis SMC, sliding variables."}
fig_6_15.png: {chapter: 6, section: "6.3 Sliding-mode control", label: "Fig 6.15",
  caption: "Fig 6.15: spacecraft SMC, control torques."}
fig_6_16.png: {chapter: 6, section: "6.3 Sliding-mode control", label: "Fig 6.16",
  caption: "Fig 6.16: spacecraft SMC, MRPs with the target of Table 6.2."}
fig_6_17.png: {chapter: 6, section: "6.3 Sliding-mode control", label: "Fig 6.17",
  caption: "Fig 6.17: spacecraft SMC, angular velocities."}
fig_6_18.png: {chapter: 6, section: "6.3 Sliding-mode control", label: "Fig 6.18",
  caption: "Fig 6.18: spacecraft SMC, Euler angles (3-2-1, from the MRPs)."}
fig_6_19.png: {chapter: 6, section: "6.3 Sliding-mode control", label: "Fig 6.19",
  caption: "Fig 6.19: spacecraft SMC, wing modal coordinates."}
fig_6_20.png: {chapter: 6, section: "6.3 Sliding-mode control", label: "Fig 6.20",
  caption: "Fig 6.20: spacecraft SMC, wing-tip displacements (the book's axis label '(m)' read as mm)."}
coupling_metrics.csv: {chapter: 6, section: "6.4 Coupling control", label: "coupling metrics",
  caption: "Settling times, peak tip vibration and peak voltages of the coupling-control slews (10 and 60 deg, SMC or the H-infinity law, with and without PPF)."}
fig_coupling_ppf_tradeoff.png: {chapter: 6, section: "6.4 Coupling control", label: "PPF trade-off",
  caption: "PPF gain design: the plate vibration energy under a hub torque with the hub free (Eq 6.65, the design criterion, relative to no PPF), slowest decay rate and mode damping of the hub-clamped loop (Eq 6.61), static softening along B_a and the Eq 6.62 margin, and the design slew's voltage range over the static softening kappa_s; the chosen design marked."}
coupling_attitude_law_study.csv: {chapter: 6, section: "6.4 Coupling control", label: "6.4.3 attitude-law study",
  caption: "6.4.3 attitude-law readings (the SMC with the printed and with the 6.3.2.1 gains, the 6.2 H-infinity controller as the robust control) with and without PPF: time to target, vibration amplitude (peak-to-peak), voltage range, torque and rate jitter, and the section's three statements tested."}
fig_6_22.png: {chapter: 6, section: "6.4 Coupling control", label: "Fig 6.22",
  caption: "Fig 6.22: piezoelectric actuation voltage of the 10 deg coupling-control slew."}
fig_6_23.png: {chapter: 6, section: "6.4 Coupling control", label: "Fig 6.23",
  caption: "Fig 6.23: flexural vibration of the plate tip, 10 deg slew, attitude control alone and with PPF."}
fig_6_24.png: {chapter: 6, section: "6.4 Coupling control", label: "Fig 6.24",
  caption: "Fig 6.24: control torque of the 10 deg slew, with and without PPF."}
fig_6_25.png: {chapter: 6, section: "6.4 Coupling control", label: "Fig 6.25",
  caption: "Fig 6.25: hub attitude angle of the 10 deg slew, with and without PPF."}
fig_6_26.png: {chapter: 6, section: "6.4 Coupling control", label: "Fig 6.26",
  caption: "Fig 6.26: hub angular velocity of the 10 deg slew, with and without PPF."}
fig_6_27.png: {chapter: 6, section: "6.4 Coupling control", label: "Fig 6.27",
  caption: "Fig 6.27: control torque of the 60 deg SMC slew, with and without PPF."}
fig_6_28.png: {chapter: 6, section: "6.4 Coupling control", label: "Fig 6.28",
  caption: "Fig 6.28: piezoelectric actuation voltage of the 60 deg slew."}
fig_6_29.png: {chapter: 6, section: "6.4 Coupling control", label: "Fig 6.29",
  caption: "Fig 6.29: hub angular velocity of the 60 deg slew, with and without PPF."}
fig_6_30.png: {chapter: 6, section: "6.4 Coupling control", label: "Fig 6.30",
  caption: "Fig 6.30: hub attitude angle of the 60 deg slew, with and without PPF."}
fig_6_31.png: {chapter: 6, section: "6.4 Coupling control", label: "Fig 6.31",
  caption: "Fig 6.31: first modal coordinate of the plate, 60 deg slew, with and without PPF."}
fig_6_32.png: {chapter: 6, section: "6.4 Coupling control", label: "Fig 6.32",
  caption: "Fig 6.32: flexural vibration of the plate tip, 60 deg slew, with and without PPF."}

# --- Chapter 7: the air-bearing testbed (digital twin) --------------------------------------
testbed_metrics.csv: {chapter: 7, section: "7 Testbed twin", label: "testbed metrics",
  caption: "Settling times, peak strains and voltages of the testbed twin's runs (the numbers of 7.3 and 7.4)."}
testbed_7_3_sensitivity.csv: {chapter: 7, section: "7.3 Attitude maneuver", label: "7.3 sensitivity",
  caption: "7.3 comparison on off-design plates: residual root strain, strain oscillation, rate jitter and final angle of the bang-bang, the robust shaped (VA + ZVD) and the VA-only torques over plate-frequency scales and damping ratios (torques designed on the nominal plate), and the worst residual within the frequency range per profile and damping."}
testbed_7_3_sensitivity.png: {chapter: 7, section: "7.3 Attitude maneuver", label: "7.3 sensitivity",
  caption: "Residual root strain (peak-to-peak after the maneuver) of the 7.3 torques over the plate-frequency scale, one panel per plate damping ratio; the torques are designed on the nominal plate (scale 1)."}
testbed_7_4_oscillation_windows.csv: {chapter: 7, section: "7.4 Coupling control experiment", label: "7.4 oscillation by window",
  caption: "Root-strain oscillation of the 60 deg twin slew (filtered strain minus its one-period moving average, peak-to-peak) in consecutive windows, attitude control alone and with PPF, and their ratio: where in the slew the PPF acts."}
testbed_7_4_ppf_first_swing.csv: {chapter: 7, section: "7.4 Coupling control experiment", label: "7.4 PPF first swing",
  caption: "Can a PPF halve the 60 deg slew's strain oscillation? The linear loop 6.65 (hub free, voltage unsaturated, no sensor filter) under the actual wheel torque of the SMC-only twin run, closed by the designed PPF and by every PPF of two families (the book's Omega_c = Omega with kappa_s split between the mode-1 and mode-2 filters; one filter of free frequency and damping), and the best PPF of each family found by differential evolution under each strain bound (book_optimised: a free gain per filter; single_optimised: the filter's gain, frequency and damping free): the root-strain oscillation in the first window, the second window and the whole slew window, and the strain during the slew, each as a ratio to the loop without PPF."}
testbed_7_4_wheel_lag.csv: {chapter: 7, section: "7.4 Coupling control experiment", label: "7.4 wheel lag",
  caption: "Does the 60 deg slew's first swing, which the PPF does not halve, hang on the wheel's torque lag (not in Table 7.1)? The twin, attitude control alone and with PPF, at each wheel time constant: the root-strain oscillation and the strain during the slew and the time to reach the target, each with its ratio to attitude control alone at the same lag."}
testbed_7_4_voltage_bound.csv: {chapter: 7, section: "7.4 Coupling control experiment", label: "7.4 patch voltage bound",
  caption: "What the patch could do at best: under the same wheel torque as the PPF first-swing table (the SMC-only twin run's, known in advance), the patch voltage history within the amplifier's limits, held over each step of the given hold, with the least root-strain oscillation during the 60 deg slew and the strain during the slew within the given bound, of those the one of least peak voltage (two linear programmes on the linear loop 6.65, hub free, simulated again exactly): the oscillation over the slew and in the first window and the strain during the slew, as values and as ratios to the loop without voltage, and the voltage range. A bound on every controller that drives the patch, causal or not."}
testbed_7_4_voltage_bound.png: {chapter: 7, section: "7.4 Coupling control experiment", label: "7.4 patch voltage bound (figure)",
  caption: "What the patch could do knowing the torque in advance: (a) the root-strain oscillation (strain minus its one-period moving average) of the 60 deg slew's first two windows under the SMC-only twin run's wheel torque, without voltage, with the designed PPF in the same idealised loop, and with the best voltage of each hold (the table testbed_7_4_voltage_bound.csv); (b) those voltages against the amplifier's limits."}
fig_7_1.png: {chapter: 7, section: "7.2 Testbed hardware", label: "Fig 7.1 (twin)",
  caption: "Fig 7.1 (project's own: the book's figure is a photograph/schematic of the hardware): the signal chain of the testbed's digital twin (FOG, strain gauges, wheel, piezo amplifier)."}
fig_7_4.png: {chapter: 7, section: "7.3 Bang-bang vs shaped slew", label: "Fig 7.4",
  caption: "Fig 7.4: commanded hub torque, (a) bang-bang, (b) shaped input (testbed twin)."}
fig_7_5.png: {chapter: 7, section: "7.3 Bang-bang vs shaped slew", label: "Fig 7.5",
  caption: "Fig 7.5: FOG rate of the bang-bang slew, before and after filtering."}
fig_7_6.png: {chapter: 7, section: "7.3 Bang-bang vs shaped slew", label: "Fig 7.6",
  caption: "Fig 7.6: root strain of the bang-bang slew, before and after filtering."}
fig_7_7.png: {chapter: 7, section: "7.3 Bang-bang vs shaped slew", label: "Fig 7.7",
  caption: "Fig 7.7: actual wheel torque, unshaped against shaped slew."}
fig_7_8.png: {chapter: 7, section: "7.3 Bang-bang vs shaped slew", label: "Fig 7.8",
  caption: "Fig 7.8: hub angular velocity (filtered FOG), unshaped against shaped slew."}
fig_7_9.png: {chapter: 7, section: "7.3 Bang-bang vs shaped slew", label: "Fig 7.9",
  caption: "Fig 7.9: hub attitude angle (integral of the FOG rate), unshaped against shaped slew."}
fig_7_10.png: {chapter: 7, section: "7.3 Bang-bang vs shaped slew", label: "Fig 7.10",
  caption: "Fig 7.10: root strain (filtered), unshaped against shaped slew."}
fig_7_11.png: {chapter: 7, section: "7.4 Coupling control experiment", label: "Fig 7.11",
  caption: "Fig 7.11: sliding manifold, sliding-mode control against coupling control (SMC + PPF)."}
fig_7_12.png: {chapter: 7, section: "7.4 Coupling control experiment", label: "Fig 7.12",
  caption: "Fig 7.12: wheel torque, SMC against SMC + PPF."}
fig_7_13.png: {chapter: 7, section: "7.4 Coupling control experiment", label: "Fig 7.13",
  caption: "Fig 7.13: hub angular velocity (filtered FOG), SMC against SMC + PPF."}
fig_7_14.png: {chapter: 7, section: "7.4 Coupling control experiment", label: "Fig 7.14",
  caption: "Fig 7.14: hub angle, SMC against SMC + PPF."}
fig_7_15.png: {chapter: 7, section: "7.4 Coupling control experiment", label: "Fig 7.15",
  caption: "Fig 7.15: root strain, SMC against SMC + PPF."}
fig_7_16.png: {chapter: 7, section: "7.4 Coupling control experiment", label: "Fig 7.16",
  caption: "Fig 7.16: piezo control voltage of the SMC + PPF run."}
fig_7_17.png: {chapter: 7, section: "7.4 Coupling control experiment", label: "Fig 7.17",
  caption: "Fig 7.17: sliding manifold for lambda = 0.2, 0.1, 0.05."}
fig_7_18.png: {chapter: 7, section: "7.4 Coupling control experiment", label: "Fig 7.18",
  caption: "Fig 7.18: wheel torque for lambda = 0.2, 0.1, 0.05."}
fig_7_19.png: {chapter: 7, section: "7.4 Coupling control experiment", label: "Fig 7.19",
  caption: "Fig 7.19: angular velocity for lambda = 0.2, 0.1, 0.05."}
fig_7_20.png: {chapter: 7, section: "7.4 Coupling control experiment", label: "Fig 7.20",
  caption: "Fig 7.20: hub angle for lambda = 0.2, 0.1, 0.05."}
fig_7_21.png: {chapter: 7, section: "7.4 Coupling control experiment", label: "Fig 7.21",
  caption: "Fig 7.21: root strain for lambda = 0.2, 0.1, 0.05."}
fig_7_22.png: {chapter: 7, section: "7.4 Coupling control experiment", label: "Fig 7.22",
  caption: "Fig 7.22: piezo voltage for lambda = 0.2, 0.1, 0.05."}
fig_7_23.png: {chapter: 7, section: "7.4 Coupling control experiment", label: "Fig 7.23",
  caption: "Fig 7.23: sliding manifold, simulation (ideal) against experiment (twin)."}
fig_7_24.png: {chapter: 7, section: "7.4 Coupling control experiment", label: "Fig 7.24",
  caption: "Fig 7.24: torques, simulation (ideal) against experiment (twin)."}
fig_7_25.png: {chapter: 7, section: "7.4 Coupling control experiment", label: "Fig 7.25",
  caption: "Fig 7.25: hub angular velocity, simulation (ideal) against experiment (twin)."}
fig_7_26.png: {chapter: 7, section: "7.4 Coupling control experiment", label: "Fig 7.26",
  caption: "Fig 7.26: hub angle, simulation (ideal) against experiment (twin)."}
fig_7_27.png: {chapter: 7, section: "7.4 Coupling control experiment", label: "Fig 7.27",
  caption: "Fig 7.27: root strain, simulation (ideal) against experiment (twin)."}
fig_7_28.png: {chapter: 7, section: "7.4 Coupling control experiment", label: "Fig 7.28",
  caption: "Fig 7.28: MRP of the attitude error, simulation (ideal) against experiment (twin)."}

# --- the validation report (the rule of workflow/rules/validation.smk): category "Validation"
validation.csv: {chapter: Validation, section: "Validation report", label: "validation table",
  caption: "Every number the book publishes that the workflow computes: book, computed, relative error, tolerance, status and evidence."}
index.html: {chapter: Validation, section: "Validation report", label: "validation report",
  caption: "The validation report: the validation table grouped by chapter, with the share of each status per chapter. Start here."}
book_vs_computed.png: {chapter: Validation, section: "Validation report", label: "book vs computed",
  caption: "Book against computed values of the validation table (log-log, one colour per chapter)."}

# --- Monte Carlo campaigns (workflow/rules/montecarlo.smk): category "Monte Carlo", one
# subcategory per campaign (results/montecarlo/<campaign>/); {campaign} is the campaign's name
montecarlo/samples.csv: {chapter: Monte Carlo, section: "campaign", label: "samples",
  caption: "Campaign {campaign}: every sample (index, noise seed), its dispersed values (SI) and every metric of the case (config montecarlo.campaigns.{campaign}; docs/montecarlo.md)."}
montecarlo/summary.csv: {chapter: Monte Carlo, section: "campaign", label: "summary",
  caption: "Campaign {campaign}: per metric the nominal value, mean, standard deviation and the 1/5/50/95/99 percentiles over the samples, and per requirement the share of samples meeting it with its binomial confidence interval."}
montecarlo/correlations.csv: {chapter: Monte Carlo, section: "campaign", label: "rank correlations",
  caption: "Campaign {campaign}: Spearman rank correlation of every metric with every dispersed parameter (what drives the metric)."}
montecarlo/cdf.png: {chapter: Monte Carlo, section: "campaign", label: "CDFs",
  caption: "Campaign {campaign}: empirical CDF of each metric over the samples (one panel per metric), the nominal value (dashed) and the requirement's limit (red) marked."}
montecarlo/correlations.png: {chapter: Monte Carlo, section: "campaign", label: "rank correlations",
  caption: "Campaign {campaign}: Spearman rank correlation of each metric with each dispersed parameter, one bar per parameter."}
