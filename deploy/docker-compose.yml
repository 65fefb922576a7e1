# The simulation stack as containers: one per service, the same command lines as usv-stack
# (build/bin/usv-stack --scenario config/scenarios/<name>.yaml [--sync] [--seed S]).
# Checked with `docker-compose config`; not run on the development machine (no Docker engine).
#
#   USV_SCENARIO=normal USV_SEED=1 docker-compose -f deploy/docker-compose.yml up
#
# The QoS profiles keep all traffic on loopback and shared memory, so the containers share
# the host's network namespace (network_mode: host) and its /dev/shm (ipc: host).
version: "3.8"

x-service: &service
  image: usv-recovery:latest
  network_mode: host
  ipc: host
  restart: on-failure
  stop_signal: SIGTERM
  stop_grace_period: 10s
  environment:
    USV_QOS_FILE: /opt/usv/config/qos/usv_qos.xml

services:
  recorder:
    <<: *service
    build:
      context: ..
      dockerfile: deploy/Dockerfile
    volumes:
      - ./recordings:/var/lib/usv/recordings
    command: >-
      /opt/usv/bin/usv-recorder --scenario /opt/usv/config/scenarios/${USV_SCENARIO:-normal}.yaml
      --config /opt/usv/config/services/stack.yaml --domain ${USV_DDS_DOMAIN:-0} --clock sim
      --output /var/lib/usv/recordings/usv-stack-${USV_SCENARIO:-normal}-seed${USV_SEED:-1}.mcap
  nav_ingest:
    <<: *service
    command: >-
      /opt/usv/bin/usv-nav-ingest --scenario /opt/usv/config/scenarios/${USV_SCENARIO:-normal}.yaml
      --config /opt/usv/config/services/stack.yaml --domain ${USV_DDS_DOMAIN:-0} --clock sim
  auv_tracker:
    <<: *service
    command: >-
      /opt/usv/bin/usv-auv-tracker --scenario /opt/usv/config/scenarios/${USV_SCENARIO:-normal}.yaml
      --config /opt/usv/config/services/stack.yaml --domain ${USV_DDS_DOMAIN:-0} --clock sim
  planner:
    <<: *service
    command: >-
      /opt/usv/bin/usv-planner --scenario /opt/usv/config/scenarios/${USV_SCENARIO:-normal}.yaml
      --config /opt/usv/config/services/stack.yaml --domain ${USV_DDS_DOMAIN:-0} --clock sim
  guidance:
    <<: *service
    command: >-
      /opt/usv/bin/usv-guidance --scenario /opt/usv/config/scenarios/${USV_SCENARIO:-normal}.yaml
      --config /opt/usv/config/services/stack.yaml --domain ${USV_DDS_DOMAIN:-0} --clock sim
  controller:
    <<: *service
    command: >-
      /opt/usv/bin/usv-controller --scenario /opt/usv/config/scenarios/${USV_SCENARIO:-normal}.yaml
      --config /opt/usv/config/services/stack.yaml --domain ${USV_DDS_DOMAIN:-0} --clock sim
  jet_gateway:
    <<: *service
    command: >-
      /opt/usv/bin/usv-jet-gateway --scenario /opt/usv/config/scenarios/${USV_SCENARIO:-normal}.yaml
      --config /opt/usv/config/services/stack.yaml --domain ${USV_DDS_DOMAIN:-0} --clock sim
  simulator:
    <<: *service
    restart: "no"
    depends_on: [recorder, nav_ingest, auv_tracker, planner, guidance, controller, jet_gateway]
    command: >-
      /opt/usv/bin/usv-simulator --scenario /opt/usv/config/scenarios/${USV_SCENARIO:-normal}.yaml
      --config /opt/usv/config/services/stack.yaml --domain ${USV_DDS_DOMAIN:-0} --clock sim
      --seed ${USV_SEED:-1} --time-warp ${USV_TIME_WARP:-1} --wait-for-services 7
