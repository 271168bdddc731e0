search:
  algo: td3
  n_timesteps: 30000
  trials: 6
  eval_freq: 5000
  eval_episodes: 3
  grace_period: 10000
  seed: 0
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
results:
  Hopper-Torque-v0:
  - trial: efc61e34
    params:
      learning_rate: 0.0018571470500322541
      noise_std: 0.3115579679011618
      net_arch: '[128, 128]'
      learning_starts: 5000
      train_freq: 4
      gradient_steps: -1
    env_steps: 30000
    score: 56.724174000000005
    packaged: false
  - trial: b481d405
    params:
      learning_rate: 0.0010615360772719654
      noise_std: 0.3860757465489678
      net_arch: '[64, 64]'
      learning_starts: 5000
      train_freq: 4
      gradient_steps: 1
    env_steps: 30000
    score: -32.181377000000005
    packaged: false
  - trial: 652f84fa
    params:
      learning_rate: 0.001
      noise_std: 0.3
      net_arch: '[64, 64]'
      learning_starts: 5000
      train_freq: 1
      gradient_steps: 1
    env_steps: 30000
    score: -74.48191733333333
    packaged: true
  - trial: a2813369
    params:
      learning_rate: 0.0028558776451619457
      noise_std: 0.41966342568668946
      net_arch: '[128, 128]'
      learning_starts: 5000
      train_freq: 4
      gradient_steps: 1
    env_steps: 30000
    score: -136.37783233333334
    packaged: false
  - trial: 04580c39
    params:
      learning_rate: 0.0006864820016633524
      noise_std: 0.2748127815197366
      net_arch: '[64, 64]'
      learning_starts: 5000
      train_freq: 1
      gradient_steps: -1
    env_steps: 10000
    score: -27.221777333333335
    packaged: false
  - trial: dc2d3bc9
    params:
      learning_rate: 0.0005516668234576248
      noise_std: 0.40969347577368664
      net_arch: '[128, 128]'
      learning_starts: 5000
      train_freq: 4
      gradient_steps: 1
    env_steps: 10000
    score: -204.68948500000002
    packaged: false
  Hopper-FixedGain-v0:
  - trial: 6a6ab682
    params:
      learning_rate: 0.0018571470500322541
      noise_std: 0.3115579679011618
      net_arch: '[128, 128]'
      learning_starts: 5000
      train_freq: 4
      gradient_steps: -1
    env_steps: 30000
    score: 117.10214066666667
    packaged: false
  - trial: a2d92721
    params:
      learning_rate: 0.0010615360772719654
      noise_std: 0.3860757465489678
      net_arch: '[64, 64]'
      learning_starts: 5000
      train_freq: 4
      gradient_steps: 1
    env_steps: 30000
    score: 6.5521063333333345
    packaged: false
  - trial: b4bb2d14
    params:
      learning_rate: 0.001
      noise_std: 0.3
      net_arch: '[64, 64]'
      learning_starts: 5000
      train_freq: 1
      gradient_steps: 1
    env_steps: 30000
    score: -7.2157469999999995
    packaged: true
  - trial: 80588e5d
    params:
      learning_rate: 0.0005516668234576248
      noise_std: 0.40969347577368664
      net_arch: '[128, 128]'
      learning_starts: 5000
      train_freq: 4
      gradient_steps: 1
    env_steps: 10000
    score: -23.138347666666665
    packaged: false
  - trial: 57ad10c9
    params:
      learning_rate: 0.0006864820016633524
      noise_std: 0.2748127815197366
      net_arch: '[64, 64]'
      learning_starts: 5000
      train_freq: 1
      gradient_steps: -1
    env_steps: 10000
    score: -67.021667
    packaged: false
  - trial: eb9bbf68
    params:
      learning_rate: 0.0028558776451619457
      noise_std: 0.41966342568668946
      net_arch: '[128, 128]'
      learning_starts: 5000
      train_freq: 4
      gradient_steps: 1
    env_steps: 10000
    score: -124.61964533333332
    packaged: false
  Hopper-VariableGain-v0:
  - trial: 0732bca3
    params:
      learning_rate: 0.001
      noise_std: 0.3
      net_arch: '[64, 64]'
      learning_starts: 5000
      train_freq: 1
      gradient_steps: 1
    env_steps: 30000
    score: 45.681368666666664
    packaged: true
  - trial: f3380816
    params:
      learning_rate: 0.0010615360772719654
      noise_std: 0.3860757465489678
      net_arch: '[64, 64]'
      learning_starts: 5000
      train_freq: 4
      gradient_steps: 1
    env_steps: 30000
    score: 33.771321
    packaged: false
  - trial: a12bbf38
    params:
      learning_rate: 0.0005516668234576248
      noise_std: 0.40969347577368664
      net_arch: '[128, 128]'
      learning_starts: 5000
      train_freq: 4
      gradient_steps: 1
    env_steps: 30000
    score: 13.570576333333333
    packaged: false
  - trial: d495ae5c
    params:
      learning_rate: 0.0006864820016633524
      noise_std: 0.2748127815197366
      net_arch: '[64, 64]'
      learning_starts: 5000
      train_freq: 1
      gradient_steps: -1
    env_steps: 30000
    score: -32.63774
    packaged: false
  - trial: b8aa8572
    params:
      learning_rate: 0.0018571470500322541
      noise_std: 0.3115579679011618
      net_arch: '[128, 128]'
      learning_starts: 5000
      train_freq: 4
      gradient_steps: -1
    env_steps: 10000
    score: -8.716646333333333
    packaged: false
  - trial: ce877440
    params:
      learning_rate: 0.0028558776451619457
      noise_std: 0.41966342568668946
      net_arch: '[128, 128]'
      learning_starts: 5000
      train_freq: 4
      gradient_steps: 1
    env_steps: 10000
    score: -25.08950866666667
    packaged: false
