# KubeRay RayService for the echoagent motion server (docs/deploy.md).
#
#   kubectl create secret generic echoagent-token --from-literal=token="$(openssl rand -hex 24)"
#   kubectl apply -f examples/ray/rayservice.yaml
#   clients: RemoteGenerator("ws://echoagent-serve-svc:8000/", token=...)  (in-cluster), or
#   put a websocket-capable Ingress / load balancer (long idle timeout) in front of it.
#
# The image is the Ray image plus echoagent, for example:
#   FROM rayproject/ray:2.61.0-py311
#   RUN pip install --no-cache-dir torch==2.13.0 'echoagent[ray]==0.1.0'
# (a GPU worker group needs the CUDA build of torch instead: `pip install torch` there).
apiVersion: ray.io/v1
kind: RayService
metadata:
  name: echoagent
spec:
  serviceUnhealthySecondThreshold: 900
  deploymentUnhealthySecondThreshold: 300
  serveConfigV2: |
    proxy_location: EveryNode
    http_options:
      host: 0.0.0.0
      port: 8000
    applications:
      - name: echoagent
        route_prefix: /
        import_path: echoagent.serve_ray:build_app
        args:
          generator: local
          sessions: 24
          waiting: 64
          autoscale: "2:84"
          target: 18
          upscale_delay_s: 5
          downscale_delay_s: 120
          num_cpus: 1
          num_gpus: 0
          host: 0.0.0.0
  rayClusterConfig:
    rayVersion: "2.61.0"
    enableInTreeAutoscaling: true     # nodes follow the replicas Serve asks for
    headGroupSpec:
      rayStartParams:
        num-cpus: "0"                 # the head runs the controller and a proxy, no replica
      template:
        spec:
          containers:
            - name: ray-head
              image: registry.example.com/echoagent-ray:0.1.0
              env: &token
                - name: ECHOAGENT_TOKEN
                  valueFrom:
                    secretKeyRef: {name: echoagent-token, key: token}
              ports:
                - {containerPort: 6379, name: gcs-server}
                - {containerPort: 8265, name: dashboard}
                - {containerPort: 8000, name: serve}
              resources:
                requests: {cpu: "2", memory: 4Gi}
                limits: {cpu: "2", memory: 4Gi}
    workerGroupSpecs:
      - groupName: cpu
        replicas: 1
        minReplicas: 1
        maxReplicas: 12
        rayStartParams: {}
        template:
          spec:
            containers:
              - name: ray-worker
                image: registry.example.com/echoagent-ray:0.1.0
                env: *token
                resources:             # 16 CPUs: 14 replicas + the node's proxy
                  requests: {cpu: "16", memory: 32Gi}
                  limits: {cpu: "16", memory: 32Gi}
      - groupName: gpu                 # for `num_gpus: 0.25` replicas (set num_cpus to match)
        replicas: 0
        minReplicas: 0
        maxReplicas: 4
        rayStartParams: {}
        template:
          spec:
            containers:
              - name: ray-worker
                image: registry.example.com/echoagent-ray-cuda:0.1.0
                env: *token
                resources:
                  requests: {cpu: "8", memory: 32Gi, nvidia.com/gpu: "1"}
                  limits: {cpu: "8", memory: 32Gi, nvidia.com/gpu: "1"}
