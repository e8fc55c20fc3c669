# The paper's statements as data: every statement of Sections 3-4 and the conclusions of
# Song, Dai and Lau (2024) that the study's data can confirm or refute. Each has the figure,
# the paper's words, the quantity computed from the aggregates (or from the model, without
# Monte Carlo), and the claim that decides "reproduced" (the grammar: src/sftrail/analysis/statements.py).
# `snakemake --cores 2 paper` evaluates them: results/paper/statements.{csv,md,png}, and under
# every reading of study.readings: results/paper/readings.{csv,png}.
#
# Levels as in study.sets: mooring_spacing none = the land track; x = tunnel point (m), or
# middle (the observation point nearest mid-tunnel), first, last.
# Statements the data cannot decide (the look of a spectrum, "harmonicity") are not here;
# docs/paper-comparison.md says what the figures show for them.

# Readings of the paper's vague words, once for every statement that uses them.
words:
  minimal: [0.8, 1.25]   # "minimal impact", "no significant differences", "almost the same", "not evident",
                         # "not significantly affected", "consistent", "around": a ratio within -20 % / +25 %
  significant: 1.5       # "significant", "apparent", "strong", "pronounced": a ratio of at least 1.5
  sharp: 2.0             # "sharply", "exacerbate": at least double
  several: 3.0           # "several times"
  negligible: 0.1        # "negligible dispersion": interquartile range below 10 % of the median
  generally: 0.9         # "generally satisfied": at least 90 % of the runs
  typically: 0.5         # "typically ranges": at least half of the runs
  in_line: [0.67, 1.5]   # "in line with": a ratio within a factor 1.5

statements:
  # ---- Section 2.1, Fig. 3: the wave spectra ------------------------------------------------
  - id: fig03-operational-peak
    section: "2.1"
    figure: fig03
    words: "the wave elevation spectrum peaks at around 1.26 rad/s, related to Tp = 5 s"
    paper: "1.26 rad/s"
    what: "peak of the operational sea's spectrum (rad/s)"
    quantity: {spectrum_peak: {sea: operational}}
    claim: {within: [1.2, 1.32]}
    units: rad s-1
  - id: fig03-rough-peak
    section: "2.1"
    figure: fig03
    words: "the wave elevation spectrum peaks at around 0.9 rad/s, related to Tp = 7 s"
    paper: "0.9 rad/s"
    what: "peak of the rough sea's spectrum (rad/s)"
    quantity: {spectrum_peak: {sea: rough}}
    claim: {within: [0.855, 0.945]}
    units: rad s-1

  # ---- Section 3.1, Fig. 7: carbody against mooring spacing and heading ----------------------
  - id: fig07-oblique-range
    section: "3.1"
    figure: fig07
    words: "When the wave headings are 30° and 60° ... The maximum carbody displacement typically ranges from 0.0045 m to 0.0073 m across all cases"
    paper: "4.5–7.3 mm"
    what: "share of the runs at 30° and 60° with a maximum in 4.5–7.3 mm"
    quantity: {fraction_within: [0.0045, 0.0073], of: {set: headings, variable: max_carbody_displacement, select: {heading: [30, 60]}}}
    claim: {above: typically}
  - id: fig07-oblique-marginal-increase
    section: "3.1"
    figure: fig07
    words: "with a marginal increase observed with larger mooring intervals"
    paper: "marginal increase, 25 → 150 m"
    what: "median at L_m 150 m / at 25 m, headings 30° and 60°"
    quantity: {ratio: [{median: {set: headings, variable: max_carbody_displacement, select: {heading: [30, 60], mooring_spacing: [150]}}},
                       {median: {set: headings, variable: max_carbody_displacement, select: {heading: [30, 60], mooring_spacing: [25]}}}]}
    claim: {within: [1.0, 1.5]}
  - id: fig07-beam-dispersion
    section: "3.1"
    figure: fig07
    words: "when the wave heading is 90°, a significant increase in dispersion of the maximum displacement is observed at mooring intervals of 100 m and 150 m"
    paper: "significant increase"
    what: "IQR at 90° / IQR at 30°, the smaller of L_m 100 and 150 m"
    quantity: {each: {ratio: [{iqr: {set: headings, variable: max_carbody_displacement, select: {heading: [90]}}},
                               {iqr: {set: headings, variable: max_carbody_displacement, select: {heading: [30]}}}]},
               over: {mooring_spacing: [100, 150]}, combine: min}
    claim: {above: significant}
  - id: fig07-beam-extreme
    section: "3.1"
    figure: fig07
    words: "Particularly at a mooring interval of 150 m, the dispersion range expands several magnitudes, with extreme values exceeding 0.033 m"
    paper: "> 33 mm"
    what: "largest maximum over the seeds, 90°, L_m 150 m"
    quantity: {max: {set: headings, variable: max_carbody_displacement, select: {heading: [90], mooring_spacing: [150]}}}
    claim: {above: 0.033}
    units: m
  - id: fig07-beam-three-times
    section: "3.1"
    figure: fig07
    words: "extreme values exceeding 0.033 m, over three times higher than other cases"
    paper: "> 3×"
    what: "largest maximum at 90°, 150 m / largest of every other case of Fig. 7"
    quantity: {ratio: [{max: {set: headings, variable: max_carbody_displacement, select: {heading: [90], mooring_spacing: [150]}}},
                       {max_of: [{max: {set: headings, variable: max_carbody_displacement, select: {heading: [30, 60]}}},
                                 {max: {set: headings, variable: max_carbody_displacement, select: {heading: [90], mooring_spacing: [25, 50, 100]}}}]}]}
    claim: {above: 3.0}

  # ---- Fig. 8: land against the tunnel -----------------------------------------------------
  - id: fig08-25m-like-land
    section: "3.1"
    figure: fig08
    words: "The presence of the SFT has a minimal impact on carbody vibration when L_m is 25 m"
    paper: "minimal impact"
    what: "median at L_m 25 m / on land, beam sea, 200 km/h"
    quantity: {ratio: [{median: {set: speeds, variable: max_carbody_displacement, select: {speed: [200], mooring_spacing: [25]}}},
                       {median: {set: speeds, variable: max_carbody_displacement, select: {speed: [200], mooring_spacing: [none]}}}]}
    claim: {within: minimal}
  - id: fig08-100m-increase
    section: "3.1"
    figure: fig08
    words: "with L_m increased to 100 m, a significant increase in carbody vibration is observed"
    paper: "significant increase"
    what: "median at L_m 100 m / on land, beam sea, 200 km/h"
    quantity: {ratio: [{median: {set: speeds, variable: max_carbody_displacement, select: {speed: [200], mooring_spacing: [100]}}},
                       {median: {set: speeds, variable: max_carbody_displacement, select: {speed: [200], mooring_spacing: [none]}}}]}
    claim: {above: significant}

  # ---- Figs. 10-12: the tunnel's frequencies ------------------------------------------------
  - id: fig10-wave-frequency
    section: "3.1"
    figure: fig10
    words: "The spectral analysis reveals peaks at the wave excitation frequency (0.2 Hz) for both L_m = 100 m and L_m = 150 m"
    paper: "0.2 Hz"
    what: "mean frequency of the tube's wave response at mid-tunnel, the lower of L_m 100 and 150 m (Hz)"
    quantity: {min_of: [{tube_mean_frequency: {sea: operational, heading: 90, mooring_spacing: 100, depth: 60, x: middle}},
                        {tube_mean_frequency: {sea: operational, heading: 90, mooring_spacing: 150, depth: 60, x: middle}}]}
    claim: {around: 0.2}
    units: Hz
  - id: fig11-frequency-150m
    section: "3.1"
    figure: fig11
    words: "At L_m = 150 m, the first natural frequency is 0.23 Hz"
    paper: "0.23 Hz"
    what: "first natural frequency at L_m 150 m, tube and track without added mass (Hz)"
    quantity: {natural_frequency: {mooring_spacing: 150, mode: 1, wet: false}}
    claim: {within: [0.225, 0.235]}
    units: Hz
  - id: fig11-frequency-rises-with-spacing
    section: "3.1"
    figure: fig11
    words: "Generally, increasing L_m leads to higher natural frequencies of the SFT"
    paper: "rises with L_m"
    what: "first natural frequency at L_m 150 m / at 25 m (dry)"
    quantity: {ratio: [{natural_frequency: {mooring_spacing: 150, mode: 1, wet: false}},
                       {natural_frequency: {mooring_spacing: 25, mode: 1, wet: false}}]}
    claim: {above: 1.0}

  # ---- Figs. 13-15: the tunnel along its length ---------------------------------------------
  - id: fig13-14-oblique-negligible-dispersion
    section: "3.1"
    figure: fig13
    words: "Generally, the dispersion of results for θ = 30° and θ = 60° is negligible"
    paper: "negligible"
    what: "IQR / median of the largest tube maximum along the tunnel, the largest of 30°, 60° × L_m 50, 150 m"
    quantity: {each: {each: {relative_iqr: {set: headings, variable: max_sft_displacement, reduce: {x: max}}},
                      over: {mooring_spacing: [50, 150]}, combine: max},
               over: {heading: [30, 60]}, combine: max}
    claim: {below: negligible}
  - id: fig15-beam-dispersion
    section: "3.1"
    figure: fig15
    words: "for θ = 90°, a more significant dispersion is observed in the SFT vibration"
    paper: "more dispersion"
    what: "IQR of the largest tube maximum at 90° / at 30°, L_m 150 m"
    quantity: {ratio: [{iqr: {set: headings, variable: max_sft_displacement, reduce: {x: max}, select: {heading: [90], mooring_spacing: [150]}}},
                       {iqr: {set: headings, variable: max_sft_displacement, reduce: {x: max}, select: {heading: [30], mooring_spacing: [150]}}}]}
    claim: {above: significant}
  - id: fig15-middle-larger
    section: "3.1"
    figure: fig15
    words: "The displacement in the middle section of the SFT is greater than at the two sides"
    paper: "middle > sides"
    what: "median tube maximum at the point nearest mid-tunnel / at the first and last points, beam sea, the smaller of L_m 50 and 150 m"
    quantity: {each: {ratio: [{median: {set: headings, variable: max_sft_displacement, select: {heading: [90], x: [middle]}}},
                              {median: {set: headings, variable: max_sft_displacement, select: {heading: [90], x: [first, last]}}}]},
               over: {mooring_spacing: [50, 150]}, combine: min}
    claim: {above: 1.0}
  - id: fig15-fifty-times
    section: "3.1"
    figure: fig15
    words: "At L_m = 150 m, the largest displacement is over fifty times larger than the configuration with L_m = 50 m, primarily due to resonant responses"
    paper: "> 50×"
    what: "largest tube maximum (points and seeds), beam sea, L_m 150 m / 50 m"
    quantity: {ratio: [{max: {set: headings, variable: max_sft_displacement, reduce: {x: max}, select: {heading: [90], mooring_spacing: [150]}}},
                       {max: {set: headings, variable: max_sft_displacement, reduce: {x: max}, select: {heading: [90], mooring_spacing: [50]}}}]}
    claim: {above: 50.0}
  - id: fig13-14-under-twenty-times
    section: "3.1"
    figure: fig13
    words: "for the other two wave angles, increasing L_m from 50 m to 150 m results in a maximum displacement increase of no more than twenty times"
    paper: "≤ 20×"
    what: "largest tube maximum, L_m 150 m / 50 m, the larger of 30° and 60°"
    quantity: {each: {ratio: [{max: {set: headings, variable: max_sft_displacement, reduce: {x: max}, select: {mooring_spacing: [150]}}},
                              {max: {set: headings, variable: max_sft_displacement, reduce: {x: max}, select: {mooring_spacing: [50]}}}]},
               over: {heading: [30, 60]}, combine: max}
    claim: {below: 20.0}

  # ---- Section 3.2, Figs. 16-19: speed -------------------------------------------------------
  - id: fig16-speed-land
    section: "3.2"
    figure: fig16
    words: "It can be observed that increasing the train speed generally leads to an overall increase in maximum carbody displacement"
    paper: "rises with speed"
    what: "median at 320 / at 200 km/h, land track"
    quantity: {ratio: [{median: {set: speeds, variable: max_carbody_displacement, select: {mooring_spacing: [none], speed: [320]}}},
                       {median: {set: speeds, variable: max_carbody_displacement, select: {mooring_spacing: [none], speed: [200]}}}]}
    claim: {above: 1.0}
  - id: fig16-speed-25m
    section: "3.2"
    figure: fig16
    words: "increasing the train speed generally leads to an overall increase in maximum carbody displacement"
    paper: "rises with speed"
    what: "median at 320 / at 200 km/h, L_m 25 m"
    quantity: {ratio: [{median: {set: speeds, variable: max_carbody_displacement, select: {mooring_spacing: [25], speed: [320]}}},
                       {median: {set: speeds, variable: max_carbody_displacement, select: {mooring_spacing: [25], speed: [200]}}}]}
    claim: {above: 1.0}
  - id: fig16-speed-50m
    section: "3.2"
    figure: fig16
    words: "increasing the train speed generally leads to an overall increase in maximum carbody displacement"
    paper: "rises with speed"
    what: "median at 320 / at 200 km/h, L_m 50 m"
    quantity: {ratio: [{median: {set: speeds, variable: max_carbody_displacement, select: {mooring_spacing: [50], speed: [320]}}},
                       {median: {set: speeds, variable: max_carbody_displacement, select: {mooring_spacing: [50], speed: [200]}}}]}
    claim: {above: 1.0}
  - id: fig16-speed-100m
    section: "3.2"
    figure: fig16
    words: "increasing the train speed generally leads to an overall increase in maximum carbody displacement"
    paper: "rises with speed"
    what: "median at 320 / at 200 km/h, L_m 100 m"
    quantity: {ratio: [{median: {set: speeds, variable: max_carbody_displacement, select: {mooring_spacing: [100], speed: [320]}}},
                       {median: {set: speeds, variable: max_carbody_displacement, select: {mooring_spacing: [100], speed: [200]}}}]}
    claim: {above: 1.0}
  - id: fig16-25m-like-land
    section: "3.2"
    figure: fig16
    words: "For L_m = 25 m and 50 m, the dynamic behaviour of the rail vehicle within the SFT does not exhibit significant differences from conventional land rail vehicles"
    paper: "no significant difference"
    what: "median at L_m 25 m / on land, all speeds"
    quantity: {ratio: [{median: {set: speeds, variable: max_carbody_displacement, select: {mooring_spacing: [25]}}},
                       {median: {set: speeds, variable: max_carbody_displacement, select: {mooring_spacing: [none]}}}]}
    claim: {within: minimal}
  - id: fig16-50m-like-land
    section: "3.2"
    figure: fig16
    words: "For L_m = 25 m and 50 m, the dynamic behaviour ... does not exhibit significant differences from conventional land rail vehicles"
    paper: "no significant difference"
    what: "median at L_m 50 m / on land, all speeds"
    quantity: {ratio: [{median: {set: speeds, variable: max_carbody_displacement, select: {mooring_spacing: [50]}}},
                       {median: {set: speeds, variable: max_carbody_displacement, select: {mooring_spacing: [none]}}}]}
    claim: {within: minimal}
  - id: fig16-100m-larger
    section: "3.2"
    figure: fig16
    words: "when L_m = 100 m, a higher dispersion and larger vibration displacement caused by the presence of the SFT become apparent"
    paper: "larger displacement"
    what: "median at L_m 100 m / on land, all speeds"
    quantity: {ratio: [{median: {set: speeds, variable: max_carbody_displacement, select: {mooring_spacing: [100]}}},
                       {median: {set: speeds, variable: max_carbody_displacement, select: {mooring_spacing: [none]}}}]}
    claim: {above: significant}
  - id: fig18-more-dispersion-each-speed
    section: "3.2"
    figure: fig18
    words: "Due to the presence of the SFT, the resulting maximum carbody displacement exhibits a higher dispersion at each speed"
    paper: "higher at each speed"
    what: "std over seeds at L_m 100 m / on land, the smallest over the four speeds"
    quantity: {each: {ratio: [{std: {set: speeds, variable: max_carbody_displacement, select: {mooring_spacing: [100]}}},
                              {std: {set: speeds, variable: max_carbody_displacement, select: {mooring_spacing: [none]}}}]},
               over: {speed: [200, 240, 280, 320]}, combine: min}
    claim: {above: 1.0}
  - id: fig18-std-rise-240-320
    section: "3.2"
    figure: fig18
    words: "The increase in train speed from 240 km/h to 320 km/h causes a 77.83% increase in the standard deviation of the evaluated maximum carbody displacement"
    paper: "+77.83 %"
    what: "std over seeds at 320 / at 240 km/h, L_m 100 m"
    quantity: {ratio: [{std: {set: speeds, variable: max_carbody_displacement, select: {mooring_spacing: [100], speed: [320]}}},
                       {std: {set: speeds, variable: max_carbody_displacement, select: {mooring_spacing: [100], speed: [240]}}}]}
    claim: {contains: 1.7783}
  - id: fig18-land-dispersion-falls
    section: "3.2"
    figure: fig18
    words: "However, for the traditional land rail vehicle, the increase in train speed leads to a decrease in dispersion"
    paper: "falls with speed"
    what: "std over seeds at 320 / at 240 km/h, land track"
    quantity: {ratio: [{std: {set: speeds, variable: max_carbody_displacement, select: {mooring_spacing: [none], speed: [320]}}},
                       {std: {set: speeds, variable: max_carbody_displacement, select: {mooring_spacing: [none], speed: [240]}}}]}
    claim: {below: 1.0}
  - id: fig17-acceleration-dispersion-rises
    section: "3.2"
    figure: fig17
    words: "the resulting maximum carbody acceleration also exhibits a higher dispersion with the increase in train speed"
    paper: "dispersion rises"
    what: "std of the maximum acceleration at 320 / at 200 km/h, the smallest of L_m 25, 50, 100 m"
    quantity: {each: {ratio: [{std: {set: speeds, variable: max_carbody_acceleration, select: {speed: [320]}}},
                              {std: {set: speeds, variable: max_carbody_acceleration, select: {speed: [200]}}}]},
               over: {mooring_spacing: [25, 50, 100]}, combine: min}
    claim: {above: 1.0}
  - id: fig17-acceleration-same-for-spacings
    section: "3.2"
    figure: fig17
    words: "The boxplots of acceleration almost remain the same for the three different L_m values"
    paper: "almost the same"
    what: "median maximum acceleration at L_m 100 m / 25 m, all speeds"
    quantity: {ratio: [{median: {set: speeds, variable: max_carbody_acceleration, select: {mooring_spacing: [100]}}},
                       {median: {set: speeds, variable: max_carbody_acceleration, select: {mooring_spacing: [25]}}}]}
    claim: {within: minimal}
  - id: fig17-comfort-operational
    section: "3.2"
    figure: fig17
    words: "It can be seen that passenger comfort performance is generally satisfied at these train speeds examined in this study"
    paper: "< 0.5 m/s²"
    what: "share of the runs of Figs. 16-17 with a maximum acceleration below 0.5 m/s²"
    quantity: {fraction_below: 0.5, of: {set: speeds, variable: max_carbody_acceleration}}
    claim: {above: generally}
  - id: fig19-tunnel-unaffected-by-speed
    section: "3.2"
    figure: fig19
    words: "the SFT vibration is not significantly affected by the increase in train speed. The largest displacement of the SFT and the dispersion of the results generally remain the same"
    paper: "not affected"
    what: "median largest tube maximum at 320 / at 200 km/h, L_m 100 m"
    quantity: {ratio: [{median: {set: speeds, variable: max_sft_displacement, reduce: {x: max}, select: {mooring_spacing: [100], speed: [320]}}},
                       {median: {set: speeds, variable: max_sft_displacement, reduce: {x: max}, select: {mooring_spacing: [100], speed: [200]}}}]}
    claim: {within: minimal}

  # ---- Section 4, Figs. 20-22: the rough sea ------------------------------------------------
  - id: fig20-rough-larger
    section: "4"
    figure: fig20
    words: "When compared to the results under operational wave conditions in Fig. 7, it is evident that the carbody vibration exhibits a larger amplitude"
    paper: "larger"
    what: "median, rough / operational beam sea, 200 km/h, L_m 25-100 m"
    quantity: {ratio: [{median: {set: rough, variable: max_carbody_displacement, select: {speed: [200]}}},
                       {median: {set: headings, variable: max_carbody_displacement, select: {heading: [90], mooring_spacing: [25, 50, 100]}}}]}
    claim: {above: 1.0}
  - id: fig20-rough-more-dispersion
    section: "4"
    figure: fig20
    words: "the carbody vibration exhibits a larger amplitude and higher dispersion under the excitation of rough waves"
    paper: "more dispersion"
    what: "IQR, rough / operational beam sea, 200 km/h, the smallest of L_m 25, 50, 100 m"
    quantity: {each: {ratio: [{iqr: {set: rough, variable: max_carbody_displacement, select: {speed: [200]}}},
                              {iqr: {set: headings, variable: max_carbody_displacement, select: {heading: [90]}}}]},
               over: {mooring_spacing: [25, 50, 100]}, combine: min}
    claim: {above: 1.0}
  - id: fig20-extremes-10x-25m
    section: "4"
    figure: fig20
    words: "The extreme values of maximum carbody vibration with L_m = 25 m, L_m = 50 m and L_m = 100 m are over 10, 20 and 30 times bigger than the results under operational wave conditions"
    paper: "> 10× at 25 m"
    what: "largest maximum, rough (all speeds) / operational beam sea at 200 km/h (Fig. 7), L_m 25 m"
    quantity: {ratio: [{max: {set: rough, variable: max_carbody_displacement, select: {mooring_spacing: [25]}}},
                       {max: {set: headings, variable: max_carbody_displacement, select: {heading: [90], mooring_spacing: [25]}}}]}
    claim: {above: 10.0}
  - id: fig20-extremes-20x-50m
    section: "4"
    figure: fig20
    words: "The extreme values ... with L_m = 25 m, L_m = 50 m and L_m = 100 m are over 10, 20 and 30 times bigger than the results under operational wave conditions"
    paper: "> 20× at 50 m"
    what: "largest maximum, rough / operational beam sea (Fig. 7), L_m 50 m"
    quantity: {ratio: [{max: {set: rough, variable: max_carbody_displacement, select: {mooring_spacing: [50]}}},
                       {max: {set: headings, variable: max_carbody_displacement, select: {heading: [90], mooring_spacing: [50]}}}]}
    claim: {above: 20.0}
  - id: fig20-extremes-30x-100m
    section: "4"
    figure: fig20
    words: "The extreme values ... with L_m = 25 m, L_m = 50 m and L_m = 100 m are over 10, 20 and 30 times bigger than the results under operational wave conditions"
    paper: "> 30× at 100 m"
    what: "largest maximum, rough / operational beam sea (Fig. 7), L_m 100 m"
    quantity: {ratio: [{max: {set: rough, variable: max_carbody_displacement, select: {mooring_spacing: [100]}}},
                       {max: {set: headings, variable: max_carbody_displacement, select: {heading: [90], mooring_spacing: [100]}}}]}
    claim: {above: 30.0}
  - id: fig20-spacing-sensitivity
    section: "4"
    figure: fig20
    words: "A strong sensitivity of resulting maximum carbody vibration to the mooring lines' interval can be observed"
    paper: "strong"
    what: "median, L_m 100 m / 25 m, rough sea, all speeds"
    quantity: {ratio: [{median: {set: rough, variable: max_carbody_displacement, select: {mooring_spacing: [100]}}},
                       {median: {set: rough, variable: max_carbody_displacement, select: {mooring_spacing: [25]}}}]}
    claim: {above: significant}
  - id: fig20-speed-not-evident
    section: "4"
    figure: fig20
    words: "With L_m = 100 m, the effect of vehicle speed is not evident, which demonstrates that the wave excitation plays a dominant role"
    paper: "not evident"
    what: "median at 320 / at 200 km/h, rough sea, L_m 100 m"
    quantity: {ratio: [{median: {set: rough, variable: max_carbody_displacement, select: {mooring_spacing: [100], speed: [320]}}},
                       {median: {set: rough, variable: max_carbody_displacement, select: {mooring_spacing: [100], speed: [200]}}}]}
    claim: {within: minimal}
  - id: fig21-acceleration-spacing
    section: "4"
    figure: fig21
    words: "It is seen that the maximum carbody acceleration does not exhibit a significant change with the mooring lines' interval"
    paper: "no significant change"
    what: "median maximum acceleration, L_m 100 m / 25 m, rough sea, all speeds"
    quantity: {ratio: [{median: {set: rough, variable: max_carbody_acceleration, select: {mooring_spacing: [100]}}},
                       {median: {set: rough, variable: max_carbody_acceleration, select: {mooring_spacing: [25]}}}]}
    claim: {within: minimal}
  - id: fig21-comfort-rough
    section: "4"
    figure: fig21
    words: "the passenger comfort performance can be generally satisfied under both the operational and rough wave conditions"
    paper: "< 0.5 m/s²"
    what: "share of the rough-sea runs (Figs. 20-21) with a maximum acceleration below 0.5 m/s²"
    quantity: {fraction_below: 0.5, of: {set: rough, variable: max_carbody_acceleration}}
    claim: {above: generally}
  - id: fig22-tunnel-ten-times
    section: "4"
    figure: fig22
    words: "In comparison with the results under the operational wave conditions shown in Fig. 19, it can be observed that the extreme value of maximum SFT vibration increases by over ten times"
    paper: "> 10×"
    what: "largest tube maximum, rough / operational, L_m 100 m, 240-320 km/h"
    quantity: {ratio: [{max: {set: rough, variable: max_sft_displacement, reduce: {x: max}, select: {mooring_spacing: [100], speed: [240, 280, 320]}}},
                       {max: {set: speeds, variable: max_sft_displacement, reduce: {x: max}, select: {mooring_spacing: [100], speed: [240, 280, 320]}}}]}
    claim: {above: 10.0}
  - id: fig22-tunnel-speed-consistent
    section: "4"
    figure: fig22
    words: "The largest displacement of the SFT and the dispersion of the results generally remain consistent for different train speeds"
    paper: "consistent"
    what: "median largest tube maximum at 320 / at 240 km/h, rough sea, L_m 100 m"
    quantity: {ratio: [{median: {set: rough, variable: max_sft_displacement, reduce: {x: max}, select: {mooring_spacing: [100], speed: [320]}}},
                       {median: {set: rough, variable: max_sft_displacement, reduce: {x: max}, select: {mooring_spacing: [100], speed: [240]}}}]}
    claim: {within: minimal}
  - id: fig20-22-carbody-in-line-with-tunnel
    section: "4"
    figure: fig22
    words: "it is evident that the extreme value of maximum carbody vibration is generally in line with the extreme value of maximum SFT displacement"
    paper: "in line"
    what: "largest carbody maximum / largest tube maximum, rough sea, L_m 100 m, 240-320 km/h"
    quantity: {ratio: [{max: {set: rough, variable: max_carbody_displacement, select: {mooring_spacing: [100], speed: [240, 280, 320]}}},
                       {max: {set: rough, variable: max_sft_displacement, reduce: {x: max}, select: {mooring_spacing: [100], speed: [240, 280, 320]}}}]}
    claim: {within: in_line}
  - id: fig16-19-carbody-not-in-line-operational
    section: "4"
    figure: fig19
    words: "However, this consistency is not observed in Figs. 16 and 19 under operational wave conditions"
    paper: "not in line"
    what: "largest carbody maximum / largest tube maximum, operational sea, L_m 100 m, 240-320 km/h"
    quantity: {ratio: [{max: {set: speeds, variable: max_carbody_displacement, select: {mooring_spacing: [100], speed: [240, 280, 320]}}},
                       {max: {set: speeds, variable: max_sft_displacement, reduce: {x: max}, select: {mooring_spacing: [100], speed: [240, 280, 320]}}}]}
    claim: {outside: in_line}

  # ---- Figs. 23-24: depth --------------------------------------------------------------------
  - id: fig23-tunnel-sharp-rise
    section: "4"
    figure: fig23
    words: "it is evident that the maximum SFT displacement sharply increases with decreasing installation depth"
    paper: "sharp rise"
    what: "median largest tube maximum at 40 m / at 60 m depth"
    quantity: {ratio: [{median: {set: depths, variable: max_sft_displacement, reduce: {x: max}, select: {depth: [40]}}},
                       {median: {set: depths, variable: max_sft_displacement, reduce: {x: max}, select: {depth: [60]}}}]}
    claim: {above: sharp}
  - id: fig23-nearly-doubled
    section: "4"
    figure: fig23
    words: "Specifically, the maximum SFT displacement is nearly doubled when the installation depth decreases from 50 m to 40 m"
    paper: "≈ 2×"
    what: "median largest tube maximum at 40 m / at 50 m depth"
    quantity: {ratio: [{median: {set: depths, variable: max_sft_displacement, reduce: {x: max}, select: {depth: [40]}}},
                       {median: {set: depths, variable: max_sft_displacement, reduce: {x: max}, select: {depth: [50]}}}]}
    claim: {around: 2.0}
  - id: fig24-carbody-rise
    section: "4"
    figure: fig24
    words: "both the maximum carbody vibration and acceleration exhibit a significant increase with decreasing SFT installation depth"
    paper: "significant increase"
    what: "median carbody maximum at 40 m / at 60 m depth"
    quantity: {ratio: [{median: {set: depths, variable: max_carbody_displacement, select: {depth: [40]}}},
                       {median: {set: depths, variable: max_carbody_displacement, select: {depth: [60]}}}]}
    claim: {above: significant}
  - id: fig24-acceleration-rise
    section: "4"
    figure: fig24
    words: "both the maximum carbody vibration and acceleration exhibit a significant increase with decreasing SFT installation depth"
    paper: "significant increase"
    what: "median maximum acceleration at 40 m / at 60 m depth"
    quantity: {ratio: [{median: {set: depths, variable: max_carbody_acceleration, select: {depth: [40]}}},
                       {median: {set: depths, variable: max_carbody_acceleration, select: {depth: [60]}}}]}
    claim: {above: significant}
  - id: fig24-comfort-exceeded-at-40m
    section: "4"
    figure: fig24
    words: "In particular, with an installation depth of 40 m, the maximum carbody acceleration in some cases exceeds the comfort threshold of 0.5 m/s²"
    paper: "> 0.5 m/s² in some runs"
    what: "largest maximum acceleration over the seeds at 40 m depth"
    quantity: {max: {set: depths, variable: max_carbody_acceleration, select: {depth: [40]}}}
    claim: {above: 0.5}
    units: m s-2

  # ---- Section 5: the conclusions -----------------------------------------------------------
  - id: conclusion-beam-sea-worst
    section: "5"
    figure: fig15
    words: "Waves that are perpendicular to the SFT are more likely to induce vibrations of significant magnitude"
    paper: "beam sea worst"
    what: "median largest tube maximum at 90° / at 30°, L_m 150 m"
    quantity: {ratio: [{median: {set: headings, variable: max_sft_displacement, reduce: {x: max}, select: {heading: [90], mooring_spacing: [150]}}},
                       {median: {set: headings, variable: max_sft_displacement, reduce: {x: max}, select: {heading: [30], mooring_spacing: [150]}}}]}
    claim: {above: significant}
  - id: conclusion-resonance-long-spacing
    section: "5"
    figure: fig15
    words: "when the longitudinal spacing between moorings is sufficiently large and the natural frequency of the system aligns closely with the wave frequencies, there is a heightened risk of substantial instability and resonance"
    paper: "resonance at large L_m"
    what: "median largest tube maximum, beam sea, L_m 150 m / 100 m"
    quantity: {ratio: [{median: {set: headings, variable: max_sft_displacement, reduce: {x: max}, select: {heading: [90], mooring_spacing: [150]}}},
                       {median: {set: headings, variable: max_sft_displacement, reduce: {x: max}, select: {heading: [90], mooring_spacing: [100]}}}]}
    claim: {above: sharp}
  - id: conclusion-dispersion-above-land
    section: "5"
    figure: fig16
    words: "The dispersion of carbody displacement is greater compared to traditional land railways"
    paper: "greater than land"
    what: "IQR at L_m 100 m / on land, all speeds"
    quantity: {ratio: [{iqr: {set: speeds, variable: max_carbody_displacement, select: {mooring_spacing: [100]}}},
                       {iqr: {set: speeds, variable: max_carbody_displacement, select: {mooring_spacing: [none]}}}]}
    claim: {above: 1.0}
  - id: conclusion-speed-amplifies-carbody
    section: "5"
    figure: fig16
    words: "Increasing the train speed primarily amplifies carbody vibration"
    paper: "speed amplifies"
    what: "median at 320 / at 200 km/h, every spacing of Fig. 16 pooled"
    quantity: {ratio: [{median: {set: speeds, variable: max_carbody_displacement, select: {speed: [320]}}},
                       {median: {set: speeds, variable: max_carbody_displacement, select: {speed: [200]}}}]}
    claim: {above: 1.0}
  - id: conclusion-speed-acceleration-dispersion
    section: "5"
    figure: fig17
    words: "Increasing the train speed primarily amplifies carbody vibration and the dispersion of carbody acceleration"
    paper: "dispersion rises"
    what: "std of the maximum acceleration at 320 / at 200 km/h, every spacing pooled"
    quantity: {ratio: [{std: {set: speeds, variable: max_carbody_acceleration, select: {speed: [320]}}},
                       {std: {set: speeds, variable: max_carbody_acceleration, select: {speed: [200]}}}]}
    claim: {above: 1.0}
  - id: conclusion-speed-minimal-on-acceleration
    section: "5"
    figure: fig17
    words: "while it has minimal impact on carbody acceleration or SFT vibration"
    paper: "minimal impact"
    what: "median maximum acceleration at 320 / at 200 km/h, every spacing pooled"
    quantity: {ratio: [{median: {set: speeds, variable: max_carbody_acceleration, select: {speed: [320]}}},
                       {median: {set: speeds, variable: max_carbody_acceleration, select: {speed: [200]}}}]}
    claim: {within: minimal}
  - id: conclusion-comfort-maintained
    section: "5"
    figure: fig21
    words: "Generally, passenger comfort is maintained under both operational and rough wave conditions"
    paper: "< 0.5 m/s²"
    what: "share of the runs below 0.5 m/s², the smaller of the operational (Fig. 17) and rough (Fig. 21) studies"
    quantity: {min_of: [{fraction_below: 0.5, of: {set: speeds, variable: max_carbody_acceleration}},
                        {fraction_below: 0.5, of: {set: rough, variable: max_carbody_acceleration}}]}
    claim: {above: generally}
  - id: conclusion-rough-several-times
    section: "5"
    figure: fig20
    words: "In rough wave conditions, the extreme values of maximum carbody vibration are several times larger than those in operational wave conditions"
    paper: "several times"
    what: "largest carbody maximum, rough / operational beam sea at 200 km/h, L_m 25-100 m"
    quantity: {ratio: [{max: {set: rough, variable: max_carbody_displacement, select: {speed: [200]}}},
                       {max: {set: headings, variable: max_carbody_displacement, select: {heading: [90], mooring_spacing: [25, 50, 100]}}}]}
    claim: {above: several}
  - id: conclusion-depth-more-pronounced
    section: "5"
    figure: fig24
    words: "a lower SFT installation depth significantly leads to more pronounced vibrations in the vehicle-SFT system"
    paper: "more pronounced"
    what: "median carbody maximum at 40 m / at 60 m depth"
    quantity: {ratio: [{median: {set: depths, variable: max_carbody_displacement, select: {depth: [40]}}},
                       {median: {set: depths, variable: max_carbody_displacement, select: {depth: [60]}}}]}
    claim: {above: significant}
