# The irregularity's band fixed in time frequency (irregularity.band_in: time), the reading of
# the paper's "time history of track irregularities ... by inverting S_z through inverse FFT":
# 0.463-55.6 Hz, so a train meets 1-120 m at 200 km/h and 1.6-192 m at 320 km/h. Figs. 16-18 and
# the indices against speed drawn under it, beside the paper's figures drawn with the band fixed
# in space (docs/paper-comparison.md, "The band fixed in time"). Its runs are those of the
# band-in-time reading of `snakemake --cores 2 paper`. Over the paper's study:
#   snakemake --cores 2 band_in_time --configfile config/band-in-time.yaml
study:
  sets:
    speeds_band_in_time:
      {sea: [operational], heading: [90], speed: [200, 240, 280, 320], mooring_spacing: [none, 25, 50, 100], depth: [60],
       irregularity.band_in: [time]}
  figures:
    fig16_band_in_time:
      {kind: boxplot, set: speeds_band_in_time, variable: max_carbody_displacement, x: speed, panels: mooring_spacing,
       caption: "Maximum carbody displacement against speed with the irregularity's band fixed in time (0.463-55.6 Hz: 1-120 m at 200 km/h, 1.6-192 m at 320 km/h): land track and 25, 50, 100 m mooring spacing; operational beam sea (paper Fig. 16 under the band-in-time reading)."}
    fig17_band_in_time:
      {kind: boxplot, set: speeds_band_in_time, variable: max_carbody_acceleration, x: speed, panels: mooring_spacing, limit: 0.5,
       caption: "Maximum carbody acceleration against speed with the irregularity's band fixed in time, with the 0.5 m/s2 comfort limit; operational beam sea (paper Fig. 17 under the band-in-time reading)."}
    fig18_band_in_time:
      {kind: dispersion, set: speeds_band_in_time, variable: max_carbody_displacement, x: speed, hue: mooring_spacing,
       select: {mooring_spacing: [none, 100]},
       caption: "Standard deviation over seeds of the maximum carbody displacement against speed with the irregularity's band fixed in time, land track and 100 m mooring spacing (paper Fig. 18 under the band-in-time reading)."}
    indices_speed_band_in_time:
      {kind: boxplot, set: speeds_band_in_time,
       variable: [sperling_index, weighted_rms_acceleration, max_wheel_load_reduction, max_dynamic_load_ratio],
       x: speed, hue: mooring_spacing, panels: variable,
       caption: "Ride comfort (Sperling Wz, ISO 2631-1 weighted RMS) and running safety (wheel-load reduction, dynamic load ratio) against speed with the irregularity's band fixed in time, land track and 25, 50, 100 m mooring spacing; operational beam sea, with limits and bootstrap intervals."}
