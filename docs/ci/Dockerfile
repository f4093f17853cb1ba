# docs/ci/Dockerfile -- the image the Kubernetes Jobs run (docs/ci/kubernetes.yaml): Debian 12
# with the glint package and a glint checkout's goldens, scenes and CI scripts in /opt/glint.
# Build it in a glint checkout holding dist/glint.deb (cd build && cpack -G DEB -B ../dist):
#   docker build -f docs/ci/Dockerfile -t registry.example.com/glint-check:0.1 .
FROM debian:12
COPY dist/glint.deb /tmp/glint.deb
RUN apt-get update && apt-get install -y --no-install-recommends /tmp/glint.deb libcgal-demo \
    && rm -rf /var/lib/apt/lists/* /tmp/glint.deb
COPY golden /opt/glint/golden
COPY scenes /opt/glint/scenes
COPY docs/ci /opt/glint/docs/ci
