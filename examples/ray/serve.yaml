# The echoagent motion server as a Ray Serve application (docs/deploy.md).
#
#   ECHOAGENT_TOKEN=... serve run examples/ray/serve.yaml        # on a Ray cluster or locally
#   ECHOAGENT_TOKEN=... serve deploy examples/ray/serve.yaml     # onto a running cluster
#
# Every node needs `pip install 'echoagent[ray]'` (the same version); the replicas read
# ECHOAGENT_TOKEN from their environment (set it on every node, e.g. from a Kubernetes
# Secret: examples/ray/rayservice.yaml). Without a token the app refuses to start on a
# non-loopback host, as `echoagent serve` does.
proxy_location: EveryNode          # one proxy per node; a load balancer spreads over them
http_options:
  host: 0.0.0.0
  port: 8000
applications:
  - name: echoagent
    route_prefix: /                # clients: RemoteGenerator("ws://<node>:8000/")
    import_path: echoagent.serve_ray:build_app
    args:                          # echoagent.serve_ray.RayServeConfig fields
      generator: local             # the shipped model (or `weights: /path/to/dir`)
      sessions: 24                 # connections per replica = max_ongoing_requests
                                   # (a RemoteGenerator holds 1 + 1 per open session)
      waiting: 64                  # connections Ray queues while every replica is full
      autoscale: "2:40"            # replicas, scaled on open connections per replica
      target: 18                   # aim: 18 of 24 connections in use per replica
      upscale_delay_s: 5
      downscale_delay_s: 120
      num_cpus: 1                  # one torch thread per replica (LocalGenerator threads=1)
      num_gpus: 0                  # e.g. 0.25: four replicas share a GPU, device cuda
      host: 0.0.0.0                # where the proxies listen (the token rule checks it)
      idle_timeout: 120
      allow_origins: []            # web pages that may connect, e.g. ["https://app.example"]
      graceful_shutdown_timeout_s: 20
