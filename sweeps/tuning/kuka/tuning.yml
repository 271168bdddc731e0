search:
  algo: td3
  n_timesteps: 40000
  trials: 6
  eval_freq: 10000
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
      - 0.05
      - 0.3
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
  KukaCircleHeight-FixedGain-v0:
  - trial: a97fbf14
    params:
      learning_rate: 0.0010615360772719654
      noise_std: 0.22879734159310489
      net_arch: '[64, 64]'
      learning_starts: 5000
      train_freq: 4
      gradient_steps: 1
    env_steps: 40000
    score: -457.36237766666665
    packaged: false
  - trial: 194cf5b2
    params:
      learning_rate: 0.0005516668234576248
      noise_std: 0.24355842235855418
      net_arch: '[128, 128]'
      learning_starts: 5000
      train_freq: 4
      gradient_steps: 1
    env_steps: 40000
    score: -771.2825213333332
    packaged: false
  - trial: 223b3d6a
    params:
      learning_rate: 0.001
      noise_std: 0.1
      net_arch: '[64, 64]'
      learning_starts: 5000
      train_freq: 1
      gradient_steps: 1
    env_steps: 30000
    score: -522.7267166666667
    packaged: true
  - trial: 9b655a82
    params:
      learning_rate: 0.0028558776451619457
      noise_std: 0.2497896410541809
      net_arch: '[128, 128]'
      learning_starts: 5000
      train_freq: 4
      gradient_steps: 1
    env_steps: 30000
    score: -663.9384876666667
    packaged: false
  - trial: 08d7b626
    params:
      learning_rate: 0.0006864820016633524
      noise_std: 0.15925798844983535
      net_arch: '[64, 64]'
      learning_starts: 5000
      train_freq: 1
      gradient_steps: -1
    env_steps: 10000
    score: -834.4895946666667
    packaged: false
  - trial: 31612d09
    params:
      learning_rate: 0.0018571470500322541
      noise_std: 0.1822237299382261
      net_arch: '[128, 128]'
      learning_starts: 5000
      train_freq: 4
      gradient_steps: -1
    env_steps: 10000
    score: -1523.1862186666667
    packaged: false
  KukaCircleHeight-VariableGain-v0:
  - trial: 8fa78890
    params:
      learning_rate: 0.0018571470500322541
      noise_std: 0.1822237299382261
      net_arch: '[128, 128]'
      learning_starts: 5000
      train_freq: 4
      gradient_steps: -1
    env_steps: 40000
    score: -13.777375999999999
    packaged: false
  - trial: 7c17b31a
    params:
      learning_rate: 0.0006864820016633524
      noise_std: 0.15925798844983535
      net_arch: '[64, 64]'
      learning_starts: 5000
      train_freq: 1
      gradient_steps: -1
    env_steps: 40000
    score: -172.16960566666668
    packaged: false
  - trial: 10d653a2
    params:
      learning_rate: 0.0005516668234576248
      noise_std: 0.24355842235855418
      net_arch: '[128, 128]'
      learning_starts: 5000
      train_freq: 4
      gradient_steps: 1
    env_steps: 40000
    score: -453.5149053333334
    packaged: false
  - trial: 62c8731d
    params:
      learning_rate: 0.0010615360772719654
      noise_std: 0.22879734159310489
      net_arch: '[64, 64]'
      learning_starts: 5000
      train_freq: 4
      gradient_steps: 1
    env_steps: 40000
    score: -1692.4620843333332
    packaged: false
  - trial: 1a45b303
    params:
      learning_rate: 0.0028558776451619457
      noise_std: 0.2497896410541809
      net_arch: '[128, 128]'
      learning_starts: 5000
      train_freq: 4
      gradient_steps: 1
    env_steps: 10000
    score: -1602.6086783333333
    packaged: false
  - trial: af46e282
    params:
      learning_rate: 0.001
      noise_std: 0.1
      net_arch: '[64, 64]'
      learning_starts: 5000
      train_freq: 1
      gradient_steps: 1
    env_steps: 10000
    score: -1695.7228043333334
    packaged: true
