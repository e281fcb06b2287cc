# expect: 6:54: error: derived.twice.expr: bad expression 'ii *': invalid syntax
base: {base}
firmware: {firmware}
parameters:
  ii: {set: components.median.ii, values: [1]}
derived: {twice: {set: components.lr_check.ii, expr: "ii *"}}
