# glgrade's service image: Debian 12, the project's packages, the project built inside the image,
# `glgrade serve` / `glgrade worker` run as the service user `glgrade` (see docker/README.md for
# the run-time flags the sandbox needs and why).
#
# Build from the repository's root:  podman build -f docker/Dockerfile -t localhost/glgrade .
ARG BASE=localhost/debian:bookworm
FROM ${BASE}

ENV DEBIAN_FRONTEND=noninteractive LANG=C.UTF-8
# scripts/packages.txt is the one list (CI installs from it too); ccache is only for the build
# below and is harmless when no cache is mounted. Its own layer: the source changes far more often.
COPY scripts/packages.txt /tmp/packages.txt
RUN apt-get update -o Acquire::Languages=none \
 && grep -v '^\s*#' /tmp/packages.txt | xargs apt-get install -y --no-install-recommends ccache \
 && rm -rf /var/lib/apt/lists/* /tmp/packages.txt

# The service user. The sandbox's slot UIDs (61000 + slot) need no /etc/passwd entry.
RUN useradd --system --home-dir /var/lib/glgrade --create-home --shell /usr/sbin/nologin glgrade

# The build is part of the image (not copied in from the host) so the image is what its
# Dockerfile says on any machine. The binaries keep compiled-in paths to the source tree
# (rubrics/, server/web/, the runtime's headers), so source and build stay at /opt/glgrade.
# A ccache mounted at /ccache (podman build -v ...) is used if present; CCACHE_BASEDIR makes its
# keys relative, so a developer's cache of another checkout hits. The tests and benchmarks are
# left out (CI runs them; here they would double the build).
COPY . /opt/glgrade
WORKDIR /opt/glgrade
RUN if [ -w /ccache ]; then export CCACHE_DIR=/ccache CCACHE_BASEDIR=/opt/glgrade CCACHE_NOHASHDIR=1; \
    else export CCACHE_DISABLE=1; fi \
 && cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DGLGRADE_SKIP="tests;bench" \
 && ninja -C build \
 && (ccache -s 2>/dev/null | grep -iE 'hits|misses' || true) \
 && find build -name '*.o' -delete

EXPOSE 8080
# Starts as root only to give the service user its cgroups, then drops to `glgrade` with
# CAP_SETUID/CAP_SETGID/CAP_KILL alone (docker/entrypoint.sh). The `db` service of compose.yaml
# runs docker/postgres.sh from the same image.
ENTRYPOINT ["/opt/glgrade/docker/entrypoint.sh"]
CMD ["serve", "--listen", "0.0.0.0:8080", "--data", "/var/lib/glgrade"]
