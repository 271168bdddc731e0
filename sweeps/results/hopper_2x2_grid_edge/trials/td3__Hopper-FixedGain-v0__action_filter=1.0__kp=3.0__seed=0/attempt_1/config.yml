algo: td3
backend: sbx
env_id: sb3_vic/Hopper-FixedGain-v0
seed: 0
conf_file: sweeps/tuning/hopper_2x2/tuned.yml
hyperparams_source: tuned.yml's entry for sb3_vic/Hopper-FixedGain-v0
env_kwargs:
  kp: 3.0
  action_filter: 1.0
env_defaults:
  decimation: 16
  episode_duration: 2.0
  tau_max: 2.5
  max_joint_velocity: 80.0
  randomize_ground: true
  ground_range:
  - -0.05
  - 0.05
  ground_change_interval:
  - 0.5
  - 1.0
  height_weight: 1.0
  flight_weight: 10.0
  impact_weight: 1.0
  impact_threshold: 10.0
  smoothness_weight: 0.01
  target_smoothness_weight: 0.0
  gain_smoothness_weight: 0.0
  height_reward: per_step
  impact_shape: above_limit
  divergence_velocity: 1000.0
  actuator: null
  kd: null
  target_map: range
  target_span: null
  action_filter: 0.15
  observe_filter: false
  kp: 5.0
hyperparams:
  n_timesteps: 150000
  policy: MlpPolicy
  learning_rate: 0.0023055015973596237
  buffer_size: 200000
  learning_starts: 5000
  batch_size: 256
  gamma: 0.98
  train_freq: 1
  gradient_steps: -1
  noise_type: normal
  noise_std: 0.33627138199254714
  policy_kwargs: dict(net_arch=[128, 128])
sb3_vic_version: 0.2.0.dev0
group:
  seeds:
  - 0
  - 1
  - 2
  trials:
  - td3__Hopper-FixedGain-v0__action_filter=1.0__kp=3.0__seed=0
  - td3__Hopper-FixedGain-v0__action_filter=1.0__kp=3.0__seed=1
  - td3__Hopper-FixedGain-v0__action_filter=1.0__kp=3.0__seed=2
