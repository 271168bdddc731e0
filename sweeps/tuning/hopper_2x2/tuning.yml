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
results:
  Hopper-VariableGain-v0:
  - trial: 8290e284
    params:
      learning_rate: 0.00271766559804893
      noise_std: 0.2155946338217541
      net_arch: '[128, 128]'
      learning_starts: 5000
      train_freq: 4
      gradient_steps: -1
    env_steps: 60000
    score: 194.4832041
    packaged: false
  - trial: 0893f001
    params:
      learning_rate: 0.0018731704541833068
      noise_std: 0.3588275276741419
      net_arch: '[128, 128]'
      learning_starts: 5000
      train_freq: 4
      gradient_steps: -1
    env_steps: 60000
    score: 189.4193067
    packaged: false
  - trial: 38086e77
    params:
      learning_rate: 0.002256942706138621
      noise_std: 0.20625815185662327
      net_arch: '[128, 128]'
      learning_starts: 5000
      train_freq: 4
      gradient_steps: -1
    env_steps: 60000
    score: 182.47992069999998
    packaged: false
  - trial: b3e6e27c
    params:
      learning_rate: 0.0012401170868859923
      noise_std: 0.2717009821646452
      net_arch: '[128, 128]'
      learning_starts: 5000
      train_freq: 4
      gradient_steps: -1
    env_steps: 60000
    score: 163.5180785
    packaged: false
  - trial: f76581d1
    params:
      learning_rate: 0.0018571470500322541
      noise_std: 0.3115579679011618
      net_arch: '[128, 128]'
      learning_starts: 5000
      train_freq: 4
      gradient_steps: -1
    env_steps: 60000
    score: 157.5587356
    packaged: false
  - trial: 3dca1aa0
    params:
      learning_rate: 0.0024072534842359272
      noise_std: 0.2867476364893929
      net_arch: '[128, 128]'
      learning_starts: 5000
      train_freq: 4
      gradient_steps: -1
    env_steps: 60000
    score: 152.1913847
    packaged: false
  - trial: 997eaec4
    params:
      learning_rate: 0.0012680072096757683
      noise_std: 0.2826066909488071
      net_arch: '[128, 128]'
      learning_starts: 5000
      train_freq: 4
      gradient_steps: -1
    env_steps: 60000
    score: 109.4888642
    packaged: false
  - trial: 9dc69c83
    params:
      learning_rate: 0.001
      noise_std: 0.3
      net_arch: '[64, 64]'
      learning_starts: 5000
      train_freq: 1
      gradient_steps: 1
    env_steps: 60000
    score: 87.3963224
    packaged: true
  - trial: 83d3fa7b
    params:
      learning_rate: 0.002841716308815722
      noise_std: 0.28746048065908064
      net_arch: '[64, 64]'
      learning_starts: 1000
      train_freq: 1
      gradient_steps: 1
    env_steps: 60000
    score: 86.1732829
    packaged: false
  - trial: 32868d3c
    params:
      learning_rate: 0.0004326043064155208
      noise_std: 0.14415005646572207
      net_arch: '[64, 64]'
      learning_starts: 5000
      train_freq: 1
      gradient_steps: 1
    env_steps: 60000
    score: 39.7799151
    packaged: false
  - trial: 41421fc7
    params:
      learning_rate: 0.0016393628274860878
      noise_std: 0.23271484285704944
      net_arch: '[128, 128]'
      learning_starts: 5000
      train_freq: 4
      gradient_steps: 1
    env_steps: 60000
    score: 38.231324
    packaged: false
  - trial: cb327d8b
    params:
      learning_rate: 0.0010615360772719654
      noise_std: 0.3860757465489678
      net_arch: '[64, 64]'
      learning_starts: 5000
      train_freq: 4
      gradient_steps: 1
    env_steps: 60000
    score: 31.320922200000002
    packaged: false
  - trial: cee4ab2f
    params:
      learning_rate: 0.001316630878852114
      noise_std: 0.16616753601375245
      net_arch: '[64, 64]'
      learning_starts: 5000
      train_freq: 1
      gradient_steps: 1
    env_steps: 20000
    score: 27.282446399999998
    packaged: false
  - trial: bbc3b01e
    params:
      learning_rate: 0.002317617158478357
      noise_std: 0.38447170858598406
      net_arch: '[64, 64]'
      learning_starts: 5000
      train_freq: 4
      gradient_steps: -1
    env_steps: 20000
    score: 27.200649
    packaged: false
  - trial: 1e5b4873
    params:
      learning_rate: 0.0006864820016633524
      noise_std: 0.2748127815197366
      net_arch: '[64, 64]'
      learning_starts: 5000
      train_freq: 1
      gradient_steps: -1
    env_steps: 20000
    score: 26.3450692
    packaged: false
  - trial: 4771be10
    params:
      learning_rate: 0.0006238848420562799
      noise_std: 0.265705197805868
      net_arch: '[128, 128]'
      learning_starts: 1000
      train_freq: 1
      gradient_steps: -1
    env_steps: 20000
    score: 20.9567184
    packaged: false
  - trial: d09cc427
    params:
      learning_rate: 0.0015215279055330374
      noise_std: 0.1780678597977256
      net_arch: '[128, 128]'
      learning_starts: 5000
      train_freq: 4
      gradient_steps: -1
    env_steps: 20000
    score: 17.9618721
    packaged: false
  - trial: 46cc71c6
    params:
      learning_rate: 0.000965229383816326
      noise_std: 0.3417167432302062
      net_arch: '[128, 128]'
      learning_starts: 1000
      train_freq: 4
      gradient_steps: -1
    env_steps: 20000
    score: 14.215415900000002
    packaged: false
  - trial: 00d0a09d
    params:
      learning_rate: 0.0006247269008869789
      noise_std: 0.3669641519854727
      net_arch: '[128, 128]'
      learning_starts: 1000
      train_freq: 1
      gradient_steps: 1
    env_steps: 20000
    score: 13.6481646
    packaged: false
  - trial: 5a38c32a
    params:
      learning_rate: 0.0012498559071593097
      noise_std: 0.35510664162777533
      net_arch: '[128, 128]'
      learning_starts: 5000
      train_freq: 4
      gradient_steps: -1
    env_steps: 20000
    score: 12.605350299999998
    packaged: false
  - trial: b94241fd
    params:
      learning_rate: 0.001954861386561762
      noise_std: 0.4887628341790143
      net_arch: '[128, 128]'
      learning_starts: 5000
      train_freq: 4
      gradient_steps: 1
    env_steps: 20000
    score: 5.5347526000000045
    packaged: false
  - trial: a9850a04
    params:
      learning_rate: 0.0005516668234576248
      noise_std: 0.40969347577368664
      net_arch: '[128, 128]'
      learning_starts: 5000
      train_freq: 4
      gradient_steps: 1
    env_steps: 20000
    score: 4.5162131
    packaged: false
  - trial: 7b1202b8
    params:
      learning_rate: 0.002725096978046567
      noise_std: 0.11525177264001973
      net_arch: '[128, 128]'
      learning_starts: 5000
      train_freq: 4
      gradient_steps: -1
    env_steps: 20000
    score: 1.7930398999999995
    packaged: false
  - trial: e05e0172
    params:
      learning_rate: 0.0028558776451619457
      noise_std: 0.41966342568668946
      net_arch: '[128, 128]'
      learning_starts: 5000
      train_freq: 4
      gradient_steps: 1
    env_steps: 20000
    score: -0.8433728000000009
    packaged: false
  - trial: d97194e8
    params:
      learning_rate: 0.0016008905254495359
      noise_std: 0.10792751613200036
      net_arch: '[128, 128]'
      learning_starts: 5000
      train_freq: 4
      gradient_steps: -1
    env_steps: 20000
    score: -10.587365199999999
    packaged: false
  - trial: 2243f091
    params:
      learning_rate: 0.0009694204015717644
      noise_std: 0.16907357419633726
      net_arch: '[128, 128]'
      learning_starts: 5000
      train_freq: 4
      gradient_steps: -1
    env_steps: 20000
    score: -37.1375584
    packaged: false
  - trial: 12aacb8c
    params:
      learning_rate: 0.0011151108079611323
      noise_std: 0.27544060538492815
      net_arch: '[64, 64]'
      learning_starts: 1000
      train_freq: 1
      gradient_steps: 1
    env_steps: 20000
    score: -43.4697461
    packaged: false
  - trial: 5cb56555
    params:
      learning_rate: 0.0008527990155293782
      noise_std: 0.3754463255347464
      net_arch: '[128, 128]'
      learning_starts: 5000
      train_freq: 1
      gradient_steps: -1
    env_steps: 20000
    score: -53.1952488
    packaged: false
  - trial: 5f85d9e6
    params:
      learning_rate: 0.0005218625383058127
      noise_std: 0.18232844802691062
      net_arch: '[128, 128]'
      learning_starts: 5000
      train_freq: 4
      gradient_steps: -1
    env_steps: 20000
    score: -53.81673119999999
    packaged: false
  - trial: beded42a
    params:
      learning_rate: 0.001815076206928622
      noise_std: 0.21191284991594164
      net_arch: '[128, 128]'
      learning_starts: 5000
      train_freq: 1
      gradient_steps: -1
    env_steps: 20000
    score: -181.08744209999998
    packaged: false
