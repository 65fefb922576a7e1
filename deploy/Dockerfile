# The USV recovery stack on Debian 12: the packages of deploy/packages.txt, the project built
# with the same deploy/setup.sh as on a laptop, the executables in /opt/usv/bin. One image for
# every service; docker-compose.yml starts one container per service with the command lines
# of usv-stack.
FROM debian:12
ENV DEBIAN_FRONTEND=noninteractive
COPY deploy/packages.txt /tmp/packages.txt
RUN apt-get update \
 && grep -v '^\s*#' /tmp/packages.txt | awk 'NF {print $1}' \
    | xargs apt-get install -y --no-install-recommends \
 && rm -rf /var/lib/apt/lists/*
COPY . /src
RUN cmake -S /src -B /build -G Ninja -DCMAKE_BUILD_TYPE=Release -DUSV_BUILD_TESTS=OFF \
      -DUSV_BUILD_BENCHMARKS=OFF \
 && cmake --build /build -j"$(nproc)" \
 && mkdir -p /opt/usv/bin /opt/usv/config \
 && cp /build/bin/usv-* /opt/usv/bin/ \
 && cp -r /src/config/. /opt/usv/config/ \
 && rm -rf /build
RUN useradd --system --home-dir /var/lib/usv --create-home usv
USER usv
WORKDIR /var/lib/usv
ENV USV_QOS_FILE=/opt/usv/config/qos/usv_qos.xml
