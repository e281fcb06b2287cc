# expect: 5:7: error: parameters.ii: 'mean_lef' in 'components.{mean_lef,mean_right}.ii' names no value of the base config
base: {base}
firmware: {firmware}
parameters:
  ii: {set: "components.{mean_lef,mean_right}.ii", values: [1, 2]}
