# Parameters of the stack's services (services/adapter/stack_config.hpp declares each one with
# unit, range and description). Every service reads this file with --config.
origin: {latitude_deg: 59.43, longitude_deg: 10.50, height_m: 0.0}
position_gate: {enabled: true, max_innovation_m: 3.0, speed_margin_m_s: 1.0, reinit_after_s: 3.0}
# The AUV drifts at well under 1 m/s; a fix farther than 5 m + 2 m/s x dt from the last
# accepted one is a jump, accepted only when it persists for 10 s.
auv_fix_gate: {enabled: true, max_innovation_m: 5.0, speed_margin_m_s: 2.0, reinit_after_s: 10.0}
input_gate: {max_future_s: 5.0, max_age_s: 60.0}
auv_pose_change: {shift_m: 3.0, heading_deg: 8.0}
# 0.25 s + one 0.1 s tick of checking keeps the trip within 300 ms of the last fresh demand
# (DESIGN.md section 5); healthy demands are 0.1 s old when applied.
gateway: {stale_after_s: 0.25}
keep_alive_timeout_s: 0.2
health_period_s: 1.0
sync: {chain_timeout_s: 2.0, input_wait_s: 0.5, plan_wait_s: 2.0}
