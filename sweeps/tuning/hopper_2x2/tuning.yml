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
  Hopper-FixedGain-v0__kp=10.0:
  - trial: 87eb6f26
    params:
      learning_rate: 0.0023055015973596237
      noise_std: 0.33627138199254714
      net_arch: '[128, 128]'
      learning_starts: 5000
      train_freq: 1
      gradient_steps: -1
    env_steps: 60000
    score: 225.8602805
    packaged: false
  - trial: d49af271
    params:
      learning_rate: 0.0029011195266043497
      noise_std: 0.38284454563661713
      net_arch: '[128, 128]'
      learning_starts: 5000
      train_freq: 1
      gradient_steps: -1
    env_steps: 60000
    score: 224.2358575
    packaged: false
  - trial: '29802858'
    params:
      learning_rate: 0.0018571470500322541
      noise_std: 0.3115579679011618
      net_arch: '[128, 128]'
      learning_starts: 5000
      train_freq: 4
      gradient_steps: -1
    env_steps: 60000
    score: 219.080062
    packaged: true
  - trial: 4ff39f8f
    params:
      learning_rate: 0.0018571470500322541
      noise_std: 0.3115579679011618
      net_arch: '[128, 128]'
      learning_starts: 5000
      train_freq: 4
      gradient_steps: -1
    env_steps: 60000
    score: 219.080062
    packaged: true
  - trial: 2a16343d
    params:
      learning_rate: 0.0018495883900263629
      noise_std: 0.26418494131901143
      net_arch: '[128, 128]'
      learning_starts: 1000
      train_freq: 4
      gradient_steps: -1
    env_steps: 60000
    score: 214.9493379
    packaged: false
  - trial: 8c6c04c8
    params:
      learning_rate: 0.0021952663649774597
      noise_std: 0.3433499987019011
      net_arch: '[128, 128]'
      learning_starts: 5000
      train_freq: 1
      gradient_steps: -1
    env_steps: 60000
    score: 212.0579292
    packaged: false
  - trial: dc9fa15f
    params:
      learning_rate: 0.0012902043721683455
      noise_std: 0.292185124983036
      net_arch: '[128, 128]'
      learning_starts: 1000
      train_freq: 4
      gradient_steps: -1
    env_steps: 60000
    score: 210.75216749999998
    packaged: false
  - trial: 47132f9c
    params:
      learning_rate: 0.002273676897926935
      noise_std: 0.40635581476829347
      net_arch: '[128, 128]'
      learning_starts: 1000
      train_freq: 4
      gradient_steps: -1
    env_steps: 60000
    score: 206.9718209
    packaged: false
  - trial: b85faba7
    params:
      learning_rate: 0.0018102414951488505
      noise_std: 0.4732290239415168
      net_arch: '[128, 128]'
      learning_starts: 5000
      train_freq: 4
      gradient_steps: -1
    env_steps: 60000
    score: 206.19993699999998
    packaged: false
  - trial: f1dadb89
    params:
      learning_rate: 0.002256942706138621
      noise_std: 0.20625815185662327
      net_arch: '[128, 128]'
      learning_starts: 5000
      train_freq: 4
      gradient_steps: -1
    env_steps: 60000
    score: 205.4430006
    packaged: false
  - trial: aeaae68f
    params:
      learning_rate: 0.002841716308815722
      noise_std: 0.28746048065908064
      net_arch: '[64, 64]'
      learning_starts: 1000
      train_freq: 1
      gradient_steps: 1
    env_steps: 60000
    score: 205.1752254
    packaged: false
  - trial: 0db354f0
    params:
      learning_rate: 0.0013606746498031409
      noise_std: 0.35217444751281257
      net_arch: '[128, 128]'
      learning_starts: 5000
      train_freq: 4
      gradient_steps: -1
    env_steps: 60000
    score: 201.8354059
    packaged: false
  - trial: dcbaa951
    params:
      learning_rate: 0.0007435364619058308
      noise_std: 0.2396288725472267
      net_arch: '[128, 128]'
      learning_starts: 5000
      train_freq: 4
      gradient_steps: -1
    env_steps: 60000
    score: 183.79630149999997
    packaged: false
  - trial: 633033c8
    params:
      learning_rate: 0.0006247269008869789
      noise_std: 0.3669641519854727
      net_arch: '[128, 128]'
      learning_starts: 1000
      train_freq: 1
      gradient_steps: 1
    env_steps: 60000
    score: 155.3804301
    packaged: false
  - trial: ee6cf7d9
    params:
      learning_rate: 0.0010615360772719654
      noise_std: 0.3860757465489678
      net_arch: '[64, 64]'
      learning_starts: 5000
      train_freq: 4
      gradient_steps: 1
    env_steps: 60000
    score: 54.7992835
    packaged: false
  - trial: a71ec4a6
    params:
      learning_rate: 0.002907290380851678
      noise_std: 0.23937922118038235
      net_arch: '[128, 128]'
      learning_starts: 1000
      train_freq: 4
      gradient_steps: -1
    env_steps: 20000
    score: 125.77936039999999
    packaged: false
  - trial: 98b33cf3
    params:
      learning_rate: 0.001722582044188842
      noise_std: 0.23077903426315932
      net_arch: '[128, 128]'
      learning_starts: 5000
      train_freq: 1
      gradient_steps: -1
    env_steps: 20000
    score: 115.3787927
    packaged: false
  - trial: 11439b42
    params:
      learning_rate: 0.0012753740813077118
      noise_std: 0.15400366732674148
      net_arch: '[128, 128]'
      learning_starts: 5000
      train_freq: 4
      gradient_steps: -1
    env_steps: 20000
    score: 92.8589952
    packaged: false
  - trial: 18ba7c80
    params:
      learning_rate: 0.0020953473642953066
      noise_std: 0.21309084623540106
      net_arch: '[64, 64]'
      learning_starts: 5000
      train_freq: 4
      gradient_steps: -1
    env_steps: 20000
    score: 65.8829766
    packaged: false
  - trial: 3e37afc8
    params:
      learning_rate: 0.0017027469209309446
      noise_std: 0.31217788340907676
      net_arch: '[128, 128]'
      learning_starts: 5000
      train_freq: 1
      gradient_steps: -1
    env_steps: 20000
    score: 58.35726210000001
    packaged: false
  - trial: 23c77496
    params:
      learning_rate: 0.0028558776451619457
      noise_std: 0.41966342568668946
      net_arch: '[128, 128]'
      learning_starts: 5000
      train_freq: 4
      gradient_steps: 1
    env_steps: 20000
    score: 56.61548119999999
    packaged: false
  - trial: 7ace1630
    params:
      learning_rate: 0.0011151108079611323
      noise_std: 0.27544060538492815
      net_arch: '[64, 64]'
      learning_starts: 1000
      train_freq: 1
      gradient_steps: 1
    env_steps: 20000
    score: 54.53788859999999
    packaged: false
  - trial: 7d7dae16
    params:
      learning_rate: 0.0020711473994646148
      noise_std: 0.3380522469834208
      net_arch: '[64, 64]'
      learning_starts: 5000
      train_freq: 4
      gradient_steps: -1
    env_steps: 20000
    score: 47.2918178
    packaged: false
  - trial: 917feb4c
    params:
      learning_rate: 0.002720855303259549
      noise_std: 0.2857657546890978
      net_arch: '[128, 128]'
      learning_starts: 5000
      train_freq: 4
      gradient_steps: 1
    env_steps: 20000
    score: 44.072242200000005
    packaged: false
  - trial: d2293ecf
    params:
      learning_rate: 0.0012128269584282293
      noise_std: 0.43892413792448626
      net_arch: '[128, 128]'
      learning_starts: 5000
      train_freq: 4
      gradient_steps: -1
    env_steps: 20000
    score: 35.6814915
    packaged: false
  - trial: aaf7d073
    params:
      learning_rate: 0.0006864820016633524
      noise_std: 0.2748127815197366
      net_arch: '[64, 64]'
      learning_starts: 5000
      train_freq: 1
      gradient_steps: -1
    env_steps: 20000
    score: 24.9341775
    packaged: false
  - trial: e60b6217
    params:
      learning_rate: 0.0005516668234576248
      noise_std: 0.40969347577368664
      net_arch: '[128, 128]'
      learning_starts: 5000
      train_freq: 4
      gradient_steps: 1
    env_steps: 20000
    score: 21.917298600000002
    packaged: false
  - trial: 114fe936
    params:
      learning_rate: 0.002690912124985378
      noise_std: 0.1425369461668856
      net_arch: '[128, 128]'
      learning_starts: 5000
      train_freq: 4
      gradient_steps: 1
    env_steps: 20000
    score: 20.856738599999996
    packaged: false
  - trial: d207b635
    params:
      learning_rate: 0.0004326043064155208
      noise_std: 0.14415005646572207
      net_arch: '[64, 64]'
      learning_starts: 5000
      train_freq: 1
      gradient_steps: 1
    env_steps: 20000
    score: 17.5396301
    packaged: false
  - trial: d1edd1cb
    params:
      learning_rate: 0.0006238848420562799
      noise_std: 0.265705197805868
      net_arch: '[128, 128]'
      learning_starts: 1000
      train_freq: 1
      gradient_steps: -1
    env_steps: 20000
    score: 0.0736731000000006
    packaged: false
