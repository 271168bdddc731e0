algo: sac
backend: sb3
env_id: sb3_vic/KukaCircleHeight-VariableGain-v0
seed: 0
conf_file: /work/main/sb3_vic/zoo_configs/sac.yml
env_kwargs:
  reward: kernel
  velocity_weight: 5.0
env_defaults:
  table_height_range:
  - 0.8
  - 1.0
  kp_range:
  - - 30.0
    - 30.0
    - 15.0
    - 15.0
    - 5.0
    - 3.0
    - 1.0
  - - 600.0
    - 600.0
    - 300.0
    - 300.0
    - 100.0
    - 60.0
    - 20.0
  target_map: relative
  target_span: 0.1
hyperparams:
  n_timesteps: 150000
  policy: MlpPolicy
  learning_rate: 0.001
  buffer_size: 200000
  learning_starts: 5000
  batch_size: 256
  gamma: 0.98
  tau: 0.005
  train_freq: 1
  gradient_steps: 1
  ent_coef: auto
  policy_kwargs: dict(net_arch=[64, 64])
sb3_vic_version: 0.1.0
