# LTLCodeGen planning service image: a build stage with the full toolchain, and a slim runtime
# stage with only the shared libraries, a non-root user and a gRPC health check.
# Both stages install their packages with deploy/install-deps.sh, like the README and CI.
#   podman build --isolation=chroot --pull=never --format docker -t ltlcodegen .
#   (--format docker keeps the HEALTHCHECK, which OCI images cannot hold; deploy/check-image.sh
#   builds and tries the image without a Docker engine)
FROM docker.io/library/debian:bookworm AS build
COPY deploy/install-deps.sh /src/deploy/install-deps.sh
RUN /src/deploy/install-deps.sh
# Only what the build reads: edits to docs, deploy scripts, prompts or tests reuse the compiled
# layer (a full build takes 20-40 minutes on two cores).
COPY CMakeLists.txt /src/
COPY proto /src/proto
COPY core /src/core
COPY server /src/server
COPY client /src/client
RUN cmake -S /src -B /build -G Ninja -DCMAKE_BUILD_TYPE=Release \
      -DLTLCG_BUILD_TESTS=OFF -DLTLCG_BUILD_BENCHMARKS=OFF \
 && cmake --build /build -j "$(nproc)" --target ltlcg ltlcg-server ltlcg-mock-llm \
 && mkdir -p /out/bin \
 && cp /build/bin/ltlcg /build/bin/ltlcg-server /build/bin/ltlcg-mock-llm /out/bin/ \
 && strip /out/bin/*

FROM docker.io/library/debian:bookworm AS runtime
COPY deploy/install-deps.sh /tmp/install-deps.sh
RUN /tmp/install-deps.sh --runtime \
 && apt-get clean && rm -rf /var/lib/apt/lists/* /tmp/install-deps.sh \
 && groupadd --system --gid 10001 ltlcg \
 && useradd --system --uid 10001 --gid 10001 --home-dir /var/lib/ltlcg --create-home \
      --shell /usr/sbin/nologin ltlcg \
 && mkdir -p /var/lib/ltlcg/sessions && chown -R 10001:10001 /var/lib/ltlcg
COPY --from=build /out/bin/ /usr/local/bin/
COPY prompts /usr/share/ltlcg/prompts
COPY deploy/demo /usr/share/ltlcg/demo
# Numeric, so orchestrators can verify runAsNonRoot without reading /etc/passwd.
USER 10001:10001
WORKDIR /var/lib/ltlcg
EXPOSE 50051 9464
VOLUME /var/lib/ltlcg/sessions
# The health check probes the plaintext health-only endpoint on the container's loopback, so it
# keeps working when the server runs with --tls_cert (an ENV, not a CMD flag, so it stays when
# CMD is overridden). Kubernetes' gRPC probes cannot do TLS either: point them at
# LTLCG_HEALTH_LISTEN=0.0.0.0:50052.
ENV LTLCG_HEALTH_LISTEN=127.0.0.1:50052
HEALTHCHECK --interval=10s --timeout=3s --start-period=5s --retries=3 \
  CMD ["ltlcg", "health", "--target", "127.0.0.1:50052"]
ENTRYPOINT ["ltlcg-server"]
CMD ["--listen=0.0.0.0:50051", "--metrics_listen=0.0.0.0:9464", \
     "--session_dir=/var/lib/ltlcg/sessions", "--prompt_dir=/usr/share/ltlcg/prompts"]
