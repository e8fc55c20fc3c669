# Trains, not one car: 1, 4, 8 and 16 cars (the paper's vehicle repeated, 25 m centre to centre,
# independent cars) at L_m = 100 m, 320 km/h, beam sea, operational and rough, 12 seeds.
# docs/model.md, "Trains", has the model and the results. Over the paper's study:
#   snakemake --cores 2 trains --configfile config/trains.yaml
study:
  sets:
    trains:
      {sea: [operational, rough], heading: [90], speed: [320], mooring_spacing: [100], depth: [60],
       train.cars: [1, 4, 8, 16]}
  figures:
    trains_maxima:
      {kind: boxplot, set: trains, variable: [max_carbody_displacement, max_carbody_acceleration, max_wheel_load_reduction],
       x: train.cars, hue: sea, panels: variable,
       caption: "The train's worst car against the train's length (1, 4, 8, 16 cars of the paper's vehicle, 25 m apart) at L_m = 100 m, 320 km/h, beam sea: largest carbody displacement and acceleration, largest wheel-load reduction of any wheel, 12 seeds per box."}
    trains_cars:
      {kind: boxplot, set: trains, variable: car_max_carbody_acceleration, x: car, hue: train.cars, panels: sea,
       caption: "Largest carbody acceleration of each car, head (1) to tail, in trains of 1, 4, 8 and 16 cars at L_m = 100 m, 320 km/h, beam sea; 12 seeds per box."}
    trains_carbody_displacement:
      {kind: boxplot, set: trains, variable: car_max_carbody_displacement, x: car, hue: train.cars, panels: sea,
       caption: "Largest carbody displacement of each car, head (1) to tail, in trains of 1, 4, 8 and 16 cars at L_m = 100 m, 320 km/h, beam sea; 12 seeds per box. It includes the tube's deflection under the train."}
    trains_tube:
      {kind: boxplot, set: trains, variable: max_sft_displacement, x: x, panels: train.cars, select: {sea: rough},
       caption: "Largest tube displacement along the tunnel during the passage of trains of 1, 4, 8 and 16 cars at L_m = 100 m, 320 km/h, rough beam sea, 12 seeds per box; red: the frequency-domain prediction (waves plus the train's own deflection)."}
