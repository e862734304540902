# glgrade across machines, here on one: PostgreSQL 15, one API server, N grading workers
# (docs/server.md, "Several machines"). The source of truth for how the stack runs; the flags are
# explained in docker/README.md ("Why these flags").
#
#   podman build -f docker/Dockerfile -t localhost/glgrade:latest .      (docker/README.md)
#   GLGRADE_DB_PASSWORD=... GLGRADE_ADMIN_PASSWORD=... podman-compose -f docker/compose.yaml up -d
#
# More workers: copy worker-2 with its own name and --slot-base (sandbox UIDs stay distinct).
# The services reach each other by name on the project's network (podman: CNI's dnsname plugin
# or netavark); only the API's port is published.

x-glgrade: &glgrade
  image: ${GLGRADE_IMAGE:-localhost/glgrade:latest}
  depends_on: [db]
  restart: on-failure
  # The sandbox inside the container (docker/entrypoint.sh): bubblewrap needs /proc unmasked to
  # mount a box's own /proc; the entrypoint needs SYS_ADMIN (remount the cgroups writable, a
  # cgroup namespace), CHOWN and SETPCAP once, the service then keeps SETUID, SETGID, KILL only.
  cap_drop: [ALL]
  cap_add: [SETUID, SETGID, KILL, CHOWN, SETPCAP, SYS_ADMIN]
  security_opt: ["unmask=/proc/*"]
  ulimits:
    nofile: {soft: 1024, hard: 1024}
    nproc: {soft: 1024, hard: 1024}
  environment: &glgrade-env
    GLGRADE_DB: postgresql://glgrade:${GLGRADE_DB_PASSWORD:?set GLGRADE_DB_PASSWORD}@db:5432/glgrade
    GLGRADE_LEASE_SECONDS: "60"

services:
  db:
    image: ${GLGRADE_IMAGE:-localhost/glgrade:latest}
    entrypoint: ["/opt/glgrade/docker/postgres.sh"]
    restart: on-failure
    cap_drop: [ALL]
    cap_add: [SETUID, SETGID, CHOWN, FOWNER, DAC_OVERRIDE]
    ulimits:
      nofile: {soft: 1024, hard: 1024}
      nproc: {soft: 1024, hard: 1024}
    environment:
      GLGRADE_DB_PASSWORD: ${GLGRADE_DB_PASSWORD:?set GLGRADE_DB_PASSWORD}
    volumes:
      - pgdata:/var/lib/postgresql/data

  api:
    <<: *glgrade
    command: [serve, --listen, "0.0.0.0:8080", --data, /var/lib/glgrade, --workers, "0"]
    ports: ["${GLGRADE_PORT:-8080}:8080"]
    environment:
      <<: *glgrade-env
      GLGRADE_ADMIN_PASSWORD: ${GLGRADE_ADMIN_PASSWORD:?set GLGRADE_ADMIN_PASSWORD}
    volumes:
      - apidata:/var/lib/glgrade

  worker-1:
    <<: *glgrade
    command: [worker, --data, /var/lib/glgrade, --workers, "1", --slot-base, "100"]

  worker-2:
    <<: *glgrade
    command: [worker, --data, /var/lib/glgrade, --workers, "1", --slot-base, "200"]

volumes:
  pgdata:
  apidata:
