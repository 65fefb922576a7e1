gateway: {stale_after_s: 0.25}
sync:
  chain_timeout_s: 2.0
  input_wait_s: [1, 2]
origin: &o {latitude_deg: 1e308}
