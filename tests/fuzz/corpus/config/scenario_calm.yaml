# calm: the bare model, no effects (thesis section 2.5's "easy conditions"). The controller's
# model is the truth; the predictor covers only the one-tick chain latency.
description: "no effects: bare vessel model, AUV fixed"
preset: table_5_2
predictor: {enabled: true, alpha_thrust: 1.0, alpha_hydro: 1.0, delay_s: 0.1}
mission: {max_attempts: 3}
