search:
  algo: td3
  backend: sbx
  conf_file: sweeps/paper/hopper_study_zoo.yml
  n_timesteps: 60000
  trials: 30
  startup_trials: 10
  eval_freq: 10000
  eval_episodes: 5
  grace_period: 20000
  seed: 0
  seeds:
  - 0
  - 1
  search:
    learning_rate:
      loguniform:
      - 0.0003
      - 0.003
    noise_std:
      uniform:
      - 0.1
      - 0.5
    net_arch:
      choice:
      - - 64
        - 64
      - - 128
        - 128
    learning_starts:
      choice:
      - 1000
      - 5000
    train_freq:
      choice:
      - 1
      - 4
    gradient_steps:
      choice:
      - 1
      - -1
results: {}
